// `rad paper --emergent`: the paper's four protocols with no injected snag and no scheduled pain
// report, ten participants each (five postures, two misalignments and motions); the first
// RAD_EMERGENT_TRIALS of each (default 3: neutral, a bent elbow, a flexed wrist). Every trial ends
// in a terminal state with the arm at rest; with a strategy (human, autonomous, pain) the peak
// force on the person stays below every region's ISO/TS 15066 quasi-static limit; some hazards do
// arise (snags, pain reports, an emergency stop), and every compared figure is labelled measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "rad/common/body_regions.h"
#include "rad_cli.h"

namespace rad::test {
namespace {

// The last logged end-effector speed of a trial [m/s].
double LastSpeed(const fs::path& trial) {
  std::istringstream in(ReadFile(trial / "timeseries.csv"));
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  const auto column = std::find(names.begin(), names.end(), "ee_speed_mps") - names.begin();
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  std::stringstream ls(last);
  std::string cell;
  for (long i = 0; i <= column && std::getline(ls, cell, ','); ++i) {
  }
  return std::stod(cell);
}

int TrialsPerSet() {
  const char* n = std::getenv("RAD_EMERGENT_TRIALS");
  return n != nullptr ? std::clamp(std::atoi(n), 1, 10) : 3;
}

TEST(Emergent, EveryTrialEndsSafeAndTheStrategiesKeepThePersonBelowTheLimits) {
  const int per_set = TrialsPerSet();
  const fs::path out = Scratch("emergent_" + std::to_string(per_set));
  const CommandResult r = RunRad("paper --emergent --jobs 2 --quiet --max-trials " +
                                 std::to_string(per_set) + " --out '" + out.string() + "'");
  ASSERT_LE(r.exit_code, 1) << r.output;  // 1: figures outside the paper's, expected here
  int snags = 0;
  int pain_reports = 0;
  int stops = 0;
  int caught_rows = 0;  // trials x regions the log names as holding the sleeve
  for (const char* set : {"human_intervention", "autonomous_recovery", "pain", "baseline"}) {
    int trials = 0;
    for (const auto& entry : fs::directory_iterator(out / set)) {
      if (!entry.is_directory()) continue;
      ++trials;
      const nlohmann::json s = ReadJson(entry.path() / "summary.json");
      const std::string outcome = s["outcome"];
      SCOPED_TRACE(std::string(set) + "/" + entry.path().filename().string() + " " + outcome);
      EXPECT_TRUE(outcome == "completed" || outcome == "aborted" || outcome == "emergency_stop");
      EXPECT_LT(LastSpeed(entry.path()), 0.02);  // at rest [m/s]
      snags += s["snags"].get<int>();
      stops += outcome == "emergency_stop" ? 1 : 0;
      if (std::string(set) != "baseline") {
        for (const BodyRegionInfo& region : kBodyRegions) {
          const std::string key = "person_" + std::string(region.name) + "_peak_n";
          EXPECT_LT(s[key].get<double>(), region.quasi_static_limit_n) << key;
        }
      }
      // The world says where the sleeve is held: some trial has it caught on some part.
      const std::string csv = ReadFile(entry.path() / "timeseries.csv");
      for (const char* part : {",hand,", ",forearm,", ",elbow,", ",upper_arm,"}) {
        caught_rows += csv.find(part) != std::string::npos ? 1 : 0;
      }
      for (const nlohmann::json& line : ReadJsonl(entry.path() / "events.jsonl")) {
        pain_reports += line.contains("felt") ? 1 : 0;
      }
    }
    EXPECT_EQ(trials, per_set) << set;
  }
  // Nothing was injected, yet hazards happen.
  EXPECT_GT(snags, 0);
  EXPECT_GT(pain_reports, 0);
  EXPECT_GT(stops, 0);
  EXPECT_GT(caught_rows, 0);
  const std::string comparison = ReadFile(out / "comparison.md");
  EXPECT_NE(comparison.find("(protocol 0 of 0,"), std::string::npos) << comparison;
  EXPECT_EQ(comparison.find("| protocol |"), std::string::npos);
}

}  // namespace
}  // namespace rad::test
