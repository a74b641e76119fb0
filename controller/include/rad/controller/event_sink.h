// Where the parts of the dressing controller put their events: each event is stamped with the
// tick's time and the force monitor's filtered force as it stands when the event is raised.
// Every emission of every part goes through `Emit`, so the event format changes in one place.
#pragma once

#include "rad/controller/events.h"
#include "rad/controller/force_monitor.h"

namespace rad {

class EventSink {
 public:
  // @pre `now_s`, `force` and `buffer` outlive the sink.
  EventSink(const double& now_s, const ForceMonitor& force, EventBuffer& buffer)
      : now_s_(now_s), force_(force), buffer_(buffer) {}
  EventSink(const EventSink&) = delete;
  EventSink& operator=(const EventSink&) = delete;

  // One typed event (a payload of rad::ev), stamped with the tick's time and filtered force.
  template <class Payload>
  void Emit(const Payload& payload) {
    buffer_.Push(Event{now_s_, force_.force_n(), EventData(payload)});
  }

 private:
  const double& now_s_;  // the tick's time [s]
  const ForceMonitor& force_;
  EventBuffer& buffer_;
};

}  // namespace rad
