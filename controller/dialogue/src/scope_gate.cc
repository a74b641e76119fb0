#include "rad/dialogue/scope_gate.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "rad/dialogue/text.h"

namespace rad::dialogue {

bool ScopeGate::Known(std::string_view word, int own) const {
  const std::string w(word);
  if (const auto it = vocabulary_.find(w); it != vocabulary_.end() && it->second > own) return true;
  if (w.size() < 4) return false;
  // One insertion, deletion, substitution or swap away from another in-scope word: a typo of
  // the domain is near it ("sloow downn"). Deletion variants meet in `deletions_`.
  auto other = [&w](const std::vector<std::string>& words) {
    return std::any_of(words.begin(), words.end(), [&w](const std::string& v) { return v != w; });
  };
  if (const auto it = deletions_.find(w); it != deletions_.end() && other(it->second)) return true;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string d = w.substr(0, i) + w.substr(i + 1);
    if (vocabulary_.count(d) != 0) return true;
    if (const auto it = deletions_.find(d); it != deletions_.end() && other(it->second)) {
      return true;
    }
  }
  return false;
}

double ScopeGate::Coverage(std::string_view normalised, int own) const {
  const std::vector<std::string_view> words = Tokens(normalised);
  if (words.empty()) return 0.0;
  int known = 0;
  for (const std::string_view w : words) known += Known(w, own) ? 1 : 0;
  return static_cast<double>(known) / static_cast<double>(words.size());
}

double ScopeGate::Logit(const std::vector<SparseFeature>& x, double coverage) const {
  const std::size_t n = features_.size();
  double z = weights_[n + 1] + weights_[n] * coverage;
  for (const SparseFeature& f : x) z += f.value * weights_[f.index];
  return z;
}

ScopeGate ScopeGate::Train(const NluData& data, const NluConfig& config) {
  ScopeGate g;
  const NluIntent* oos = data.Find(kOutOfScopeIntent);
  if (!config.out_of_scope_gate || oos == nullptr || oos->examples.empty() ||
      oos->examples.size() == data.NumExamples()) {
    return g;
  }
  g.features_ = NgramFeatures(config);
  std::vector<std::string> in_scope, out_scope;
  for (const NluIntent& intent : data.intents) {
    for (const NluExample& ex : intent.examples) {
      (&intent == oos ? out_scope : in_scope).push_back(Normalise(ex.text));
    }
  }
  for (const std::string& t : in_scope) {
    const std::vector<std::string_view> words = Tokens(t);
    for (const std::string_view w : std::set<std::string_view>(words.begin(), words.end())) {
      ++g.vocabulary_[std::string(w)];
    }
  }
  for (const auto& [word, count] : g.vocabulary_) {
    if (word.size() < 3) continue;
    for (std::size_t i = 0; i < word.size(); ++i) {
      g.deletions_[word.substr(0, i) + word.substr(i + 1)].push_back(word);
    }
  }

  struct Sample {
    std::vector<SparseFeature> x;
    double coverage;
    double label;   // 1: out of scope
    double weight;  // each class weighs half in all
  };
  // Interleaved: the k-th out-of-scope example after every (in/out)-th in-scope one.
  std::vector<Sample> samples;
  const double w_in = 0.5 * static_cast<double>(in_scope.size() + out_scope.size()) /
                      static_cast<double>(in_scope.size());
  const double w_out = 0.5 * static_cast<double>(in_scope.size() + out_scope.size()) /
                       static_cast<double>(out_scope.size());
  std::size_t o = 0;
  for (std::size_t i = 0; i < in_scope.size(); ++i) {
    g.features_.Add(in_scope[i]);
    samples.push_back({{}, g.Coverage(in_scope[i], 1), 0.0, w_in});
    while (o < out_scope.size() && o * in_scope.size() <= i * out_scope.size()) {
      g.features_.Add(out_scope[o]);
      samples.push_back({{}, g.Coverage(out_scope[o], 0), 1.0, w_out});
      ++o;
    }
  }
  for (; o < out_scope.size(); ++o) {
    g.features_.Add(out_scope[o]);
    samples.push_back({{}, g.Coverage(out_scope[o], 0), 1.0, w_out});
  }
  // Featurised once every n-gram is numbered, the texts taken in sample order.
  std::size_t next_in = 0, next_out = 0;
  for (Sample& s : samples) {
    g.features_.Featurise(s.label > 0.5 ? out_scope[next_out++] : in_scope[next_in++], &s.x);
  }

  const std::size_t n = g.features_.size();
  g.weights_.assign(n + 2, 0.0F);
  for (int epoch = 0; epoch < config.out_of_scope_epochs; ++epoch) {
    const double lr = config.learning_rate / (1.0 + config.learning_rate_decay * epoch);
    for (const Sample& s : samples) {
      const double p = 1.0 / (1.0 + std::exp(-g.Logit(s.x, s.coverage)));
      const auto grad = static_cast<float>(lr * s.weight * (p - s.label));
      for (const SparseFeature& f : s.x) g.weights_[f.index] -= grad * f.value;
      g.weights_[n] -= grad * static_cast<float>(s.coverage);
      g.weights_[n + 1] -= grad;
    }
    const auto shrink = static_cast<float>(1.0 - lr * config.l2);
    for (std::size_t k = 0; k < n; ++k) g.weights_[k] *= shrink;
  }
  return g;
}

double ScopeGate::Probability(std::string_view normalised) const {
  if (!trained() || normalised.empty()) return 0.0;
  std::vector<SparseFeature> x;
  features_.Featurise(normalised, &x);
  return 1.0 / (1.0 + std::exp(-Logit(x, Coverage(normalised, 0))));
}

}  // namespace rad::dialogue
