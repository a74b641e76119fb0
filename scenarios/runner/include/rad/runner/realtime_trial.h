// Hardware-in-the-loop replay of one trial: the same Session as RunTrial, but its control side
// runs on rad::hw's real-time loop, paced by the wall clock, behind the real robot's model (lost
// packets, reflexes) and the trial's faults, exactly as the arm would run.
#pragma once

#include "rad/runner/trial_runner.h"

namespace rad::runner {

// Runs one trial at real time and writes its outputs (plus latency.json) under
// out_dir/SET/TRIAL/. The trial's `faults` are injected as in RunTrial. Never throws.
TrialResult RunTrialRealtime(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                             const SharedModels& models, const RunOptions& options);

}  // namespace rad::runner
