// A trial driven through the served world's person link on the wall clock (the controller and the
// chatbot on this side, as `rad hw --participant served` runs them; the participant freeing a
// snag on the other) ends as the same trial does in the batch replay, its peak force within 2 N.
#include "rad/runner/served_trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "rad/runner/served_world.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"

namespace rad::runner {
namespace {

namespace fs = std::filesystem;

const char* const kScenario = RAD_SOURCE_DIR "/tests/hw/data/served_trial.yaml";

ServedWorldOptions LinkOnAnyPort() {
  ServedWorldOptions o;
  o.models_dir = RAD_MODELS_DIR;
  o.link_port = 0;
  return o;
}

// The highest filtered force the controller read over the trial [N].
double PeakForce(const scenarios::TrialRecord& r) {
  double peak = 0.0;
  for (const scenarios::TimeSample& s : r.samples) peak = std::max(peak, s.force_n);
  return peak;
}

// The trial through the link on the wall clock (about a minute), against the same trial in the
// batch replay. The driver sees the person through the world's camera, over the link.
TEST(ServedTrial, ATrialThroughThePersonLinkEndsAsInTheReplay) {
  const scenarios::TrialSet set = scenarios::LoadTrialSet(kScenario);
  const scenarios::TrialSpec& trial = set.trials.front();
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  RunOptions options;
  options.models_dir = RAD_MODELS_DIR;
  options.out_dir = fs::path(::testing::TempDir()) / "served_trial_replay";
  const TrialResult replay = RunTrial(set, trial, *models, options);
  ASSERT_TRUE(replay.error.empty()) << replay.error;

  ServedWorld world(set, trial, LinkOnAnyPort());
  world.Configure();
  world.Start();
  world.StartLink();
  PersonLink link("127.0.0.1", world.link_port());
  ASSERT_TRUE(link.start_pose().valid);
  EXPECT_NEAR((link.start_pose().elbow - world.sim().StartKeypoints().elbow).norm(), 0.0, 1e-9);
  hw::LoopOptions loop;
  loop.overrun_limit = hw::kMaxOverrunLimit;  // a shared machine's stalls must not end it
  loop.print_warnings = false;
  options.out_dir = fs::path(::testing::TempDir()) / "served_trial_link";
  const TrialResult served =
      RunServedTrial(set, trial, *models, options, &world, nullptr, &link, loop,
                     [](const std::string& line) { std::cout << "  " << line << "\n"; });
  world.StopLink();
  world.Stop();
  ASSERT_TRUE(served.error.empty()) << served.error;
  std::cout << "  replay: " << replay.summary.outcome << ", peak " << PeakForce(replay.record)
            << " N, on the person " << replay.summary.PersonPeakN()
            << " N; served: " << served.summary.outcome << ", peak " << PeakForce(served.record)
            << " N, on the person " << served.summary.PersonPeakN() << " N, in "
            << served.wall_time_s << " s\n";
  EXPECT_EQ(served.summary.outcome, "completed");
  EXPECT_EQ(served.summary.outcome, replay.summary.outcome);
  EXPECT_EQ(served.summary.escalated_snags, replay.summary.escalated_snags);
  EXPECT_GE(served.summary.escalated_resolved, 1);
  EXPECT_NEAR(PeakForce(served.record), PeakForce(replay.record), 2.0);
  // The same path at the same pace, but not to the tick: the camera's frames reach the driver
  // 10-20 ms later than in the replay, and how long the reference takes to settle on a waypoint
  // that moves with the noisy keypoints depends on when each frame lands (measured: 37.1 s
  // against 38.4 s; with a fixed pose instead of the camera, 34.9 s).
  EXPECT_NEAR(served.summary.duration_s, replay.summary.duration_s, 4.0);
  EXPECT_GT(served.summary.PersonPeakN(), 0.0);  // the world's reports reached the time series
  // The participant's words came over the link and the chatbot understood them.
  int participant_lines = 0;
  for (const scenarios::ChatLine& c : served.record.chat)
    participant_lines += c.speaker == "participant";
  EXPECT_GE(participant_lines, 4);  // start, garment in, help, fixed
  EXPECT_TRUE(fs::exists(options.out_dir / set.name / trial.id / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(options.out_dir / set.name / trial.id / "dialogue.jsonl"));
  EXPECT_TRUE(served.verdict.Holds()) << "a safety property was violated";
}

}  // namespace
}  // namespace rad::runner
