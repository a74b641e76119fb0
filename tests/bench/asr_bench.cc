// Speech recognition on one core (rad::speech with Debian's en-us model): a test utterance spoken
// by espeak-ng, transcribed whole as a batch recognizer does once speech has ended, then handed
// to the chatbot's NLU. Reported: the real-time factor (seconds of audio per second of decoding;
// the target is at least 5) and, per iteration, the latency from the end of speech to the intent.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"
#include "rad/speech/recognizer.h"
#include "rad/speech/synthesis.h"
#include "rad/speech/wav.h"

namespace {

using rad::speech::Audio;

struct Fixture {
  rad::dialogue::DialogueData data =
      rad::dialogue::LoadDialogueData(std::string(RAD_MODELS_DIR) + "/dialogue");
  rad::dialogue::IntentClassifier nlu =
      rad::dialogue::IntentClassifier::Train(data.nlu, data.config);
  rad::speech::Recognizer asr{data.nlu};
  std::vector<Audio> utterances;
  Fixture() {
    const std::string wav = (std::filesystem::temp_directory_path() / "asr_bench.wav").string();
    for (const char* text : {"could you help me get my jacket on", "stop, that hurts",
                             "the sleeve is caught on my elbow"}) {
      if (std::optional<Audio> a = rad::speech::Speak(text, wav, "en", 175)) {
        utterances.push_back(std::move(*a));
      }
    }
  }
};

Fixture& Shared() {
  static Fixture f;
  return f;
}

void BM_SpeechToIntent(benchmark::State& state) {
  Fixture& f = Shared();
  if (f.utterances.empty()) {
    state.SkipWithError("espeak-ng and sox are needed to make the test utterances");
    return;
  }
  double audio_s = 0.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const Audio& a = f.utterances[k++ % f.utterances.size()];
    const rad::speech::Transcript t = f.asr.Transcribe(a);
    benchmark::DoNotOptimize(f.nlu.Parse(rad::speech::ForChatbot(t, f.nlu)));
    audio_s += a.duration_s();
  }
  // Audio seconds per wall second of the loop: the real-time factor.
  state.counters["real_time_factor"] = benchmark::Counter(audio_s, benchmark::Counter::kIsRate);
  state.counters["audio_s"] = audio_s / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SpeechToIntent)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
