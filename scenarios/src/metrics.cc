#include "rad/scenarios/metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "rad/controller/waypoints.h"

namespace rad::scenarios {
namespace {

// Figures in summary.json carry 4 decimals: enough for ms and cN, and stable across platforms.
double Round4(double v) { return std::round(v * 1e4) / 1e4; }

nlohmann::json RangeJson(const Range& r) {
  if (r.empty()) return nlohmann::json::array({nullptr, nullptr});
  return nlohmann::json::array({Round4(r.min), Round4(r.max)});
}

nlohmann::json NumberOrNull(double v) {
  if (!std::isfinite(v)) return nullptr;
  return Round4(v);
}

SnagRecord* Find(std::vector<SnagRecord>& records, int index) {
  for (auto& r : records) {
    if (r.index == index) return &r;
  }
  return nullptr;
}

std::string OutcomeOf(ControllerState s) {
  switch (s) {
    case ControllerState::kCompleted:
      return "completed";
    case ControllerState::kAborted:
      return "aborted";
    case ControllerState::kEmergencyStopped:
      return "emergency_stop";
    default:
      return "unfinished";
  }
}

}  // namespace

void Range::Add(double v) {
  if (!std::isfinite(v)) return;
  min = count == 0 ? v : std::min(min, v);
  max = count == 0 ? v : std::max(max, v);
  ++count;
}

void Range::Merge(const Range& other) {
  if (other.empty()) return;
  Add(other.min);
  Add(other.max);
  count += other.count - 2;
}

TrialSummary SummarizeTrial(const std::string& id, StrategyMode mode,
                            const std::vector<Event>& events,
                            const std::vector<TimeSample>& samples) {
  TrialSummary s;
  s.id = id;
  s.mode = mode;
  std::vector<SnagRecord>& recs = s.snag_records;
  for (const Event& e : events) {
    s.duration_s = std::max(s.duration_s, e.time_s);
    // Any event inside an open snag also samples its force.
    if (!recs.empty() && recs.back().end == SnagRecord::End::kOpen) {
      recs.back().peak_force_n = std::max(recs.back().peak_force_n, e.force_n);
    }
    switch (e.type) {
      case EventType::kSnagStarted: {
        SnagRecord r;
        r.index = e.index;
        r.start_s = e.time_s;
        r.peak_force_n = e.force_n;
        recs.push_back(r);
        break;
      }
      case EventType::kSnagEscalated:
        if (SnagRecord* r = Find(recs, e.index)) r->escalation_s = e.time_s;
        break;
      case EventType::kSnagResolved:
        if (SnagRecord* r = Find(recs, e.index); r != nullptr && r->end == SnagRecord::End::kOpen) {
          r->end = SnagRecord::End::kResolved;
          r->end_s = e.time_s;
          r->duration_s = e.value;
          r->peak_force_n = std::max(r->peak_force_n, e.value2);
          r->resolved_force_n = e.force_n;
        }
        break;
      case EventType::kRecoveryAttempt:
        ++s.attempts;
        if (!recs.empty()) ++recs.back().attempts;
        break;
      case EventType::kRecoveryTimeout:
        if (SnagRecord* r = Find(recs, e.index)) {
          r->timed_out = true;
          r->timeout_after_s = e.value;
        }
        break;
      case EventType::kAbortStarted:
        ++s.aborts;
        s.abort_reason = std::string(ToString(static_cast<AbortReason>(e.a)));
        if (!recs.empty() && recs.back().end == SnagRecord::End::kOpen) {
          SnagRecord& r = recs.back();
          r.end = SnagRecord::End::kAborted;
          r.end_s = e.time_s;
          r.duration_s = e.time_s - (r.escalated() ? r.escalation_s : r.start_s);
        }
        break;
      case EventType::kBandCrossed:
        if (e.a == static_cast<std::uint8_t>(ForceBand::kHazardous) &&
            e.b != static_cast<std::uint8_t>(ForceBand::kHazardous)) {
          ++s.hazardous_entries;
        }
        break;
      case EventType::kWaypointReached:
        ++s.trajectory_pauses;
        s.last_waypoint = std::max(s.last_waypoint, e.index);
        break;
      case EventType::kPromptRequested:
        switch (static_cast<PromptKind>(e.a)) {
          case PromptKind::kPainGentlerOrAbort:
            ++s.pain_pauses;
            break;
          case PromptKind::kSpeedCheck:
            ++s.speed_check_pauses;
            break;
          case PromptKind::kSnagAssistOrAbort:
            ++s.snag_prompts;
            break;
          default:
            break;
        }
        break;
      case EventType::kRequestReceived:
        ++s.replies;
        break;
      case EventType::kStateChanged:
        if (IsTerminal(static_cast<ControllerState>(e.a))) {
          s.outcome = OutcomeOf(static_cast<ControllerState>(e.a));
        }
        break;
      default:
        break;
    }
  }

  // Peaks from the time series, which sees every logged tick, not only the event ticks.
  if (!samples.empty()) s.duration_s = std::max(s.duration_s, samples.back().time_s);
  for (SnagRecord& r : recs) {
    auto it = std::lower_bound(samples.begin(), samples.end(), r.start_s,
                               [](const TimeSample& a, double t) { return a.time_s < t; });
    const double until = r.end_s >= 0.0 ? r.end_s : std::numeric_limits<double>::infinity();
    for (; it != samples.end() && it->time_s <= until; ++it) {
      r.peak_force_n = std::max(r.peak_force_n, it->force_n);
    }
  }

  for (const SnagRecord& r : recs) {
    ++s.snags;
    if (!r.escalated()) {
      ++s.potential_snags;
      s.potential_force_n.Add(r.peak_force_n);
      if (r.end == SnagRecord::End::kResolved) {
        ++s.potential_resolved;
        s.potential_time_s.Add(r.duration_s);
      }
      continue;
    }
    ++s.escalated_snags;
    s.escalated_force_n.Add(r.peak_force_n);
    if (r.end == SnagRecord::End::kResolved) {
      ++s.escalated_resolved;
      s.resolved_attempts += r.attempts;
      s.resolved_force_n.Add(r.peak_force_n);
      s.resolved_time_s.Add(r.duration_s);
      s.recovery_durations_s.push_back(r.duration_s);
    } else if (r.end == SnagRecord::End::kAborted) {
      ++s.escalated_aborted;
      s.aborted_force_n.Add(r.peak_force_n);
      s.aborted_time_s.Add(r.duration_s);
    }
    if (r.timed_out) {
      ++s.timeouts;
      s.timeout_attempts += r.attempts;
      s.timeout_force_n.Add(r.peak_force_n);
      s.timeout_time_s.Add(r.timeout_after_s);
    }
  }
  s.waypoint_reached = WaypointName(s.last_waypoint, "none");
  return s;
}

TableKind TableKindFor(StrategyMode mode) {
  switch (mode) {
    case StrategyMode::kHuman:
    case StrategyMode::kHybrid:
      return TableKind::kHumanIntervention;
    case StrategyMode::kAutonomous:
      return TableKind::kAutonomousRecovery;
    case StrategyMode::kPain:
      return TableKind::kPain;
    case StrategyMode::kBaseline:
      return TableKind::kBaseline;
  }
  return TableKind::kHumanIntervention;
}

std::string_view ToString(TableKind k) {
  switch (k) {
    case TableKind::kHumanIntervention:
      return "human_intervention";
    case TableKind::kAutonomousRecovery:
      return "autonomous_recovery";
    case TableKind::kPain:
      return "pain";
    case TableKind::kBaseline:
      return "baseline";
  }
  return "?";
}

double SetSummary::MeanRecoveryS() const {
  const auto& d = total.recovery_durations_s;
  if (d.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
}

SetSummary AggregateSet(const std::string& name, TableKind kind,
                        const std::vector<TrialSummary>& trials) {
  SetSummary set;
  set.name = name;
  set.kind = kind;
  set.trials = trials;
  TrialSummary& t = set.total;
  t.id = name;
  for (const TrialSummary& x : trials) {
    t.snags += x.snags;
    t.potential_snags += x.potential_snags;
    t.potential_resolved += x.potential_resolved;
    t.escalated_snags += x.escalated_snags;
    t.escalated_resolved += x.escalated_resolved;
    t.escalated_aborted += x.escalated_aborted;
    t.attempts += x.attempts;
    t.resolved_attempts += x.resolved_attempts;
    t.timeouts += x.timeouts;
    t.timeout_attempts += x.timeout_attempts;
    t.hazardous_entries += x.hazardous_entries;
    t.aborts += x.aborts;
    t.potential_force_n.Merge(x.potential_force_n);
    t.potential_time_s.Merge(x.potential_time_s);
    t.resolved_force_n.Merge(x.resolved_force_n);
    t.resolved_time_s.Merge(x.resolved_time_s);
    t.aborted_force_n.Merge(x.aborted_force_n);
    t.aborted_time_s.Merge(x.aborted_time_s);
    t.timeout_force_n.Merge(x.timeout_force_n);
    t.timeout_time_s.Merge(x.timeout_time_s);
    t.escalated_force_n.Merge(x.escalated_force_n);
    t.recovery_durations_s.insert(t.recovery_durations_s.end(), x.recovery_durations_s.begin(),
                                  x.recovery_durations_s.end());
    t.trajectory_pauses += x.trajectory_pauses;
    t.pain_pauses += x.pain_pauses;
    t.speed_check_pauses += x.speed_check_pauses;
    t.snag_prompts += x.snag_prompts;
    t.replies += x.replies;
    t.duration_s += x.duration_s;
  }
  return set;
}

nlohmann::json SetSummaryJson(const SetSummary& set) {
  const TrialSummary& t = set.total;
  nlohmann::json j;
  j["trials"] = set.trials.size();
  switch (set.kind) {
    case TableKind::kHumanIntervention:
      j["snags"] = t.snags;
      j["potential_snags"] = t.potential_snags;
      j["escalated_snags"] = t.escalated_snags;
      j["escalated_resolved"] = t.escalated_resolved;
      j["aborts"] = t.aborts;
      j["potential_force_n"] = RangeJson(t.potential_force_n);
      j["potential_time_s"] = RangeJson(t.potential_time_s);
      j["resolved_force_n"] = RangeJson(t.resolved_force_n);
      j["resolved_time_s"] = RangeJson(t.resolved_time_s);
      j["aborted_force_n"] = RangeJson(t.aborted_force_n);
      j["aborted_time_s"] = RangeJson(t.aborted_time_s);
      j["mean_recovery_s"] = NumberOrNull(set.MeanRecoveryS());
      break;
    case TableKind::kAutonomousRecovery:
      j["snags"] = t.snags;
      j["potential_resolved"] = t.potential_resolved;
      j["escalated_snags"] = t.escalated_snags;
      j["attempts"] = t.attempts;
      j["escalated_resolved"] = t.escalated_resolved;
      j["resolved_attempts"] = t.resolved_attempts;
      j["timeouts"] = t.timeouts;
      j["timeout_attempts"] = t.timeout_attempts;
      j["potential_force_n"] = RangeJson(t.potential_force_n);
      j["potential_time_s"] = RangeJson(t.potential_time_s);
      j["resolved_force_n"] = RangeJson(t.resolved_force_n);
      j["resolved_time_s"] = RangeJson(t.resolved_time_s);
      j["timeout_force_n"] = RangeJson(t.timeout_force_n);
      j["timeout_time_s"] = RangeJson(t.timeout_time_s);
      j["mean_recovery_s"] = NumberOrNull(set.MeanRecoveryS());
      break;
    case TableKind::kPain: {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& x : set.trials) {
        list.push_back({{"trajectory_hri_pauses", x.trajectory_pauses},
                        {"pain_hri_pauses", x.pain_pauses},
                        {"speed_check_hri_pauses", x.speed_check_pauses},
                        {"waypoint_reached", x.waypoint_reached},
                        {"status", x.outcome}});
      }
      j["trials"] = list;
      break;
    }
    case TableKind::kBaseline: {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& x : set.trials) {
        list.push_back({{"escalated_snags", x.escalated_snags},
                        {"force_n", RangeJson(x.escalated_force_n)},
                        {"outcome", x.outcome}});
      }
      j["trials"] = list;
      break;
    }
  }
  return j;
}

