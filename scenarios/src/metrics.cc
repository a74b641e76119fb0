#include "rad/scenarios/metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "rad/controller/waypoints.h"

namespace rad::scenarios {
namespace {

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

double TrialSummary::PersonPeakN() const {
  return *std::max_element(person_peak_n.begin(), person_peak_n.end());
}

void PersonForceFigures(const std::vector<TimeSample>& samples, RegionForces* peak_n,
                        RegionForces* above_limit_s) {
  peak_n->fill(0.0);
  above_limit_s->fill(0.0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    for (int r = 0; r < kBodyRegionCount; ++r) {
      const double f = samples[i].person_force_n[r];
      (*peak_n)[r] = std::max((*peak_n)[r], f);
      if (f > kBodyRegions[r].quasi_static_limit_n && i + 1 < samples.size()) {
        (*above_limit_s)[r] += samples[i + 1].time_s - samples[i].time_s;
      }
    }
  }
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
    switch (e.type()) {
      case EventType::kSnagStarted: {
        SnagRecord r;
        r.index = e.As<ev::SnagStarted>()->snag;
        r.start_s = e.time_s;
        r.peak_force_n = e.force_n;
        recs.push_back(r);
        break;
      }
      case EventType::kSnagEscalated:
        if (SnagRecord* r = Find(recs, e.As<ev::SnagEscalated>()->snag)) r->escalation_s = e.time_s;
        break;
      case EventType::kSnagResolved: {
        const auto& p = *e.As<ev::SnagResolved>();
        if (SnagRecord* r = Find(recs, p.snag); r != nullptr && r->end == SnagRecord::End::kOpen) {
          r->end = SnagRecord::End::kResolved;
          r->end_s = e.time_s;
          r->duration_s = p.duration_s;
          r->peak_force_n = std::max(r->peak_force_n, p.peak_force_n);
          r->resolved_force_n = e.force_n;
        }
        break;
      }
      case EventType::kRecoveryAttempt:
        ++s.attempts;
        if (!recs.empty()) ++recs.back().attempts;
        break;
      case EventType::kRecoveryTimeout: {
        const auto& p = *e.As<ev::RecoveryTimeout>();
        if (SnagRecord* r = Find(recs, p.snag)) {
          r->timed_out = true;
          r->timeout_after_s = p.since_escalation_s;
        }
        break;
      }
      case EventType::kAbortStarted:
        ++s.aborts;
        s.abort_reason = std::string(ToString(e.As<ev::AbortStarted>()->reason));
        if (!recs.empty() && recs.back().end == SnagRecord::End::kOpen) {
          SnagRecord& r = recs.back();
          r.end = SnagRecord::End::kAborted;
          r.end_s = e.time_s;
          r.duration_s = e.time_s - (r.escalated() ? r.escalation_s : r.start_s);
        }
        break;
      case EventType::kBandCrossed: {
        const auto& p = *e.As<ev::BandCrossed>();
        if (p.band == ForceBand::kHazardous && p.previous != ForceBand::kHazardous) {
          ++s.hazardous_entries;
        }
        break;
      }
      case EventType::kWaypointReached:
        ++s.trajectory_pauses;
        s.last_waypoint = std::max(s.last_waypoint, e.As<ev::WaypointReached>()->waypoint);
        break;
      case EventType::kPromptRequested:
        switch (e.As<ev::PromptRequested>()->prompt) {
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
      case EventType::kStateChanged: {
        const ControllerState to = e.As<ev::StateChanged>()->state;
        if (IsTerminal(to)) s.outcome = OutcomeOf(to);
        break;
      }
      default:
        break;
    }
  }

  // Peaks from the time series, which sees every logged tick, not only the event ticks.
  if (!samples.empty()) s.duration_s = std::max(s.duration_s, samples.back().time_s);
  PersonForceFigures(samples, &s.person_peak_n, &s.person_above_limit_s);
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
    for (int r = 0; r < kBodyRegionCount; ++r) {
      t.person_peak_n[r] = std::max(t.person_peak_n[r], x.person_peak_n[r]);
      t.person_above_limit_s[r] += x.person_above_limit_s[r];
    }
  }
  return set;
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
  auto adopt = [&](const Event& e, int snag) {
    f = FirstSnagEvents{};
    f.trial_id = trial_id;
    candidate = snag;
    f.potential_s = starts[snag].first;
    f.potential_force_n = starts[snag].second;
    f.escalated_s = e.time_s;
    f.escalated_force_n = e.force_n;
    paused = compliant = prompted = confirmed = resumed = resolved = false;
  };
  for (const Event& e : events) {
    switch (e.type()) {
      case EventType::kSnagStarted:
        starts[e.As<ev::SnagStarted>()->snag] = {e.time_s, e.force_n};
        break;
      case EventType::kSnagEscalated: {
        const int snag = e.As<ev::SnagEscalated>()->snag;
        if (candidate < 0 || (resolved && snag != candidate)) adopt(e, snag);
        break;
      }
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
            e.As<ev::PromptRequested>()->prompt == PromptKind::kSnagAssistOrAbort) {
          prompted = true;
          f.prompted_s = e.time_s;
        }
        break;
      case EventType::kRequestReceived: {
        const auto& p = *e.As<ev::RequestReceived>();
        if (candidate >= 0 && prompted && p.acted && p.request == Request::kSnagFixed) {
          confirmed = true;
          f.confirmed_s = e.time_s;
        }
        break;
      }
      case EventType::kSnagResolved: {
        const auto& p = *e.As<ev::SnagResolved>();
        if (candidate >= 0 && p.snag == candidate && !resolved) {
          resolved = true;
          f.recovery_s = p.duration_s;
          f.resolved_force_n = e.force_n;
        }
        break;
      }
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
