// The robot's collision reflex has one model, the robot's (hw::LossyBackend in front of the
// simulator): a scene that enables force_sensor.reflex_enabled gets it in the batch replay too.
// With the reflex below the hazardous band, the severe snag trips it and the robot stops itself;
// without it, the same trial reaches the strategy's hazardous stop and goes on.
#include <gtest/gtest.h>

#include <algorithm>

#include "rad/runner/trial_runner.h"
#include "severe_snag_trial.h"

namespace rad::runner {
namespace {

int Count(const TrialResult& r, EventType type) {
  return static_cast<int>(std::count_if(r.record.events.begin(), r.record.events.end(),
                                        [&](const Event& e) { return e.type() == type; }));
}

TEST(RobotReflex, SceneReflexStopsTheRobotInTheBatchReplay) {
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  const RunOptions options = testing::FreshRunOptions("robot_reflex");
  scenarios::TrialSet set = testing::SevereSnagSet(
      "reflex", "one short trial with a severe snag, with the robot's reflex at 20 N",
      "sim:\n  force_sensor: {reflex_enabled: true, reflex_threshold_n: 20}");

  const TrialResult with = RunTrial(set, set.trials[0], *models, options);
  ASSERT_TRUE(with.error.empty()) << with.error;
  EXPECT_EQ(Count(with, EventType::kRobotStopped), 1);
  EXPECT_EQ(Count(with, EventType::kSnagEscalated), 0);  // the reflex came first
  EXPECT_EQ(with.summary.outcome, "emergency_stop");

  set.sim["force_sensor"]["reflex_enabled"] = false;
  const TrialResult without = RunTrial(set, set.trials[0], *models, options);
  ASSERT_TRUE(without.error.empty()) << without.error;
  EXPECT_EQ(Count(without, EventType::kRobotStopped), 0);
  EXPECT_GE(Count(without, EventType::kSnagEscalated), 1);
}

}  // namespace
}  // namespace rad::runner