nlohmann::json TrialSummaryJson(const TrialSummary& t) {
  nlohmann::json j;
  j["id"] = t.id;
  j["mode"] = std::string(ToString(t.mode));
  j["outcome"] = t.outcome;
  j["abort_reason"] = t.abort_reason;
  j["duration_s"] = Round4(t.duration_s);
  j["snags"] = t.snags;
  j["potential_snags"] = t.potential_snags;
  j["potential_resolved"] = t.potential_resolved;
  j["escalated_snags"] = t.escalated_snags;
  j["escalated_resolved"] = t.escalated_resolved;
  j["escalated_aborted"] = t.escalated_aborted;
  j["hazardous_entries"] = t.hazardous_entries;
  j["aborts"] = t.aborts;
  j["attempts"] = t.attempts;
  j["resolved_attempts"] = t.resolved_attempts;
  j["timeouts"] = t.timeouts;
  j["timeout_attempts"] = t.timeout_attempts;
  j["potential_force_n"] = RangeJson(t.potential_force_n);
  j["potential_time_s"] = RangeJson(t.potential_time_s);
  j["resolved_force_n"] = RangeJson(t.resolved_force_n);
  j["resolved_time_s"] = RangeJson(t.resolved_time_s);
  j["aborted_force_n"] = RangeJson(t.aborted_force_n);
  j["aborted_time_s"] = RangeJson(t.aborted_time_s);
  j["timeout_force_n"] = RangeJson(t.timeout_force_n);
  j["timeout_time_s"] = RangeJson(t.timeout_time_s);
  j["escalated_force_n"] = RangeJson(t.escalated_force_n);
  nlohmann::json rec = nlohmann::json::array();
  for (double d : t.recovery_durations_s) rec.push_back(Round4(d));
  j["recovery_durations_s"] = rec;
  j["trajectory_hri_pauses"] = t.trajectory_pauses;
  j["pain_hri_pauses"] = t.pain_pauses;
  j["speed_check_hri_pauses"] = t.speed_check_pauses;
  j["snag_prompts"] = t.snag_prompts;
  j["replies"] = t.replies;
  j["waypoint_reached"] = t.waypoint_reached;
  return j;
}

