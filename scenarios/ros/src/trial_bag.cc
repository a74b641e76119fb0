#include "rad/ros/trial_bag.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bag_writer.h"
#include "rad/common/body_regions.h"
#include "rad/scenarios/event_json.h"

namespace rad::ros {

void WriteTrialBag(const std::filesystem::path& file, const scenarios::TrialRecord& record) {
  detail::BagLayout layout;
  for (const BodyRegionInfo& r : kBodyRegions) layout.regions.emplace_back(r.name);
  std::vector<detail::BagSample> samples;
  samples.reserve(record.samples.size());
  for (const scenarios::TimeSample& s : record.samples) {
    detail::BagSample b;
    b.time_s = s.time_s;
    b.q = s.q;
    b.dq = s.dq;
    b.tau = s.tau_j;
    b.wrench = {s.force_xyz_n[0],   s.force_xyz_n[1],   s.force_xyz_n[2],
                s.torque_xyz_nm[0], s.torque_xyz_nm[1], s.torque_xyz_nm[2]};
    b.o_t_ee = s.o_t_ee;
    b.pose_valid = s.pose_valid;
    b.keypoints = s.keypoints_m;
    b.person_force_n.assign(s.person_force_n.begin(), s.person_force_n.end());
    nlohmann::ordered_json j;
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
    samples.push_back(std::move(b));
  }
  std::vector<detail::BagText> texts;
  texts.reserve(record.events.size() + record.chat.size());
  for (const Event& e : record.events) {
    texts.push_back({e.time_s, "/rad/events", scenarios::EventToJson(e).dump()});
  }
  for (const scenarios::ChatLine& c : record.chat) {
    const nlohmann::ordered_json j{{"time_s", c.time_s}, {"speaker", c.speaker}, {"text", c.text}};
    texts.push_back(
        {c.time_s, "/rad/chat", j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)});
  }
  std::stable_sort(
      texts.begin(), texts.end(),
      [](const detail::BagText& a, const detail::BagText& b) { return a.time_s < b.time_s; });
  detail::WriteBag(file.string(), layout, samples, texts);
}

}  // namespace rad::ros
