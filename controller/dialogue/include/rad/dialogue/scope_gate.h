// The out-of-scope gate (OutOfScopeClassifier in config.yml): is a message about the task at all?
//
// A logistic regression trained on the project's `out_of_scope` examples against every other
// example, on the n-gram features of all of them plus one distance-to-training-data feature: the
// share of the message's words that occur in the in-scope examples (for a training example,
// in the other in-scope examples, so that the feature means at training what it means on new
// text); a word one typo away from a domain word counts as seen. Words never seen in the domain
// push a message out; domain words pull it in. The two
// classes weigh alike whatever their sizes. Deterministic: fixed epochs, examples interleaved in
// file order.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rad/dialogue/features.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

class ScopeGate {
 public:
  // Trains on `data`; untrained (probability 0 for every text) when it has no out_of_scope examples
  // or the config has no OutOfScopeClassifier.
  static ScopeGate Train(const NluData& data, const NluConfig& config);

  // P(out of scope) of normalised text.
  [[nodiscard]] double Probability(std::string_view normalised) const;
  [[nodiscard]] bool trained() const { return !weights_.empty(); }

 private:
  // A word of the in-scope vocabulary: in more than `own` in-scope examples (own = 1 for an
  // in-scope training example, which must not count itself), or one typo away from another one.
  [[nodiscard]] bool Known(std::string_view word, int own) const;
  // Share of the words of `normalised` that are Known.
  [[nodiscard]] double Coverage(std::string_view normalised, int own) const;
  [[nodiscard]] double Logit(const std::vector<SparseFeature>& x, double coverage) const;

  NgramFeatures features_;
  std::unordered_map<std::string, int> vocabulary_;  // word -> in-scope examples holding it
  std::unordered_map<std::string, std::vector<std::string>>
      deletions_;               // one-deletion variant -> words
  std::vector<float> weights_;  // per feature; then coverage, bias
};

}  // namespace rad::dialogue
