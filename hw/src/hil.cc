#include "rad/hw/hil.h"

#include <algorithm>

namespace rad::hw {

HilOptions HilOptionsFor(const FrankaOptions& robot) {
  HilOptions o;
  const auto& f = robot.collision.upper_force;
  o.faults.reflex_force_n = std::min({f[0], f[1], f[2]});
  return o;
}

HilOptions ParseHilOptions(YamlMap& map, const HilOptions& defaults) {
  HilOptions o = defaults;
  LoopOptions& l = o.loop;
  l.fifo_priority = map.Int("fifo_priority", l.fifo_priority, 1, 99);
  l.overrun_limit = map.Int("overrun_limit", l.overrun_limit, 1, kMaxOverrunLimit);
  l.overrun_window_s = map.Double("overrun_window_s", l.overrun_window_s, 1e-3, 10.0);
  l.max_duration_s = map.Double("max_duration_s", l.max_duration_s, 0.0, 1e6);
  FaultPlan& f = o.faults;
  f.loss_probability = map.Double("loss_probability", f.loss_probability, 0.0, 1.0);
  f.seed = static_cast<std::uint64_t>(map.Int("seed", static_cast<int>(f.seed), 0));
  f.max_consecutive_lost = map.Int("max_consecutive_lost", f.max_consecutive_lost, 1, 100000);
  f.reflex_force_n = map.Double("reflex_force_n", f.reflex_force_n, 0.0, 1000.0);
  f.reflex_at_s = map.Double("reflex_at_s", f.reflex_at_s, -1.0, 1e6);
  const YAML::Node bursts = map.Node("loss_bursts");
  if (bursts) {
    if (!bursts.IsSequence()) throw map.ErrorAt(bursts, "loss_bursts must be a list");
    f.bursts.clear();
    for (const YAML::Node& b : bursts) {
      YamlMap bm(b, map.file(), map.KeyPath("loss_bursts"));
      LossBurst burst;
      burst.start_s = bm.Double("start_s", 0.0, 0.0, 1e6);
      burst.periods = bm.Int("periods", 0, 0, 1000000);
      bm.Finish();
      f.bursts.push_back(burst);
    }
  }
  map.Finish();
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
