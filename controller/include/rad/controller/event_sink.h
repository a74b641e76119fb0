// Where the parts of the dressing controller put their events: each event is stamped with the
// tick's time and the force monitor's filtered force as it stands when the event is raised.
// Every emission of every part goes through `Emit`, so the event format changes in one place.
#pragma once

#include <cstdint>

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

  void Emit(EventType type, std::uint8_t a = 0, std::uint8_t b = 0, std::int32_t index = -1,
            double value = 0.0, double value2 = 0.0) {
    Event e;
    e.time_s = now_s_;
    e.type = type;
    e.a = a;
    e.b = b;
    e.index = index;
    e.force_n = force_.force_n();
    e.value = value;
    e.value2 = value2;
    buffer_.Push(e);
  }

 private:
  const double& now_s_;  // the tick's time [s]
  const ForceMonitor& force_;
  EventBuffer& buffer_;
};

}  // namespace rad
