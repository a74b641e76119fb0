// Studies: the file's strictness, common random numbers across arms, the distributions, and the
// bootstrap against known answers.
#include "rad/scenarios/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"

namespace rad::scenarios {
namespace {

StudySpec Parse(const std::string& yaml) {
  return ParseStudy(LoadYamlString(yaml, "study.yaml"), "study.yaml");
}

constexpr const char* kStudy = R"(study: s
seed: 5
trials_per_arm: 40
population:
  posture: {choice: {neutral: 0.5, elbow_flexion: 0.5}}
  reaction_delay_s: {uniform: [0.5, 3.0]}
  typing_speed_cps: {normal: {mean: 6, sd: 2, min: 2, max: 12}}
hazards:
  snags_per_trial: {uniform_int: [0, 3]}
  snag:
    stiffness_n_per_m: {uniform: [500, 1500]}
    release: retract
    retract_distance_m: 0.05
    response: assist
arms:
  - {name: ask, mode: human}
  - {name: alone, mode: autonomous}
  - {name: none, mode: baseline}
)";

TEST(Study, EveryArmMeetsTheSameParticipantsAndSnags) {
  const StudySpec spec = Parse(kStudy);
  const std::vector<TrialSet> sets = StudySets(spec);
  ASSERT_EQ(sets.size(), 3u);
  int snags = 0;
  for (int i = 0; i < spec.trials_per_arm; ++i) {
    const TrialSpec& a = sets[0].trials[i];
    for (const TrialSet& other : sets) {
      const TrialSpec& b = other.trials[i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.seed, b.seed);
      EXPECT_EQ(a.participant.posture, b.participant.posture);
      EXPECT_EQ(a.participant.reaction_delay_s, b.participant.reaction_delay_s);
      ASSERT_EQ(a.snags.size(), b.snags.size());
      for (std::size_t k = 0; k < a.snags.size(); ++k) {
        EXPECT_EQ(a.snags[k].stiffness_n_per_m, b.snags[k].stiffness_n_per_m);
        EXPECT_EQ(a.snags[k].where.path_fraction, b.snags[k].where.path_fraction);
      }
    }
    snags += static_cast<int>(a.snags.size());
    // The person frees it in the arms that never retract; a retraction does where one happens.
    for (const SnagSpec& s : sets[0].trials[i].snags) EXPECT_EQ(s.release, ReleaseRule::kPerson);
    for (const SnagSpec& s : sets[1].trials[i].snags) EXPECT_EQ(s.release, ReleaseRule::kRetract);
  }
  EXPECT_GT(snags, spec.trials_per_arm / 2);  // the hazards were sampled, not all empty
  // And the same file gives the same study.
  const std::vector<TrialSet> again = StudySets(Parse(kStudy));
  EXPECT_EQ(EmitYaml(ToYaml(again[1])), EmitYaml(ToYaml(sets[1])));
}

TEST(Study, AChunkOfTrialsIsTheSameAsThoseTrialsOfTheWholeStudy) {
  const StudySpec spec = Parse(kStudy);
  const std::vector<TrialSet> whole = StudySets(spec);
  const std::vector<TrialSet> chunk = StudySets(spec, 17, 5);
  ASSERT_EQ(chunk.size(), whole.size());
  for (std::size_t a = 0; a < whole.size(); ++a) {
    ASSERT_EQ(chunk[a].trials.size(), 5u);
    TrialSet slice = whole[a];
    slice.trials.assign(whole[a].trials.begin() + 17, whole[a].trials.begin() + 22);
    EXPECT_EQ(EmitYaml(ToYaml(chunk[a])), EmitYaml(ToYaml(slice)));
  }
  // The last chunk stops at the study's end.
  EXPECT_EQ(StudySets(spec, 38, 10)[0].trials.size(), 2u);
  EXPECT_EQ(StudySets(spec, 38, 10)[0].trials.back().id, "t0040");
}

TEST(Study, DistributionsStayInTheirBoundsAndHonourTheirWeights) {
  std::mt19937_64 rng(1);
  const StudySpec spec = Parse(kStudy);
  const Distribution& speed = spec.participant.at("typing_speed_cps");
  const Distribution& posture = spec.participant.at("posture");
  int neutral = 0;
  double sum = 0.0;
  for (int i = 0; i < 4000; ++i) {
    const double v = speed.Sample(rng);
    ASSERT_GE(v, 2.0);
    ASSERT_LE(v, 12.0);
    sum += v;
    neutral += posture.SampleName(rng) == "neutral" ? 1 : 0;
  }
  EXPECT_NEAR(sum / 4000.0, 6.0, 0.15);
  EXPECT_NEAR(neutral / 4000.0, 0.5, 0.03);
}

struct BadStudy {
  const char* replace;  // text in kStudy
  const char* with;
  int line;
  const char* message;
};

// A nested participant key, dotted, is drawn per trial into its section.
TEST(Study, DrawsNestedParticipantKeys) {
  std::string text = kStudy;
  const std::string at = "  typing_speed_cps:";
  text.insert(text.find(at),
              "  comfort.enabled: true\n  comfort.tolerance_n.hand: {uniform: [5, 40]}\n");
  const StudySpec spec = Parse(text);
  const std::vector<TrialSet> sets = StudySets(spec);
  double lo = 1e9;
  double hi = -1e9;
  for (const TrialSpec& t : sets[0].trials) {
    EXPECT_TRUE(t.participant.comfort.enabled);
    lo = std::min(lo, t.participant.comfort.tolerance_n.hand);
    hi = std::max(hi, t.participant.comfort.tolerance_n.hand);
    EXPECT_EQ(t.participant.comfort.tolerance_n.forearm, RegionTolerances{}.forearm);
  }
  EXPECT_GE(lo, 5.0);
  EXPECT_LE(hi, 40.0);
  EXPECT_GT(hi - lo, 10.0);  // drawn, not fixed
  text.replace(text.find("comfort.tolerance_n.hand"), 24, "comfort.tolerance_n.thumb");
  EXPECT_THROW(Parse(text), ConfigError);
}

class BadStudies : public ::testing::TestWithParam<BadStudy> {};

TEST_P(BadStudies, AreRejectedAtFileAndLine) {
  std::string text = kStudy;
  const BadStudy& c = GetParam();
  const auto at = text.find(c.replace);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string(c.replace).size(), c.with);
  try {
    Parse(text);
    FAIL() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadStudies,
    ::testing::Values(BadStudy{"  reaction_delay_s:", "  reaction_time_s:", 6, "unknown key"},
                      BadStudy{"[0.5, 3.0]", "[3.0, 0.5]", 6, "lo above hi"},
                      BadStudy{"neutral: 0.5, elbow_flexion: 0.5", "neutral: 0, elbow_flexion: 0",
                               5, "sum to zero"},
                      BadStudy{"{uniform_int: [0, 3]}", "{poisson: 2}", 9, "must be a number"},
                      BadStudy{"    stiffness_n_per_m:", "    stiffness:", 11, "unknown key"},
                      BadStudy{"mode: baseline", "mode: reckless", 18, "mode"},
                      BadStudy{"name: none", "name: ask", 18, "unique"},
                      BadStudy{"trials_per_arm: 40", "trials_per_arm: 0", 3, "trials_per_arm"}));

// The bootstrap against known answers.
TEST(Bootstrap, IdenticalArmsShowNoDifference) {
  const std::vector<double> zero(100, 0.0);
  const Interval ci = BootstrapMean(zero, 2000, 3);
  EXPECT_EQ(ci.estimate, 0.0);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_EQ(ci.hi, 0.0);
}

TEST(Bootstrap, FindsAKnownDifferenceAndCoversTheTruthAtAboutTheStatedRate) {
  // Paired differences drawn around a true mean of 0.5: the interval excludes 0 and, over many
  // repetitions, covers 0.5 about 95 % of the time.
  int covered = 0;
  int excludes_zero = 0;
  constexpr int kRepeats = 200;
  for (int r = 0; r < kRepeats; ++r) {
    std::mt19937_64 rng(100 + r);
    std::normal_distribution<double> d(0.5, 1.0);
    std::vector<double> x(80);
    for (double& v : x) v = d(rng);
    const Interval ci = BootstrapMean(x, 1000, r);
    covered += ci.lo <= 0.5 && 0.5 <= ci.hi ? 1 : 0;
    excludes_zero += ci.lo > 0.0 ? 1 : 0;
  }
  EXPECT_GE(covered, static_cast<int>(0.90 * kRepeats));
  EXPECT_LE(covered, static_cast<int>(0.99 * kRepeats));
  EXPECT_GE(excludes_zero, static_cast<int>(0.95 * kRepeats));  // power at n = 80, d = 0.5
}

// A synthetic study on disk: two arms' trial summaries with a known paired difference in the
// peak force on the person (+2 N, with noise shared by the pair), in completion (the second arm
// aborts every fourth trial the first completes) and none in prompts.
class SyntheticStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("synthetic_study_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  StudySpec Write(double peak_shift_n, bool second_aborts) {
    StudySpec spec = Parse(R"(study: synthetic
seed: 3
trials_per_arm: 60
population:
  reaction_delay_s: {uniform: [0.5, 3.0]}
arms:
  - {name: ask, mode: human}
  - {name: alone, mode: autonomous}
)");
    std::mt19937_64 rng(17);
    std::normal_distribution<double> noise(0.0, 0.5);
    for (int i = 0; i < spec.trials_per_arm; ++i) {
      const double base = 20.0 + 5.0 * std::sin(i) + noise(rng);
      for (int a = 0; a < 2; ++a) {
        char id[16];
        std::snprintf(id, sizeof id, "t%04d", i + 1);
        const auto trial = dir_ / spec.arms[a].name / id;
        std::filesystem::create_directories(trial);
        const bool aborts = a == 1 && second_aborts && i % 4 == 0;
        nlohmann::json j;
        j["outcome"] = aborts ? "aborted" : "completed";
        j["abort_reason"] = aborts ? "recovery_timeout" : "none";
        const double jitter = peak_shift_n != 0.0 ? 0.2 * noise(rng) : 0.0;
        j["person_peak_n"] = base + (a == 1 ? peak_shift_n + jitter : 0.0);
        j["snags"] = 1;
        j["snag_prompts"] = i % 3;
        j["duration_s"] = 60.0;
        std::ofstream(trial / "summary.json") << j.dump();
      }
    }
    return spec;
  }
  std::filesystem::path dir_;
};

