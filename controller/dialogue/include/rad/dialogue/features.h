// Sparse n-gram features of normalised text, as Rasa's CountVectorsFeaturizer: word n-grams and
// char_wb n-grams, counted, each group scaled to unit length. Features are numbered in order of
// first appearance, so the same training text gives the same columns.
#pragma once

#include <cstdint>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

struct SparseFeature {
  std::uint32_t index;  // column
  float value;          // count, scaled to unit length per group (words, characters)
};

class NgramFeatures {
 public:
  NgramFeatures() = default;
  explicit NgramFeatures(const NluConfig& config) : config_(config) {}

  // Numbers the n-grams of `normalised` not seen before.
  void Add(std::string_view normalised);
  // The known n-grams of `normalised`, by column.
  void Featurise(std::string_view normalised, std::vector<SparseFeature>* out) const;
  [[nodiscard]] std::size_t size() const { return index_.size(); }

 private:
  NluConfig config_;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;  // n-gram hash -> column
};

}  // namespace rad::dialogue
