#include "rad/controller/point_motion.h"

#include <algorithm>
#include <cmath>

namespace rad {

bool PointMotion::Step(const Eigen::Vector3d& target, double v_cap, double dt) {
  const Eigen::Vector3d delta = target - position_;
  const double d = delta.norm();
  if (dt <= 0.0) return d < 1e-9 && speed_ == 0.0;
  const double v_goal = std::min(std::max(v_cap, 0.0), std::sqrt(2.0 * max_accel_ * d));
  speed_ += std::clamp(v_goal - speed_, -2.0 * max_accel_ * dt, max_accel_ * dt);
  speed_ = std::max(speed_, 0.0);
  const double step = speed_ * dt;
  // Within one tick of the target at a speed that the braking law would take there: arrive.
  if (d <= 1e-9 || (step >= d && speed_ <= 4.0 * max_accel_ * dt + 1e-12)) {
    position_ = target;
    velocity_.setZero();
    speed_ = 0.0;
    return true;
  }
  const Eigen::Vector3d dir = delta / d;
  position_ += dir * std::min(step, d);
  velocity_ = dir * speed_;
  return false;
}

}  // namespace rad
