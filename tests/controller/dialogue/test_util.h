// Shared fixtures: the shipped dialogue data, trained once per test program.
#pragma once

#include <string>

#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue::testing {

inline std::string DataDir() { return std::string(RAD_MODELS_DIR) + "/dialogue"; }

inline const DialogueData& ShippedData() {
  static const DialogueData kData = LoadDialogueData(DataDir());
  return kData;
}

inline const IntentClassifier& ShippedModel() {
  static const IntentClassifier kModel =
      IntentClassifier::Train(ShippedData().nlu, ShippedData().config);
  return kModel;
}

}  // namespace rad::dialogue::testing
