// The NLU pipeline in the manner of Rasa's default one: whitespace tokens, word n-gram counts and
// char_wb n-gram counts (CountVectorsFeaturizer), a linear softmax intent classifier, the
// out-of-scope gate, the FallbackClassifier rule and the safety guard; and the entity extractor.
//
// Training is deterministic without a seed: features are numbered in order of first appearance,
// examples are visited round-robin across intents in file order, and plain SGD runs a fixed number
// of epochs. The same data and config give byte-identical weights and outputs.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rad/dialogue/entity_extractor.h"
#include "rad/dialogue/features.h"
#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/scope_gate.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

struct IntentScore {
  std::string name;
  double confidence = 0.0;
};

struct ParseResult {
  std::string text;         // as given
  std::string intent;       // the chosen intent, out_of_scope, or kFallbackIntent
  double confidence = 0.0;  // of `intent` (the threshold itself for a fallback, as in Rasa)
  std::vector<IntentScore> ranking;  // up to 10, best first; a fallback or out_of_scope heads it
  std::vector<ExtractedEntity> entities;
  double out_of_scope = 0.0;  // the gate's P(out of scope); 0 without a gate, on a fallback or cue
  CueMatch cues;              // pain or stop cues found by the safety guard
  bool masked = false;        // the guard zeroed at least one continue intent with weight
  [[nodiscard]] bool is_fallback() const { return intent == kFallbackIntent; }
  [[nodiscard]] bool is_out_of_scope() const { return intent == kOutOfScopeIntent; }
};

class IntentClassifier {
 public:
  static constexpr std::size_t kRankingLength = 10;

  // Trains on `data`. @pre every intent has examples (as the loaders check). With an
  // OutOfScopeClassifier, the out_of_scope examples train the gate instead of an intent.
  static IntentClassifier Train(const NluData& data, const NluConfig& config);

  // Classifies one message and extracts its entities. Never throws; an empty or unknown text
  // falls back. A message with a stop or pain cue is never answered out_of_scope.
  [[nodiscard]] ParseResult Parse(std::string_view text) const;

  // Probabilities per intent (order of intents()) before gate, fallback and guard.
  [[nodiscard]] std::vector<double> Probabilities(std::string_view text) const;

  // The intents of the softmax (out_of_scope is not one when the gate is trained).
  [[nodiscard]] const std::vector<std::string>& intents() const { return intents_; }
  [[nodiscard]] const NluConfig& config() const { return config_; }
  [[nodiscard]] const ScopeGate& gate() const { return gate_; }
  [[nodiscard]] const EntityExtractor& entities() const { return entities_; }
  [[nodiscard]] std::size_t num_features() const { return features_.size(); }
  // Weights, feature-major with stride intents().size() padded; biases last. For checks only.
  [[nodiscard]] const std::vector<float>& weights() const { return weights_; }

 private:
  void Logits(const std::vector<SparseFeature>& x, float* logits) const;

  NluConfig config_;
  std::vector<std::string> intents_;
  NgramFeatures features_;
  ScopeGate gate_;
  EntityExtractor entities_;
  std::size_t stride_ = 0;      // intents padded to a multiple of 8
  std::vector<float> weights_;  // [feature][intent], then [intent] biases
};

}  // namespace rad::dialogue
