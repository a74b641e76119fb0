// Input errors through `rad run`: exit code 2 and a file:line:column message, nothing written.
#include <gtest/gtest.h>

#include <regex>

#include "rad_cli.h"

namespace rad::test {
namespace {

// Writes `text` as NAME under a fresh scratch folder and runs `rad run` on it.
CommandResult RunOn(const std::string& name, const std::string& text, fs::path* out_dir) {
  const fs::path dir = Scratch("errors_" + name);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  *out_dir = dir / "out";
  return RunRad("run '" + file.string() + "' --out '" + out_dir->string() + "' --quiet");
}

constexpr const char* kHead = R"(set: broken
defaults:
  mode: human
trials:
  - id: t1
    seed: 1
)";

TEST(CliErrors, UnknownKeyNamesFileLineAndColumn) {
  fs::path out;
  const auto r = RunOn("unknown_key", std::string(kHead) + R"(    snags:
      - {at: {path_fraction: 0.3}, kind: fabric_caught, stifness_n_per_m: 400}
)",
                       &out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(unknown_key\.yaml:8:[0-9]+: .*stifness)")))
      << r.output;
  EXPECT_FALSE(fs::exists(out)) << "an input error must not write results";
}

TEST(CliErrors, OutOfRangeValueNamesItsLine) {
  fs::path out;
  const auto r = RunOn("range", std::string(kHead) + R"(    time_limit_s: -5
)",
                       &out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(range\.yaml:7:[0-9]+: .*time_limit_s)")))
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliErrors, CrossFieldRuleNamesItsLine) {
  fs::path out;
  // A direct force has no breakaway.
  const auto r = RunOn("cross", std::string(kHead) + R"(    snags:
      - {at: {path_fraction: 0.3}, kind: direct_force, force_n: 30, duration_s: 1, breakaway_n: 5}
)",
                       &out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(cross\.yaml:8:[0-9]+: )"))) << r.output;
}

TEST(CliErrors, UnknownTrialAndMissingFileAreUsageErrors) {
  const auto trial = RunRad("run " + DataFile("e2e_pain.yaml") + " --trial nope --out '" +
                            Scratch("errors_trial").string() + "/out' --quiet");
  EXPECT_EQ(trial.exit_code, 2) << trial.output;
  EXPECT_NE(trial.output.find("nope"), std::string::npos) << trial.output;
  const auto missing = RunRad("run /nonexistent/scenario.yaml --quiet");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
}

}  // namespace
}  // namespace rad::test
