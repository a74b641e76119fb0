// What the scenario files share inside the library: the schema's names, one table each (modes
// with the controller strategy each maps onto, snag kinds, anchors, release rules, responses,
// pain endings, fault kinds), and the pieces the parser (scenario.cc), the field tables
// (scenario_fields.cc) and the cross-field rules (scenario_checks.cc) call in one another.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rad/scenarios/scenario.h"

namespace rad::scenarios::detail {

template <typename E, std::size_t N>
using NameTable = std::array<std::pair<const char*, E>, N>;

template <typename E, std::size_t N>
std::string_view NameOf(E e, const NameTable<E, N>& table) {
  for (const auto& [n, v] : table) {
    if (v == e) return n;
  }
  return "?";
}

// The (name, value) pairs FieldTable::Choice takes.
template <typename E, std::size_t N>
std::vector<std::pair<std::string, E>> Pairs(const NameTable<E, N>& table) {
  std::vector<std::pair<std::string, E>> out;
  out.reserve(N);
  for (const auto& [n, e] : table) out.emplace_back(n, e);
  return out;
}

// The modes: name, the controller's snag strategy (a registry name) and its pain switch.
struct ModeRow {
  const char* name;
  StrategyMode mode;
  const char* strategy;
  bool pain_enabled;
};
inline constexpr std::array<ModeRow, 5> kModeTable{{
    {"human", StrategyMode::kHuman, "human", true},
    {"autonomous", StrategyMode::kAutonomous, "autonomous", true},
    {"hybrid", StrategyMode::kHybrid, "hybrid", true},
    {"pain", StrategyMode::kPain, "human", true},
    {"baseline", StrategyMode::kBaseline, "none", false},
}};
inline constexpr NameTable<StrategyMode, 5> kModes = [] {
  NameTable<StrategyMode, 5> out{};
  for (std::size_t i = 0; i < kModeTable.size(); ++i) {
    out[i] = {kModeTable[i].name, kModeTable[i].mode};
  }
  return out;
}();
inline constexpr NameTable<SnagKind, 2> kKinds{{
    {"fabric_caught", SnagKind::kFabricCaught},
    {"direct_force", SnagKind::kDirectForce},
}};
inline constexpr NameTable<SnagAnchor, 3> kAnchors{{
    {"robot", SnagAnchor::kRobot},
    {"limb", SnagAnchor::kLimb},
    {"world", SnagAnchor::kWorld},
}};
inline constexpr NameTable<ReleaseRule, 3> kReleases{{
    {"person", ReleaseRule::kPerson},
    {"retract", ReleaseRule::kRetract},
    {"never", ReleaseRule::kNever},
}};
inline constexpr NameTable<SnagResponse, 4> kResponses{{
    {"assist", SnagResponse::kAssist},
    {"abort", SnagResponse::kAbort},
    {"assist_then_abort", SnagResponse::kAssistThenAbort},
    {"assist_then_autonomous", SnagResponse::kAssistThenAutonomous},
}};
inline constexpr NameTable<PainFinally, 3> kFinally{{
    {"speed_ok", PainFinally::kSpeedOk},
    {"abort", PainFinally::kAbort},
    {"until_minimum", PainFinally::kUntilMinimum},
}};
inline constexpr NameTable<FaultKind, 9> kFaultKinds{{
    {"force_nan", FaultKind::kForceNan},
    {"force_inf", FaultKind::kForceInf},
    {"force_stuck", FaultKind::kForceStuck},
    {"force_dropout", FaultKind::kForceDropout},
    {"force_bias_step", FaultKind::kForceBiasStep},
    {"pose_loss", FaultKind::kPoseLoss},
    {"pose_jump", FaultKind::kPoseJump},
    {"chat_silence", FaultKind::kChatSilence},
    {"emergency_stop", FaultKind::kEmergencyStop},
}};

// Waypoints a segment ends at: every one but the hand alignment (LWRS, LELB, LSHO).
const std::vector<std::string>& SegmentNames();

// A set or trial name: 1 to 64 of [A-Za-z0-9_-] (names an output folder).
bool ValidName(const std::string& name);
// A set's or study's `sim:` override, in `file`: a mapping, and none of the keys every trial
// sets itself (the seed, the posture, the cuff offset, the snags), which would be replaced
// without a word; the error says where each belongs. @throws ConfigError.
void CheckSimOverride(const YAML::Node& sim, const std::string& file);
// A snag as the resolved YAML writes it: its `at`, then its keys.
YAML::Node SnagYaml(const SnagSpec& s);
// The trial's keys, its snags starting from `snag_defaults` (the set's `defaults.snag`).
FieldTable<TrialSpec> BuildTrialFields(const SnagSpec& snag_defaults);

// The snag's cross-field rules, once its keys are read from `m`. @throws ConfigError.
void CheckSnag(const SnagSpec& s, YamlMap& m);
// The rules that need the whole trial (`m` is its mapping): path order, the mode's needs and a
// phrase for everything the participant will say. @throws ConfigError.
void ValidateTrial(const TrialSpec& t, YamlMap& m);

}  // namespace rad::scenarios::detail
