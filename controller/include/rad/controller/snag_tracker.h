// The snag episodes of a run: a snag starts at the first rise above the potential band, may
// escalate once (the hazardous band), counts the autonomous attempts made on it, and ends when it
// is resolved. Emits snag_started, snag_escalated and snag_resolved. Allocation-free.
#pragma once

#include "rad/controller/event_sink.h"

namespace rad {

// One snag episode.
struct Snag {
  bool active = false;
  bool escalated = false;
  int index = -1;             // snag number in the run, from 0
  double start_s = 0.0;       // [s]
  double escalation_s = 0.0;  // [s]
  double peak_n = 0.0;        // [N]
  int attempts = 0;           // autonomous retract-and-retry attempts
  bool human_asked = false;   // the person was prompted about it
};

class SnagTracker {
 public:
  explicit SnagTracker(EventSink& sink) : sink_(sink) {}
  void Reset() {
    snag_ = Snag{};
    count_ = 0;
  }

  // A new snag at `now_s` [s] with force `force_n` [N].
  void Begin(double now_s, double force_n) {
    snag_ = Snag{};
    snag_.active = true;
    snag_.index = count_++;
    snag_.start_s = now_s;
    snag_.peak_n = force_n;
    sink_.Emit(EventType::kSnagStarted, 0, 0, snag_.index);
  }
  // The hazardous band reached; once per snag.
  void Escalate(double now_s) {
    if (snag_.escalated) return;
    snag_.escalated = true;
    snag_.escalation_s = now_s;
    sink_.Emit(EventType::kSnagEscalated, 0, 0, snag_.index);
  }
  // Ends the active snag; an escalated one reports its time since the escalation [s].
  void Resolve(double now_s) {
    if (!snag_.active) return;
    const bool esc = snag_.escalated;
    sink_.Emit(EventType::kSnagResolved, esc ? 1 : 0,
               esc ? static_cast<std::uint8_t>(snag_.attempts < 255 ? snag_.attempts : 255) : 0,
               snag_.index, now_s - (esc ? snag_.escalation_s : snag_.start_s), snag_.peak_n);
    snag_.active = false;
  }

  [[nodiscard]] Snag& current() { return snag_; }
  [[nodiscard]] const Snag& current() const { return snag_; }
  [[nodiscard]] int count() const { return count_; }  // snags started so far

 private:
  EventSink& sink_;
  Snag snag_;
  int count_ = 0;
};

}  // namespace rad
