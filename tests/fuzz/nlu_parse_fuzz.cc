// NLU parse: the classifier on arbitrary bytes, and the line handling of `rad nlu parse`, which
// must answer every line with a JSON object (an intent or an "error") that serialises.
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_target.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/rasa_json.h"
#include "rad/dialogue/training_data.h"

namespace rad::fuzz {
namespace {

const dialogue::IntentClassifier& Model() {
  static const dialogue::IntentClassifier kModel = [] {
    const dialogue::DialogueData d = dialogue::LoadDialogueData(RAD_MODELS_DIR "/dialogue");
    return dialogue::IntentClassifier::Train(d.nlu, d.config);
  }();
  return kModel;
}

}  // namespace

RAD_FUZZ_TARGET(FuzzNluParse) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const dialogue::IntentClassifier& model = Model();
  const dialogue::ParseResult r = model.Parse(text);
  if (r.intent.empty() || r.ranking.size() > dialogue::IntentClassifier::kRankingLength) {
    std::abort();
  }
  const nlohmann::json j = dialogue::ParseLine(model, text, 1);
  if (!j.is_object() || (!j.contains("error") && !j.contains("intent"))) std::abort();
  // dump() throws on invalid UTF-8: a line that reached the classifier must have been valid.
  (void)j.dump();
  return 0;
}

}  // namespace rad::fuzz
