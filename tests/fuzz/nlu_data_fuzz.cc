// nlu.yml loading: any text either parses (and, checked against the shipped domain, trains a
// classifier) or throws ConfigError.
#include <string>

#include "fuzz_target.h"
#include "rad/common/config_error.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"

namespace rad::fuzz {
namespace {

// Training is linear in the examples; a bound keeps each run to milliseconds.
constexpr std::size_t kMaxTrainedExamples = 64;

const dialogue::DialogueData& Shipped() {
  static const dialogue::DialogueData kData =
      dialogue::LoadDialogueData(RAD_MODELS_DIR "/dialogue");
  return kData;
}

}  // namespace

RAD_FUZZ_TARGET(FuzzNluData) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const dialogue::DialogueData& shipped = Shipped();
  try {
    const dialogue::NluData nlu = dialogue::ParseNlu(text, "nlu.yml");
    dialogue::CheckConsistency(nlu, shipped.domain);
    if (nlu.NumExamples() <= kMaxTrainedExamples) {
      const auto model = dialogue::IntentClassifier::Train(nlu, shipped.config);
      (void)model.Parse(nlu.intents.front().examples.front().text);
    }
  } catch (const ConfigError&) {
  }
  // The same bytes as the other two files of the folder.
  try {
    (void)dialogue::ParseDomain(text, "domain.yml");
  } catch (const ConfigError&) {
  }
  try {
    (void)dialogue::ParseNluConfig(text, "config.yml");
  } catch (const ConfigError&) {
  }
  return 0;
}

}  // namespace rad::fuzz
