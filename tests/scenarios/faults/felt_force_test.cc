// The baseline participant presses the emergency stop on the force on their arm (summed over the
// body regions), not on the robot's force estimate: a push on the gripper that the robot's
// filtered estimate keeps below the tolerance presses the sleeve onto the forearm past it; and a
// tube sleeve caught on the chair (a world anchor) pulls hard on the robot while the arm barely
// feels it, and the participant lets it be.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "rad/runner/session.h"
#include "rad/runner/trial_runner.h"
#include "severe_snag_trial.h"

namespace rad::runner {
namespace {

constexpr double kToleranceN = 25.0;

constexpr const char* kSet = R"(
set: felt
description: "baseline: a push on the gripper that the sleeve passes on to the forearm"
defaults:
  mode: baseline
  time_limit_s: 120
  participant: {reaction_delay_s: 0.5, typing_speed_cps: 40, force_tolerance_n: 25, tolerance_time_s: 0.3}
trials:
  - id: push
    seed: 11
    snags:
      - {at: {path_fraction: 0.4}, kind: direct_force, force_n: 40, duration_s: 3}
)";

// The set's only trial, run in a fresh scratch folder named `name`.
TrialResult RunOnlyTrial(const char* yaml, const std::string& name) {
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  const scenarios::TrialSet set = scenarios::ParseTrialSet(yaml, name + ".yaml");
  return RunTrial(set, set.trials[0], *models, testing::FreshRunOptions(name));
}

TEST(FeltForce, BaselineParticipantStopsOnTheForceOnTheArmNotTheRobotsEstimate) {
  const TrialResult r = RunOnlyTrial(kSet, "felt_force");
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& samples = r.record.samples;
  ASSERT_FALSE(samples.empty());
  double robot_max_n = 0.0;
  double person_max_n = 0.0;
  for (const auto& s : samples) {
    robot_max_n = std::max(robot_max_n, s.force_n);
    person_max_n = std::max(person_max_n, FeltForce(s.person_force_n));
  }
  // The robot's estimate never reached the tolerance, so a participant watching it would not
  // have stopped; the arm felt more, and the participant did.
  EXPECT_LT(robot_max_n, kToleranceN);
  EXPECT_GT(person_max_n, kToleranceN);
  EXPECT_EQ(r.summary.outcome, "emergency_stop");
  EXPECT_EQ(std::count_if(r.record.events.begin(), r.record.events.end(),
                          [](const Event& e) { return e.type() == EventType::kEmergencyStop; }),
            1);
}

// After the stop the log goes on while the brakes bring the arm to rest, so it ends with the
// arm still rather than at the instant of the stop.
TEST(FeltForce, TheLogShowsTheArmBrakedToRestAfterTheStop) {
  const TrialResult r = RunOnlyTrial(kSet, "felt_force_braking");
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto stop =
      std::find_if(r.record.events.begin(), r.record.events.end(),
                   [](const Event& e) { return e.type() == EventType::kEmergencyStop; });
  ASSERT_NE(stop, r.record.events.end());
  ASSERT_FALSE(r.record.samples.empty());
  const auto& last = r.record.samples.back();
  EXPECT_GE(last.time_s, stop->time_s + 0.05);  // at least the 50 ms at rest [s]
  EXPECT_LT(last.ee_speed_mps, 0.005);
  EXPECT_GE(r.summary.duration_s, last.time_s - 1e-9);
}

constexpr const char* kCaughtSet = R"(
set: unfelt
description: "baseline: the tube caught on the chair, pulling on the robot, hardly on the arm"
sim: {sleeve: {model: tube}}
defaults:
  mode: baseline
  time_limit_s: 40
  participant: {reaction_delay_s: 0.5, typing_speed_cps: 40, force_tolerance_n: 25, tolerance_time_s: 0.3}
trials:
  - id: caught
    seed: 12
    snags:
      - {at: {path_fraction: 0.4}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: never}
)";

TEST(FeltForce, BaselineParticipantLetsBeAPullTheArmDoesNotFeel) {
  const TrialResult r = RunOnlyTrial(kCaughtSet, "unfelt_force");
  ASSERT_TRUE(r.error.empty()) << r.error;
  double stop_s = 1e9;
  for (const Event& e : r.record.events) {
    if (e.type() == EventType::kEmergencyStop) stop_s = std::min(stop_s, e.time_s);
  }
  // How long the robot's estimate was above the tolerance while the arm felt less than it,
  // before any stop [s].
  double unfelt_s = 0.0;
  double robot_max_n = 0.0;
  double previous_s = -1.0;
  for (const auto& s : r.record.samples) {
    if (s.time_s >= stop_s) break;
    const double dt = previous_s < 0.0 ? 0.0 : s.time_s - previous_s;
    previous_s = s.time_s;
    robot_max_n = std::max(robot_max_n, s.force_n);
    if (s.force_n > kToleranceN && FeltForce(s.person_force_n) < kToleranceN) unfelt_s += dt;
  }
  std::printf(
      "robot peak %.1f N before any stop, %.2f s above the tolerance unfelt, stop at %.2f s\n",
      robot_max_n, unfelt_s, stop_s);
  EXPECT_GT(robot_max_n, 1.5 * kToleranceN);
  EXPECT_GT(unfelt_s, 1.0);  // a participant watching the robot's estimate would have stopped
}

}  // namespace
}  // namespace rad::runner