TEST_F(SyntheticStudy, FindsTheKnownDifferenceAndSaysSoInWords) {
  const StudySpec spec = Write(2.0, true);
  const auto r = StudyResults(spec, dir_);
  const auto& d = r["paired_differences"][0];
  const double peak = d["person_peak_n"]["difference"];
  EXPECT_NEAR(peak, 2.0, 0.1);
  EXPECT_GT(d["person_peak_n"]["ci95"][0].get<double>(), 1.8);
  EXPECT_LT(d["person_peak_n"]["ci95"][1].get<double>(), 2.2);
  EXPECT_NEAR(d["completion_rate"]["difference"].get<double>(), -0.25, 1e-12);
  EXPECT_LT(d["completion_rate"]["ci95"][1].get<double>(), 0.0);
  EXPECT_EQ(d["prompts"]["difference"].get<double>(), 0.0);
  EXPECT_EQ(r["arms"][1]["aborts_by_cause"]["recovery_timeout"].get<int>(), 15);
  const std::string report = FormatStudyReport(spec, r);
  EXPECT_NE(report.find("25.0 points fewer completed dressings"), std::string::npos) << report;
  EXPECT_NE(report.find("N higher peak force on the person"), std::string::npos) << report;
  EXPECT_NE(report.find("no resolved difference in prompts per trial"), std::string::npos)
      << report;
  EXPECT_NE(report.find("Pareto front** (safety, burden, completion): ask. Off it: alone"),
            std::string::npos)
      << report;
}

