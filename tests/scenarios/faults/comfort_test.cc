// The comfort model in the simulated world: pain reports that arise from what the participant
// feels, typed through the chatbot, and the pain strategy's answer to them. A participant who
// finds the sleeve sliding over their skin at the full dressing speed (0.06 m/s) too fast reports
// it, and the strategy slows down until nothing hurts (the sleeve slips faster than the robot
// moves at times, so one step may not be enough); one whose hand is more sensitive than what the
// sleeve presses on it reports that, and the robot holds and asks each time.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "rad/runner/session.h"
#include "rad/runner/trial_runner.h"
#include "severe_snag_trial.h"

namespace rad::runner {
namespace {

// A pain-strategy dressing with no snag and no scheduled report; `comfort` is the participant's.
scenarios::TrialSet ComfortSet(const std::string& name, const std::string& comfort) {
  const std::string yaml = "set: " + name + R"(
description: "the comfort model: pain reports from what is felt"
defaults:
  mode: pain
  time_limit_s: 150
  participant: {reaction_delay_s: 0.5, typing_speed_cps: 40, comfort: )" +
                           comfort + R"(}
trials:
  - id: t
    seed: 11
)";
  return scenarios::ParseTrialSet(yaml, name + ".yaml");
}

TrialResult RunOnly(const scenarios::TrialSet& set, const std::string& folder) {
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  return RunTrial(set, set.trials[0], *models, testing::FreshRunOptions(folder));
}

// The participant's lines the comfort model raised.
std::vector<scenarios::ChatLine> FeltReports(const TrialResult& r) {
  std::vector<scenarios::ChatLine> out;
  for (const auto& c : r.record.chat) {
    if (!c.felt.empty()) out.push_back(c);
  }
  return out;
}

int Count(const TrialResult& r, EventType type) {
  return static_cast<int>(std::count_if(r.record.events.begin(), r.record.events.end(),
                                        [&](const Event& e) { return e.type() == type; }));
}

// The speed factor in force at `t` (from the logged samples).
double FactorAt(const TrialResult& r, double t) {
  double factor = 1.0;
  for (const auto& s : r.record.samples) {
    if (s.time_s > t) break;
    factor = s.speed_factor;
  }
  return factor;
}

TEST(Comfort, TooFastAtFullSpeedAndTheStrategySlowsDownUntilItIsNot) {
  constexpr double kComfortableMps = 0.05;
  const TrialResult r = RunOnly(
      ComfortSet("comfort_speed", "{enabled: true, comfortable_speed_mps: 0.05, dwell_s: 0.3}"),
      "comfort_speed");
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto reports = FeltReports(r);
  ASSERT_FALSE(reports.empty());
  // The first comes at full speed (0.06 m/s), naming the sliding speed.
  EXPECT_NE(reports[0].felt.find("over 0.05 m/s"), std::string::npos) << reports[0].felt;
  EXPECT_DOUBLE_EQ(FactorAt(r, reports[0].time_s), 1.0);
  // Each report is met with a slow-down, and after the last one nothing hurts.
  ASSERT_EQ(Count(r, EventType::kSpeedChanged), static_cast<int>(reports.size()));
  double last_change_s = 0.0;
  double finishing_s = 1e9;  // the sleeve let go, the robot off home at its transit speed [s]
  for (const auto& e : r.record.events) {
    if (e.type() == EventType::kSpeedChanged) last_change_s = e.time_s;
    if (const auto* c = e.As<ev::StateChanged>(); c && c->state == ControllerState::kFinishing) {
      finishing_s = std::min(finishing_s, e.time_s);
    }
  }
  EXPECT_LT(reports.back().time_s, last_change_s);
  EXPECT_EQ(r.summary.outcome, "completed");
  double fastest_after = 0.0;  // the path speed the robot dressed at after the last slow-down
  for (const auto& s : r.record.samples) {
    if (s.time_s > last_change_s && s.time_s < finishing_s) {
      fastest_after = std::max(fastest_after, s.reference_speed_mps);
    }
  }
  EXPECT_GT(fastest_after, 0.0);
  EXPECT_LE(fastest_after, kComfortableMps);
}

TEST(Comfort, ASensitiveHandReportsWhatPressesOnItAndTheRobotHolds) {
  const TrialResult r =
      RunOnly(ComfortSet("comfort_hand", "{enabled: true, tolerance_n: {hand: 4}, dwell_s: 0.3}"),
              "comfort_hand");
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto reports = FeltReports(r);
  ASSERT_FALSE(reports.empty());
  for (const auto& c : reports) EXPECT_EQ(c.felt.rfind("hand ", 0), 0u) << c.felt;
  // Each report is the pain strategy's: the robot holds and asks, gentler or abort.
  int pain_prompts = 0;
  for (const auto& e : r.record.events) {
    if (const auto* p = e.As<ev::PromptRequested>()) {
      pain_prompts += p->prompt == PromptKind::kPainGentlerOrAbort ? 1 : 0;
    }
  }
  EXPECT_EQ(pain_prompts, static_cast<int>(reports.size()));
  EXPECT_TRUE(r.summary.outcome == "completed" || r.summary.outcome == "aborted")
      << r.summary.outcome;
}

// The same dressing for a person at ease with faster sliding and with the default tolerances
// (ISO/TS 15066's limits): nothing to report, no slow-down.
TEST(Comfort, NothingToReportWithinTheDefaultLimitsAndAFasterComfortableSpeed) {
  const TrialResult r = RunOnly(
      ComfortSet("comfort_calm", "{enabled: true, comfortable_speed_mps: 0.12, dwell_s: 0.3}"),
      "comfort_calm");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(FeltReports(r).empty());
  EXPECT_EQ(Count(r, EventType::kSpeedChanged), 0);
  EXPECT_EQ(r.summary.outcome, "completed");
}

}  // namespace
}  // namespace rad::runner
