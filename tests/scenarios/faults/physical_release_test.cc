// Release decided by the physics: with a bent elbow (the elbow_flexion posture) and a straight
// path, the sleeve catches at the elbow with no injected snag and the robot stops at 35 N. Asked
// to help, the participant straightens the elbow half way toward relaxed; the fabric comes free
// and the dressing completes. A participant who only says it is done (freeing_fraction 0) leaves
// it caught: the robot meets it again, and the second time they are asked they end the task.
// The same on the hand: a thumb pointing out, a cuff of 0.25 m and the camera 4 cm off toward the
// thumb; the cuff's rim catches on the thumb, and tucking it in along the palm frees it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "rad/runner/trial_runner.h"
#include "severe_snag_trial.h"

namespace rad::runner {
namespace {

// One human-strategy trial where nothing is injected: `sim` and `who` (participant keys) set up
// the catch, `freeing_fraction` how far the participant moves when asked.
TrialResult RunCatch(const std::string& name, const std::string& sim, const std::string& who,
                     int seed, double freeing_fraction) {
  const std::string yaml =
      "set: " + name + "\nsim: " + sim + R"(
defaults:
  mode: human
  time_limit_s: 200
  participant: {)" +
      who +
      R"(, reaction_delay_s: 1.0, typing_speed_cps: 30, fixing_time_s: 3.0, freeing_fraction: )" +
      std::to_string(freeing_fraction) + R"(}
trials:
  - id: t
    seed: )" +
      std::to_string(seed) + "\n";
  const scenarios::TrialSet set = scenarios::ParseTrialSet(yaml, name + ".yaml");
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  return RunTrial(set, set.trials[0], *models, testing::FreshRunOptions(name));
}

// A bent elbow catches the sleeve; the participant straightens it, or does not.
TrialResult RunElbow(const std::string& name, double freeing_fraction) {
  return RunCatch(name, "{}", "posture: elbow_flexion", 5002, freeing_fraction);
}

// The cuff catches on a thumb pointing out; the participant tucks it in, or does not.
TrialResult RunThumb(const std::string& name, double freeing_fraction) {
  return RunCatch(
      name, "{person: {thumb_along_palm: false}, sleeve: {tube: {cuff_circumference_m: 0.25}}}",
      "posture: neutral, pose_error_m: 0.04, pose_error_toward: thumb", 11, freeing_fraction);
}

// The region the world says holds the sleeve when the first escalation happened (-1 none).
int CaughtAtFirstEscalation(const TrialResult& r, double* force_n) {
  const auto e = std::find_if(r.record.events.begin(), r.record.events.end(),
                              [](const Event& x) { return x.type() == EventType::kSnagEscalated; });
  if (e == r.record.events.end()) return -1;
  for (const scenarios::TimeSample& s : r.record.samples) {
    if (s.time_s + 1e-9 < e->time_s) continue;
    *force_n = s.force_n;
    return s.caught_region;
  }
  return -1;
}

int Count(const TrialResult& r, EventType type) {
  return static_cast<int>(std::count_if(r.record.events.begin(), r.record.events.end(),
                                        [&](const Event& e) { return e.type() == type; }));
}

TEST(PhysicalRelease, StraighteningTheElbowFreesTheSleeve) {
  const TrialResult r = RunElbow("release_straighten", 0.5);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_GE(Count(r, EventType::kSnagEscalated), 1);  // it did catch, with nothing injected
  EXPECT_EQ(r.summary.outcome, "completed");
  EXPECT_EQ(r.summary.waypoint_reached, "LSHO");
}

TEST(PhysicalRelease, SayingItIsDoneWithoutMovingLeavesItCaught) {
  const TrialResult r = RunElbow("release_none", 0.0);
  ASSERT_TRUE(r.error.empty()) << r.error;
  // The same catch again after each "done", until the participant asks to end the task.
  EXPECT_GE(Count(r, EventType::kSnagEscalated), 2);
  EXPECT_EQ(r.summary.outcome, "aborted");
  EXPECT_NE(r.summary.waypoint_reached, "LSHO");
}

TEST(PhysicalRelease, TuckingTheThumbInFreesTheCuffCaughtOnTheHand) {
  const TrialResult r = RunThumb("release_thumb", 0.5);
  ASSERT_TRUE(r.error.empty()) << r.error;
  double force_n = 0.0;
  EXPECT_EQ(CaughtAtFirstEscalation(r, &force_n), RegionIndex(BodyRegion::kHand));
  EXPECT_GE(force_n, 35.0);
  EXPECT_EQ(r.summary.outcome, "completed");
  EXPECT_EQ(r.summary.waypoint_reached, "LSHO");
}

TEST(PhysicalRelease, AThumbLeftOutKeepsTheCuffCaught) {
  const TrialResult r = RunThumb("release_thumb_none", 0.0);
  ASSERT_TRUE(r.error.empty()) << r.error;
  double force_n = 0.0;
  EXPECT_EQ(CaughtAtFirstEscalation(r, &force_n), RegionIndex(BodyRegion::kHand));
  EXPECT_GE(Count(r, EventType::kSnagEscalated), 2);
  EXPECT_EQ(r.summary.outcome, "aborted");
  EXPECT_NE(r.summary.waypoint_reached, "LSHO");
}

}  // namespace
}  // namespace rad::runner
