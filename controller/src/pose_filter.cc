#include "rad/controller/pose_filter.h"

#include <algorithm>

namespace rad {

PoseFilter::PoseFilter(const MotionConfig& config)
    : follow_speed_mps_(config.pose_follow_speed_mps),
      jump_reject_m_(config.pose_jump_reject_m),
      timeout_s_(config.pose_timeout_s) {}

void PoseFilter::Reset() {
  seen_ = false;
  stamp_s_ = -1.0;
  lost_since_s_ = -1.0;
}

void PoseFilter::Update(const PersonPose& pose, double now_s, double dt_s) {
  const bool usable = pose.valid && pose.stamp_s >= 0.0 && pose.hand.allFinite() &&
                      pose.wrist.allFinite() && pose.elbow.allFinite() && pose.shoulder.allFinite();
  if (usable && pose.stamp_s > stamp_s_) {
    const Keypoints raw{pose.hand, pose.wrist, pose.elbow, pose.shoulder};
    if (!seen_) {
      keypoints_ = raw;
      seen_ = true;
      stamp_s_ = pose.stamp_s;
    } else {
      double jump = 0.0;
      for (int i = 0; i < 4; ++i) jump = std::max(jump, (raw[i] - keypoints_[i]).norm());
      if (jump <= jump_reject_m_) {
        // The path follows the person at a bounded speed, so noise and latency cannot jerk it.
        const double max_step = follow_speed_mps_ * dt_s;
        for (int i = 0; i < 4; ++i) {
          const Eigen::Vector3d d = raw[i] - keypoints_[i];
          const double n = d.norm();
          keypoints_[i] += n > max_step ? Eigen::Vector3d(d * (max_step / n)) : d;
        }
        stamp_s_ = pose.stamp_s;
      }
    }
  }
  if (Fresh(now_s)) {
    lost_since_s_ = -1.0;
  } else if (lost_since_s_ < 0.0) {
    lost_since_s_ = now_s;
  }
}

}  // namespace rad
