// The scenario's rules across fields: a snag's keys against each other, and a trial's parts
// against its mode and its phrases. Each names the offending key with file:line:column.
#include <set>
#include <string>

#include "scenario_schema.h"

namespace rad::scenarios::detail {

void CheckSnag(const SnagSpec& s, YamlMap& m) {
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
}

void ValidateTrial(const TrialSpec& t, YamlMap& m) {
  const YAML::Node snags = m.node()["snags"];
  for (std::size_t i = 1; i < t.snags.size(); ++i) {
    // A snag placed after the one before it is in order by definition.
    if (t.snags[i].where.Relative() || t.snags[i - 1].where.Relative()) continue;
    if (t.snags[i].where.Ordinal() < t.snags[i - 1].where.Ordinal()) {
      throw m.ErrorAt(snags[i], "snags must be listed in path order: snag " +
                                    std::to_string(i + 1) + " comes before snag " +
                                    std::to_string(i));
    }
  }
  const YAML::Node pains = m.node()["pain"];
  for (std::size_t i = 0; i < t.pain.size(); ++i) {
    if (t.pain[i].where.Relative()) {
      throw m.ErrorAt(pains[i]["at"],
                      "'after_previous_m' places snags only: give a pain report "
                      "'path_fraction', 'segment' or 'at_waypoint'");
    }
  }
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

}  // namespace rad::scenarios::detail
