// Synthetic event sequences for the metrics and writer tests, emitted in the order the dressing
// controller emits them (see controller/src/dressing_controller.cc).
#pragma once

#include <vector>

#include "rad/controller/arm_types.h"
#include "rad/controller/events.h"
#include "rad/scenarios/metrics.h"

namespace rad::scenarios {

class Log {
 public:
  // An event at `t` [s] with the filtered force `force` [N].
  Log& Add(double t, const EventData& data, double force = 0.0) {
    events.push_back(Event{t, force, data});
    return *this;
  }
  Log& State(double t, ControllerState to, ControllerState from) {
    return Add(t, ev::StateChanged{to, from});
  }
  Log& Reply(double t, Request r, bool acted = true) {
    return Add(t, ev::RequestReceived{r, acted});
  }
  Log& Prompt(double t, PromptKind k) { return Add(t, ev::PromptRequested{k}); }
  Log& Band(double t, ForceBand to, ForceBand from, double f) {
    return Add(t, ev::BandCrossed{to, from}, f);
  }
  std::vector<Event> events;
};

inline TimeSample Sample(double t, double f) {
  TimeSample s;
  s.time_s = t;
  s.force_n = f;
  return s;
}

using CS = ControllerState;
using FB = ForceBand;

// Human trial: a light snag, an escalated snag freed by the person, an escalated snag that ends
// in the person's abort.
inline Log HumanTrial() {
  Log l;
  l.Add(5.0, ev::WaypointReached{0}, 3.0);
  // Snag 0: potential only, 6.0 to 7.5 s; the controller saw a peak of 21.3 N.
  l.Band(6.0, FB::kPotential, FB::kNormal, 15.2).Add(6.0, ev::SnagStarted{0}, 15.2);
  l.Band(7.5, FB::kNormal, FB::kPotential, 14.0)
      .Add(7.5, ev::SnagResolved{0, 1.5, 0, 21.3, false}, 14.0);
  l.Add(9.0, ev::WaypointReached{1}, 2.0);
  // Snag 1: escalates at 12.0 s, the person frees it, resolved 6.5 s after the escalation.
  l.Band(10.0, FB::kPotential, FB::kNormal, 15.1).Add(10.0, ev::SnagStarted{1}, 15.1);
  l.Band(12.0, FB::kHazardous, FB::kPotential, 35.2)
      .Add(12.0, ev::SnagEscalated{1}, 35.2)
      .Add(12.0, ev::Paused{CS::kDressing}, 35.2)
      .State(12.0, CS::kSnagHold, CS::kDressing);
  l.Add(12.4, ev::ComplianceOn{}, 34.0)
      .Prompt(12.4, PromptKind::kSnagAssistOrAbort)
      .State(12.4, CS::kSnagPrompt, CS::kSnagHold);
  l.State(15.0, CS::kSnagAssisting, CS::kSnagPrompt).Reply(15.0, Request::kSnagAssist);
  l.Add(18.5, ev::ComplianceOff{}, 2.0)
      .Add(18.5, ev::SnagResolved{1, 6.5, 0, 36.0, true}, 2.0)
      .Add(18.5, ev::Resumed{}, 2.0)
      .State(18.5, CS::kDressing, CS::kSnagAssisting)
      .Reply(18.5, Request::kSnagFixed);
  // Snag 2: escalates at 21.0 s; the person tries, gives up, and asks to abort at 53.0 s.
  l.Add(20.0, ev::SnagStarted{2}, 16.0);
  l.Add(21.0, ev::SnagEscalated{2}, 35.1).Add(21.0, ev::Paused{CS::kDressing}, 35.1);
  l.Add(21.4, ev::ComplianceOn{}).Prompt(21.4, PromptKind::kSnagAssistOrAbort);
  l.Reply(24.0, Request::kSnagAssist);
  l.Prompt(50.0, PromptKind::kSnagFollowUp).Reply(50.0, Request::kCannotResolve);
  l.Add(53.0, ev::AbortStarted{AbortReason::kUserRequest}, 33.0)
      .Add(53.0, ev::Gripper{GripperAction::kOpen})
      .State(53.0, CS::kAbortOpening, CS::kSnagFollowUp)
      .Reply(53.0, Request::kAbort);
  l.Add(56.0, ev::SafePoseReached{}).Add(60.0, ev::HomeReached{});
  l.State(61.0, CS::kAborted, CS::kAbortHome);
  return l;
}

inline std::vector<TimeSample> HumanSamples() {
  // 22.0 N inside snag 0 (above the event's 21.3), 35.9 N inside snag 1 (below its 36.0),
  // 37.5 N inside snag 2, and 50 N after everything (outside every snag).
  return {Sample(6.5, 22.0), Sample(12.1, 35.9), Sample(22.0, 37.5), Sample(70.0, 50.0)};
}

}  // namespace rad::scenarios
