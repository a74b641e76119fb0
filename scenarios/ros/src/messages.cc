#include "messages.h"

#include <geometry_msgs/TransformStamped.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace rad::ros::detail {
namespace {

// Rotation matrix (column-major 4x4 pose) to a unit quaternion (Shepperd's method).
geometry_msgs::Quaternion Rotation(const std::array<double, 16>& m) {
  const double r00 = m[0], r10 = m[1], r20 = m[2];
  const double r01 = m[4], r11 = m[5], r21 = m[6];
  const double r02 = m[8], r12 = m[9], r22 = m[10];
  geometry_msgs::Quaternion q;
  const double trace = r00 + r11 + r22;
  if (trace > 0.0) {
    const double s = 2.0 * std::sqrt(trace + 1.0);
    q.w = 0.25 * s;
    q.x = (r21 - r12) / s;
    q.y = (r02 - r20) / s;
    q.z = (r10 - r01) / s;
  } else if (r00 > r11 && r00 > r22) {
    const double s = 2.0 * std::sqrt(1.0 + r00 - r11 - r22);
    q.w = (r21 - r12) / s;
    q.x = 0.25 * s;
    q.y = (r01 + r10) / s;
    q.z = (r02 + r20) / s;
  } else if (r11 > r22) {
    const double s = 2.0 * std::sqrt(1.0 + r11 - r00 - r22);
    q.w = (r02 - r20) / s;
    q.x = (r01 + r10) / s;
    q.y = 0.25 * s;
    q.z = (r12 + r21) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + r22 - r00 - r11);
    q.w = (r10 - r01) / s;
    q.x = (r02 + r20) / s;
    q.y = (r12 + r21) / s;
    q.z = 0.25 * s;
  }
  return q;
}

geometry_msgs::TransformStamped Transform(const ::ros::Time& t, const char* parent,
                                          const char* child) {
  geometry_msgs::TransformStamped x;
  x.header.stamp = t;
  x.header.frame_id = parent;
  x.child_frame_id = child;
  x.transform.rotation.w = 1.0;
  return x;
}

}  // namespace

::ros::Time Stamp(double time_s) {
  ::ros::Time t;
  t.fromSec(std::max(time_s, 1e-9));
  return t;
}

SampleMessages ToMessages(const BagLayout& layout, const BagSample& s, const ::ros::Time& t) {
  SampleMessages m;
  m.joints.header.stamp = t;
  for (int j = 0; j < 7; ++j) {
    m.joints.name.push_back("panda_joint" + std::to_string(j + 1));
    m.joints.position.push_back(s.q[j]);
    m.joints.velocity.push_back(s.dq[j]);
    m.joints.effort.push_back(s.tau[j]);
  }

  m.wrench.header.stamp = t;
  m.wrench.header.frame_id = kChainFrames[0];
  m.wrench.wrench.force.x = s.wrench[0];
  m.wrench.wrench.force.y = s.wrench[1];
  m.wrench.wrench.force.z = s.wrench[2];
  m.wrench.wrench.torque.x = s.wrench[3];
  m.wrench.wrench.torque.y = s.wrench[4];
  m.wrench.wrench.torque.z = s.wrench[5];

  const std::size_t regions = std::min(layout.regions.size(), s.person_force_n.size());
  m.person.resize(regions);
  for (std::size_t r = 0; r < regions; ++r) m.person[r].data = s.person_force_n[r];

  for (std::size_t k = 0; k + 1 < std::size(kChainFrames); ++k) {
    geometry_msgs::TransformStamped x = Transform(t, kChainFrames[k], kChainFrames[k + 1]);
    const std::array<double, 16>& p = s.chain[k];
    x.transform.translation.x = p[12];
    x.transform.translation.y = p[13];
    x.transform.translation.z = p[14];
    x.transform.rotation = Rotation(p);
    m.tf.transforms.push_back(x);
  }
  m.has_keypoints = s.pose_valid;
  if (s.pose_valid) {
    m.keypoints.header.stamp = t;
    m.keypoints.header.frame_id = kChainFrames[0];
    for (std::size_t p = 0; p < std::size(kArmFrames); ++p) {
      geometry_msgs::Pose pose;
      pose.position.x = s.keypoints[3 * p];
      pose.position.y = s.keypoints[3 * p + 1];
      pose.position.z = s.keypoints[3 * p + 2];
      pose.orientation.w = 1.0;
      m.keypoints.poses.push_back(pose);
      geometry_msgs::TransformStamped x = Transform(t, kChainFrames[0], kArmFrames[p]);
      x.transform.translation.x = pose.position.x;
      x.transform.translation.y = pose.position.y;
      x.transform.translation.z = pose.position.z;
      m.tf.transforms.push_back(x);
    }
  }

  m.state.data = s.state_json;
  return m;
}

}  // namespace rad::ros::detail
