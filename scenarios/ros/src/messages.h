// A trial's sample as ROS 1 messages, shared by the bag writer and the live node (C++17, see
// bag_writer.h).
#pragma once

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/time.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <vector>

#include "bag_writer.h"

namespace rad::ros::detail {

// One sample's messages, all stamped alike.
struct SampleMessages {
  sensor_msgs::JointState joints;         // /joint_states
  geometry_msgs::WrenchStamped wrench;    // /rad/wrench_estimate
  std::vector<std_msgs::Float64> person;  // /rad/person_force/<region>, as BagLayout
  bool has_keypoints = false;             // no pose yet: no /rad/keypoints message
  geometry_msgs::PoseArray keypoints;     // /rad/keypoints
  tf2_msgs::TFMessage tf;                 // /tf
  std_msgs::String state;                 // /rad/controller_state
};

// Bags refuse time zero: a stamp is at least one nanosecond.
::ros::Time Stamp(double time_s);

SampleMessages ToMessages(const BagLayout& layout, const BagSample& s, const ::ros::Time& stamp);

}  // namespace rad::ros::detail
