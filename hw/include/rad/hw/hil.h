// Hardware-in-the-loop: a stepped backend (the MuJoCo plant) paced by the wall clock through the
// real robot's failure model, on the same RealtimeLoop the Panda runs on, so timing, queues and
// logging meet what they meet on the arm. `rad run --realtime` runs the same chain (plus the
// trial's faults) through runner::Session, the loop's observer.
#pragma once

#include <functional>

#include "rad/common/yaml_reader.h"
#include "rad/hw/franka_config.h"
#include "rad/hw/lossy_backend.h"
#include "rad/hw/realtime_loop.h"

namespace rad::hw {

struct HilOptions {
  LoopOptions loop;  // the robot's loop settings (1 kHz, the overrun rule)
  FaultPlan faults;  // lost packets and reflexes; see LossyBackend
};

// The real robot's model for the given robot settings: the reflex fires above the smallest upper
// force threshold of the collision behaviour, as on the arm.
HilOptions HilOptionsFor(const FrankaOptions& robot);

// Reads a `realtime:` mapping (every key optional, unknown keys rejected), starting from
// `defaults`: fifo_priority, overrun_limit, overrun_window_s, max_duration_s, loss_probability,
// seed, max_consecutive_lost, reflex_force_n, reflex_at_s, loss_bursts: [{start_s, periods}].
// @throws ConfigError.
HilOptions ParseHilOptions(YamlMap& map, const HilOptions& defaults = {});

// Runs `controller` against `sim` at the wall-clock rate through a LossyBackend. `sim` must be
// configured and started, and the controller Reset with its state. `observer` (may be null) runs
// on the control thread after each tick, for the runner's lockstep work (participant model,
// recorders): it must not block or allocate. `on_event` and `on_idle` run on the calling thread.
// Returns the loop's figures; the caller writes them (WriteLatencyJson) next to its outputs.
LoopStats RunHardwareInTheLoop(ArmBackend* sim, DressingController* controller, PoseSource* pose,
                               RequestQueue* requests, const HilOptions& options,
                               const std::function<void(const Event&)>& on_event = {},
                               const std::function<void()>& on_idle = {},
                               TickObserver* observer = nullptr);

}  // namespace rad::hw
