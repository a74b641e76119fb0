#include "rad/ros/trial_bag.h"

#include <algorithm>
#include <vector>

#include "convert.h"

namespace rad::ros {

void WriteTrialBag(const std::filesystem::path& file, const scenarios::TrialRecord& record,
                   const PandaKinematics& kinematics) {
  std::vector<detail::BagSample> samples;
  samples.reserve(record.samples.size());
  for (const scenarios::TimeSample& s : record.samples) {
    samples.push_back(detail::ToBagSample(s, kinematics));
  }
  std::vector<detail::BagText> texts;
  texts.reserve(record.events.size() + record.chat.size());
  for (const Event& e : record.events) texts.push_back(detail::EventText(e));
  for (const scenarios::ChatLine& c : record.chat) texts.push_back(detail::ChatText(c));
  std::stable_sort(
      texts.begin(), texts.end(),
      [](const detail::BagText& a, const detail::BagText& b) { return a.time_s < b.time_s; });
  detail::WriteBag(file.string(), detail::Layout(), samples, texts);
}

}  // namespace rad::ros
