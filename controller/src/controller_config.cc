#include "rad/controller/controller_config.h"

#include <string>
#include <utility>
#include <vector>

#include "rad/controller/snag_strategy.h"

namespace rad {
namespace {

FieldTable<StiffnessSet> StiffnessFields() {
  using S = StiffnessSet;
  FieldTable<S> t;
  t.Double("translational_n_per_m", &S::translational_n_per_m, 0.0, 5000.0, "N/m", "K for x, y, z")
      .Double("rotational_nm_per_rad", &S::rotational_nm_per_rad, 0.0, 300.0, "N m/rad",
              "K for rotations");
  return t;
}

FieldTable<ForceMonitorConfig> ForceFields() {
  using F = ForceMonitorConfig;
  FieldTable<F> t;
  t.Double("potential_snag_n", &F::potential_snag_n, 0.0, 500.0, "N",
           "lower edge of the potential-snag band")
      .Double("hazardous_n", &F::hazardous_n, 0.0, 500.0, "N", "lower edge of the hazardous band")
      .Double("hysteresis_n", &F::hysteresis_n, 0.0, 50.0, "N",
              "a band is left only this far below its edge")
      .Double("lowpass_cutoff_hz", &F::lowpass_cutoff_hz, 0.0, 500.0, "Hz",
              "first-order filter on the magnitude; 0 disables it")
      .Int("max_invalid_samples", &F::max_invalid_samples, 0, 1000, "samples",
           "consecutive NaN/Inf readings tolerated before a sensor fault")
      .Int("max_frozen_samples", &F::max_frozen_samples, 0, 1000000, "samples",
           "consecutive bit-identical readings tolerated before a sensor fault; 0 disables it");
  return t;
}

FieldTable<ImpedanceConfig> ImpedanceFields() {
  using I = ImpedanceConfig;
  FieldTable<I> t;
  t.Section("trajectory", &I::trajectory, StiffnessFields())
      .Section("compliance", &I::compliance, StiffnessFields())
      .Double("damping_ratio", &I::damping_ratio, 0.1, 5.0, "", "zeta of the Cartesian damping")
      .Double("nullspace_stiffness_nm_per_rad", &I::nullspace_stiffness_nm_per_rad, 0.0, 200.0,
              "N m/rad", "K_ns, pulls the elbow toward the home posture")
      .Double("nullspace_damping_nms_per_rad", &I::nullspace_damping_nms_per_rad, 0.0, 100.0,
              "N m s/rad", "D_ns")
      .Double("blend_time_s", &I::blend_time_s, 0.0, 5.0, "s", "stiffness blend on a mode switch")
      .Double("torque_rate_limit_nm_per_s", &I::torque_rate_limit_nm_per_s, 1.0, 1000.0, "N m/s",
              "limit on d(tau)/dt (the Panda's)");
  return t;
}

FieldTable<MotionConfig> MotionFields() {
  using M = MotionConfig;
  FieldTable<M> t;
  t.Double("dressing_speed_mps", &M::dressing_speed_mps, 0.001, 0.5, "m/s",
           "path speed at speed factor 1")
      .Double("transit_speed_mps", &M::transit_speed_mps, 0.001, 0.5, "m/s",
              "to the hand, the safe pose and home")
      .Double("retract_speed_mps", &M::retract_speed_mps, 0.001, 0.5, "m/s",
              "autonomous retraction")
      .Double("max_accel_mps2", &M::max_accel_mps2, 0.01, 5.0, "m/s^2",
              "reference acceleration bound")
      .Double("waypoint_pause_s", &M::waypoint_pause_s, 0.0, 60.0, "s",
              "hold at each waypoint for a pose update")
      .Int("passes", &M::passes, 1, 50, "count",
           "dressing passes: after the shoulder, back down to the hand and up again, this many "
           "times in all")
      .Double("align_ahead_m", &M::align_ahead_m, 0.0, 0.5, "m",
              "alignment point beyond the hand centre, along the arm")
      .Doubles("cuff_offset_m", &M::cuff_offset_m, -0.5, 0.5, "m",
               "gripper relative to the arm axis")
      .Double("shoulder_margin_m", &M::shoulder_margin_m, 0.0, 0.3, "m",
              "stop this short of the shoulder keypoint")
      .Double("pose_follow_speed_mps", &M::pose_follow_speed_mps, 0.0, 5.0, "m/s",
              "how fast the path follows a moving keypoint")
      .Double("pose_timeout_s", &M::pose_timeout_s, 0.001, 60.0, "s",
              "older keypoints count as lost: the motion holds")
      .Double("pose_abort_s", &M::pose_abort_s, 0.001, 600.0, "s",
              "keypoints lost this long: abort")
      .Double("pose_jump_reject_m", &M::pose_jump_reject_m, 0.01, 2.0, "m",
              "a keypoint jumping further than this is an outlier")
      .Doubles("safe_retreat_m", &M::safe_retreat_m, -0.6, 0.6, "m",
               "safe pose = release point + this")
      .Doubles("q_home_rad", &M::q_home, -3.8, 3.8, "rad", "home (ready) posture")
      .Double("rest_speed_radps", &M::rest_speed_radps, 1e-4, 1.0, "rad/s",
              "terminal states wait until every joint speed is below this")
      .Double("pause_timeout_s", &M::pause_timeout_s, 1.0, 86400.0, "s",
              "a pause nobody ends aborts safely after this");
  return t;
}

FieldTable<SnagConfig> SnagFields() {
  using N = SnagConfig;
  FieldTable<N> t;
  // The registry's names as they are when a file is read: a strategy registered after this
  // table was built (RegisterSnagStrategy) is valid too.
  std::string names;  // the README's range: the built-in ones
  for (const std::string& name : SnagStrategyNames()) names += (names.empty() ? "" : ", ") + name;
  t.Custom(
       "strategy", "", names,
       "what follows a hazardous snag (a name of the snag-strategy registry)",
       [](YamlMap& m, N& n) { n.strategy = m.Choice("strategy", n.strategy, SnagStrategyNames()); },
       [](const N& n, SeqStyle) { return YAML::Node(n.strategy); },
       [](const N& n) { return n.strategy; })
      .Double("hold_before_compliance_s", &N::hold_before_compliance_s, 0.0, 10.0, "s",
              "stopped, stiff, before yielding")
      .Double("reply_timeout_s", &N::reply_timeout_s, 1.0, 3600.0, "s",
              "no answer from the person this long: abort")
      .Double("recovery_compliance_s", &N::recovery_compliance_s, 0.0, 10.0, "s",
              "autonomous: yield this long before retracting")
      .Double("retract_distance_m", &N::retract_distance_m, 0.001, 0.3, "m",
              "autonomous: back along the path")
      .Double("adjust_step_m", &N::adjust_step_m, 0.0, 0.05, "m",
              "autonomous: path raised this much per attempt")
      .Double("recovery_timeout_s", &N::recovery_timeout_s, 1.0, 600.0, "s",
              "autonomous: give up this long after escalation")
      .Int("hybrid_max_attempts", &N::hybrid_max_attempts, 1, 100, "count",
           "hybrid: autonomous attempts before asking");
  return t;
}

FieldTable<PainConfig> PainFields() {
  using P = PainConfig;
  FieldTable<P> t;
  t.Bool("enabled", &P::enabled, "the pain strategy (off in the baseline)")
      .Double("speed_step", &P::speed_step, 0.01, 0.9, "fraction",
              "speed factor removed per \"more gentle\"")
      .Double("min_speed_factor", &P::min_speed_factor, 0.01, 1.0, "fraction",
              "a request below this aborts");
  return t;
}

FieldTable<GripperConfig> GripperFields() {
  using G = GripperConfig;
  FieldTable<G> t;
  t.Double("grasp_time_s", &G::grasp_time_s, 0.0, 10.0, "s", "closing on the garment")
      .Double("open_time_s", &G::open_time_s, 0.0, 10.0, "s", "releasing it");
  return t;
}

FieldTable<ControllerConfig> BuildControllerFields() {
  using C = ControllerConfig;
  FieldTable<C> t;
  t.Section("force", &C::force, ForceFields())
      .Section("impedance", &C::impedance, ImpedanceFields())
      .Section("motion", &C::motion, MotionFields())
      .Section("snag", &C::snag, SnagFields())
      .Section("pain", &C::pain, PainFields())
      .Section("gripper", &C::gripper, GripperFields());
  return t;
}

}  // namespace

const FieldTable<ControllerConfig>& ControllerConfigFields() {
  static const FieldTable<ControllerConfig> kFields = BuildControllerFields();
  return kFields;
}

ControllerConfig ParseControllerConfig(YamlMap& map) {
  ControllerConfig c;
  ControllerConfigFields().Read(map, &c);
  try {
    ValidateControllerConfig(c, map.file());
  } catch (const ConfigError& e) {
    // Point at the section the rule is about, so the message carries a line and column.
    const std::string what = e.what();
    const std::string message = what.substr(what.find(": ") + 2);
    const char* section = message.rfind("pain", 0) == 0     ? "pain"
                          : message.rfind("motion", 0) == 0 ? "motion"
                                                            : "force";
    YAML::Node at = map.node().IsMap() ? map.node()[section] : YAML::Node();
    throw YamlError(map.file(), at.IsDefined() ? at : map.node(), message);
  }
  return c;
}

void ValidateControllerConfig(const ControllerConfig& c, const std::string& file) {
  auto fail = [&](const std::string& what) { throw ConfigError(file, 0, 0, what); };
  if (!(c.force.potential_snag_n > 0.0 && c.force.potential_snag_n < c.force.hazardous_n)) {
    fail("force thresholds must satisfy 0 < potential_snag_n < hazardous_n (got " +
         std::to_string(c.force.potential_snag_n) + " and " + std::to_string(c.force.hazardous_n) +
         " N)");
  }
  if (c.force.hysteresis_n >= c.force.potential_snag_n) {
    fail("force.hysteresis_n must be smaller than force.potential_snag_n");
  }
  if (c.force.hazardous_n - c.force.hysteresis_n <= c.force.potential_snag_n) {
    fail("force.hazardous_n - force.hysteresis_n must stay above force.potential_snag_n");
  }
  if (c.pain.min_speed_factor > 1.0 - c.pain.speed_step + 1e-12 && c.pain.enabled) {
    fail("pain.min_speed_factor must allow at least one step below 1 (min <= 1 - speed_step)");
  }
  if (c.motion.pose_abort_s < c.motion.pose_timeout_s) {
    fail("motion.pose_abort_s must be at least motion.pose_timeout_s");
  }
  RegisteredSnagStrategy(c.snag.strategy, file);
}

ControllerConfig LoadControllerConfig(const std::string& path) {
  YAML::Node root = LoadYamlFile(path);
  YamlMap map(root, path);
  return ParseControllerConfig(map);
}

YAML::Node ToYaml(const ControllerConfig& c) { return ControllerConfigFields().ToYaml(c); }

}  // namespace rad
