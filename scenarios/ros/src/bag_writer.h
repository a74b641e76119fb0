// The ROS side of trial bags, in plain C++17 types: Debian's generated ROS 1 message headers
// use std::allocator<void>::rebind, which C++20 removed, so bag_writer.cc is compiled as C++17
// and sees nothing of rad's C++20 headers.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace rad::ros::detail {

// The robot's frames from the base to the end effector (the tip of rad's kinematics), and the
// person's keypoint frames, children of the base.
inline constexpr const char* kChainFrames[9] = {"panda_link0", "panda_link1", "panda_link2",
                                                "panda_link3", "panda_link4", "panda_link5",
                                                "panda_link6", "panda_link7", "panda_EE"};
inline constexpr const char* kArmFrames[4] = {"person_hand", "person_wrist", "person_elbow",
                                              "person_shoulder"};

struct BagSample {
  double time_s = 0.0;                     // [s] simulated
  std::array<double, 7> q{}, dq{}, tau{};  // [rad], [rad/s], [N m]
  std::array<double, 6> wrench{};          // O_F_ext_hat_K [N, N m]
  // The robot's TF chain, each frame in its parent's (kChainFrames), column-major 4x4 [m].
  std::array<std::array<double, 16>, 8> chain{};
  bool pose_valid = false;
  std::array<double, 12> keypoints{};  // hand, wrist, elbow, shoulder [m]
  std::vector<double> person_force_n;  // per region, as BagLayout::regions [N]
  std::string state_json;              // the controller's state and telemetry
};

struct BagText {
  double time_s = 0.0;  // [s] simulated
  std::string topic;
  std::string json;
};

struct BagLayout {
  std::vector<std::string> regions;  // body regions, for /rad/person_force/<region>
};

// @throws std::runtime_error naming the file when the bag cannot be written.
void WriteBag(const std::string& file, const BagLayout& layout,
              const std::vector<BagSample>& samples, const std::vector<BagText>& texts);

}  // namespace rad::ros::detail
