#include "rad/dialogue/intent_classifier.h"

#include <algorithm>
#include <cmath>

#include "rad/dialogue/text.h"

namespace rad::dialogue {
namespace {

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

void IntentClassifier::Logits(const std::vector<SparseFeature>& x, float* logits) const {
  const float* bias = weights_.data() + features_.size() * stride_;
  std::copy_n(bias, stride_, logits);
  for (const SparseFeature& f : x) {
    const float* w = weights_.data() + static_cast<std::size_t>(f.index) * stride_;
    for (std::size_t c = 0; c < stride_; ++c) logits[c] += f.value * w[c];
  }
}

IntentClassifier IntentClassifier::Train(const NluData& data, const NluConfig& config) {
  IntentClassifier m;
  m.config_ = config;
  m.features_ = NgramFeatures(config);
  m.gate_ = ScopeGate::Train(data, config);
  m.entities_ = EntityExtractor::Train(data, config);
  // With a trained gate, out_of_scope is the gate's business, not a class of the softmax.
  std::vector<const NluIntent*> classes;
  for (const NluIntent& intent : data.intents) {
    if (m.gate_.trained() && intent.name == kOutOfScopeIntent) continue;
    classes.push_back(&intent);
    m.intents_.push_back(intent.name);
  }
  const std::size_t num_classes = m.intents_.size();
  m.stride_ = (num_classes + 7) / 8 * 8;

  // Round-robin over intents in file order: balanced, and no random shuffle to seed.
  struct Sample {
    std::vector<SparseFeature> x;
    std::size_t label;
  };
  std::vector<Sample> samples;
  std::size_t longest = 0;
  for (const NluIntent* intent : classes) longest = std::max(longest, intent->examples.size());
  for (std::size_t k = 0; k < longest; ++k) {
    for (std::size_t c = 0; c < num_classes; ++c) {
      const auto& examples = classes[c]->examples;
      if (k >= examples.size()) continue;
      const std::string text = Normalise(examples[k].text);
      // Number new n-grams in order of first appearance, then featurise as at parse time.
      m.features_.Add(text);
      Sample s;
      s.label = c;
      m.features_.Featurise(text, &s.x);
      samples.push_back(std::move(s));
    }
  }

  const std::size_t num_features = m.features_.size();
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
      for (const SparseFeature& f : s.x) {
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
  std::vector<SparseFeature> x;
  features_.Featurise(Normalise(text), &x);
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
    std::vector<SparseFeature> x;
    features_.Featurise(normalised, &x);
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
  // The gate: a message the intent model reads but the gate finds off the task is answered
  // out_of_scope, unless it carries a stop or pain cue (a false pain report is the safe error;
  // the guard and the fallback rule handle the cue). Unreadable text still falls back.
  if (!fallback && !r.cues.any()) r.out_of_scope = gate_.Probability(normalised);
  if (!fallback && !r.cues.any() && gate_.trained() &&
      r.out_of_scope >= config_.out_of_scope_threshold) {
    r.intent = kOutOfScopeIntent;
    r.confidence = r.out_of_scope;
    r.ranking.push_back({kOutOfScopeIntent, r.out_of_scope});
  } else if (fallback) {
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
  r.entities = entities_.Extract(text);
  return r;
}

}  // namespace rad::dialogue