const std::vector<ColumnDefinition>& ColumnDefinitions() {
  using K = TableKind;
  static const std::vector<ColumnDefinition> kDefs{
      {K::kHumanIntervention, "Trials", "trials", "trials run in the set"},
      {K::kHumanIntervention, "Snags", "snags",
       "snag episodes: each starts when the filtered force rises from the normal band above "
       "the potential threshold (15 N), or straight above the hazardous one"},
      {K::kHumanIntervention, "Pot. Snags", "potential_snags",
       "snags whose force never crossed the hazardous threshold (35 N)"},
      {K::kHumanIntervention, "Esc. Snags", "escalated_snags",
       "snags whose force crossed the hazardous threshold (35 N)"},
      {K::kHumanIntervention, "Aborts", "aborts",
       "trials in which an abort started (any reason); the breakdown row counts escalated snags "
       "still open when it started"},
      {K::kHumanIntervention, "Esc. Snags (Resolved)", "escalated_resolved",
       "escalated snags the controller declared resolved (person freed it, or a retried path "
       "went through with the force back in the normal band)"},
      {K::kHumanIntervention, "Force (N)", "*_force_n",
       "min-max over the snags of the row of each snag's peak filtered force, from its start to "
       "its resolution or abort"},
      {K::kHumanIntervention, "Time (s)", "*_time_s",
       "min-max over the snags of the row of: potential, start to resolution; escalated "
       "resolved, escalation to resolution; aborted, escalation to the start of the abort"},
      {K::kHumanIntervention, "Mean recovery (s)", "mean_recovery_s",
       "mean escalation-to-resolution time of the resolved escalated snags"},
      {K::kAutonomousRecovery, "Trials", "trials", "trials run in the set"},
      {K::kAutonomousRecovery, "Snags", "snags", "snag episodes, as in the human table"},
      {K::kAutonomousRecovery, "Pot. Res.", "potential_resolved",
       "snags that never crossed 35 N and ended with the force back in the normal band"},
      {K::kAutonomousRecovery, "Esc. Snags", "escalated_snags", "snags that crossed 35 N"},
      {K::kAutonomousRecovery, "Attempts", "attempts",
       "autonomous retract-and-retry cycles started, over all snags; the breakdown rows split "
       "them by the snag they belong to (resolved_attempts, timeout_attempts)"},
      {K::kAutonomousRecovery, "Esc. Resolved", "escalated_resolved",
       "escalated snags resolved by the recovery"},
      {K::kAutonomousRecovery, "Timeout Cases", "timeouts",
       "escalated snags on which the recovery gave up after its timeout (40 s)"},
      {K::kAutonomousRecovery, "Force (N)", "*_force_n",
       "min-max of each snag's peak filtered force, as in the human table"},
      {K::kAutonomousRecovery, "Time (s)", "*_time_s",
       "potential: start to resolution; resolved: escalation to resolution; timeout: escalation "
       "to the timeout event"},
      {K::kAutonomousRecovery, "Mean recovery (s)", "mean_recovery_s",
       "mean escalation-to-resolution time of the resolved escalated snags"},
      {K::kPain, "Trajectory HRI Pauses", "trajectory_hri_pauses",
       "waypoints reached (hand alignment, LWRS, LELB, LSHO): the robot holds at each for a pose "
       "update"},
      {K::kPain, "Pain HRI Pauses", "pain_hri_pauses",
       "prompts asking, after a pain report, whether to go gentler or abort"},
      {K::kPain, "Speed Check HRI Pauses", "speed_check_hri_pauses",
       "prompts asking, after a speed reduction, whether the new speed is comfortable"},
      {K::kPain, "Waypoints Reached", "waypoint_reached", "the furthest waypoint reached"},
      {K::kPain, "Task Status", "status",
       "the terminal state: completed, aborted, emergency_stop, or unfinished (cut off)"},
      {K::kBaseline, "Escalated Snags (>35N)", "escalated_snags",
       "snag episodes whose force crossed 35 N (an episode ends when the force is back in the "
       "normal band)"},
      {K::kBaseline, "Force Range (N)", "force_n",
       "min-max over the escalated snags of each one's peak filtered force"},
      {K::kBaseline, "Outcome", "outcome", "the terminal state, as in the pain table"},
  };
  return kDefs;
}

