#include "convert.h"

#include <nlohmann/json.hpp>
#include <string>

#include "rad/common/body_regions.h"
#include "rad/scenarios/event_json.h"

namespace rad::ros::detail {
namespace {

std::array<double, 16> ColumnMajor(const Eigen::Isometry3d& x) {
  std::array<double, 16> out{};
  Eigen::Map<Eigen::Matrix4d>(out.data()) = x.matrix();  // Eigen's default is column-major
  return out;
}

}  // namespace

BagLayout Layout() {
  BagLayout layout;
  for (const BodyRegionInfo& r : kBodyRegions) layout.regions.emplace_back(r.name);
  return layout;
}

BagSample ToBagSample(const scenarios::TimeSample& s, const PandaKinematics& kinematics) {
  BagSample b;
  b.time_s = s.time_s;
  b.q = s.q;
  b.dq = s.dq;
  b.tau = s.tau_j;
  b.wrench = {s.force_xyz_n[0],   s.force_xyz_n[1],   s.force_xyz_n[2],
              s.torque_xyz_nm[0], s.torque_xyz_nm[1], s.torque_xyz_nm[2]};
  // Each link in its parent's frame: the frame after joint j is link j+1; the tip is panda_EE.
  const Vector7d q = Eigen::Map<const Vector7d>(s.q.data());
  Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
  for (int j = 0; j < 8; ++j) {
    const Eigen::Isometry3d frame = kinematics.ForwardTo(q, j);
    b.chain[j] = ColumnMajor(parent.inverse() * frame);
    parent = frame;
  }
  b.pose_valid = s.pose_valid;
  b.keypoints = s.keypoints_m;
  b.person_force_n.assign(s.person_force_n.begin(), s.person_force_n.end());
  nlohmann::ordered_json j;
  j["time_s"] = s.time_s;
  j["state"] = std::string(ToString(s.state));
  j["band"] = std::string(ToString(s.band));
  j["force_n"] = s.force_n;
  j["ee_speed_mps"] = s.ee_speed_mps;
  j["speed_factor"] = s.speed_factor;
  j["waypoint"] = s.waypoint;
  j["compliant"] = s.compliant;
  j["recovering"] = s.recovering;
  j["path_progress_m"] = s.path_progress_m;
  j["snag_tensions_n"] = s.snag_tensions_n;
  b.state_json = j.dump();
  return b;
}

BagText EventText(const Event& e) {
  return {e.time_s, "/rad/events", scenarios::EventToJson(e).dump()};
}

BagText ChatText(const scenarios::ChatLine& c) {
  const nlohmann::ordered_json j{{"time_s", c.time_s}, {"speaker", c.speaker}, {"text", c.text}};
  return {c.time_s, "/rad/chat", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)};
}

}  // namespace rad::ros::detail
