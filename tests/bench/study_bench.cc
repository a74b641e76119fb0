// BM_Bootstrap: one paired difference's 95 % interval as the study report computes it: 10,000
// resamples of 1,000 trials (target: at most 1 s).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "rad/scenarios/study.h"

namespace {

void BM_Bootstrap(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> d(0.2, 1.0);
  std::vector<double> x(static_cast<std::size_t>(state.range(0)));
  for (double& v : x) v = d(rng);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rad::scenarios::BootstrapMean(x, 10000, 7));
  }
  state.counters["trials"] = static_cast<double>(x.size());
}

}  // namespace

BENCHMARK(BM_Bootstrap)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
