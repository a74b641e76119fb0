// Every tunable of the dressing controller, with units in the names. Defaults are the values
// documented in controller/README.md; a YAML file overrides any subset, strictly validated.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>

#include "rad/common/field_table.h"
#include "rad/common/yaml_reader.h"
#include "rad/controller/arm_types.h"
#include "rad/controller/force_monitor.h"
#include "rad/controller/impedance_controller.h"

namespace rad {

struct MotionConfig {
  double dressing_speed_mps = 0.06;  // path speed at speed factor 1 [m/s]
  double transit_speed_mps = 0.12;   // to the hand, the safe pose and home [m/s]
  double retract_speed_mps = 0.05;   // autonomous retraction [m/s]
  double max_accel_mps2 = 0.3;       // reference acceleration bound [m/s^2]
  double waypoint_pause_s = 1.0;     // hold at each waypoint for a pose update [s]
  // Dressing passes: after the shoulder the sleeve is drawn back down the arm to the hand along
  // the same waypoints and pulled up again, this many times in all (a repeated trial) [count].
  int passes = 1;
  double align_ahead_m = 0.0;  // alignment point beyond the hand centre, along the arm [m]
  std::array<double, 3> cuff_offset_m{0.0, 0.0, 0.075};  // gripper relative to the arm axis [m]
  double shoulder_margin_m = 0.04;     // stop this short of the shoulder keypoint [m]
  double pose_follow_speed_mps = 0.3;  // how fast the path follows a moving keypoint [m/s]
  double pose_timeout_s = 0.5;         // older keypoints count as lost: the motion holds [s]
  double pose_abort_s = 10.0;          // keypoints lost this long: abort [s]
  double pose_jump_reject_m = 0.15;    // a keypoint jumping further than this is an outlier [m]
  std::array<double, 3> safe_retreat_m{-0.15, 0.0, 0.20};  // safe pose = release point + this [m]
  JointVector q_home{0.0,
                     -0.7853981633974483,
                     0.0,
                     -2.356194490192345,
                     0.0,
                     1.5707963267948966,
                     0.7853981633974483};  // home (ready) posture [rad]
  double rest_speed_radps = 0.05;  // terminal states wait until every |dq| is below this [rad/s]
  double pause_timeout_s = 300.0;  // a pause nobody ends aborts safely after this [s]
};

struct SnagConfig {
  // A name from the snag-strategy registry (snag_strategy.h): human, autonomous, hybrid, none.
  std::string strategy = "human";
  double hold_before_compliance_s = 0.4;  // stopped, stiff, before yielding [s]
  double reply_timeout_s = 60.0;          // no answer from the person this long: abort [s]
  double recovery_compliance_s = 1.0;     // autonomous: yield this long before retracting [s]
  double retract_distance_m = 0.06;       // autonomous: back along the path [m]
  double adjust_step_m = 0.01;            // autonomous: path raised this much per attempt [m]
  double recovery_timeout_s = 40.0;       // autonomous: give up this long after escalation [s]
  int hybrid_max_attempts = 2;            // hybrid: autonomous attempts before asking [count]
};

struct PainConfig {
  bool enabled = true;            // the pain strategy (off in the baseline)
  double speed_step = 0.25;       // speed factor removed per "more gentle" [fraction]
  double min_speed_factor = 0.5;  // a request below this aborts [fraction]
};

struct GripperConfig {
  double grasp_time_s = 0.5;  // closing on the garment [s]
  double open_time_s = 0.5;   // releasing it [s]
};

struct ControllerConfig {
  ForceMonitorConfig force;
  ImpedanceConfig impedance;
  MotionConfig motion;
  SnagConfig snag;
  PainConfig pain;
  GripperConfig gripper;
};

// Every key of the configuration: parsing, ToYaml and the key tables in controller/README.md.
const FieldTable<ControllerConfig>& ControllerConfigFields();
// Reads the mapping `map` (every key optional, unknown keys rejected). @throws ConfigError.
ControllerConfig ParseControllerConfig(YamlMap& map);
// Loads a YAML file whose top level is the controller mapping. @throws ConfigError.
ControllerConfig LoadControllerConfig(const std::string& path);
// Checks cross-field rules (0 < potential < hazardous, ...). @throws ConfigError at `file`.
void ValidateControllerConfig(const ControllerConfig& config, const std::string& file);
// The resolved configuration as YAML, readable back by ParseControllerConfig.
YAML::Node ToYaml(const ControllerConfig& config);

}  // namespace rad
