// A trial's record as a ROS 1 bag (rosbag format 2.0), stamped with the simulated time, for
// rosbag play, rqt_bag, PlotJuggler and Foxglove. Topics (README "ROS"):
//   /joint_states                   sensor_msgs/JointState       panda_joint1..7: q, dq, tau_J
//   /rad/wrench_estimate            geometry_msgs/WrenchStamped  O_F_ext_hat_K, panda_link0
//   /rad/person_force/<region>      std_msgs/Float64             force on the person [N]
//   /rad/keypoints                  geometry_msgs/PoseArray      hand, wrist, elbow, shoulder
//   /tf                             tf2_msgs/TFMessage           panda_link0 -> panda_link1 ->
//                                                                ... -> panda_link7 -> panda_EE;
//                                                                panda_link0 -> person_hand,
//                                                                _wrist, _elbow, _shoulder
//   /rad/controller_state           std_msgs/String              JSON: state, band, force, ...
//   /rad/events                     std_msgs/String              JSON, as events.jsonl
//   /rad/chat                       std_msgs/String              JSON: speaker, text
// One message per topic per logged sample (the rows of timeseries.csv); events and chat when
// they happened.
#pragma once

#include <filesystem>

#include "rad/controller/kinematics.h"
#include "rad/scenarios/writers.h"

namespace rad::ros {

// `kinematics` gives the robot's TF from the logged joint angles.
// @throws std::runtime_error naming the file when it cannot be written.
void WriteTrialBag(const std::filesystem::path& file, const scenarios::TrialRecord& record,
                   const PandaKinematics& kinematics);

}  // namespace rad::ros
