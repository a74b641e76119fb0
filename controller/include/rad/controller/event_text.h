// The words for events: one place for every text made from an event, so that events.log,
// events.jsonl's "text" and the console of `rad chat` say the same thing. Not for the tick: these
// allocate.
#pragma once

#include <string>
#include <vector>

#include "rad/controller/events.h"

namespace rad {

// Thresholds the texts quote [N] (the trial's controller.force).
struct EventTextContext {
  double potential_snag_n = 15.0;           // [N]
  double hazardous_n = 35.0;                // [N]
  std::vector<std::string> property_names;  // the trial's safety properties, by index
};

// The log line of an event, without its time: every field, with units.
std::string FormatEvent(const Event& e, const EventTextContext& context = {});

// The console line `rad chat` shows the person, in plainer words; empty for events the person
// need not see (state changes are described from the controller's telemetry instead). Forces
// there have 0.1 N and durations 0.1 s: what a person reads at a glance.
std::string FormatEventForPerson(const Event& e, const EventTextContext& context = {});
// Whether the console shows the person's line as a warning (a snag, an abort, a stop).
bool IsWarning(const Event& e);

// "your hand", "your wrist", "your elbow", "your shoulder" for waypoints 0..3.
const char* WaypointForPerson(int waypoint);

}  // namespace rad
