// Determinism: the same trial set gives byte-identical output files with one thread or two, and
// on a rerun (every file under the output folders is compared).
#include <gtest/gtest.h>

#include "rad_cli.h"

namespace rad::test {
namespace {

const std::string kSets = DataFile("e2e_human.yaml") + " " + DataFile("e2e_autonomous.yaml") + " " +
                          DataFile("e2e_pain.yaml");

std::map<std::string, std::string> Replay(const std::string& name, int jobs) {
  const fs::path out = Scratch(name);
  const CommandResult r = RunRad("run " + kSets + " --out '" + out.string() + "' --quiet --jobs " +
                                 std::to_string(jobs));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return ReadTree(out);
}

void ExpectSameFiles(const std::map<std::string, std::string>& a,
                     const std::map<std::string, std::string>& b, const std::string& what) {
  std::vector<std::string> names_a, names_b;
  for (const auto& [k, v] : a) names_a.push_back(k);
  for (const auto& [k, v] : b) names_b.push_back(k);
  ASSERT_EQ(names_a, names_b) << what << ": different file lists";
  for (const auto& [name, bytes] : a) {
    EXPECT_TRUE(bytes == b.at(name)) << what << ": " << name << " differs";
  }
}

TEST(Determinism, SameBytesForOneAndTwoJobsAndOnRerun) {
  const auto one = Replay("det_jobs1", 1);
  const auto two = Replay("det_jobs2", 2);
  const auto again = Replay("det_jobs2_again", 2);
  // Three trials, five files each, plus tables.md/.csv/.tex and summary.json.
  ASSERT_GE(one.size(), 3u * 5u + 4u);
  ExpectSameFiles(one, two, "--jobs 1 vs --jobs 2");
  ExpectSameFiles(two, again, "rerun with --jobs 2");
}

}  // namespace
}  // namespace rad::test
