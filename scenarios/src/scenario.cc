#include "rad/scenarios/scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "rad/common/yaml_reader.h"
#include "rad/controller/snag_strategy.h"

namespace rad::scenarios {
namespace {

template <typename E, std::size_t N>
E FromName(const std::string& name, const std::array<std::pair<const char*, E>, N>& table) {
  for (const auto& [n, e] : table) {
    if (name == n) return e;
  }
  return table[0].second;  // Choice() has already rejected anything else
}

template <typename E, std::size_t N>
std::vector<std::string> Names(const std::array<std::pair<const char*, E>, N>& table) {
  std::vector<std::string> out;
  out.reserve(N);
  for (const auto& [n, e] : table) out.emplace_back(n);
  return out;
}

template <typename E, std::size_t N>
std::string_view NameOf(E e, const std::array<std::pair<const char*, E>, N>& table) {
  for (const auto& [n, v] : table) {
    if (v == e) return n;
  }
  return "?";
}

template <typename E, std::size_t N>
std::vector<std::pair<std::string, E>> Pairs(
    const std::array<std::pair<const char*, E>, N>& table) {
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
constexpr std::array<ModeRow, 5> kModeTable{{
    {"human", StrategyMode::kHuman, "human", true},
    {"autonomous", StrategyMode::kAutonomous, "autonomous", true},
    {"hybrid", StrategyMode::kHybrid, "hybrid", true},
    {"pain", StrategyMode::kPain, "human", true},
    {"baseline", StrategyMode::kBaseline, "none", false},
}};
const ModeRow& RowOf(StrategyMode m) {
  for (const ModeRow& row : kModeTable) {
    if (row.mode == m) return row;
  }
  return kModeTable[0];
}
const std::array<std::pair<const char*, StrategyMode>, 5> kModes = [] {
  std::array<std::pair<const char*, StrategyMode>, 5> out{};
  for (std::size_t i = 0; i < kModeTable.size(); ++i) {
    out[i] = {kModeTable[i].name, kModeTable[i].mode};
  }
  return out;
}();
const std::array<std::pair<const char*, SnagKind>, 2> kKinds{{
    {"fabric_caught", SnagKind::kFabricCaught},
    {"direct_force", SnagKind::kDirectForce},
}};
const std::array<std::pair<const char*, SnagAnchor>, 3> kAnchors{{
    {"robot", SnagAnchor::kRobot},
    {"limb", SnagAnchor::kLimb},
    {"world", SnagAnchor::kWorld},
}};
const std::array<std::pair<const char*, ReleaseRule>, 3> kReleases{{
    {"person", ReleaseRule::kPerson},
    {"retract", ReleaseRule::kRetract},
    {"never", ReleaseRule::kNever},
}};
const std::array<std::pair<const char*, SnagResponse>, 4> kResponses{{
    {"assist", SnagResponse::kAssist},
    {"abort", SnagResponse::kAbort},
    {"assist_then_abort", SnagResponse::kAssistThenAbort},
    {"assist_then_autonomous", SnagResponse::kAssistThenAutonomous},
}};
const std::array<std::pair<const char*, PainFinally>, 3> kFinally{{
    {"speed_ok", PainFinally::kSpeedOk},
    {"abort", PainFinally::kAbort},
    {"until_minimum", PainFinally::kUntilMinimum},
}};

// Waypoints a segment ends at: every one but the hand alignment.
const std::vector<std::string> kSegmentNames{kWaypointNames.begin() + 1, kWaypointNames.end()};

Phrases DefaultPhrases() {
  return {
      {"start", {"please help me put my jacket on"}},
      {"garment_ready", {"the jacket is in your gripper"}},
      {"snag_assist", {"yes, I can help with that"}},
      {"snag_fixed", {"I have freed it, carry on"}},
      {"cannot_resolve", {"I cannot free it"}},
      {"try_autonomous", {"you try to free it yourself"}},
      {"abort", {"stop the dressing please"}},
      {"pain", {"ouch, that hurts"}},
      {"more_gentle", {"slower please"}},
      {"speed_ok", {"this speed is fine"}},
      {"pause", {"wait a moment"}},
      {"resume", {"go on"}},
  };
}

PathLocation ParseLocation(YamlMap& m) {
  PathLocation loc;
  const bool by_path = m.Has("path_fraction");
  const bool by_segment = m.Has("segment");
  loc.path_fraction = m.Double("path_fraction", -1.0, 0.0, 1.0);
  const std::string seg = m.Choice("segment", "LWRS", kSegmentNames);
  loc.segment_fraction = m.Double("segment_fraction", 0.5, 0.0, 1.0);
  if (by_segment) loc.segment = WaypointIndex(seg);
  if (m.Has("segment_fraction") && !by_segment) {
    throw m.ErrorAt(m.Node("segment_fraction"),
                    "'" + m.KeyPath("segment_fraction") + "' needs 'segment' beside it");
  }
  if (by_path && by_segment) {
    throw m.ErrorAt(m.Node("segment"), "give either 'path_fraction' or 'segment', not both, in '" +
                                           m.KeyPath("") + "'");
  }
  if (!by_path && !by_segment) {
    throw m.ErrorAt(m.node(), "'" + m.KeyPath("") + "' needs 'path_fraction' or 'segment'");
  }
  return loc;
}

FieldTable<ParticipantSpec> BuildParticipantFields() {
  using P = ParticipantSpec;
  FieldTable<P> t;
  t.Custom(
       "posture", "", "text", "a posture name known to the person model",
       [](YamlMap& m, P& p) {
         p.posture = m.String("posture", p.posture);
         if (p.posture.empty()) throw m.ErrorAt(m.Node("posture"), "'posture' must not be empty");
       },
       [](const P& p, SeqStyle) { return YAML::Node(p.posture); },
       [](const P& p) { return p.posture; })
      .Choice("arm_motion", &P::arm_motion, {"still", "sway", "drift"}, "how the arm moves")
      .Double("arm_motion_amplitude_m", &P::arm_motion_amplitude_m, 0.0, 0.2, "m",
              "amplitude of that motion")
      .Double("force_tolerance_n", &P::force_tolerance_n, 1.0, 200.0, "N",
              "baseline: the force on the arm that becomes too much")
      .Double("tolerance_time_s", &P::tolerance_time_s, 0.0, 60.0, "s",
              "above the tolerance this long: the participant presses the e-stop")
      .Double("reaction_delay_s", &P::reaction_delay_s, 0.0, 60.0, "s",
              "from a prompt to starting to type")
      .Double("typing_speed_cps", &P::typing_speed_cps, 0.5, 50.0, "characters/s", "typing speed")
      .Double("typo_probability", &P::typo_probability, 0.0, 1.0, "",
              "per word, a chance of one swapped letter")
      .Double("fixing_time_s", &P::fixing_time_s, 0.0, 120.0, "s", "to free a snag by hand")
      .Check([](const P& p, YamlMap& m) {
        if (p.arm_motion != "still" && p.arm_motion_amplitude_m <= 0.0 &&
            m.Has("arm_motion_amplitude_m")) {
          throw m.ErrorAt(m.Node("arm_motion_amplitude_m"),
                          "a moving arm ('" + p.arm_motion + "') needs arm_motion_amplitude_m > 0");
        }
      });
  return t;
}

ParticipantSpec ParseParticipant(YamlMap m, const ParticipantSpec& d) {
  ParticipantSpec p = d;
  ParticipantFields().Read(m, &p);
  return p;
}

FieldTable<SnagSpec> BuildSnagFields() {
  using N = SnagSpec;
  FieldTable<N> t;
  t.Choice("kind", &N::kind, Pairs(kKinds), "fabric caught, or a force pushed on the gripper")
      .Choice("anchor", &N::anchor, Pairs(kAnchors), "what the fabric is caught on")
      .Double("stiffness_n_per_m", &N::stiffness_n_per_m, 0.0, 1e5, "N/m",
              "fabric_caught: spring once the slack is taken up")
      .Double("slack_m", &N::slack_m, 0.0, 0.5, "m", "fabric_caught: free travel before it pulls")
      .Double("breakaway_n", &N::breakaway_n, 0.0, 500.0, "N",
              "the fabric slips free at this tension; 0 never")
      .Double("force_n", &N::force_n, 0.0, 500.0, "N", "direct_force: peak force")
      .Double("duration_s", &N::duration_s, 0.0, 600.0, "s", "direct_force: how long it is applied")
      .Choice("release", &N::release, Pairs(kReleases), "what frees it")
      .Double("retract_distance_m", &N::retract_distance_m, 0.0, 1.0, "m",
              "retract: freed by a retraction at least this long")
      .WrittenIf([](const N& s) { return s.release == ReleaseRule::kRetract; })
      .Double("release_probability", &N::release_probability, 0.0, 1.0, "",
              "retract: chance each attempt frees it")
      .WrittenIf([](const N& s) { return s.release == ReleaseRule::kRetract; })
      .Choice("response", &N::response, Pairs(kResponses),
              "what the participant chooses when asked")
      .Double("fixing_time_s", &N::fixing_time_s, -1.0, 120.0, "s",
              "freeing takes this long; -1 the participant's fixing_time_s")
      .Double("give_up_after_s", &N::give_up_after_s, 0.0, 600.0, "s",
              "assist_then_*: tries this long before giving up");
  return t;
}

SnagSpec ParseSnag(YamlMap m, const SnagSpec& d, bool location_required) {
  SnagSpec s = d;
  if (location_required) {
    YamlMap at = m.Map("at");
    s.where = ParseLocation(at);
    at.Finish();
  }
  SnagFields().ReadFields(m, &s);
  if (!location_required) {  // defaults: no cross rules until a snag is complete
    m.Finish();
    return s;
  }
  auto fail = [&](const std::string& key, const std::string& what) {
    throw m.ErrorAt(m.Has(key) ? m.Node(key) : m.node(), what);
  };
  if (s.kind == SnagKind::kFabricCaught && s.stiffness_n_per_m <= 0.0) {
    fail("stiffness_n_per_m", "a fabric_caught snag needs stiffness_n_per_m > 0");
  }
  if (s.kind == SnagKind::kDirectForce && (s.force_n <= 0.0 || s.duration_s <= 0.0)) {
    fail("force_n", "a direct_force snag needs force_n > 0 and duration_s > 0");
  }
  if (s.kind == SnagKind::kDirectForce && s.breakaway_n > 0.0) {
    fail("breakaway_n", "breakaway_n applies to fabric_caught snags only");
  }
  if (s.release == ReleaseRule::kRetract && s.retract_distance_m <= 0.0 &&
      s.release_probability <= 0.0) {
    fail("release", "release: retract needs retract_distance_m > 0 or release_probability > 0");
  }
  if (s.release != ReleaseRule::kRetract &&
      (m.Has("retract_distance_m") || m.Has("release_probability"))) {
    fail(m.Has("retract_distance_m") ? "retract_distance_m" : "release_probability",
         "retract_distance_m and release_probability need release: retract");
  }
  const bool gives_up = s.response == SnagResponse::kAssistThenAbort ||
                        s.response == SnagResponse::kAssistThenAutonomous;
  if (gives_up && s.give_up_after_s <= 0.0) {
    fail("give_up_after_s", "give_up_after_s must be > 0 for " + std::string(ToString(s.response)));
  }
  m.Finish();
  return s;
}

PainSpec ParsePain(YamlMap m, const PainSpec& d) {
  PainSpec p = d;
  if (m.Has("at_waypoint")) {
    if (m.Has("at")) {
      throw m.ErrorAt(m.Node("at"), "give either 'at' or 'at_waypoint', not both");
    }
    p.at_waypoint = WaypointIndex(m.Choice("at_waypoint", "LWRS", kSegmentNames));
  } else {
    if (!m.Has("at")) throw m.ErrorAt(m.node(), "a pain report needs 'at' or 'at_waypoint'");
    YamlMap at = m.Map("at");
    p.where = ParseLocation(at);
    at.Finish();
  }
  p.gentler_requests = m.Int("gentler_requests", d.gentler_requests, 0, 20);
  p.finally =
      FromName(m.Choice("finally", std::string(ToString(d.finally)), Names(kFinally)), kFinally);
  m.Finish();
  return p;
}

constexpr std::array<std::pair<const char*, FaultKind>, 9> kFaultKinds{{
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

FieldTable<FaultSpec> BuildFaultFields() {
  using F = FaultSpec;
  FieldTable<F> t;
  t.Choice("kind", &F::kind, Pairs(kFaultKinds), "what fails (see above)")
      .Custom(
          "at_s", "s", "[0, 36000]", "trial time when it starts",
          [](YamlMap& m, F& f) {
            m.Required("at_s");
            f.at_s = m.Double("at_s", f.at_s, 0.0, 36000.0);
          },
          [](const F& f, SeqStyle) { return YAML::Node(f.at_s); },
          [](const F&) { return std::string("required"); })
      .Double("duration_s", &F::duration_s, -1.0, 36000.0, "s",
              "how long it lasts; 0 or less: to the end of the trial")
      .Double("value", &F::value, -1000.0, 1000.0, "N or m",
              "magnitude for force_bias_step [N] and pose_jump [m]");
  return t;
}

FaultSpec ParseFault(YamlMap m) {
  FaultSpec f;
  FaultFields().Read(m, &f);
  return f;
}

Phrases ParsePhrases(YamlMap m, const Phrases& d) {
  Phrases out = d;
  for (const std::string& key : PhraseKeys()) {
    YAML::Node n = m.Node(key);
    if (!n.IsDefined() || n.IsNull()) continue;
    std::vector<std::string> alternatives;
    auto add = [&](const YAML::Node& s) {
      if (!s.IsScalar() || s.Scalar().empty()) {
        throw m.ErrorAt(s, "'" + m.KeyPath(key) + "' must be text or a list of non-empty texts");
      }
      alternatives.push_back(s.Scalar());
    };
    if (n.IsSequence()) {
      if (n.size() == 0) throw m.ErrorAt(n, "'" + m.KeyPath(key) + "' must not be empty");
      for (const auto& s : n) add(s);
    } else {
      add(n);
    }
    out[key] = alternatives;
  }
  m.Finish();
  return out;
}

bool ValidId(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

YAML::Node LocationYaml(const PathLocation& l) {
  YAML::Node n;
  if (l.segment >= 1) {
    n["segment"] = kWaypointNames[l.segment];
    n["segment_fraction"] = l.segment_fraction;
  } else {
    n["path_fraction"] = l.path_fraction;
  }
  return n;
}

YAML::Node ParticipantYaml(const ParticipantSpec& p) { return ParticipantFields().ToYaml(p); }

YAML::Node SnagYaml(const SnagSpec& s) {
  YAML::Node n;
  n["at"] = LocationYaml(s.where);
  for (const auto& kv : SnagFields().ToYaml(s)) n[kv.first.Scalar()] = kv.second;
  return n;
}

YAML::Node TrialYaml(const TrialSpec& t) {
  YAML::Node n;
  n["id"] = t.id;
  n["mode"] = std::string(ToString(t.mode));
  n["seed"] = t.seed;
  n["time_limit_s"] = t.time_limit_s;
  n["participant"] = ParticipantYaml(t.participant);
  n["snags"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : t.snags) n["snags"].push_back(SnagYaml(s));
  n["pain"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& p : t.pain) {
    YAML::Node pn;
    if (p.at_waypoint >= 1) {
      pn["at_waypoint"] = kWaypointNames[p.at_waypoint];
    } else {
      pn["at"] = LocationYaml(p.where);
    }
    pn["gentler_requests"] = p.gentler_requests;
    pn["finally"] = std::string(ToString(p.finally));
    n["pain"].push_back(pn);
  }
  if (!t.faults.empty()) {
    for (const auto& f : t.faults) {
      n["faults"].push_back(FaultFields().ToYaml(f));
    }
  }
  for (const auto& [key, alternatives] : t.phrases) {
    for (const auto& a : alternatives) n["phrases"][key].push_back(a);
  }
  return n;
}

// Checks that need the whole trial: order, the mode's needs, phrases for what will be said.
void ValidateTrial(const TrialSpec& t, YamlMap& m) {
  const YAML::Node snags = m.node()["snags"];
  for (std::size_t i = 1; i < t.snags.size(); ++i) {
    if (t.snags[i].where.Ordinal() < t.snags[i - 1].where.Ordinal()) {
      throw m.ErrorAt(snags[i], "snags must be listed in path order: snag " +
                                    std::to_string(i + 1) + " comes before snag " +
                                    std::to_string(i));
    }
  }
  const YAML::Node pains = m.node()["pain"];
  if (!PainEnabledFor(t.mode) && !t.pain.empty()) {
    throw m.ErrorAt(pains, "a " + std::string(ToString(t.mode)) +
                               " trial has no pain strategy: remove its pain reports");
  }
  for (std::size_t i = 0; i < t.snags.size(); ++i) {
    const SnagSpec& s = t.snags[i];
    const bool asks = AsksAboutSnags(t.mode);
    if (!asks && snags[i]["response"].IsDefined()) {
      throw m.ErrorAt(snags[i]["response"], "a " + std::string(ToString(t.mode)) +
                                                " trial never asks about a snag: drop 'response'");
    }
    if (s.breakaway_n > 0.0 && s.breakaway_n <= t.controller.force.potential_snag_n) {
      throw m.ErrorAt(snags[i]["breakaway_n"],
                      "breakaway_n must exceed the potential threshold (controller "
                      "force.potential_snag_n) or the snag is never detected");
    }
    if (asks && s.response == SnagResponse::kAssist && s.release == ReleaseRule::kNever &&
        s.breakaway_n <= 0.0) {
      throw m.ErrorAt(snags[i],
                      "response: assist on a snag nobody can free (release: never) would wait "
                      "forever; use assist_then_abort or assist_then_autonomous");
    }
    if (t.mode == StrategyMode::kHuman && s.response == SnagResponse::kAssist &&
        s.release == ReleaseRule::kRetract) {
      throw m.ErrorAt(snags[i],
                      "in a human trial nothing retracts: release: retract never frees it");
    }
  }
  std::set<std::string> needed{"start", "garment_ready"};
  for (const auto& s : t.snags) {
    if (!AsksAboutSnags(t.mode)) break;
    switch (s.response) {
      case SnagResponse::kAssist:
        needed.insert({"snag_assist", "snag_fixed"});
        break;
      case SnagResponse::kAbort:
        needed.insert("abort");
        break;
      case SnagResponse::kAssistThenAbort:
        needed.insert({"snag_assist", "cannot_resolve", "abort"});
        break;
      case SnagResponse::kAssistThenAutonomous:
        needed.insert({"snag_assist", "cannot_resolve", "try_autonomous"});
        break;
    }
  }
  for (const auto& p : t.pain) {
    needed.insert("pain");
    if (p.gentler_requests > 0 || p.finally == PainFinally::kUntilMinimum) {
      needed.insert("more_gentle");
    }
    needed.insert(p.finally == PainFinally::kAbort ? "abort" : "speed_ok");
  }
  for (const auto& key : needed) {
    auto it = t.phrases.find(key);
    if (it == t.phrases.end() || it->second.empty()) {
      throw m.ErrorAt(m.node(), "trial '" + t.id + "' needs a phrase for '" + key + "'");
    }
  }
}

}  // namespace

const FieldTable<ParticipantSpec>& ParticipantFields() {
  static const FieldTable<ParticipantSpec> kFields = BuildParticipantFields();
  return kFields;
}

const FieldTable<SnagSpec>& SnagFields() {
  static const FieldTable<SnagSpec> kFields = BuildSnagFields();
  return kFields;
}

const FieldTable<FaultSpec>& FaultFields() {
  static const FieldTable<FaultSpec> kFields = BuildFaultFields();
  return kFields;
}

std::string_view ToString(StrategyMode m) { return NameOf(m, kModes); }
std::string_view ToString(SnagKind k) { return NameOf(k, kKinds); }
std::string_view ToString(SnagAnchor a) { return NameOf(a, kAnchors); }
std::string_view ToString(ReleaseRule r) { return NameOf(r, kReleases); }
std::string_view ToString(SnagResponse r) { return NameOf(r, kResponses); }
std::string_view ToString(PainFinally f) { return NameOf(f, kFinally); }

const char* SnagStrategyFor(StrategyMode m) { return RowOf(m).strategy; }

bool PainEnabledFor(StrategyMode m) { return RowOf(m).pain_enabled; }

bool AsksAboutSnags(StrategyMode m) {
  const SnagStrategyEntry* entry = FindSnagStrategy(SnagStrategyFor(m));
  return entry != nullptr && entry->asks_person;
}

double PathLocation::Ordinal() const {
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

TrialSet ParseTrialSet(const YAML::Node& root, const std::string& file) {
  YamlMap top(root, file);
  TrialSet set;
  set.source_file = file;
  const YAML::Node name = top.Required("set");
  set.name = top.String("set", "");
  if (!ValidId(set.name)) {
    throw top.ErrorAt(name, "'set' must be a name of letters, digits, '_' or '-'");
  }
  set.description = top.String("description", "");
  set.controller_yaml = top.Node("controller");
  YamlMap controller_map(set.controller_yaml, file, "controller");
  const ControllerConfig controller = ParseControllerConfig(controller_map);
  set.sim = top.Node("sim");
  if (set.sim.IsDefined() && !set.sim.IsNull() && !set.sim.IsMap()) {
    throw top.ErrorAt(set.sim, "'sim' must be a mapping");
  }

  YamlMap defaults = top.Map("defaults");
  const ParticipantSpec participant = ParseParticipant(defaults.Map("participant"), {});
  const Phrases phrases = ParsePhrases(defaults.Map("phrases"), DefaultPhrases());
  const SnagSpec snag_default = ParseSnag(defaults.Map("snag"), {}, false);
  const double time_limit_default = defaults.Double("time_limit_s", 600.0, 1.0, 36000.0);
  const std::string mode_default = defaults.Choice("mode", "human", Names(kModes));
  defaults.Finish();

  const YAML::Node trials = top.Required("trials");
  if (!trials.IsSequence() || trials.size() == 0) {
    throw top.ErrorAt(trials, "'trials' must be a non-empty list");
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    YamlMap m(trials[i], file, "trials[" + std::to_string(i) + "]");
    TrialSpec t;
    t.source_file = file;
    t.source_line = trials[i].Mark().line + 1;
    const YAML::Node id = m.Required("id");
    t.id = m.String("id", "");
    if (!ValidId(t.id)) {
      throw m.ErrorAt(id, "trial id '" + t.id + "' must be letters, digits, '_' or '-'");
    }
    if (!ids.insert(t.id).second) throw m.ErrorAt(id, "duplicate trial id '" + t.id + "'");
    t.mode = FromName(m.Choice("mode", mode_default, Names(kModes)), kModes);
    m.Required("seed");
    t.seed = static_cast<std::uint64_t>(m.Int("seed", 0, 0));
    t.time_limit_s = m.Double("time_limit_s", time_limit_default, 1.0, 36000.0);
    t.participant = ParseParticipant(m.Map("participant"), participant);
    const YAML::Node snags = m.Node("snags");
    if (snags.IsDefined() && !snags.IsNull()) {
      if (!snags.IsSequence()) throw m.ErrorAt(snags, "'snags' must be a list");
      for (std::size_t k = 0; k < snags.size(); ++k) {
        t.snags.push_back(
            ParseSnag(YamlMap(snags[k], file, m.KeyPath("snags[" + std::to_string(k) + "]")),
                      snag_default, true));
      }
    }
    const YAML::Node pains = m.Node("pain");
    if (pains.IsDefined() && !pains.IsNull()) {
      if (!pains.IsSequence()) throw m.ErrorAt(pains, "'pain' must be a list");
      for (std::size_t k = 0; k < pains.size(); ++k) {
        t.pain.push_back(
            ParsePain(YamlMap(pains[k], file, m.KeyPath("pain[" + std::to_string(k) + "]")), {}));
      }
    }
    const YAML::Node faults = m.Node("faults");
    if (faults.IsDefined() && !faults.IsNull()) {
      if (!faults.IsSequence()) throw m.ErrorAt(faults, "'faults' must be a list");
      for (std::size_t k = 0; k < faults.size(); ++k) {
        t.faults.push_back(
            ParseFault(YamlMap(faults[k], file, m.KeyPath("faults[" + std::to_string(k) + "]"))));
      }
    }
    t.phrases = ParsePhrases(m.Map("phrases"), phrases);
    m.Finish();
    t.controller = controller;
    t.controller.snag.strategy = SnagStrategyFor(t.mode);
    t.controller.pain.enabled = PainEnabledFor(t.mode);
    ValidateTrial(t, m);
    set.trials.push_back(std::move(t));
  }
  top.Finish();
  return set;
}

std::string_view ToString(FaultKind k) {
  for (const auto& [name, kind] : kFaultKinds) {
    if (kind == k) return name;
  }
  return "unknown";
}

TrialSet ParseTrialSet(const std::string& text, const std::string& source_name) {
  return ParseTrialSet(LoadYamlString(text, source_name), source_name);
}

TrialSet LoadTrialSet(const std::string& path) { return ParseTrialSet(LoadYamlFile(path), path); }

YAML::Node ToYaml(const TrialSet& set) {
  YAML::Node n;
  n["set"] = set.name;
  if (!set.description.empty()) n["description"] = set.description;
  if (!set.trials.empty()) n["controller"] = rad::ToYaml(set.trials.front().controller);
  if (set.sim.IsDefined() && !set.sim.IsNull()) n["sim"] = YAML::Clone(set.sim);
  n["trials"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& t : set.trials) n["trials"].push_back(TrialYaml(t));
  return n;
}

YAML::Node ResolvedTrialYaml(const TrialSet& set, const TrialSpec& trial) {
  YAML::Node n;
  n["set"] = set.name;
  if (!set.description.empty()) n["description"] = set.description;
  n["controller"] = rad::ToYaml(trial.controller);
  if (set.sim.IsDefined() && !set.sim.IsNull()) n["sim"] = YAML::Clone(set.sim);
  n["trials"].push_back(TrialYaml(trial));
  return n;
}

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rad::scenarios
