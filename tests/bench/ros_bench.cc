// The cost of rad run --rosbag: the first trial of the paper's human-intervention set run as
// `rad run` does (simulation, controller, chatbot, participant, every output file), without
// (BM_TrialBag/0) and with (BM_TrialBag/1) its trial.bag. Target: /1 at most 1.1x /0. Run with
// --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true so both see the same
// machine; the counter bag_ms is the bag writing alone.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "rad/ros/trial_bag.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"

namespace {

namespace fs = std::filesystem;

void BM_TrialBag(benchmark::State& state) {
  const bool bag = state.range(0) != 0;
  const auto set = rad::scenarios::LoadTrialSet(std::string(RAD_SOURCE_DIR) +
                                                "/scenarios/paper/human_intervention.yaml");
  const auto models = rad::runner::SharedModels::Load(RAD_MODELS_DIR);
  rad::runner::RunOptions options;
  options.models_dir = RAD_MODELS_DIR;
  options.out_dir = fs::path(RAD_BINARY_DIR) / "bench" / (bag ? "ros_bag" : "ros_plain");
  double bag_s = 0.0;
  if (bag) {
    options.extra_output = [&bag_s, &models](const fs::path& dir,
                                             const rad::scenarios::TrialRecord& r) {
      const auto start = std::chrono::steady_clock::now();
      rad::ros::WriteTrialBag(dir / "trial.bag", r, models->kinematics);
      bag_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
  }
  for (auto _ : state) {
    const auto result = rad::runner::RunTrial(set, set.trials.front(), *models, options);
    if (!result.error.empty()) state.SkipWithError(result.error.c_str());
  }
  state.counters["bag_ms"] = 1e3 * bag_s;
}

}  // namespace

BENCHMARK(BM_TrialBag)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