FirstSnagEvents FindFirstAssistedSnag(const std::string& trial_id,
                                      const std::vector<Event>& events) {
  FirstSnagEvents f;
  std::map<int, std::pair<double, double>> starts;  // snag index -> (time [s], force [N])
  int candidate = -1;
  // Key moments of the candidate seen so far. The controller emits the reply's receipt after
  // acting on it, so "confirmed" may follow "resolved" and "resumed" within the same tick.
  bool paused = false, compliant = false, prompted = false, confirmed = false, resumed = false,
       resolved = false;
  auto adopt = [&](const Event& e) {
    f = FirstSnagEvents{};
    f.trial_id = trial_id;
    candidate = e.index;
    f.potential_s = starts[e.index].first;
    f.potential_force_n = starts[e.index].second;
    f.escalated_s = e.time_s;
    f.escalated_force_n = e.force_n;
    paused = compliant = prompted = confirmed = resumed = resolved = false;
  };
  for (const Event& e : events) {
    switch (e.type) {
      case EventType::kSnagStarted:
        starts[e.index] = {e.time_s, e.force_n};
        break;
      case EventType::kSnagEscalated:
        if (candidate < 0 || (resolved && e.index != candidate)) adopt(e);
        break;
      case EventType::kPaused:
        if (candidate >= 0 && !paused) {
          paused = true;
          f.paused_s = e.time_s;
        }
        break;
      case EventType::kComplianceOn:
        if (candidate >= 0 && paused && !compliant) {
          compliant = true;
          f.compliance_s = e.time_s;
        }
        break;
      case EventType::kPromptRequested:
        if (candidate >= 0 && paused && !prompted &&
            static_cast<PromptKind>(e.a) == PromptKind::kSnagAssistOrAbort) {
          prompted = true;
          f.prompted_s = e.time_s;
        }
        break;
      case EventType::kRequestReceived:
        if (candidate >= 0 && prompted && e.b == 1 &&
            static_cast<Request>(e.a) == Request::kSnagFixed) {
          confirmed = true;
          f.confirmed_s = e.time_s;
        }
        break;
      case EventType::kSnagResolved:
        if (candidate >= 0 && e.index == candidate && !resolved) {
          resolved = true;
          f.recovery_s = e.value;
          f.resolved_force_n = e.force_n;
        }
        break;
      case EventType::kResumed:
        if (candidate >= 0 && prompted && !resumed) {
          resumed = true;
          f.resumed_s = e.time_s;
        }
        break;
      case EventType::kAbortStarted:
        candidate = -1;
        break;
      default:
        break;
    }
    if (candidate >= 0 && paused && compliant && prompted && confirmed && resumed && resolved) {
      f.found = true;
      return f;
    }
  }
  return FirstSnagEvents{};
}

}  // namespace rad::scenarios
