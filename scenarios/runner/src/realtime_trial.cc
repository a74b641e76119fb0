#include "rad/runner/realtime_trial.h"

#include <chrono>

#include "rad/hw/hil.h"
#include "rad/hw/realtime_loop.h"
#include "rad/runner/session.h"

namespace rad::runner {

TrialResult RunTrialRealtime(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                             const SharedModels& models, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialResult result;
  try {
    hw::HilOptions hil;
    hil.loop.max_duration_s = trial.time_limit_s + options.abort_grace_s;
    hil.loop.overrun_limit = options.overrun_limit;
    // The control side on the loop's real-time thread: the simulator behind the robot's model
    // and the trial's faults, the tick, and the session's world step before each write.
    Session session(set, trial, models, options, nullptr, nullptr, &hil.faults);
    session.Begin();
    hw::RealtimeLoop loop(&session.backend(), &session.controller(), &session.pose(),
                          &session.requests(), hil.loop);
    loop.set_observer(&session);
    const hw::LoopStats stats =
        loop.Run([&](const Event& e) { session.Deliver(e); }, [&] { session.Converse(); });
    session.End();
    session.WriteOutputs(set, &result);
    hw::WriteLatencyJson(
        stats, (options.out_dir / set.name / session.trial().id / "latency.json").string());
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace rad::runner
