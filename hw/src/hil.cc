#include "rad/hw/hil.h"

#include <algorithm>
#include <limits>

namespace rad::hw {

HilOptions HilOptionsFor(const FrankaOptions& robot) {
  HilOptions o;
  const auto& f = robot.collision.upper_force;
  o.faults.reflex_force_n = std::min({f[0], f[1], f[2]});
  return o;
}

namespace {

FieldTable<LoopOptions> LoopFields() {
  using L = LoopOptions;
  FieldTable<L> t;
  t.Int("fifo_priority", &L::fifo_priority, 1, 99, "", "SCHED_FIFO priority of the control thread")
      .Int("overrun_limit", &L::overrun_limit, 1, kMaxOverrunLimit, "count",
           "missed deadlines within overrun_window_s that stop the run safely")
      .Double("overrun_window_s", &L::overrun_window_s, 1e-3, 10.0, "s",
              "window of the overrun rule")
      .Double("max_duration_s", &L::max_duration_s, 0.0, 1e6, "s",
              "end after this much wall time; 0 runs until the end");
  return t;
}

FieldTable<LossBurst> BurstFields() {
  FieldTable<LossBurst> t;
  t.Double("start_s", &LossBurst::start_s, 0.0, 1e6, "s", "backend time of the first lost period")
      .Int("periods", &LossBurst::periods, 0, 1000000, "count", "consecutive periods lost");
  return t;
}

FieldTable<FaultPlan> FaultFields() {
  using F = FaultPlan;
  FieldTable<F> t;
  t.Double("loss_probability", &F::loss_probability, 0.0, 1.0, "",
           "each period independently lost with this chance")
      .Int("seed", &F::seed, 0, std::numeric_limits<int>::max(), "",
           "for loss_probability; same seed, same losses")
      .Int("max_consecutive_lost", &F::max_consecutive_lost, 1, 100000, "count",
           "the robot stops once this many are lost in a row")
      .Double("reflex_force_n", &F::reflex_force_n, 0.0, 1000.0, "N",
              "reflex above this end-effector force; 0 disables it (the robot's default: its "
              "smallest upper force threshold)")
      .Double("reflex_at_s", &F::reflex_at_s, -1.0, 1e6, "s",
              "scripted reflex at this backend time; < 0 never")
      .List("loss_bursts", &F::bursts, BurstFields(), "scripted runs of lost periods");
  return t;
}

FieldTable<HilOptions> BuildHilFields() {
  FieldTable<HilOptions> t;
  t.Inline(&HilOptions::loop, LoopFields()).Inline(&HilOptions::faults, FaultFields());
  return t;
}

}  // namespace

const FieldTable<HilOptions>& HilOptionsFields() {
  static const FieldTable<HilOptions> kFields = BuildHilFields();
  return kFields;
}

HilOptions ParseHilOptions(YamlMap& map, const HilOptions& defaults) {
  HilOptions o = defaults;
  HilOptionsFields().Read(map, &o);
  return o;
}

LoopStats RunHardwareInTheLoop(ArmBackend* sim, DressingController* controller, PoseSource* pose,
                               RequestQueue* requests, const HilOptions& options,
                               const std::function<void(const Event&)>& on_event,
                               const std::function<void()>& on_idle, TickObserver* observer) {
  LossyBackend robot_model(sim, options.faults);
  RealtimeLoop loop(&robot_model, controller, pose, requests, options.loop);
  loop.set_observer(observer);
  return loop.Run(on_event, on_idle);
}

}  // namespace rad::hw
