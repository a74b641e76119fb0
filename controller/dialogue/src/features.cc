#include "rad/dialogue/features.h"

#include <algorithm>
#include <cmath>

#include "rad/dialogue/text.h"

namespace rad::dialogue {
namespace {

// FNV-1a, 64 bit: a stable hash of an n-gram; `kind` keeps word and character n-grams apart.
std::uint64_t Fnv(std::uint8_t kind, std::string_view a, std::string_view b = {}) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](unsigned char c) {
    h ^= c;
    h *= 1099511628211ULL;
  };
  mix(kind);
  for (const char c : a) mix(static_cast<unsigned char>(c));
  if (!b.empty()) {
    mix(' ');
    for (const char c : b) mix(static_cast<unsigned char>(c));
  }
  return h;
}

// Calls `emit(hash, group)` for every n-gram of `normalised`: group 0 words, group 1 characters
// (char_wb: each token padded with one space either side; a short token counts once per length).
template <typename Emit>
void ForEachNgram(std::string_view normalised, const NluConfig& c, Emit&& emit) {
  const std::vector<std::string_view> tokens = Tokens(normalised);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (c.word_min_ngram <= 1 && c.word_max_ngram >= 1) emit(Fnv(1, tokens[i]), 0);
    if (c.word_min_ngram <= 2 && c.word_max_ngram >= 2 && i + 1 < tokens.size()) {
      emit(Fnv(2, tokens[i], tokens[i + 1]), 0);
    }
  }
  char padded[64];
  for (const std::string_view token : tokens) {
    // Tokens longer than the buffer are cut: n-grams of 4 gain nothing from the far tail.
    const std::size_t len = std::min<std::size_t>(token.size(), sizeof(padded) - 2);
    padded[0] = ' ';
    std::copy_n(token.data(), len, padded + 1);
    padded[len + 1] = ' ';
    const std::string_view w(padded, len + 2);
    for (int n = c.char_min_ngram; n <= c.char_max_ngram; ++n) {
      const auto un = static_cast<std::size_t>(n);
      const auto kind = static_cast<std::uint8_t>(10 + n);
      // As scikit-learn's char_wb: a padded token no longer than n counts once, whole.
      if (un >= w.size()) {
        emit(Fnv(kind, w), 1);
        break;
      }
      for (std::size_t off = 0; off + un <= w.size(); ++off) emit(Fnv(kind, w.substr(off, un)), 1);
    }
  }
}

// Sums duplicate columns, then scales each group to unit length so long and short messages
// weigh alike.
void Finalise(std::vector<std::pair<std::uint32_t, std::uint8_t>>& raw,
              std::vector<std::pair<std::uint32_t, float>>* out_pairs) {
  std::sort(raw.begin(), raw.end());
  double norm2[2] = {0.0, 0.0};
  std::vector<std::pair<std::uint32_t, float>>& out = *out_pairs;
  out.clear();
  std::vector<std::uint8_t> groups;
  for (std::size_t i = 0; i < raw.size();) {
    std::size_t j = i;
    while (j < raw.size() && raw[j].first == raw[i].first) ++j;
    const auto count = static_cast<float>(j - i);
    out.emplace_back(raw[i].first, count);
    groups.push_back(raw[i].second);
    norm2[raw[i].second] += static_cast<double>(count) * count;
    i = j;
  }
  const float scale[2] = {norm2[0] > 0 ? static_cast<float>(1.0 / std::sqrt(norm2[0])) : 0.0F,
                          norm2[1] > 0 ? static_cast<float>(1.0 / std::sqrt(norm2[1])) : 0.0F};
  for (std::size_t i = 0; i < out.size(); ++i) out[i].second *= scale[groups[i]];
}

}  // namespace

void NgramFeatures::Add(std::string_view normalised) {
  ForEachNgram(normalised, config_, [this](std::uint64_t h, int /*group*/) {
    index_.emplace(h, static_cast<std::uint32_t>(index_.size()));
  });
}

void NgramFeatures::Featurise(std::string_view normalised, std::vector<SparseFeature>* out) const {
  std::vector<std::pair<std::uint32_t, std::uint8_t>> raw;
  ForEachNgram(normalised, config_, [&](std::uint64_t h, int group) {
    const auto it = index_.find(h);
    if (it != index_.end()) raw.emplace_back(it->second, static_cast<std::uint8_t>(group));
  });
  std::vector<std::pair<std::uint32_t, float>> pairs;
  Finalise(raw, &pairs);
  out->clear();
  for (const auto& [index, value] : pairs) out->push_back({index, value});
}

}  // namespace rad::dialogue