TEST_F(SyntheticStudy, AnAbortStillRunningAtTheTimeLimitCountsAsTheLimitNotThePerson) {
  const StudySpec spec = Write(0.0, false);  // time_limit_s: the default 200 s
  auto abort = [&](int trial, double duration_s) {
    char id[16];
    std::snprintf(id, sizeof id, "t%04d", trial);
    nlohmann::json j;
    j["outcome"] = "aborted";
    j["abort_reason"] = "user_request";
    j["person_peak_n"] = 20.0;
    j["duration_s"] = duration_s;
    std::ofstream(dir_ / "ask" / id / "summary.json") << j.dump();
  };
  abort(1, 215.0);  // the runner's abort after the limit
  abort(2, 200.0);  // exactly at it
  abort(3, 120.0);  // the person's own
  const auto r = StudyResults(spec, dir_);
  EXPECT_EQ(r["arms"][0]["aborts_by_cause"]["time_limit"].get<int>(), 2);
  EXPECT_EQ(r["arms"][0]["aborts_by_cause"]["user_request"].get<int>(), 1);
}

TEST_F(SyntheticStudy, IdenticalArmsResolveNoDifference) {
  const StudySpec spec = Write(0.0, false);
  const auto r = StudyResults(spec, dir_);
  for (const char* metric : {"completion_rate", "person_peak_n", "prompts", "task_time_s"}) {
    const auto& d = r["paired_differences"][0][metric];
    EXPECT_EQ(d["difference"].get<double>(), 0.0) << metric;
    EXPECT_LE(d["ci95"][0].get<double>(), 0.0) << metric;
    EXPECT_GE(d["ci95"][1].get<double>(), 0.0) << metric;
  }
  const std::string report = FormatStudyReport(spec, r);
  EXPECT_NE(report.find("no resolved difference in completed dressings"), std::string::npos);
  EXPECT_NE(report.find("no resolved difference in peak force on the person"), std::string::npos);
  EXPECT_NE(report.find("Completion** is 100.0 % in every arm"), std::string::npos) << report;
  EXPECT_NE(report.find("Pareto front** (safety, burden, completion): ask, alone."),
            std::string::npos)
      << report;
}

TEST(Bootstrap, IsReproducibleForItsSeed) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8};
  const Interval a = BootstrapMean(x, 500, 9);
  const Interval b = BootstrapMean(x, 500, 9);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 4.5);
  EXPECT_GT(a.hi, 4.5);
}

}  // namespace
}  // namespace rad::scenarios
