// The paper's four trial sets describe its protocol: these counts are what the protocol fixes.
#include <gtest/gtest.h>

#include <string>

#include "rad/scenarios/scenario.h"

namespace rad::scenarios {
namespace {

TrialSet Load(const std::string& name) {
  return LoadTrialSet(std::string(RAD_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml");
}

struct Counts {
  int snags = 0;
  int light = 0;  // slips free below the hazardous threshold
  int severe = 0;
  int assist = 0;
  int assist_then_abort = 0;
  int never = 0;
  int retract = 0;
};

Counts Count(const TrialSet& set) {
  Counts c;
  for (const auto& t : set.trials) {
    for (const auto& s : t.snags) {
      ++c.snags;
      const bool light = s.breakaway_n > 0.0 && s.breakaway_n < t.controller.force.hazardous_n;
      light ? ++c.light : ++c.severe;
      if (light) continue;
      if (s.response == SnagResponse::kAssist) ++c.assist;
      if (s.response == SnagResponse::kAssistThenAbort) ++c.assist_then_abort;
      if (s.release == ReleaseRule::kNever) ++c.never;
      if (s.release == ReleaseRule::kRetract) ++c.retract;
    }
  }
  return c;
}

TEST(PaperScenariosTest, HumanIntervention) {
  const TrialSet set = Load("human_intervention");
  EXPECT_EQ(set.name, "human_intervention");
  ASSERT_EQ(set.trials.size(), 12u);
  const Counts c = Count(set);
  EXPECT_EQ(c.snags, 75);
  EXPECT_EQ(c.light, 44);
  EXPECT_EQ(c.severe, 31);
  EXPECT_EQ(c.assist, 25);
  EXPECT_EQ(c.assist_then_abort, 6);
  for (const auto& t : set.trials) {
    EXPECT_EQ(t.mode, StrategyMode::kHuman);
    // An abort ends the trial, so nothing may be scheduled after the snag that leads to it.
    for (std::size_t i = 0; i + 1 < t.snags.size(); ++i) {
      EXPECT_NE(t.snags[i].response, SnagResponse::kAssistThenAbort) << t.id;
    }
  }
}

TEST(PaperScenariosTest, AutonomousRecovery) {
  const TrialSet set = Load("autonomous_recovery");
  ASSERT_EQ(set.trials.size(), 9u);
  const Counts c = Count(set);
  EXPECT_EQ(c.snags, 39);
  EXPECT_EQ(c.light, 16);
  EXPECT_EQ(c.severe, 23);
  EXPECT_EQ(c.retract, 20);  // simple snags: a retraction frees them
  EXPECT_EQ(c.never, 3);     // complex snags: the recovery times out
  for (const auto& t : set.trials) {
    EXPECT_EQ(t.controller.snag.strategy, "autonomous");
    EXPECT_DOUBLE_EQ(t.controller.snag.recovery_timeout_s, 40.0);
  }
}

TEST(PaperScenariosTest, Pain) {
  const TrialSet set = Load("pain");
  ASSERT_EQ(set.trials.size(), 3u);
  for (const auto& t : set.trials) {
    EXPECT_TRUE(t.controller.pain.enabled);
    EXPECT_TRUE(t.snags.empty());
  }
  ASSERT_EQ(set.trials[0].pain.size(), 1u);
  EXPECT_EQ(set.trials[0].pain[0].at_waypoint, WaypointIndex("LELB"));
  EXPECT_EQ(set.trials[0].pain[0].finally, PainFinally::kUntilMinimum);
  ASSERT_EQ(set.trials[1].pain.size(), 1u);
  EXPECT_GT(set.trials[1].pain[0].where.Ordinal(), 2.0 / 3.0);  // after LELB
  EXPECT_EQ(set.trials[1].pain[0].finally, PainFinally::kUntilMinimum);
  ASSERT_EQ(set.trials[2].pain.size(), 2u);
  EXPECT_LT(set.trials[2].pain[0].where.Ordinal(), 2.0 / 3.0);  // before LELB
  // on the last stretch to LSHO: the 1 s pause at LSHO is shorter than typing the report
  EXPECT_GT(set.trials[2].pain[1].where.Ordinal(), 2.0 / 3.0);
  EXPECT_EQ(set.trials[2].pain[1].finally, PainFinally::kSpeedOk);
}

TEST(PaperScenariosTest, Baseline) {
  const TrialSet set = Load("baseline");
  ASSERT_EQ(set.trials.size(), 3u);
  const int expected[] = {21, 19, 21};
  for (std::size_t i = 0; i < 3; ++i) {
    const TrialSpec& t = set.trials[i];
    EXPECT_EQ(t.controller.snag.strategy, "none");
    EXPECT_FALSE(t.controller.pain.enabled);
    EXPECT_EQ(static_cast<int>(t.snags.size()), expected[i]);
    EXPECT_GT(t.participant.force_tolerance_n, t.controller.force.hazardous_n);
    EXPECT_EQ(t.snags.back().release, ReleaseRule::kNever);  // the one that ends in the e-stop
  }
}

}  // namespace
}  // namespace rad::scenarios
