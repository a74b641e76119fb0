// Settings of the real arm: network, libfranka's real-time and filter options, the robot's own
// collision behaviour and the gripper. Plain data with no libfranka dependency, so the dry run
// checks them on any machine. Defaults are in hw/config/franka.yaml with the reasons.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>

#include "rad/common/field_table.h"
#include "rad/common/yaml_reader.h"

namespace rad::hw {

// The robot's own collision reflex (libfranka's setCollisionBehavior). Above an upper threshold
// the robot stops itself and needs error recovery; the lower ones only raise contact flags. The
// upper force thresholds sit above the controller's hazardous threshold (35 N by default) so that
// the dressing strategy, not the reflex, answers a snag; the reflex stays the backstop.
struct CollisionBehavior {
  std::array<double, 7> lower_torque_nm{40, 40, 36, 36, 24, 20, 16};  // contact flags [N m]
  std::array<double, 7> upper_torque_nm{80, 80, 72, 72, 40, 32, 24};  // reflex [N m]
  std::array<double, 6> lower_force{40, 40, 40, 20, 20, 20};  // contact flags [N, N, N, Nm x3]
  std::array<double, 6> upper_force{60, 60, 60, 30, 30, 30};  // reflex [N, N, N, Nm x3]
};

struct GripperOptions {
  bool enabled = true;             // false: the arm runs without franka::Gripper
  bool home_on_start = true;       // calibrate the fingers once when the session starts
  double grasp_width_m = 0.0;      // width the fingers close to on the garment [m]
  double grasp_speed_mps = 0.05;   // [m/s]
  double grasp_force_n = 20.0;     // [N]
  double epsilon_inner_m = 0.005;  // grasp tolerance, narrower than grasp_width_m [m]
  double epsilon_outer_m = 0.04;   // grasp tolerance, wider (fabric is soft) [m]
  double open_width_m = 0.08;      // fully open [m]
  double open_speed_mps = 0.1;     // [m/s]
};

struct FrankaOptions {
  std::string robot_ip;                // the Panda's control (FCI) address; set by --robot
  bool enforce_realtime = true;        // refuse to run without a real-time kernel (kEnforce)
  bool limit_rate = true;              // libfranka's torque-rate limiter
  double cutoff_frequency_hz = 100.0;  // libfranka's low-pass on the commanded torques [Hz]
  // Largest tolerated mismatch between the URDF kinematics and franka::Model at start [m].
  double model_check_tolerance_m = 0.01;
  // Required gap between the strategy's hazardous force and the reflex thresholds [N]: the stop
  // takes a tick and the force can overshoot while the arm decelerates.
  double reflex_margin_n = 10.0;
  CollisionBehavior collision;
  GripperOptions gripper;
};

// Every key of the robot settings: parsing, ToYaml and the key table in hw/README.md.
const FieldTable<FrankaOptions>& FrankaOptionsFields();
// Reads the mapping (every key optional, unknown keys rejected). @throws ConfigError.
FrankaOptions ParseFrankaOptions(YamlMap& map);
// Loads a YAML file whose top level is the options mapping. @throws ConfigError.
FrankaOptions LoadFrankaOptions(const std::string& path);
YAML::Node ToYaml(const FrankaOptions& options);

}  // namespace rad::hw
