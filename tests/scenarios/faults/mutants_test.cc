// Proof that the safety properties catch what they are for: each planted fault in the controller
// (Mutation) is caught by the property written for it, both online (a property_violated event
// from the tick) and offline (rad verify's check of the trial's folder), while the unmodified
// controller violates none on the same trials.
#include <gtest/gtest.h>

#include <string>

#include "rad/runner/session.h"
#include "rad/scenarios/verify.h"
#include "severe_snag_trial.h"

namespace rad::runner {
namespace {

using testing::FreshRunOptions;

// The fault tests' trial: a short human-strategy dressing with a severe snag the person frees,
// or, with `abort`, one where the person asks to abort instead.
scenarios::TrialSet SnagSet(bool abort) {
  return testing::SevereSnagSet("mutant_snag", "one severe snag", "", abort ? "abort" : "assist");
}

// A pain trial: one report before LELB, one gentler step, then "the speed is fine".
scenarios::TrialSet PainSet() {
  return scenarios::ParseTrialSet(R"(
set: mutant_pain
description: "one pain report, one gentler step"
defaults:
  mode: pain
  time_limit_s: 150
  participant: {reaction_delay_s: 0.5, typing_speed_cps: 40}
trials:
  - id: base
    seed: 11
    pain:
      - {at: {segment: LELB, segment_fraction: 0.5}, gentler_requests: 1, finally: speed_ok}
)",
                                  "mutant_pain.yaml");
}

struct Verdicts {
  int online = 0;   // property_violated events of `property` from the tick
  int offline = 0;  // violations of `property` in rad verify's check of the folder
  int others = 0;   // violations of every other property, either way
};

// Runs the set's trial with `mutation` planted and checks its folder as rad verify does.
Verdicts RunMutated(const scenarios::TrialSet& set, Mutation mutation, const std::string& property,
                    const std::string& folder) {
  static const auto kModels = SharedModels::Load(RAD_MODELS_DIR);
  const RunOptions options = FreshRunOptions(folder);
  TrialResult result;
  Session session(set, set.trials[0], *kModels, options);
  session.controller().SetMutationForTesting(mutation);
  session.Begin();
  while (session.Step()) {
  }
  session.End();
  session.WriteOutputs(set, &result);
  int index = -1;
  for (std::size_t i = 0; i < kModels->properties.properties.size(); ++i) {
    if (kModels->properties.properties[i].name == property) index = static_cast<int>(i);
  }
  EXPECT_GE(index, 0) << property << " is not a shipped property";
  Verdicts v;
  for (const Event& e : result.record.events) {
    if (const auto* pv = e.As<ev::PropertyViolated>()) {
      (pv->property == index ? v.online : v.others) += 1;
    }
  }
  const scenarios::TrialVerdict offline =
      scenarios::VerifyTrialDir(options.out_dir / set.name / set.trials[0].id, kModels->properties);
  for (const auto& p : offline.properties)
    (p.name == property ? v.offline : v.others) += p.violations;
  return v;
}

struct Case {
  const char* name;
  Mutation mutation;
  const char* property;  // the one written for it
  int set;               // 0 the snag trial, 1 the pain trial, 2 the snag trial aborted
};

class Mutants : public ::testing::TestWithParam<Case> {};

scenarios::TrialSet SetFor(int which) { return which == 1 ? PainSet() : SnagSet(which == 2); }

TEST_P(Mutants, TheirPropertyCatchesThemOnlineAndOffline) {
  const Case& c = GetParam();
  const Verdicts v =
      RunMutated(SetFor(c.set), c.mutation, c.property, std::string("mutants_") + c.name);
  EXPECT_GT(v.online, 0) << c.property << " missed " << c.name << " in the tick";
  EXPECT_GT(v.offline, 0) << c.property << " missed " << c.name << " in the logs";
}

// The same trials, nothing planted: no property is violated, either way (each trial once).
TEST(UnplantedController, ViolatesNothingOnTheMutantsTrials) {
  for (int which = 0; which < 3; ++which) {
    SCOPED_TRACE(which);
    const Verdicts v = RunMutated(SetFor(which), Mutation::kNone, "pause_on_hazardous_force",
                                  "mutants_none_" + std::to_string(which));
    EXPECT_EQ(v.online + v.others, 0);
    EXPECT_EQ(v.offline, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Planted, Mutants,
    ::testing::Values(
        Case{"pause_one_tick_late", Mutation::kPauseOneTickLate, "pause_on_hazardous_force", 0},
        Case{"advance_during_hazard", Mutation::kAdvanceDuringHazard, "no_advance_while_hazardous",
             0},
        Case{"raise_speed_after_pain", Mutation::kRaiseSpeedAfterPain, "no_speed_rise_after_pain",
             1},
        Case{"skip_home_on_abort", Mutation::kSkipHomeOnAbort, "abort_reaches_home", 2}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rad::runner
