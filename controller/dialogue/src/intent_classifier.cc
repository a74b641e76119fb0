#include "rad/dialogue/intent_classifier.h"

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

void Softmax(const float* logits, std::size_t n, double* p) {
  float max_logit = logits[0];
  for (std::size_t i = 1; i < n; ++i) max_logit = std::max(max_logit, logits[i]);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = std::exp(static_cast<double>(logits[i] - max_logit));
    sum += p[i];
  }
  for (std::size_t i = 0; i < n; ++i) p[i] /= sum;
}

}  // namespace

void IntentClassifier::Featurise(std::string_view normalised, std::vector<Feature>* out) const {
  std::vector<std::pair<std::uint32_t, std::uint8_t>> raw;
  ForEachNgram(normalised, config_, [&](std::uint64_t h, int group) {
    const auto it = feature_index_.find(h);
    if (it != feature_index_.end()) raw.emplace_back(it->second, static_cast<std::uint8_t>(group));
  });
  std::vector<std::pair<std::uint32_t, float>> pairs;
  Finalise(raw, &pairs);
  out->clear();
  for (const auto& [index, value] : pairs) out->push_back({index, value});
}

void IntentClassifier::Logits(const std::vector<Feature>& x, float* logits) const {
  const float* bias = weights_.data() + feature_index_.size() * stride_;
  std::copy_n(bias, stride_, logits);
  for (const Feature& f : x) {
    const float* w = weights_.data() + static_cast<std::size_t>(f.index) * stride_;
    for (std::size_t c = 0; c < stride_; ++c) logits[c] += f.value * w[c];
  }
}

IntentClassifier IntentClassifier::Train(const NluData& data, const NluConfig& config) {
  IntentClassifier m;
  m.config_ = config;
  for (const NluIntent& intent : data.intents) m.intents_.push_back(intent.name);
  const std::size_t num_classes = m.intents_.size();
  m.stride_ = (num_classes + 7) / 8 * 8;

  // Round-robin over intents in file order: balanced, and no random shuffle to seed.
  struct Sample {
    std::vector<Feature> x;
    std::size_t label;
  };
  std::vector<Sample> samples;
  std::size_t longest = 0;
  for (const NluIntent& intent : data.intents) longest = std::max(longest, intent.examples.size());
  for (std::size_t k = 0; k < longest; ++k) {
    for (std::size_t c = 0; c < num_classes; ++c) {
      const auto& examples = data.intents[c].examples;
      if (k >= examples.size()) continue;
      const std::string text = Normalise(examples[k].text);
      // Number new n-grams in order of first appearance, then featurise as at parse time.
      ForEachNgram(text, config, [&m](std::uint64_t h, int /*group*/) {
        m.feature_index_.emplace(h, static_cast<std::uint32_t>(m.feature_index_.size()));
      });
      Sample s;
      s.label = c;
      m.Featurise(text, &s.x);
      samples.push_back(std::move(s));
    }
  }

  const std::size_t num_features = m.feature_index_.size();
  m.weights_.assign((num_features + 1) * m.stride_, 0.0F);
  float* bias = m.weights_.data() + num_features * m.stride_;
  std::vector<float> logits(m.stride_);
  std::vector<double> p(num_classes);
  std::vector<float> grad(m.stride_, 0.0F);
  for (int epoch = 0; epoch < config.epochs; ++epoch) {
    const auto lr =
        static_cast<float>(config.learning_rate / (1.0 + config.learning_rate_decay * epoch));
    for (const Sample& s : samples) {
      m.Logits(s.x, logits.data());
      Softmax(logits.data(), num_classes, p.data());
      for (std::size_t c = 0; c < num_classes; ++c) {
        grad[c] = lr * static_cast<float>(p[c] - (c == s.label ? 1.0 : 0.0));
      }
      for (const Feature& f : s.x) {
        float* w = m.weights_.data() + static_cast<std::size_t>(f.index) * m.stride_;
        for (std::size_t c = 0; c < m.stride_; ++c) w[c] -= f.value * grad[c];
      }
      for (std::size_t c = 0; c < m.stride_; ++c) bias[c] -= grad[c];
    }
    const auto shrink = static_cast<float>(1.0 - lr * config.l2);
    for (std::size_t i = 0; i < num_features * m.stride_; ++i) m.weights_[i] *= shrink;
  }
  return m;
}

std::vector<double> IntentClassifier::Probabilities(std::string_view text) const {
  std::vector<Feature> x;
  Featurise(Normalise(text), &x);
  std::vector<float> logits(stride_);
  Logits(x, logits.data());
  std::vector<double> p(intents_.size());
  Softmax(logits.data(), intents_.size(), p.data());
  return p;
}

ParseResult IntentClassifier::Parse(std::string_view text) const {
  ParseResult r;
  r.text = std::string(text);
  const std::string normalised = Normalise(text);
  std::vector<double> p;
  if (normalised.empty()) {
    p.assign(intents_.size(), 1.0 / static_cast<double>(intents_.size()));
  } else {
    std::vector<Feature> x;
    Featurise(normalised, &x);
    float logits[64];
    std::vector<float> big;
    float* l = logits;
    if (stride_ > 64) {
      big.resize(stride_);
      l = big.data();
    }
    Logits(x, l);
    p.resize(intents_.size());
    Softmax(l, intents_.size(), p.data());
  }

  // The safety guard: zero the continue intents, without renormalising, when a cue is present.
  r.cues = FindCues(normalised);
  if (r.cues.any()) {
    for (std::size_t c = 0; c < intents_.size(); ++c) {
      if (IsContinueIntent(intents_[c]) && p[c] > 0.0) {
        p[c] = 0.0;
        r.masked = true;
      }
    }
  }

  std::vector<std::size_t> order(intents_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&p](std::size_t a, std::size_t b) { return p[a] > p[b]; });
  const double top = p[order[0]];
  const double second = order.size() > 1 ? p[order[1]] : 0.0;
  const bool fallback = normalised.empty() || top < config_.fallback_threshold ||
                        top - second < config_.ambiguity_threshold;
  if (fallback) {
    // Rasa's FallbackClassifier: nlu_fallback at the threshold, first in the ranking.
    r.intent = kFallbackIntent;
    r.confidence = config_.fallback_threshold;
    r.ranking.push_back({kFallbackIntent, config_.fallback_threshold});
  } else {
    r.intent = intents_[order[0]];
    r.confidence = top;
  }
  for (std::size_t i = 0; i < order.size() && r.ranking.size() < kRankingLength; ++i) {
    r.ranking.push_back({intents_[order[i]], p[order[i]]});
  }
  return r;
}

}  // namespace rad::dialogue
