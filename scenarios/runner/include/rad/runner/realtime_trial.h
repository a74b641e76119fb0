// Hardware-in-the-loop replay of one trial: the same controller, chatbot and participant as
// RunTrial, but the simulator is paced by the wall clock through rad::hw's real-time loop and
// its real-robot model (lost packets, reflexes), exactly as the arm would run.
#pragma once

#include "rad/runner/trial_runner.h"

namespace rad::runner {

// Runs one trial at real time and writes its outputs (plus latency.json) under
// out_dir/SET/TRIAL/. The trial's `faults` are not injected in this mode. Never throws.
TrialResult RunTrialRealtime(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                             const SharedModels& models, const RunOptions& options);

}  // namespace rad::runner
