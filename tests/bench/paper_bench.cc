// Wall time of replaying the paper's four trial sets (human intervention, autonomous recovery,
// pain, baseline) with 2 worker threads, as `rad paper --jobs 2` does: simulation, controller,
// chatbot, participant and every output file; plots excluded. One iteration each: a full replay
// takes tens of seconds. Counters: seconds (wall), trials, sim_seconds (simulated time) and
// realtime_factor (simulated over wall).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "rad/runner/batch.h"
#include "rad/scenarios/scenario.h"
#include "rad/scenarios/verify.h"

namespace {

namespace fs = std::filesystem;

void Replay(benchmark::State& state, int max_trials_per_set, const char* name) {
  std::vector<rad::scenarios::TrialSet> sets;
  for (const char* set : {"human_intervention", "autonomous_recovery", "pain", "baseline"}) {
    sets.push_back(rad::scenarios::LoadTrialSet(std::string(RAD_SOURCE_DIR) + "/scenarios/paper/" +
                                                set + ".yaml"));
  }
  const auto models = rad::runner::SharedModels::Load(RAD_MODELS_DIR);
  rad::runner::BatchOptions options;
  options.run.models_dir = RAD_MODELS_DIR;
  options.run.out_dir = fs::path(RAD_BINARY_DIR) / "bench" / name;
  options.jobs = 2;
  options.max_trials_per_set = max_trials_per_set;
  options.progress = false;
  int trials = 0;
  double sim_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto results = rad::runner::RunSets(sets, *models, options);
    rad::runner::WriteRun(results, options.run.out_dir,
                          std::string(RAD_SOURCE_DIR) + "/results/reference/paper.yaml",
                          models->properties);
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    trials = 0;
    sim_s = 0.0;
    for (const auto& s : results) {
      for (const auto& r : s.results) {
        if (!r.error.empty()) state.SkipWithError(r.error.c_str());
        ++trials;
        sim_s += r.summary.duration_s;
      }
    }
  }
  state.counters["seconds"] = wall_s;
  state.counters["trials"] = trials;
  state.counters["sim_seconds"] = sim_s;
  state.counters["realtime_factor"] = wall_s > 0.0 ? sim_s / wall_s : 0.0;
}

void BM_PaperReplay(benchmark::State& state) { Replay(state, -1, "paper_replay"); }

// rad verify over the full replay BM_PaperReplay just wrote (target: at most 2 s): every trial's
// logs read back and every shipped property checked. Counters: trials, frames.
void BM_VerifyPaperReplay(benchmark::State& state) {
  const fs::path dir = fs::path(RAD_BINARY_DIR) / "bench" / "paper_replay";
  const auto properties = rad::verification::LoadPropertySet(
      std::string(RAD_MODELS_DIR) + "/" + rad::verification::kShippedPropertiesFile);
  const auto dirs = rad::scenarios::FindTrialDirs(dir);
  if (dirs.empty()) {
    state.SkipWithError("no replay to verify: run BM_PaperReplay first");
    return;
  }
  double frames = 0.0;
  for (auto _ : state) {
    frames = 0.0;
    for (const auto& d : dirs) frames += rad::scenarios::VerifyTrialDir(d, properties).frames;
  }
  state.counters["trials"] = static_cast<double>(dirs.size());
  state.counters["frames"] = frames;
}
void BM_PaperReplayQuick(benchmark::State& state) { Replay(state, 1, "paper_replay_quick"); }

}  // namespace

BENCHMARK(BM_PaperReplayQuick)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_PaperReplay)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_VerifyPaperReplay)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
