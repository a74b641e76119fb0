// Intent classification in the manner of Rasa's default pipeline: whitespace tokens, word n-gram
// counts and char_wb n-gram counts (CountVectorsFeaturizer), a linear softmax classifier, then
// the FallbackClassifier rule and the safety guard.
//
// Training is deterministic without a seed: features are numbered in order of first appearance,
// examples are visited round-robin across intents in file order, and plain SGD runs a fixed number
// of epochs. The same data and config give byte-identical weights and outputs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

struct IntentScore {
  std::string name;
  double confidence = 0.0;
};

struct ParseResult {
  std::string text;         // as given
  std::string intent;       // the chosen intent, or kFallbackIntent
  double confidence = 0.0;  // of `intent` (the threshold itself for a fallback, as in Rasa)
  std::vector<IntentScore> ranking;  // up to 10, best first; a fallback heads it
  CueMatch cues;                     // pain or stop cues found by the safety guard
  bool masked = false;               // the guard zeroed at least one continue intent with weight
  [[nodiscard]] bool is_fallback() const { return intent == kFallbackIntent; }
};

class IntentClassifier {
 public:
  static constexpr std::size_t kRankingLength = 10;

  // Trains on `data`. @pre data passed LoadDialogueData's checks (every intent has examples).
  static IntentClassifier Train(const NluData& data, const NluConfig& config);

  // Classifies one message. Never throws; an empty or unknown text falls back.
  [[nodiscard]] ParseResult Parse(std::string_view text) const;

  // Probabilities per intent (order of intents()) before fallback and guard.
  [[nodiscard]] std::vector<double> Probabilities(std::string_view text) const;

  [[nodiscard]] const std::vector<std::string>& intents() const { return intents_; }
  [[nodiscard]] const NluConfig& config() const { return config_; }
  [[nodiscard]] std::size_t num_features() const { return feature_index_.size(); }
  // Weights, feature-major with stride intents().size() padded; biases last. For checks only.
  [[nodiscard]] const std::vector<float>& weights() const { return weights_; }

 private:
  struct Feature {
    std::uint32_t index;  // column in the feature index
    float value;          // count, scaled to unit length per group (words, characters)
  };
  // Sparse feature vector of normalised text over the known features.
  void Featurise(std::string_view normalised, std::vector<Feature>* out) const;
  void Logits(const std::vector<Feature>& x, float* logits) const;

  NluConfig config_;
  std::vector<std::string> intents_;
  std::unordered_map<std::uint64_t, std::uint32_t> feature_index_;  // n-gram hash -> column
  std::size_t stride_ = 0;      // intents padded to a multiple of 8
  std::vector<float> weights_;  // [feature][intent], then [intent] biases
};

}  // namespace rad::dialogue
