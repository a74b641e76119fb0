#include "rad/scenarios/scenario.h"

#include <gtest/gtest.h>

#include <string>

#include "rad/common/config_error.h"

namespace rad::scenarios {
namespace {

const char* const kMinimal = R"(set: demo
controller:
  force: {potential_snag_n: 15, hazardous_n: 35}
sim: {timestep_s: 0.002, anything: [1, 2]}
defaults:
  participant: {reaction_delay_s: 1.5, fixing_time_s: 4}
trials:
  - id: t1
    mode: human
    seed: 7
    snags:
      - at: {path_fraction: 0.2}
        stiffness_n_per_m: 300
        breakaway_n: 22
      - at: {segment: LELB, segment_fraction: 0.25}
        release: person
        response: assist
        fixing_time_s: 2
  - id: t2
    mode: baseline
    seed: 8
    participant: {force_tolerance_n: 45}
)";

// The error message of `text`, or "" when it loads.
std::string ErrorOf(const std::string& text) {
  try {
    ParseTrialSet(text, "x.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioTest, LoadsAndResolvesDefaults) {
  const TrialSet set = ParseTrialSet(kMinimal, "x.yaml");
  ASSERT_EQ(set.trials.size(), 2u);
  const TrialSpec& t1 = set.trials[0];
  EXPECT_EQ(t1.id, "t1");
  EXPECT_EQ(t1.seed, 7u);
  EXPECT_EQ(t1.controller.snag.strategy, "human");
  EXPECT_TRUE(t1.controller.pain.enabled);
  EXPECT_DOUBLE_EQ(t1.participant.reaction_delay_s, 1.5);
  EXPECT_DOUBLE_EQ(t1.participant.fixing_time_s, 4.0);
  ASSERT_EQ(t1.snags.size(), 2u);
  EXPECT_DOUBLE_EQ(t1.snags[0].where.path_fraction, 0.2);
  EXPECT_DOUBLE_EQ(t1.snags[0].breakaway_n, 22.0);
  EXPECT_EQ(t1.snags[1].where.segment, 2);
  EXPECT_NEAR(t1.snags[1].where.Ordinal(), (1 + 0.25) / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(t1.snags[1].fixing_time_s, 2.0);
  EXPECT_FALSE(t1.phrases.at("snag_assist").empty());
  const TrialSpec& t2 = set.trials[1];
  EXPECT_EQ(t2.controller.snag.strategy, "none");
  EXPECT_FALSE(t2.controller.pain.enabled);
  EXPECT_DOUBLE_EQ(t2.participant.force_tolerance_n, 45.0);
  EXPECT_DOUBLE_EQ(t2.participant.reaction_delay_s, 1.5);  // from the set's defaults
  EXPECT_TRUE(set.sim["anything"].IsSequence());
}

TEST(ScenarioTest, ResolvedFormLoadsBackTheSame) {
  const TrialSet set = ParseTrialSet(kMinimal, "x.yaml");
  const std::string text = EmitYaml(ToYaml(set));
  const TrialSet again = ParseTrialSet(text, "resolved.yaml");
  EXPECT_EQ(EmitYaml(ToYaml(again)), text);
  ASSERT_EQ(again.trials.size(), 2u);
  EXPECT_EQ(again.trials[1].controller.snag.strategy, "none");
  const std::string one = EmitYaml(ResolvedTrialYaml(set, set.trials[0]));
  const TrialSet single = ParseTrialSet(one, "one.yaml");
  ASSERT_EQ(single.trials.size(), 1u);
  EXPECT_EQ(single.trials[0].snags.size(), 2u);
  EXPECT_EQ(single.trials[0].phrases, set.trials[0].phrases);
}

TEST(ScenarioTest, UnknownKeyNamesLineAndColumn) {
  std::string text = kMinimal;
  text.replace(text.find("seed: 8"), 7, "sead: 8");
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("x.yaml:"), std::string::npos) << e;
  // A missing 'seed' is reported for trial t2, whose entry starts on line 19.
  EXPECT_NE(e.find("seed"), std::string::npos) << e;
  std::string text2 = kMinimal;
  text2.replace(text2.find("fixing_time_s: 2"), 16, "fixing_tme_s: 2");
  const std::string e2 = ErrorOf(text2);
  EXPECT_EQ(e2.rfind("x.yaml:18:9:", 0), 0u) << e2;
  EXPECT_NE(e2.find("fixing_tme_s"), std::string::npos) << e2;
}

// A `sim:` key that every trial sets itself would be replaced without a word; the error says
// where it belongs.
TEST(ScenarioTest, SimKeysTheTrialsSetAreRefusedWithWhereTheyBelong) {
  const auto with = [](const std::string& sim) {
    std::string t = kMinimal;
    const std::string from = "sim: {timestep_s: 0.002, anything: [1, 2]}";
    t.replace(t.find(from), from.size(), sim);
    return ErrorOf(t);
  };
  const std::string posture = with("sim: {person: {posture: elbow_flexion}}");
  EXPECT_EQ(posture.rfind("x.yaml:4:", 0), 0u) << posture;
  EXPECT_NE(posture.find("'sim.person.posture'"), std::string::npos) << posture;
  EXPECT_NE(posture.find("participant's 'posture'"), std::string::npos) << posture;
  EXPECT_NE(with("sim: {seed: 3}").find("each trial's 'seed'"), std::string::npos);
  EXPECT_NE(with("sim: {cuff_offset_m: [0, 0, 0.07]}").find("motion.cuff_offset_m"),
            std::string::npos);
  EXPECT_NE(with("sim: {snags: []}").find("the trials' 'snags'"), std::string::npos);
  EXPECT_NE(with("sim: [1, 2]").find("'sim' must be a mapping"), std::string::npos);
  // Other person keys are the set's to change.
  EXPECT_EQ(with("sim: {person: {fist: true}}"), "");
}

TEST(ScenarioTest, RangeAndCrossFieldRules) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kMinimal;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return ErrorOf(t);
  };
  EXPECT_NE(with("path_fraction: 0.2", "path_fraction: 1.2").find("out of range"),
            std::string::npos);
  EXPECT_NE(with("path_fraction: 0.2", "path_fraction: 0.2, segment: LWRS").find("not both"),
            std::string::npos);
  EXPECT_NE(with("path_fraction: 0.2", "path_fraction: 0.9").find("path order"), std::string::npos);
  EXPECT_NE(with("mode: human", "mode: humane").find("not one of"), std::string::npos);
  EXPECT_NE(with("id: t2", "id: t1").find("duplicate"), std::string::npos);
  EXPECT_NE(with("id: t2", "id: t 2").find("letters"), std::string::npos);
  EXPECT_NE(with("release: person", "release: never").find("wait forever"), std::string::npos);
  EXPECT_NE(with("release: person", "release: retract").find("retract_distance_m"),
            std::string::npos);
  EXPECT_NE(with("mode: human", "mode: autonomous").find("drop 'response'"), std::string::npos);
  EXPECT_NE(with("hazardous_n: 35", "hazardous_n: 10").find("potential_snag_n"), std::string::npos);
  EXPECT_NE(with("participant: {force_tolerance_n: 45}",
                 "participant: {force_tolerance_n: 45}\n    pain: [{at_waypoint: LELB}]")
                .find("baseline"),
            std::string::npos);
  EXPECT_NE(with("stiffness_n_per_m: 300", "stiffness_n_per_m: 0").find("stiffness"),
            std::string::npos);
  EXPECT_NE(with("breakaway_n: 22", "breakaway_n: 14").find("never detected"), std::string::npos);
  EXPECT_EQ(with("stiffness_n_per_m: 300", "stiffness_n_per_m: 310"), "");
  // A snag after the one before it: alone, any order; never beside another way to place it,
  // never for a pain report.
  EXPECT_EQ(with("segment: LELB, segment_fraction: 0.25", "after_previous_m: 0.02"), "");
  EXPECT_EQ(with("path_fraction: 0.2", "after_previous_m: 0.0"), "");
  EXPECT_NE(with("segment: LELB, segment_fraction: 0.25", "after_previous_m: 0.02, segment: LELB")
                .find("give one of"),
            std::string::npos);
  EXPECT_NE(
      with("segment: LELB, segment_fraction: 0.25", "after_previous_m: -0.1").find("out of range"),
      std::string::npos);
  EXPECT_NE(with("participant: {force_tolerance_n: 45}",
                 "participant: {force_tolerance_n: 45}\n  - id: t3\n    mode: pain\n    seed: 9\n"
                 "    pain: [{at: {after_previous_m: 0.1}}]")
                .find("snags only"),
            std::string::npos);
}

TEST(ScenarioTest, ASnagAfterThePreviousOneRoundTrips) {
  std::string t = kMinimal;
  const std::string from = "segment: LELB, segment_fraction: 0.25";
  t.replace(t.find(from), from.size(), "after_previous_m: 0.02");
  const TrialSet set = ParseTrialSet(t, "x.yaml");
  const SnagSpec& s = set.trials[0].snags[1];
  EXPECT_TRUE(s.where.Relative());
  EXPECT_DOUBLE_EQ(s.where.after_previous_m, 0.02);
  EXPECT_EQ(s.where.Ordinal(), -1.0);
  const std::string text = EmitYaml(ToYaml(set));
  EXPECT_NE(text.find("after_previous_m: 0.02"), std::string::npos);
  EXPECT_EQ(text.find("segment_fraction"), std::string::npos);
  const TrialSet again = ParseTrialSet(text, "resolved.yaml");
  EXPECT_DOUBLE_EQ(again.trials[0].snags[1].where.after_previous_m, 0.02);
  EXPECT_EQ(EmitYaml(ToYaml(again)), text);
}

TEST(ScenarioTest, PhrasesNeededByThePlanMustExist) {
  std::string text = kMinimal;
  text.replace(text.find("    seed: 7\n"), 12, "    seed: 7\n    phrases: {snag_fixed: []}\n");
  EXPECT_NE(ErrorOf(text).find("must not be empty"), std::string::npos) << ErrorOf(text);
  std::string text2 = kMinimal;
  text2.replace(text2.find("    seed: 7\n"), 12,
                "    seed: 7\n    phrases: {snag_fixed: [\"done\", \"all good\"]}\n");
  const TrialSet set = ParseTrialSet(text2, "x.yaml");
  EXPECT_EQ(set.trials[0].phrases.at("snag_fixed").size(), 2u);
  std::string text3 = kMinimal;
  text3.replace(text3.find("    seed: 7\n"), 12, "    seed: 7\n    phrases: {hello: hi}\n");
  EXPECT_NE(ErrorOf(text3).find("hello"), std::string::npos);
}

}  // namespace
}  // namespace rad::scenarios
