// The names of the scenario schema's choices, the mode table's mapping onto the controller, and
// the path locations' arithmetic.
#include "rad/controller/snag_strategy.h"
#include "scenario_schema.h"

namespace rad::scenarios {

using detail::kModeTable;
using detail::NameOf;

namespace {

const detail::ModeRow& RowOf(StrategyMode m) {
  for (const detail::ModeRow& row : kModeTable) {
    if (row.mode == m) return row;
  }
  return kModeTable[0];
}

}  // namespace

const std::vector<std::string>& detail::SegmentNames() {
  static const std::vector<std::string> kNames{kWaypointNames.begin() + 1, kWaypointNames.end()};
  return kNames;
}

std::string_view ToString(StrategyMode m) { return NameOf(m, detail::kModes); }
std::string_view ToString(SnagKind k) { return NameOf(k, detail::kKinds); }
std::string_view ToString(SnagAnchor a) { return NameOf(a, detail::kAnchors); }
std::string_view ToString(ReleaseRule r) { return NameOf(r, detail::kReleases); }
std::string_view ToString(SnagResponse r) { return NameOf(r, detail::kResponses); }
std::string_view ToString(PainFinally f) { return NameOf(f, detail::kFinally); }

std::string_view ToString(FaultKind k) {
  const std::string_view name = NameOf(k, detail::kFaultKinds);
  return name == "?" ? "unknown" : name;
}

const char* SnagStrategyFor(StrategyMode m) { return RowOf(m).strategy; }

bool PainEnabledFor(StrategyMode m) { return RowOf(m).pain_enabled; }

bool AsksAboutSnags(StrategyMode m) {
  const SnagStrategyEntry* entry = FindSnagStrategy(SnagStrategyFor(m));
  return entry != nullptr && entry->asks_person;
}

double PathLocation::Ordinal() const {
  if (Relative()) return -1.0;
  if (segment >= 1) return (segment - 1 + segment_fraction) / 3.0;
  return path_fraction;
}

double PathLocation::PathShare(const std::array<double, 3>& lengths) const {
  if (segment < 1) return path_fraction;
  const double total = lengths[0] + lengths[1] + lengths[2];
  if (!(total > 0.0)) return Ordinal();
  double before = 0.0;
  for (int i = 0; i < segment - 1; ++i) before += lengths[i];
  return (before + segment_fraction * lengths[segment - 1]) / total;
}

const std::vector<std::string>& PhraseKeys() {
  static const std::vector<std::string> kKeys{
      "start", "garment_ready", "snag_assist", "snag_fixed", "cannot_resolve", "try_autonomous",
      "abort", "pain",          "more_gentle", "speed_ok",   "pause",          "resume"};
  return kKeys;
}

}  // namespace rad::scenarios
