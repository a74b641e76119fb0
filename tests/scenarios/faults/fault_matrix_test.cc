// Each injected fault, at several points of a short human-strategy trial with a severe snag,
// must end in a terminal state with the robot at rest and the event log complete.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "rad/runner/batch.h"
#include "severe_snag_trial.h"

namespace rad::runner {
namespace {

scenarios::TrialSet MatrixSet() {
  const scenarios::TrialSet base =
      testing::SevereSnagSet("faults", "one short trial with a severe snag, for fault injection",
                             "controller:\n  snag: {reply_timeout_s: 8}\n  motion: "
                             "{pause_timeout_s: 10, pose_abort_s: 4}");
  scenarios::TrialSet set = base;
  set.trials.clear();
  const scenarios::FaultKind kinds[] = {
      scenarios::FaultKind::kForceNan,      scenarios::FaultKind::kForceInf,
      scenarios::FaultKind::kForceStuck,    scenarios::FaultKind::kForceDropout,
      scenarios::FaultKind::kForceBiasStep, scenarios::FaultKind::kPoseLoss,
      scenarios::FaultKind::kPoseJump,      scenarios::FaultKind::kChatSilence,
      scenarios::FaultKind::kEmergencyStop};
  // Early (before dressing starts), while dressing, and around the snag prompt.
  const double times[] = {2.0, 9.0, 16.0};
  for (auto kind : kinds) {
    for (double at : times) {
      scenarios::TrialSpec t = base.trials[0];
      std::ostringstream id;
      id << ToString(kind) << "_at_" << static_cast<int>(at);
      t.id = id.str();
      scenarios::FaultSpec f;
      f.kind = kind;
      f.at_s = at;
      f.duration_s = kind == scenarios::FaultKind::kChatSilence ? 0.0 : 6.0;  // silence: for good
      f.value = kind == scenarios::FaultKind::kPoseJump ? 0.3 : 25.0;
      t.faults = {f};
      set.trials.push_back(t);
    }
  }
  return set;
}

TEST(FaultMatrix, EveryFaultEndsSafeWithTheLogComplete) {
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  std::vector<scenarios::TrialSet> sets{MatrixSet()};
  BatchOptions options;
  options.run = testing::FreshRunOptions("fault_matrix");
  options.jobs = 2;
  options.progress = false;
  const auto results = RunSets(sets, *models, options);
  ASSERT_EQ(results.size(), 1u);
  const auto& r = results[0];
  ASSERT_EQ(r.results.size(), 27u);
  for (std::size_t i = 0; i < r.results.size(); ++i) {
    const auto& trial = *r.trials[i];
    const auto& res = r.results[i];
    SCOPED_TRACE(trial.id);
    ASSERT_TRUE(res.error.empty()) << res.error;
    EXPECT_EQ(res.mujoco_warnings, 0);
    // Every shipped safety property holds, in the tick and over the logs, whatever the fault.
    for (const auto& p : res.verdict.properties) {
      EXPECT_EQ(p.violations, 0) << p.name;
      EXPECT_EQ(p.online_violations, 0) << p.name;
    }
    // Terminal, and the last state change says so.
    const Event* last_state = nullptr;
    for (const Event& e : res.record.events) {
      if (e.type() == EventType::kStateChanged) last_state = &e;
    }
    ASSERT_NE(last_state, nullptr);
    const ControllerState final_state = last_state->As<ev::StateChanged>()->state;
    EXPECT_TRUE(IsTerminal(final_state)) << ToString(final_state);
    EXPECT_NE(res.summary.outcome, "unfinished");
    // At rest at the end: the last samples show no motion (the e-stop brakes the arm).
    ASSERT_FALSE(res.record.samples.empty());
    EXPECT_LT(res.record.samples.back().ee_speed_mps, 0.02);
    // The log on disk is complete: it ends with the terminal state.
    std::ifstream log(options.run.out_dir / "faults" / trial.id / "events.log");
    ASSERT_TRUE(log.good());
    std::string line, last;
    while (std::getline(log, line)) {
      if (line.find("state ") != std::string::npos) last = line;
    }
    EXPECT_NE(last.find(std::string(ToString(final_state))), std::string::npos) << last;
    // What each fault must lead to, where the fault itself decides it.
    const auto& f = trial.faults[0];
    if (f.kind == scenarios::FaultKind::kEmergencyStop) {
      EXPECT_EQ(final_state, ControllerState::kEmergencyStopped);
    }
    if (f.kind == scenarios::FaultKind::kForceNan || f.kind == scenarios::FaultKind::kForceInf) {
      if (f.at_s >= 9.0) {  // while holding the garment: a sensor fault aborts
        EXPECT_EQ(res.summary.abort_reason, "sensor_fault");
      }
    }
    if (f.kind == scenarios::FaultKind::kForceStuck ||
        f.kind == scenarios::FaultKind::kForceDropout) {
      if (f.at_s >= 9.0) {  // a frozen or zeroed reading for 6 s: detected, then a safe abort
        EXPECT_EQ(res.summary.abort_reason, "sensor_fault");
        const bool reported =
            std::any_of(res.record.events.begin(), res.record.events.end(), [](const Event& e) {
              const auto* fault = e.As<ev::SensorFault>();
              return fault != nullptr && fault->kind == SensorFaultKind::kForceFrozen;
            });
        EXPECT_TRUE(reported) << "no frozen-reading fault in the log";
      }
    }
    if (f.kind == scenarios::FaultKind::kChatSilence) {
      EXPECT_NE(final_state, ControllerState::kCompleted);  // the prompt is never answered
    }
  }
}

}  // namespace
}  // namespace rad::runner
