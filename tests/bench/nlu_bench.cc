// Parse latency (target: median under 20 us) and training time (target: under 50 ms) of the
// intent classifier on the shipped data. Run with --benchmark_repetitions=N for medians.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"

namespace {

const rad::dialogue::DialogueData& Data() {
  static const rad::dialogue::DialogueData kData =
      rad::dialogue::LoadDialogueData(std::string(RAD_MODELS_DIR) + "/dialogue");
  return kData;
}

// A mix of short, long, typo-laden and unclear messages, cycled through.
const std::vector<std::string> kMessages = {
    "slow down please",
    "ouch",
    "I can't free it, the sleeve is really stuck on my elbow",
    "ok it's in your gripper now, you can take it",
    "have a go yourself",
    "contniue",
    "stop!",
    "purple monkey dishwasher",
};

void BM_NluParse(benchmark::State& state) {
  const auto model = rad::dialogue::IntentClassifier::Train(Data().nlu, Data().config);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = model.Parse(kMessages[i++ % kMessages.size()]);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_NluParse);

void BM_NluTrain(benchmark::State& state) {
  for (auto _ : state) {
    auto model = rad::dialogue::IntentClassifier::Train(Data().nlu, Data().config);
    benchmark::DoNotOptimize(model);
  }
  state.counters["examples"] = static_cast<double>(Data().nlu.NumExamples());
}
BENCHMARK(BM_NluTrain)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
