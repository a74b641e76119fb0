// Everything tunable in the simulated world, loaded strictly from YAML (units in every key) and
// written back out next to results. Defaults are the shipped values of models/scene/sim.yaml.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rad/common/field_table.h"
#include "rad/common/yaml_reader.h"

namespace rad::sim {

struct PhysicsConfig {
  double timestep_s = 0.001;        // MuJoCo step; the backend runs 1 ms / timestep steps per tick
  int solver_iterations = 30;       // Newton iterations cap (it usually converges in 2-4)
  double control_period_s = 0.001;  // ArmBackend period, the Panda's 1 kHz
  std::string solver = "Newton";    // MuJoCo solver: Newton, CG or PGS
  double tolerance = 1e-8;          // solver stop criterion (relative cost improvement)
  std::string jacobian = "dense";   // dense or sparse constraint Jacobian
};

struct RobotConfig {
  std::string model_file = "panda/panda.xml";  // relative to the models folder
  // Seed for the start-pose inverse kinematics and the pose used when the hand is unreachable.
  std::array<double, 7> seed_q_rad{0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785398};
  bool start_at_hand = true;         // place the TCP on the hand (plus cuff offset) at start
  bool gravity_compensation = true;  // add the arm's gravity torques, as the real robot does
  double brake_stiffness_nm_per_rad = 1000.0;  // joint hold while the user stop is pressed
  double brake_damping_nms_per_rad = 30.0;
};

struct GripperConfig {
  double open_width_m = 0.08;      // both fingers fully open
  double closed_width_m = 0.004;   // fingers on the fabric
  double capture_radius_m = 0.03;  // the cuff must be this close to the TCP to be grasped
  bool start_grasped = true;       // the participant put the garment in the gripper
};

// The real robot's estimate of the external wrench: biased, noisy, low-passed.
struct ForceSensorConfig {
  std::array<double, 3> bias_n{0.3, -0.2, 0.4};      // constant force bias [N]
  std::array<double, 3> bias_nm{0.02, -0.01, 0.01};  // constant torque bias [N m]
  double noise_std_n = 0.25;                         // white noise per force axis [N]
  double noise_std_nm = 0.02;                        // white noise per torque axis [N m]
  double cutoff_hz = 30.0;                           // first-order low-pass; <= 0 disables it [Hz]
  // The robot's collision reflex, applied by the runner's robot model (hw::LossyBackend's
  // reflex_force_n) in front of the simulator: off lets the strategy act at its thresholds.
  bool reflex_enabled = false;
  double reflex_threshold_n = 80.0;  // |F| above this stops the robot (kReflex) [N]
};

// A ZED-like camera reporting the left-arm keypoints.
struct PoseSensorConfig {
  double rate_hz = 30.0;              // frames per second
  double latency_s = 0.07;            // capture-to-delivery delay [s]
  double noise_std_m = 0.004;         // per-axis Gaussian noise per keypoint [m]
  double dropout_probability = 0.02;  // probability that a frame loses the person
  // A constant error of every keypoint for the whole trial (calibration, the person's clothing),
  // base frame [m]; set per trial from the participant's pose_error_m, not from sim.yaml.
  std::array<double, 3> bias_m{0.0, 0.0, 0.0};
  // Added to it: this much toward the thumb side of the hand at the start pose (the hand's +z),
  // a misalignment of known direction; set per trial (participant.pose_error_toward) [m].
  double bias_toward_thumb_m = 0.0;
};

// Adult dimensions (FACTS.md) and where the person sits in the robot base frame.
struct PersonConfig {
  std::string posture = "neutral";
  std::string postures_file = "person/postures.yaml";  // relative to the models folder
  // The seat is placed so that the left shoulder joint lands here [m, base frame].
  std::array<double, 3> shoulder_in_base_m{0.66, 0.14, 0.22};
  double facing_yaw_rad = 3.141592653589793;  // torso forward axis yaw; pi: facing the robot
  double upper_arm_length_m = 0.30;
  double forearm_length_m = 0.26;
  double hand_length_m = 0.19;
  double upper_arm_radius_m = 0.048;  // 0.30 m circumference
  double elbow_radius_m = 0.043;      // 0.27 m
  double wrist_radius_m = 0.027;      // 0.17 m
  double hand_radius_m = 0.024;       // hoops' world: a flat hand as a capsule, fingers together
  double hand_width_m = 0.075;        // palm breadth across the knuckles
  double hand_thickness_m = 0.026;    // palm, back to front
  bool fist = false;                  // fingers clenched: a shorter, thicker hand
  bool thumb_along_palm = true;       // thumb tucked in, as when the hand is put into a sleeve
  double upper_arm_mass_kg = 2.0;
  double forearm_mass_kg = 1.2;
  double hand_mass_kg = 0.45;
  double shoulder_stiffness_nm_per_rad = 400.0;  // muscle tone holding the posture
  double elbow_stiffness_nm_per_rad = 200.0;
  double wrist_stiffness_nm_per_rad = 40.0;
  double skin_friction = 0.45;  // sleeve fabric on skin or clothing
};

// The tapered jacket sleeve: `segments` rings from the armhole (ring 0, held by the
// gripper) to the cuff, their circumference interpolated linearly between the two, gathered over
// the hand at the start (`start_spacing_m`; 0: laid out at its length beyond the hand).
struct TubeConfig {
  int segments = 12;
  int ring_sides = 8;                     // capsules per ring
  double length_m = 0.60;                 // armhole to cuff, laid flat
  double armhole_circumference_m = 0.47;  // the held opening
  double cuff_circumference_m = 0.27;     // a flat hand only just passes through
  double thread_radius_m = 0.003;         // capsule radius
  double mass_kg = 0.15;                  // the whole sleeve
  double start_spacing_m = 0.006;         // ring spacing at start; 0: laid out at length_m
  double min_spacing_m = 0.005;           // closest ring spacing (the fabric bunched up)
  double stretch = 0.05;                  // extra length the fabric gives when pulled taut
  double bend_stiffness_nm_per_rad = 0.05;
  double bend_damping_nms_per_rad = 0.004;
  double slide_stiffness_n_per_m = 20.0;  // back toward the start spacing
  double slide_damping_ns_per_m = 0.2;
  double joint_armature = 0.0005;  // kg m^2 (bend) and kg (slide)
  // 1: one bend hinge per ring, about alternating axes (a bend in any plane over two rings);
  // 2: both axes at every ring. One makes 11 fewer degrees of freedom in a chain whose dense
  // solve and factorisations grow with their square.
  int hinges_per_ring = 1;
  // Dry friction in the joints: gathered fabric stays gathered and a bent sleeve stays bent
  // until something pulls, as layers of cloth hold on each other.
  double slide_friction_n = 1.0;
  double bend_friction_nm = 0.1;
};

// The sleeve: a chain of rings, each a polygon of capsules, joined by bend hinges and a
// slide (bunching, limited stretch). `model` picks the first version's six equal hoops (the keys
// below, the default) or the tapered tube (`tube`).
struct SleeveConfig {
  std::string model = "tube";  // tube | hoops (the first version)
  TubeConfig tube;
  int rings = 6;                   // ring 0 is the one the gripper holds
  int ring_sides = 8;              // capsules per ring
  double ring_radius_m = 0.075;    // opening of ~0.47 m circumference
  double thread_radius_m = 0.006;  // capsule radius
  double ring_mass_kg = 0.05;
  double bunched_spacing_m = 0.012;  // spacing at start (gathered on the hand)
  double min_spacing_m = 0.005;
  double max_spacing_m = 0.09;  // fabric length between rings when pulled taut
  double bend_stiffness_nm_per_rad = 0.05;
  double bend_damping_nms_per_rad = 0.004;
  double slide_stiffness_n_per_m = 30.0;  // gathers the fabric back toward the bunched spacing
  double slide_damping_ns_per_m = 0.3;
  double joint_armature = 0.0005;  // kg m^2 (bend) and kg (slide); steadies the light rings
};

// Either sleeve model as the scene builder and the backend use it: one entry per ring.
struct SleeveLayout {
  int rings = 0;
  int sides = 0;
  std::vector<double> radius_m;  // polygon corner radius per ring, ring 0 held [m]
  double thread_radius_m = 0.0;
  double ring_mass_kg = 0.0;
  double bunched_spacing_m = 0.0;
  double min_spacing_m = 0.0;
  double max_spacing_m = 0.0;
  double bend_stiffness_nm_per_rad = 0.0;
  double bend_damping_nms_per_rad = 0.0;
  double slide_stiffness_n_per_m = 0.0;
  double slide_damping_ns_per_m = 0.0;
  double joint_armature = 0.0;
  int hinges_per_ring = 2;  // 1: about y on odd rings, z on even ones
  double slide_friction_n = 0.0;
  double bend_friction_nm = 0.0;
  // Distance from the ring's axis to the middle of an edge: where the ring rests on the arm [m].
  [[nodiscard]] double EdgeRadius(int ring) const;
};
[[nodiscard]] SleeveLayout LayoutSleeve(const SleeveConfig& sleeve);

enum class SnagKind : std::uint8_t { kFabricCaught = 0, kDirectForce = 1 };
enum class SnagAnchor : std::uint8_t {
  kUpperArm = 0,
  kForearm = 1,
  kHand = 2,
  kRobot = 3,
  kWorld = 4,
  kLimb = 5  // the arm segment under the path where it catches: forearm, else upper arm
};
enum class SnagRelease : std::uint8_t { kPersonHelp = 0, kRetraction = 1, kNever = 2 };

struct SnagConfig {
  std::string name = "snag";
  SnagKind kind = SnagKind::kFabricCaught;
  int ring = 3;  // sleeve ring the snag acts on (1 .. rings-1)
  // When it starts: at a time, when the held ring has travelled this share of the path, or this
  // far along the path after the snag before it let go.
  double trigger_time_s = -1.0;   // < 0: not by time
  double trigger_progress = 0.4;  // arc-length share of the path (PathProgress); < 0: off
  // >= 0: metres of forward travel along the path after the previous snag in the list was
  // released (the first: after the start); trigger_progress is then not used [m].
  double trigger_after_previous_m = -1.0;
  // fabric_caught
  SnagAnchor anchor = SnagAnchor::kForearm;  // what the fabric is caught on
  double stiffness_n_per_m = 1500.0;
  double damping_ns_per_m = 20.0;
  double slack_m = 0.02;  // free play before tension builds
  SnagRelease release = SnagRelease::kPersonHelp;
  double fixing_time_s = 3.0;        // person helping this long frees it
  double retract_distance_m = 0.05;  // retraction this far frees a simple snag ...
  double release_probability = 1.0;  // ... with this probability per retraction
  double breakaway_n = 0.0;          // slips free by itself at this tension; 0 never [N]
  // direct_force: magnitude profile [s since trigger, N] applied along `direction`
  std::vector<std::array<double, 2>> profile_s_n{};
  std::array<double, 3> direction{0.0, 0.0, -1.0};  // base frame; normalised on load
};

// A change of the person's joint targets during a trial (drift, sudden flexion).
struct PersonMotionConfig {
  std::string joint = "elbow_flexion";
  double start_s = 5.0;
  double duration_s = 0.3;     // ramp length; short: a sudden flexion, long: a drift
  double amplitude_rad = 0.3;  // added to the posture's angle at the end of the ramp
};

struct SimConfig {
  std::uint64_t seed = 1;
  PhysicsConfig physics;
  RobotConfig robot;
  GripperConfig gripper;
  ForceSensorConfig force_sensor;
  PoseSensorConfig pose_sensor;
  PersonConfig person;
  SleeveConfig sleeve;
  std::array<double, 3> cuff_offset_m{0.0, 0.0, 0.075};  // TCP above the arm axis, base frame
  std::vector<SnagConfig> snags;
  std::vector<PersonMotionConfig> motions;
  std::string models_dir;  // where relative model paths resolve (not in YAML)
};

// One posture of the left arm, angles from the anatomical reference described in postures.yaml.
struct Posture {
  std::string name;
  std::string description;
  double shoulder_abduction_deg = 0.0;
  double shoulder_horizontal_flexion_deg = 0.0;
  double shoulder_internal_rotation_deg = 0.0;
  double elbow_flexion_deg = 0.0;
  double forearm_pronation_deg = 0.0;
  double wrist_flexion_deg = 0.0;
  // The six angles in kPersonJoints' order [rad].
  [[nodiscard]] std::array<double, 6> JointAnglesRad() const {
    constexpr double kDeg = 3.141592653589793 / 180.0;
    return {shoulder_abduction_deg * kDeg,         shoulder_horizontal_flexion_deg * kDeg,
            shoulder_internal_rotation_deg * kDeg, elbow_flexion_deg * kDeg,
            forearm_pronation_deg * kDeg,          wrist_flexion_deg * kDeg};
  }
};

using PostureLibrary = std::map<std::string, Posture>;

// Names of the person's actuated joints, in actuator order (used by motions).
inline const std::array<const char*, 6> kPersonJoints{
    "shoulder_abduction", "shoulder_horizontal_flexion", "shoulder_internal_rotation",
    "elbow_flexion",      "forearm_pronation",           "wrist_flexion"};

// Every key of the simulated world: parsing, SimConfigToYaml and the key tables in sim/README.md.
const FieldTable<SimConfig>& SimConfigFields();

// Loading. @throws ConfigError with file:line:column.
SimConfig LoadSimConfig(const std::string& path, const std::string& models_dir);
SimConfig SimConfigFromString(const std::string& yaml, const std::string& source_name,
                              const std::string& models_dir);
PostureLibrary LoadPostureLibrary(const std::string& path);
PostureLibrary PostureLibraryFromString(const std::string& yaml, const std::string& source_name);
// Writing back (loads again to an equal config).
std::string SimConfigToYaml(const SimConfig& config);
std::string PostureLibraryToYaml(const PostureLibrary& library);

// Reads one snag (the scenario runner builds snags from its own files with this).
SnagConfig SnagFromYaml(YamlMap& map);

const char* ToString(SnagKind kind);
const char* ToString(SnagAnchor anchor);
const char* ToString(SnagRelease release);

}  // namespace rad::sim
