// A Cartesian reference point that travels in a straight line toward a (possibly moving) target
// with a speed cap and a bounded acceleration, arriving at rest. The speed cap may change every
// tick (the live speed factor): the reference speed always changes by at most a_max * dt per
// tick, so a change of speed never makes the velocity jump.
//
//   v_goal = min(v_cap, sqrt(2 a_max d)),   d = |target - p|
//   v     <- v + clamp(v_goal - v, -2 a_max dt, a_max dt)   (braking may use up to 2 a_max)
//   p     <- p + v dt (target - p) / d
// On the arrival tick the reference lands on the target and its speed (then at most 4 a_max dt)
// drops to zero.
#pragma once

#include <Eigen/Core>

namespace rad {

class PointMotion {
 public:
  explicit PointMotion(double max_accel_mps2 = 0.3) : max_accel_(max_accel_mps2) {}

  // At rest at `p` [m].
  void Reset(const Eigen::Vector3d& p) {
    position_ = p;
    velocity_.setZero();
    speed_ = 0.0;
  }
  // Immediate stop where the reference is (safety stop: the one allowed velocity jump).
  void Halt() {
    velocity_.setZero();
    speed_ = 0.0;
  }
  // One tick of `dt` [s] toward `target` [m] with speed cap `v_cap` [m/s]. Returns true when
  // the reference is at the target and at rest.
  bool Step(const Eigen::Vector3d& target, double v_cap, double dt);

  [[nodiscard]] const Eigen::Vector3d& position() const { return position_; }
  [[nodiscard]] const Eigen::Vector3d& velocity() const { return velocity_; }  // [m/s]
  [[nodiscard]] double speed() const { return speed_; }                        // [m/s]
  [[nodiscard]] double max_accel() const { return max_accel_; }                // [m/s^2]

 private:
  double max_accel_;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  double speed_ = 0.0;
};

}  // namespace rad
