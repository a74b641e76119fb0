// The scenario schema as field tables, one per section: a path location (`at`), the
// participant, a snag, a pain report, a fault, the phrases and a trial's own keys. Each drives
// the parsing (file:line:column errors), the resolved YAML and the key tables of
// scenarios/README.md.
#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scenario_schema.h"

namespace rad::scenarios {
namespace {

using detail::kAnchors;
using detail::kFaultKinds;
using detail::kFinally;
using detail::kKinds;
using detail::kModes;
using detail::kReleases;
using detail::kResponses;
using detail::Pairs;
using detail::SegmentNames;

std::string Joined(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : sep) + x;
  return out;
}

FieldTable<PathLocation> BuildLocationFields() {
  using L = PathLocation;
  FieldTable<L> t;
  t.Double("path_fraction", &L::path_fraction, 0.0, 1.0, "",
           "0 hand alignment point .. 1 shoulder; -1 (unset) with segment")
      .WrittenIf([](const L& l) { return l.segment < 1 && !l.Relative(); })
      .Custom(
          "segment", "", Joined(SegmentNames(), ", "), "instead: along the segment ending there",
          [](YamlMap& m, L& l) {
            const std::string seg = m.Choice("segment", "LWRS", SegmentNames());
            if (m.Has("segment")) l.segment = WaypointIndex(seg);
          },
          [](const L& l, SeqStyle) { return YAML::Node(kWaypointNames[l.segment]); },
          [](const L&) { return std::string("none"); })
      .WrittenIf([](const L& l) { return l.segment >= 1; })
      .Double("segment_fraction", &L::segment_fraction, 0.0, 1.0, "",
              "with segment: how far along it")
      .WrittenIf([](const L& l) { return l.segment >= 1; })
      .Double("after_previous_m", &L::after_previous_m, 0.0, 10.0, "m",
              "instead, snags only: this far of forward travel along the path after the snag "
              "before it let go (the first: after the start)")
      .WrittenIf([](const L& l) { return l.Relative(); })
      .Check([](const L&, YamlMap& m) {
        const bool by_path = m.Has("path_fraction");
        const bool by_segment = m.Has("segment");
        if (m.Has("after_previous_m") && (by_path || by_segment)) {
          throw m.ErrorAt(m.Node("after_previous_m"),
                          "give one of 'path_fraction', 'segment' and 'after_previous_m' in '" +
                              m.KeyPath("") + "'");
        }
        if (m.Has("after_previous_m")) return;
        if (m.Has("segment_fraction") && !by_segment) {
          throw m.ErrorAt(m.Node("segment_fraction"),
                          "'" + m.KeyPath("segment_fraction") + "' needs 'segment' beside it");
        }
        if (by_path && by_segment) {
          throw m.ErrorAt(
              m.Node("segment"),
              "give either 'path_fraction' or 'segment', not both, in '" + m.KeyPath("") + "'");
        }
        if (!by_path && !by_segment) {
          throw m.ErrorAt(m.node(), "'" + m.KeyPath("") +
                                        "' needs 'path_fraction', 'segment' or 'after_previous_m'");
        }
      });
  return t;
}

// `key` of `m` (absent: an error there) read as a location.
PathLocation ReadLocation(YamlMap& m, const std::string& key) {
  YamlMap at = m.Map(key);
  PathLocation loc;
  LocationFields().Read(at, &loc);
  return loc;
}

FieldTable<RegionTolerances> BuildToleranceFields() {
  using R = RegionTolerances;
  FieldTable<R> t;
  t.Double("hand", &R::hand, 1.0, 1000.0, "N", "hand and fingers")
      .Double("forearm", &R::forearm, 1.0, 1000.0, "N", "lower arm and wrist")
      .Double("elbow", &R::elbow, 1.0, 1000.0, "N", "elbow")
      .Double("upper_arm", &R::upper_arm, 1.0, 1000.0, "N", "upper arm")
      .Double("shoulder_torso", &R::shoulder_torso, 1.0, 1000.0, "N", "shoulder and chest");
  return t;
}

FieldTable<ComfortSpec> BuildComfortFields() {
  using C = ComfortSpec;
  static const FieldTable<RegionTolerances> kTolerances = BuildToleranceFields();
  FieldTable<C> t;
  t.Bool("enabled", &C::enabled, "pain reports arise from what the participant feels")
      .Section("tolerance_n", &C::tolerance_n, kTolerances)
      .Double("dwell_s", &C::dwell_s, 0.0, 60.0, "s",
              "discomfort felt this long (gaps up to 0.1 s bridged) is reported")
      .Double("comfortable_speed_mps", &C::comfortable_speed_mps, 0.0, 1.0, "m/s",
              "the sleeve sliding along the arm faster than this hurts; 0 any speed")
      .Double("max_push_rad", &C::max_push_rad, 0.0, 3.2, "rad",
              "a joint of the arm pushed further than this from the posture hurts; 0 no limit");
  return t;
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
      .Double("freeing_fraction", &P::freeing_fraction, 0.0, 1.0, "",
              "fabric the arm itself holds: how far the caught part is straightened toward the "
              "relaxed posture (a thumb pointing out is tucked in whenever > 0)")
      .Double("pose_error_m", &P::pose_error_m, 0.0, 0.1, "m",
              "the pose camera's constant error of every keypoint, in a direction drawn from the "
              "trial's seed")
      .Choice("pose_error_toward", &P::pose_error_toward, {"random", "thumb"},
              "the direction of pose_error_m: drawn from the trial's seed, or toward the thumb "
              "side of the hand at the start")
      .Section("comfort", &P::comfort, ComfortFields())
      .Check([](const P& p, YamlMap& m) {
        if (p.arm_motion != "still" && p.arm_motion_amplitude_m <= 0.0 &&
            m.Has("arm_motion_amplitude_m")) {
          throw m.ErrorAt(m.Node("arm_motion_amplitude_m"),
                          "a moving arm ('" + p.arm_motion + "') needs arm_motion_amplitude_m > 0");
        }
      });
  return t;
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

FieldTable<PainSpec> BuildPainFields() {
  using P = PainSpec;
  FieldTable<P> t;
  t.Custom(
       "at_waypoint", "", Joined(SegmentNames(), ", "),
       "during the pause at this waypoint; instead of at",
       [](YamlMap& m, P& p) {
         if (!m.Has("at_waypoint")) return;
         if (m.Has("at")) {
           throw m.ErrorAt(m.Node("at"), "give either 'at' or 'at_waypoint', not both");
         }
         p.at_waypoint = WaypointIndex(m.Choice("at_waypoint", "LWRS", SegmentNames()));
       },
       [](const P& p, SeqStyle) { return YAML::Node(kWaypointNames[p.at_waypoint]); },
       [](const P&) { return std::string("none"); })
      .WrittenIf([](const P& p) { return p.at_waypoint >= 1; })
      .Custom(
          "at", "", "location", "while moving, when the path reaches this point (table above)",
          [](YamlMap& m, P& p) {
            if (m.Has("at_waypoint")) return;
            if (!m.Has("at"))
              throw m.ErrorAt(m.node(), "a pain report needs 'at' or 'at_waypoint'");
            p.where = ReadLocation(m, "at");
          },
          [](const P& p, SeqStyle style) { return LocationFields().ToYaml(p.where, style); },
          [](const P&) { return std::string("required without at_waypoint"); })
      .WrittenIf([](const P& p) { return p.at_waypoint < 1; })
      .Int("gentler_requests", &P::gentler_requests, 0, 20, "count",
           "\"more gentle\" replies after the report")
      .Choice("finally", &P::finally, Pairs(kFinally), "what the participant says after them");
  return t;
}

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

// What each phrase key is said for.
constexpr std::pair<const char*, const char*> kPhraseDocs[] = {
    {"start", "asks for help with the jacket"},
    {"garment_ready", "says the jacket is in the gripper"},
    {"snag_assist", "will help free a snag"},
    {"snag_fixed", "has freed the snag"},
    {"cannot_resolve", "cannot free the snag"},
    {"try_autonomous", "hands the snag to the robot"},
    {"abort", "asks the robot to stop"},
    {"pain", "says it hurts"},
    {"more_gentle", "asks for gentler motion"},
    {"speed_ok", "says the speed is fine"},
    {"pause", "asks the robot to wait"},
    {"resume", "asks the robot to go on"},
};

FieldTable<Phrases> BuildPhraseFields() {
  FieldTable<Phrases> t;
  // In the map's (alphabetical) order, the order the resolved YAML has always had.
  std::map<std::string, std::string> docs;
  for (const auto& [key, doc] : kPhraseDocs) docs[key] = doc;
  for (const auto& [key, doc] : docs) {
    t.Custom(
         key, "", "text, or a list of texts", "the participant " + doc,
         [key = key](YamlMap& m, Phrases& p) {
           const YAML::Node n = m.Node(key);
           if (!n.IsDefined() || n.IsNull()) return;
           std::vector<std::string> alternatives;
           auto add = [&](const YAML::Node& s) {
             if (!s.IsScalar() || s.Scalar().empty()) {
               throw m.ErrorAt(
                   s, "'" + m.KeyPath(key) + "' must be text or a list of non-empty texts");
             }
             alternatives.push_back(s.Scalar());
           };
           if (n.IsSequence()) {
             if (n.size() == 0) throw m.ErrorAt(n, "'" + m.KeyPath(key) + "' must not be empty");
             for (const auto& s : n) add(s);
           } else {
             add(n);
           }
           p[key] = alternatives;
         },
         [key = key](const Phrases& p, SeqStyle) {
           YAML::Node list(YAML::NodeType::Sequence);
           if (auto it = p.find(key); it != p.end()) {
             for (const auto& a : it->second) list.push_back(a);
           }
           return list;
         },
         [key = key](const Phrases& p) {
           auto it = p.find(key);
           return it == p.end() ? std::string() : "\"" + Joined(it->second, "\", \"") + "\"";
         })
        .WrittenIf([key = key](const Phrases& p) {
          auto it = p.find(key);
          return it != p.end() && !it->second.empty();
        });
  }
  return t;
}

bool ValidId(const std::string& id) {
  if (id.empty() || id.size() > 64) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

SnagSpec ReadSnag(YamlMap m, const SnagSpec& defaults) {
  SnagSpec s = defaults;
  s.where = ReadLocation(m, "at");
  SnagFields().ReadFields(m, &s);
  detail::CheckSnag(s, m);
  m.Finish();
  return s;
}

}  // namespace

bool detail::ValidName(const std::string& name) { return ValidId(name); }

void detail::CheckSimOverride(const YAML::Node& sim, const std::string& file) {
  if (!sim.IsDefined() || sim.IsNull()) return;
  if (!sim.IsMap()) throw YamlError(file, sim, "'sim' must be a mapping");
  struct Replaced {
    const char* section;  // nullptr: top level of `sim`
    const char* key;
    const char* belongs;
  };
  static constexpr Replaced kReplaced[] = {
      {nullptr, "seed", "each trial's 'seed'"},
      {nullptr, "cuff_offset_m", "the controller's 'motion.cuff_offset_m'"},
      {nullptr, "snags", "the trials' 'snags'"},
      {"person", "posture", "the participant's 'posture' (defaults.participant or a trial's)"},
  };
  for (const Replaced& r : kReplaced) {
    const YAML::Node parent = r.section == nullptr ? sim : sim[r.section];
    if (!parent.IsDefined() || !parent.IsMap()) continue;
    const YAML::Node node = parent[r.key];
    if (!node.IsDefined()) continue;
    const std::string path =
        std::string("sim.") + (r.section == nullptr ? "" : std::string(r.section) + ".") + r.key;
    throw YamlError(
        file, node,
        "'" + path + "' is set by every trial and would be ignored here: give it as " + r.belongs);
  }
}

YAML::Node detail::SnagYaml(const SnagSpec& s) {
  YAML::Node n;
  n["at"] = LocationFields().ToYaml(s.where);
  for (const auto& kv : SnagFields().ToYaml(s)) n[kv.first.Scalar()] = kv.second;
  return n;
}

FieldTable<TrialSpec> detail::BuildTrialFields(const SnagSpec& snag_defaults) {
  using T = TrialSpec;
  FieldTable<T> t;
  t.Custom(
       "id", "", "text", "unique in the set: letters, digits, _ or - (names the output folder)",
       [](YamlMap& m, T& trial) {
         const YAML::Node id = m.Required("id");
         trial.id = m.String("id", "");
         if (!ValidId(trial.id)) {
           throw m.ErrorAt(id, "trial id '" + trial.id + "' must be letters, digits, '_' or '-'");
         }
       },
       [](const T& trial, SeqStyle) { return YAML::Node(trial.id); },
       [](const T&) { return std::string("required"); })
      .Choice("mode", &T::mode, Pairs(kModes), "the strategy (Modes above); defaults.mode")
      .Custom(
          "seed", "", "[0, 2147483647]", "the trial's random stream",
          [](YamlMap& m, T& trial) {
            m.Required("seed");
            trial.seed = static_cast<std::uint64_t>(m.Int("seed", 0, 0));
          },
          [](const T& trial, SeqStyle) { return YAML::Node(trial.seed); },
          [](const T&) { return std::string("required"); })
      .Double("time_limit_s", &T::time_limit_s, 1.0, 36000.0, "s",
              "simulated time after which the trial is cut off; defaults.time_limit_s")
      .Custom(
          "participant", "", "mapping", "overrides, key by key, of defaults.participant",
          [](YamlMap& m, T& trial) {
            YamlMap sub = m.Map("participant");
            ParticipantFields().Read(sub, &trial.participant);
          },
          [](const T& trial, SeqStyle style) {
            return ParticipantFields().ToYaml(trial.participant, style);
          },
          [](const T&) { return std::string("defaults.participant"); })
      .Custom(
          "snags", "", "list", "snags in path order, each from defaults.snag",
          [snag_defaults](YamlMap& m, T& trial) {
            const YAML::Node snags = m.Node("snags");
            if (!snags.IsDefined() || snags.IsNull()) return;
            if (!snags.IsSequence()) throw m.ErrorAt(snags, "'snags' must be a list");
            for (std::size_t k = 0; k < snags.size(); ++k) {
              trial.snags.push_back(ReadSnag(
                  YamlMap(snags[k], m.file(), m.KeyPath("snags[" + std::to_string(k) + "]")),
                  snag_defaults));
            }
          },
          [](const T& trial, SeqStyle) {
            YAML::Node list(YAML::NodeType::Sequence);
            for (const auto& s : trial.snags) list.push_back(SnagYaml(s));
            return list;
          },
          [](const T& trial) { return std::to_string(trial.snags.size()) + " items"; })
      .List("pain", &T::pain, PainFields(), "pain reports")
      .List("faults", &T::faults, FaultFields(), "injected faults (robustness runs only)")
      .WrittenIf([](const T& trial) { return !trial.faults.empty(); })
      .Custom(
          "phrases", "", "mapping", "overrides, key by key, of defaults.phrases",
          [](YamlMap& m, T& trial) {
            YamlMap sub = m.Map("phrases");
            PhraseFields().Read(sub, &trial.phrases);
          },
          [](const T& trial, SeqStyle style) {
            return PhraseFields().ToYaml(trial.phrases, style);
          },
          [](const T&) { return std::string("defaults.phrases"); })
      .WrittenIf([](const T& trial) { return !trial.phrases.empty(); });
  return t;
}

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

const FieldTable<PathLocation>& LocationFields() {
  static const FieldTable<PathLocation> kFields = BuildLocationFields();
  return kFields;
}

const FieldTable<ParticipantSpec>& ParticipantFields() {
  static const FieldTable<ParticipantSpec> kFields = BuildParticipantFields();
  return kFields;
}

const FieldTable<SnagSpec>& SnagFields() {
  static const FieldTable<SnagSpec> kFields = BuildSnagFields();
  return kFields;
}

const FieldTable<ComfortSpec>& ComfortFields() {
  static const FieldTable<ComfortSpec> kFields = BuildComfortFields();
  return kFields;
}

const FieldTable<PainSpec>& PainFields() {
  static const FieldTable<PainSpec> kFields = BuildPainFields();
  return kFields;
}

const FieldTable<FaultSpec>& FaultFields() {
  static const FieldTable<FaultSpec> kFields = BuildFaultFields();
  return kFields;
}

const FieldTable<Phrases>& PhraseFields() {
  static const FieldTable<Phrases> kFields = BuildPhraseFields();
  return kFields;
}

const FieldTable<TrialSpec>& TrialFields() {
  static const FieldTable<TrialSpec> kFields = detail::BuildTrialFields(SnagSpec{});
  return kFields;
}

}  // namespace rad::scenarios
