#include "rad/controller/controller_config.h"

#include <string>
#include <vector>

#include "rad/controller/snag_strategy.h"

namespace rad {
namespace {

constexpr double kBig = 1e6;

template <std::size_t N>
std::array<double, N> ToArrayN(const std::vector<double>& v) {
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

template <std::size_t N>
std::vector<double> ToVec(const std::array<double, N>& a) {
  return {a.begin(), a.end()};
}

StiffnessSet ParseStiffness(YamlMap map, const StiffnessSet& d) {
  StiffnessSet s;
  s.translational_n_per_m =
      map.Double("translational_n_per_m", d.translational_n_per_m, 0.0, 5000.0);
  s.rotational_nm_per_rad =
      map.Double("rotational_nm_per_rad", d.rotational_nm_per_rad, 0.0, 300.0);
  map.Finish();
  return s;
}

}  // namespace

ControllerConfig ParseControllerConfig(YamlMap& map) {
  ControllerConfig c;
  {
    YamlMap m = map.Map("force");
    auto& f = c.force;
    f.potential_snag_n = m.Double("potential_snag_n", f.potential_snag_n, 0.0, 500.0);
    f.hazardous_n = m.Double("hazardous_n", f.hazardous_n, 0.0, 500.0);
    f.hysteresis_n = m.Double("hysteresis_n", f.hysteresis_n, 0.0, 50.0);
    f.lowpass_cutoff_hz = m.Double("lowpass_cutoff_hz", f.lowpass_cutoff_hz, 0.0, 500.0);
    f.max_invalid_samples = m.Int("max_invalid_samples", f.max_invalid_samples, 0, 1000);
    f.max_frozen_samples = m.Int("max_frozen_samples", f.max_frozen_samples, 0, 1000000);
    m.Finish();
  }
  {
    YamlMap m = map.Map("impedance");
    auto& i = c.impedance;
    i.trajectory = ParseStiffness(m.Map("trajectory"), i.trajectory);
    i.compliance = ParseStiffness(m.Map("compliance"), i.compliance);
    i.damping_ratio = m.Double("damping_ratio", i.damping_ratio, 0.1, 5.0);
    i.nullspace_stiffness_nm_per_rad =
        m.Double("nullspace_stiffness_nm_per_rad", i.nullspace_stiffness_nm_per_rad, 0.0, 200.0);
    i.nullspace_damping_nms_per_rad =
        m.Double("nullspace_damping_nms_per_rad", i.nullspace_damping_nms_per_rad, 0.0, 100.0);
    i.blend_time_s = m.Double("blend_time_s", i.blend_time_s, 0.0, 5.0);
    i.torque_rate_limit_nm_per_s =
        m.Double("torque_rate_limit_nm_per_s", i.torque_rate_limit_nm_per_s, 1.0, 1000.0);
    m.Finish();
  }
  {
    YamlMap m = map.Map("motion");
    auto& mo = c.motion;
    mo.dressing_speed_mps = m.Double("dressing_speed_mps", mo.dressing_speed_mps, 0.001, 0.5);
    mo.transit_speed_mps = m.Double("transit_speed_mps", mo.transit_speed_mps, 0.001, 0.5);
    mo.retract_speed_mps = m.Double("retract_speed_mps", mo.retract_speed_mps, 0.001, 0.5);
    mo.max_accel_mps2 = m.Double("max_accel_mps2", mo.max_accel_mps2, 0.01, 5.0);
    mo.waypoint_pause_s = m.Double("waypoint_pause_s", mo.waypoint_pause_s, 0.0, 60.0);
    mo.align_ahead_m = m.Double("align_ahead_m", mo.align_ahead_m, 0.0, 0.5);
    mo.cuff_offset_m =
        ToArrayN<3>(m.Doubles("cuff_offset_m", ToVec(mo.cuff_offset_m), 3, -0.5, 0.5));
    mo.shoulder_margin_m = m.Double("shoulder_margin_m", mo.shoulder_margin_m, 0.0, 0.3);
    mo.pose_follow_speed_mps =
        m.Double("pose_follow_speed_mps", mo.pose_follow_speed_mps, 0.0, 5.0);
    mo.pose_timeout_s = m.Double("pose_timeout_s", mo.pose_timeout_s, 0.001, 60.0);
    mo.pose_abort_s = m.Double("pose_abort_s", mo.pose_abort_s, 0.001, 600.0);
    mo.pose_jump_reject_m = m.Double("pose_jump_reject_m", mo.pose_jump_reject_m, 0.01, 2.0);
    mo.safe_retreat_m =
        ToArrayN<3>(m.Doubles("safe_retreat_m", ToVec(mo.safe_retreat_m), 3, -0.6, 0.6));
    mo.q_home = ToArrayN<7>(m.Doubles("q_home_rad", ToVec(mo.q_home), 7, -3.8, 3.8));
    mo.rest_speed_radps = m.Double("rest_speed_radps", mo.rest_speed_radps, 1e-4, 1.0);
    mo.pause_timeout_s = m.Double("pause_timeout_s", mo.pause_timeout_s, 1.0, 86400.0);
    m.Finish();
  }
  {
    YamlMap m = map.Map("snag");
    auto& s = c.snag;
    s.strategy = m.Choice("strategy", s.strategy, SnagStrategyNames());
    s.hold_before_compliance_s =
        m.Double("hold_before_compliance_s", s.hold_before_compliance_s, 0.0, 10.0);
    s.reply_timeout_s = m.Double("reply_timeout_s", s.reply_timeout_s, 1.0, 3600.0);
    s.recovery_compliance_s = m.Double("recovery_compliance_s", s.recovery_compliance_s, 0.0, 10.0);
    s.retract_distance_m = m.Double("retract_distance_m", s.retract_distance_m, 0.001, 0.3);
    s.adjust_step_m = m.Double("adjust_step_m", s.adjust_step_m, 0.0, 0.05);
    s.recovery_timeout_s = m.Double("recovery_timeout_s", s.recovery_timeout_s, 1.0, 600.0);
    s.hybrid_max_attempts = m.Int("hybrid_max_attempts", s.hybrid_max_attempts, 1, 100);
    m.Finish();
  }
  {
    YamlMap m = map.Map("pain");
    auto& p = c.pain;
    p.enabled = m.Bool("enabled", p.enabled);
    p.speed_step = m.Double("speed_step", p.speed_step, 0.01, 0.9);
    p.min_speed_factor = m.Double("min_speed_factor", p.min_speed_factor, 0.01, 1.0);
    m.Finish();
  }
  {
    YamlMap m = map.Map("gripper");
    c.gripper.grasp_time_s = m.Double("grasp_time_s", c.gripper.grasp_time_s, 0.0, 10.0);
    c.gripper.open_time_s = m.Double("open_time_s", c.gripper.open_time_s, 0.0, 10.0);
    m.Finish();
  }
  map.Finish();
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

YAML::Node ToYaml(const ControllerConfig& c) {
  YAML::Node n;
  n["force"]["potential_snag_n"] = c.force.potential_snag_n;
  n["force"]["hazardous_n"] = c.force.hazardous_n;
  n["force"]["hysteresis_n"] = c.force.hysteresis_n;
  n["force"]["lowpass_cutoff_hz"] = c.force.lowpass_cutoff_hz;
  n["force"]["max_invalid_samples"] = c.force.max_invalid_samples;
  n["force"]["max_frozen_samples"] = c.force.max_frozen_samples;
  auto stiff = [](const StiffnessSet& s) {
    YAML::Node m;
    m["translational_n_per_m"] = s.translational_n_per_m;
    m["rotational_nm_per_rad"] = s.rotational_nm_per_rad;
    return m;
  };
  n["impedance"]["trajectory"] = stiff(c.impedance.trajectory);
  n["impedance"]["compliance"] = stiff(c.impedance.compliance);
  n["impedance"]["damping_ratio"] = c.impedance.damping_ratio;
  n["impedance"]["nullspace_stiffness_nm_per_rad"] = c.impedance.nullspace_stiffness_nm_per_rad;
  n["impedance"]["nullspace_damping_nms_per_rad"] = c.impedance.nullspace_damping_nms_per_rad;
  n["impedance"]["blend_time_s"] = c.impedance.blend_time_s;
  n["impedance"]["torque_rate_limit_nm_per_s"] = c.impedance.torque_rate_limit_nm_per_s;
  const auto& mo = c.motion;
  n["motion"]["dressing_speed_mps"] = mo.dressing_speed_mps;
  n["motion"]["transit_speed_mps"] = mo.transit_speed_mps;
  n["motion"]["retract_speed_mps"] = mo.retract_speed_mps;
  n["motion"]["max_accel_mps2"] = mo.max_accel_mps2;
  n["motion"]["waypoint_pause_s"] = mo.waypoint_pause_s;
  n["motion"]["align_ahead_m"] = mo.align_ahead_m;
  n["motion"]["cuff_offset_m"] = ToVec(mo.cuff_offset_m);
  n["motion"]["shoulder_margin_m"] = mo.shoulder_margin_m;
  n["motion"]["pose_follow_speed_mps"] = mo.pose_follow_speed_mps;
  n["motion"]["pose_timeout_s"] = mo.pose_timeout_s;
  n["motion"]["pose_abort_s"] = mo.pose_abort_s;
  n["motion"]["pose_jump_reject_m"] = mo.pose_jump_reject_m;
  n["motion"]["safe_retreat_m"] = ToVec(mo.safe_retreat_m);
  n["motion"]["q_home_rad"] = ToVec(mo.q_home);
  n["motion"]["rest_speed_radps"] = mo.rest_speed_radps;
  n["motion"]["pause_timeout_s"] = mo.pause_timeout_s;
  const auto& s = c.snag;
  n["snag"]["strategy"] = s.strategy;
  n["snag"]["hold_before_compliance_s"] = s.hold_before_compliance_s;
  n["snag"]["reply_timeout_s"] = s.reply_timeout_s;
  n["snag"]["recovery_compliance_s"] = s.recovery_compliance_s;
  n["snag"]["retract_distance_m"] = s.retract_distance_m;
  n["snag"]["adjust_step_m"] = s.adjust_step_m;
  n["snag"]["recovery_timeout_s"] = s.recovery_timeout_s;
  n["snag"]["hybrid_max_attempts"] = s.hybrid_max_attempts;
  n["pain"]["enabled"] = c.pain.enabled;
  n["pain"]["speed_step"] = c.pain.speed_step;
  n["pain"]["min_speed_factor"] = c.pain.min_speed_factor;
  n["gripper"]["grasp_time_s"] = c.gripper.grasp_time_s;
  n["gripper"]["open_time_s"] = c.gripper.open_time_s;
  return n;
}

}  // namespace rad
