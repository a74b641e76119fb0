#include "rad/hw/franka_config.h"

namespace rad::hw {
namespace {

FieldTable<CollisionBehavior> CollisionFields() {
  using C = CollisionBehavior;
  FieldTable<C> t;
  t.Doubles("lower_torque_nm", &C::lower_torque_nm, 0, 200, "N m", "contact flags, per joint")
      .Doubles("upper_torque_nm", &C::upper_torque_nm, 0, 200, "N m", "reflex, per joint")
      .Doubles("lower_force", &C::lower_force, 0, 300, "N x3, N m x3", "contact flags, Cartesian")
      .Doubles("upper_force", &C::upper_force, 0, 300, "N x3, N m x3", "reflex, Cartesian");
  return t;
}

FieldTable<GripperOptions> GripperFields() {
  using G = GripperOptions;
  FieldTable<G> t;
  t.Bool("enabled", &G::enabled, "false: the arm runs without franka::Gripper")
      .Bool("home_on_start", &G::home_on_start,
            "calibrate the fingers once when the session starts")
      .Double("grasp_width_m", &G::grasp_width_m, 0.0, 0.08, "m",
              "width the fingers close to on the garment")
      .Double("grasp_speed_mps", &G::grasp_speed_mps, 0.001, 0.1, "m/s", "closing speed")
      .Double("grasp_force_n", &G::grasp_force_n, 1.0, 70.0, "N", "grasp force")
      .Double("epsilon_inner_m", &G::epsilon_inner_m, 0.0, 0.08, "m",
              "grasp tolerance, narrower than grasp_width_m")
      .Double("epsilon_outer_m", &G::epsilon_outer_m, 0.0, 0.08, "m",
              "grasp tolerance, wider (fabric is soft)")
      .Double("open_width_m", &G::open_width_m, 0.0, 0.08, "m", "fully open")
      .Double("open_speed_mps", &G::open_speed_mps, 0.001, 0.1, "m/s", "opening speed");
  return t;
}

FieldTable<FrankaOptions> BuildFrankaFields() {
  using O = FrankaOptions;
  FieldTable<O> t;
  t.String("robot_ip", &O::robot_ip, "the Panda's control (FCI) address; set by --robot")
      .Bool("enforce_realtime", &O::enforce_realtime,
            "refuse to run without a real-time kernel (kEnforce)")
      .Bool("limit_rate", &O::limit_rate, "libfranka's torque-rate limiter")
      .Double("cutoff_frequency_hz", &O::cutoff_frequency_hz, 1.0, 1000.0, "Hz",
              "libfranka's low-pass on the commanded torques")
      .Double("model_check_tolerance_m", &O::model_check_tolerance_m, 0.0, 0.2, "m",
              "largest URDF vs franka::Model kinematics mismatch at start")
      .Double("reflex_margin_n", &O::reflex_margin_n, 0.0, 100.0, "N",
              "required gap between the hazardous force and the reflex thresholds")
      .Section("collision_behavior", &O::collision, CollisionFields())
      .Section("gripper", &O::gripper, GripperFields());
  return t;
}

}  // namespace

const FieldTable<FrankaOptions>& FrankaOptionsFields() {
  static const FieldTable<FrankaOptions> kFields = BuildFrankaFields();
  return kFields;
}

FrankaOptions ParseFrankaOptions(YamlMap& map) {
  FrankaOptions o;
  FrankaOptionsFields().Read(map, &o);
  return o;
}

FrankaOptions LoadFrankaOptions(const std::string& path) {
  YAML::Node root = LoadYamlFile(path);
  YamlMap map(root, path);
  return ParseFrankaOptions(map);
}

YAML::Node ToYaml(const FrankaOptions& o) { return FrankaOptionsFields().ToYaml(o); }

}  // namespace rad::hw
