// Filters the pose camera's keypoints for the dressing path: a keypoint follows a new reading at
// no more than `pose_follow_speed_mps`, a reading jumping further than `pose_jump_reject_m` is an
// outlier and ignored, and readings older than `pose_timeout_s` count as lost. Allocation-free.
#pragma once

#include <Eigen/Core>
#include <array>

#include "rad/controller/controller_config.h"
#include "rad/controller/person_pose.h"

namespace rad {

class PoseFilter {
 public:
  // Keypoints in the order hand, wrist, elbow, shoulder [m].
  using Keypoints = std::array<Eigen::Vector3d, 4>;

  explicit PoseFilter(const MotionConfig& config);
  void Reset();
  // Feeds the camera's newest observation at tick time `now_s` [s], `dt_s` [s] after the last.
  void Update(const PersonPose& pose, double now_s, double dt_s);

  [[nodiscard]] const Keypoints& keypoints() const { return keypoints_; }
  // True once a usable observation arrived.
  [[nodiscard]] bool seen() const { return seen_; }
  // True while the last accepted observation is at most `pose_timeout_s` old at `now_s`.
  [[nodiscard]] bool Fresh(double now_s) const { return seen_ && now_s - stamp_s_ <= timeout_s_; }
  // When the pose stopped being fresh [s]; -1 while it is fresh.
  [[nodiscard]] double lost_since_s() const { return lost_since_s_; }

 private:
  double follow_speed_mps_;  // [m/s]
  double jump_reject_m_;     // [m]
  double timeout_s_;         // [s]
  Keypoints keypoints_{};
  bool seen_ = false;
  double stamp_s_ = -1.0;       // capture time of the last accepted observation [s]
  double lost_since_s_ = -1.0;  // [s]
};

}  // namespace rad
