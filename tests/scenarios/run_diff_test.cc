#include "rad/scenarios/run_diff.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "rad/common/config_error.h"

namespace rad::scenarios {
namespace {

namespace fs = std::filesystem;

// A run folder: summary.json of the set, and one trial with its summary.
class RunDiffTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("rad_run_diff_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path Run(const std::string& name, const std::string& set_figures,
               const std::string& trial_summary) {
    fs::path dir = root_ / name;
    fs::create_directories(dir / "s" / "t1");
    std::ofstream(dir / "summary.json") << "{\"s\": " << set_figures << "}";
    std::ofstream(dir / "s" / "t1" / "summary.json") << trial_summary;
    return dir;
  }

  fs::path root_;
};

constexpr const char* kTrial =
    R"({"outcome": "completed", "snags": 2, "peak_force_n": [20.0, 36.0], "duration_s": 50.0,
        "mean_ratio": 2.0, "aborted_force_n": [null, null]})";

TEST_F(RunDiffTest, TheSameRunShowsNothing) {
  const auto a = Run("a", R"({"snags": 2})", kTrial);
  const auto b = Run("b", R"({"snags": 2})", kTrial);
  const RunDiff d = DiffRuns(a, b, DiffTolerance{});
  EXPECT_EQ(d.trials_compared, 1);
  EXPECT_EQ(d.figures_compared, 9);  // 1 set figure, 8 trial values
  EXPECT_TRUE(d.changes.empty());
  EXPECT_NE(FormatRunDiff(d, "a", "b").find("nothing changed beyond tolerance"), std::string::npos);
}

// A safety property that held before and is violated now is a change, exactly.
TEST_F(RunDiffTest, APropertyVerdictThatChangedShows) {
  const auto a = Run("a", R"({"snags": 2})",
                     R"({"outcome": "completed", "property_violations": {"p": 0, "q": 0}})");
  const auto b = Run("b", R"({"snags": 2})",
                     R"({"outcome": "completed", "property_violations": {"p": 0, "q": 1}})");
  const RunDiff d = DiffRuns(a, b, DiffTolerance{});
  ASSERT_EQ(d.changes.size(), 1u);
  EXPECT_NE(d.changes[0].figure.find('q'), std::string::npos) << d.changes[0].figure;
  EXPECT_EQ(d.changes[0].band, "exact");
}

TEST_F(RunDiffTest, CountsAreExactForcesAndTimesWithinTheirBands) {
  const auto a = Run("a", R"({"snags": 2})", kTrial);
  const auto b = Run("b", R"({"snags": 3})",
                     R"({"outcome": "aborted", "snags": 2, "peak_force_n": [20.4, 37.0],
                         "duration_s": 50.2, "mean_ratio": 2.01, "aborted_force_n": [null, 35.0]})");
  const RunDiff d = DiffRuns(a, b, DiffTolerance{});
  std::set<std::string> changed;
  for (const FigureChange& c : d.changes) changed.insert(c.where + " " + c.figure);
  // 20.4 is within 0.5 N, 50.2 within 0.25 s, 2.01 within 1 %; 37 is not; counts, outcomes
  // and a range that appeared are exact.
  EXPECT_EQ(changed, (std::set<std::string>{"s snags", "s/t1 outcome", "s/t1 peak_force_n[1]",
                                            "s/t1 aborted_force_n[1]"}));
}

TEST_F(RunDiffTest, AToleranceFileWidensOrTightensNamedFigures) {
  const auto a = Run("a", R"({"snags": 2})", kTrial);
  const auto b = Run("b", R"({"snags": 3})",
                     R"({"outcome": "completed", "snags": 2, "peak_force_n": [20.4, 37.0],
                         "duration_s": 50.0, "mean_ratio": 2.0, "aborted_force_n": [null, null]})");
  const fs::path file = root_ / "tol.yaml";
  std::ofstream(file) << "force_n: 2\nfigures: {snags: 1, peak_force_n: 0.1}\n";
  const DiffTolerance t = LoadDiffTolerance(file.string());
  EXPECT_EQ(t.force_n, 2.0);
  const RunDiff d = DiffRuns(a, b, t);
  ASSERT_EQ(d.changes.size(), 2u);  // both ends of the peak range, at 0.1 N; snags within 1
  EXPECT_EQ(d.changes[0].figure, "peak_force_n[0]");
  EXPECT_EQ(d.changes[0].band, "within 0.1");
}

TEST_F(RunDiffTest, DifferentTrialsOrSetsAreBadInput) {
  const auto a = Run("a", R"({"snags": 2})", kTrial);
  const auto b = Run("b", R"({"snags": 2})", kTrial);
  fs::rename(b / "s" / "t1", b / "s" / "t2");
  try {
    (void)DiffRuns(a, b, DiffTolerance{});
    FAIL() << "different trials accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("missing from the run: t1"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("not in the baseline: t2"), std::string::npos) << e.what();
  }
  std::ofstream(b / "summary.json") << R"({"other": {}})";
  EXPECT_THROW((void)DiffRuns(a, b, DiffTolerance{}), ConfigError);
  EXPECT_THROW((void)DiffRuns(a, root_ / "none", DiffTolerance{}), ConfigError);
}

TEST_F(RunDiffTest, ToleranceFileErrorsNameTheLine) {
  fs::create_directories(root_);
  const fs::path file = root_ / "tol.yaml";
  std::ofstream(file) << "force_n: 1\ntimes_s: 2\n";
  try {
    (void)LoadDiffTolerance(file.string());
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("unknown key 'times_s'"), std::string::npos);
  }
  std::ofstream(file) << "figures: {snags: -1}\n";
  EXPECT_THROW((void)LoadDiffTolerance(file.string()), ConfigError);
  std::ofstream(file) << "force_n: .nan\n";
  EXPECT_THROW((void)LoadDiffTolerance(file.string()), ConfigError);
  std::ofstream(file) << "force_n: [1\n";
  EXPECT_THROW((void)LoadDiffTolerance(file.string()), ConfigError);
}

}  // namespace
}  // namespace rad::scenarios
