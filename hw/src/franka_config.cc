#include "rad/hw/franka_config.h"

#include <algorithm>
#include <vector>

namespace rad::hw {
namespace {

template <std::size_t N>
std::vector<double> ToVec(const std::array<double, N>& a) {
  return {a.begin(), a.end()};
}
template <std::size_t N>
std::array<double, N> ToArr(const std::vector<double>& v) {
  std::array<double, N> out{};
  std::copy_n(v.begin(), N, out.begin());
  return out;
}

}  // namespace

FrankaOptions ParseFrankaOptions(YamlMap& map) {
  FrankaOptions o;
  o.robot_ip = map.String("robot_ip", o.robot_ip);
  o.enforce_realtime = map.Bool("enforce_realtime", o.enforce_realtime);
  o.limit_rate = map.Bool("limit_rate", o.limit_rate);
  o.cutoff_frequency_hz = map.Double("cutoff_frequency_hz", o.cutoff_frequency_hz, 1.0, 1000.0);
  o.model_check_tolerance_m =
      map.Double("model_check_tolerance_m", o.model_check_tolerance_m, 0.0, 0.2);
  o.reflex_margin_n = map.Double("reflex_margin_n", o.reflex_margin_n, 0.0, 100.0);
  {
    YamlMap m = map.Map("collision_behavior");
    auto& c = o.collision;
    c.lower_torque_nm = ToArr<7>(m.Doubles("lower_torque_nm", ToVec(c.lower_torque_nm), 7, 0, 200));
    c.upper_torque_nm = ToArr<7>(m.Doubles("upper_torque_nm", ToVec(c.upper_torque_nm), 7, 0, 200));
    c.lower_force = ToArr<6>(m.Doubles("lower_force", ToVec(c.lower_force), 6, 0, 300));
    c.upper_force = ToArr<6>(m.Doubles("upper_force", ToVec(c.upper_force), 6, 0, 300));
    m.Finish();
  }
  {
    YamlMap m = map.Map("gripper");
    auto& g = o.gripper;
    g.enabled = m.Bool("enabled", g.enabled);
    g.home_on_start = m.Bool("home_on_start", g.home_on_start);
    g.grasp_width_m = m.Double("grasp_width_m", g.grasp_width_m, 0.0, 0.08);
    g.grasp_speed_mps = m.Double("grasp_speed_mps", g.grasp_speed_mps, 0.001, 0.1);
    g.grasp_force_n = m.Double("grasp_force_n", g.grasp_force_n, 1.0, 70.0);
    g.epsilon_inner_m = m.Double("epsilon_inner_m", g.epsilon_inner_m, 0.0, 0.08);
    g.epsilon_outer_m = m.Double("epsilon_outer_m", g.epsilon_outer_m, 0.0, 0.08);
    g.open_width_m = m.Double("open_width_m", g.open_width_m, 0.0, 0.08);
    g.open_speed_mps = m.Double("open_speed_mps", g.open_speed_mps, 0.001, 0.1);
    m.Finish();
  }
  map.Finish();
  return o;
}

FrankaOptions LoadFrankaOptions(const std::string& path) {
  YAML::Node root = LoadYamlFile(path);
  YamlMap map(root, path);
  return ParseFrankaOptions(map);
}

YAML::Node ToYaml(const FrankaOptions& o) {
  YAML::Node n;
  n["robot_ip"] = o.robot_ip;
  n["enforce_realtime"] = o.enforce_realtime;
  n["limit_rate"] = o.limit_rate;
  n["cutoff_frequency_hz"] = o.cutoff_frequency_hz;
  n["model_check_tolerance_m"] = o.model_check_tolerance_m;
  n["reflex_margin_n"] = o.reflex_margin_n;
  n["collision_behavior"]["lower_torque_nm"] = ToVec(o.collision.lower_torque_nm);
  n["collision_behavior"]["upper_torque_nm"] = ToVec(o.collision.upper_torque_nm);
  n["collision_behavior"]["lower_force"] = ToVec(o.collision.lower_force);
  n["collision_behavior"]["upper_force"] = ToVec(o.collision.upper_force);
  const auto& g = o.gripper;
  n["gripper"]["enabled"] = g.enabled;
  n["gripper"]["home_on_start"] = g.home_on_start;
  n["gripper"]["grasp_width_m"] = g.grasp_width_m;
  n["gripper"]["grasp_speed_mps"] = g.grasp_speed_mps;
  n["gripper"]["grasp_force_n"] = g.grasp_force_n;
  n["gripper"]["epsilon_inner_m"] = g.epsilon_inner_m;
  n["gripper"]["epsilon_outer_m"] = g.epsilon_outer_m;
  n["gripper"]["open_width_m"] = g.open_width_m;
  n["gripper"]["open_speed_mps"] = g.open_speed_mps;
  return n;
}

}  // namespace rad::hw
