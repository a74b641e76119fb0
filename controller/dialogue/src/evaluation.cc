#include "rad/dialogue/evaluation.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

namespace rad::dialogue {
namespace {

std::string Fixed(double v, int width, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%*.*f", width, decimals, v);
  return buf;
}

std::string Pad(const std::string& s, std::size_t width, bool right = false) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

nlohmann::json MetricsJson(const IntentMetrics& m) {
  return {
      {"precision", m.precision}, {"recall", m.recall}, {"f1-score", m.f1}, {"support", m.support}};
}

}  // namespace

EvaluationReport Evaluate(const IntentClassifier& model, const NluData& test) {
  EvaluationReport r;
  r.test_file = test.file;
  // Labels: the model's intents, any test intent it lacks, then the fallback.
  r.labels = model.intents();
  for (const NluIntent& i : test.intents) {
    if (std::find(r.labels.begin(), r.labels.end(), i.name) == r.labels.end()) {
      r.labels.push_back(i.name);
    }
  }
  r.labels.emplace_back(kFallbackIntent);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < r.labels.size(); ++i) index[r.labels[i]] = i;
  r.confusion.assign(r.labels.size(), std::vector<int>(r.labels.size(), 0));

  // Entity spans per name: [annotated, found, correct].
  std::vector<std::string> entity_names;
  std::map<std::string, std::array<int, 3>> spans;
  auto name_of = [&](const std::string& n) -> std::array<int, 3>& {
    if (spans.count(n) == 0) entity_names.push_back(n);
    return spans[n];
  };
  for (const NluIntent& intent : test.intents) {
    for (const NluExample& ex : intent.examples) {
      const ParseResult p = model.Parse(ex.text);
      if (index.count(p.intent) == 0) {  // out_of_scope from the gate, not a class of the model
        r.labels.insert(r.labels.end() - 1, p.intent);
        for (auto& row : r.confusion) row.insert(row.end() - 1, 0);
        r.confusion.insert(r.confusion.end() - 1, std::vector<int>(r.labels.size(), 0));
        index.clear();
        for (std::size_t i = 0; i < r.labels.size(); ++i) index[r.labels[i]] = i;
      }
      ++r.confusion[index.at(intent.name)][index.at(p.intent)];
      if (intent.name == kOutOfScopeIntent) {
        ++r.out_of_scope_total;
        if (p.is_out_of_scope() || p.is_fallback()) ++r.out_of_scope_rejected;
      }
      std::set<std::tuple<std::string, std::size_t, std::size_t>> gold;
      for (const NluEntity& e : ex.entities) {
        gold.emplace(e.entity, CharOffset(ex.text, e.start), CharOffset(ex.text, e.end));
        ++name_of(e.entity)[0];
      }
      for (const ExtractedEntity& e : p.entities) {
        ++name_of(e.entity)[1];
        if (gold.count({e.entity, e.start, e.end}) != 0) ++name_of(e.entity)[2];
      }
      ++r.total;
      if (p.intent == intent.name) {
        ++r.correct;
      } else {
        r.errors.push_back({ex.text, ex.line, intent.name, p.intent, p.confidence});
      }
    }
  }
  r.accuracy = r.total > 0 ? static_cast<double>(r.correct) / r.total : 0.0;

  int support_sum = 0;
  for (const NluIntent& intent : test.intents) {
    const std::size_t k = index.at(intent.name);
    int tp = r.confusion[k][k], predicted = 0, actual = 0;
    for (std::size_t j = 0; j < r.labels.size(); ++j) {
      predicted += r.confusion[j][k];
      actual += r.confusion[k][j];
    }
    IntentMetrics m;
    m.name = intent.name;
    m.support = actual;
    m.precision = predicted > 0 ? static_cast<double>(tp) / predicted : 0.0;
    m.recall = actual > 0 ? static_cast<double>(tp) / actual : 0.0;
    m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
    r.intents.push_back(m);
    const double n = static_cast<double>(test.intents.size());
    r.macro_avg.precision += m.precision / n;
    r.macro_avg.recall += m.recall / n;
    r.macro_avg.f1 += m.f1 / n;
    r.weighted_avg.precision += m.precision * actual;
    r.weighted_avg.recall += m.recall * actual;
    r.weighted_avg.f1 += m.f1 * actual;
    support_sum += actual;
  }
  for (const std::string& n : entity_names) {
    const auto [annotated, found, correct] = spans.at(n);
    IntentMetrics m;
    m.name = n;
    m.support = annotated;
    m.precision = found > 0 ? static_cast<double>(correct) / found : 0.0;
    m.recall = annotated > 0 ? static_cast<double>(correct) / annotated : 0.0;
    m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
    r.entity.entities.push_back(m);
    r.entity.annotated += annotated;
    r.entity.found += found;
    r.entity.correct += correct;
  }
  {
    IntentMetrics& m = r.entity.micro_avg;
    m.name = "micro avg";
    m.support = r.entity.annotated;
    m.precision = r.entity.found > 0 ? static_cast<double>(r.entity.correct) / r.entity.found : 0.0;
    m.recall =
        r.entity.annotated > 0 ? static_cast<double>(r.entity.correct) / r.entity.annotated : 0.0;
    m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
  }
  r.macro_avg.name = "macro avg";
  r.weighted_avg.name = "weighted avg";
  r.macro_avg.support = r.weighted_avg.support = support_sum;
  if (support_sum > 0) {
    r.weighted_avg.precision /= support_sum;
    r.weighted_avg.recall /= support_sum;
    r.weighted_avg.f1 /= support_sum;
  }
  return r;
}

std::string FormatReport(const EvaluationReport& r) {
  std::string out = "Intent evaluation on " + r.test_file + "\n\n";
  std::size_t w = 12;
  for (const std::string& l : r.labels) w = std::max(w, l.size());
  out += Pad("", w) + "  precision  recall  f1-score  support\n";
  auto row = [&](const IntentMetrics& m) {
    out += Pad(m.name, w) + Fixed(m.precision, 11, 3) + Fixed(m.recall, 8, 3) + Fixed(m.f1, 10, 3) +
           Pad(std::to_string(m.support), 9, true) + "\n";
  };
  for (const IntentMetrics& m : r.intents) row(m);
  out += "\n" + Pad("accuracy", w) + Fixed(r.accuracy, 29, 3) +
         Pad(std::to_string(r.total), 9, true) + "\n";
  row(r.macro_avg);
  row(r.weighted_avg);
  out += "\n" + std::to_string(r.correct) + " of " + std::to_string(r.total) + " correct\n";
  if (r.out_of_scope_total > 0) {
    out += std::to_string(r.out_of_scope_rejected) + " of " + std::to_string(r.out_of_scope_total) +
           " out-of-scope examples answered out_of_scope or nlu_fallback\n";
  }
  if (!r.entity.entities.empty()) {
    out += "\nEntity evaluation (exact spans: " + std::to_string(r.entity.correct) + " right of " +
           std::to_string(r.entity.found) + " found, " + std::to_string(r.entity.annotated) +
           " annotated)\n\n";
    out += Pad("", w) + "  precision  recall  f1-score  support\n";
    for (const IntentMetrics& m : r.entity.entities) row(m);
    row(r.entity.micro_avg);
  }

  // Confusion matrix: rows expected, columns predicted, labels numbered to keep it narrow.
  out += "\nConfusion matrix (rows: expected, columns: predicted)\n";
  out += Pad("", w + 5);
  for (std::size_t j = 0; j < r.labels.size(); ++j) out += Pad(std::to_string(j), 4, true);
  out += "\n";
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    out += Pad(std::to_string(i), 3, true) + "  " + Pad(r.labels[i], w);
    for (std::size_t j = 0; j < r.labels.size(); ++j) {
      out += Pad(r.confusion[i][j] == 0 ? "." : std::to_string(r.confusion[i][j]), 4, true);
    }
    out += "\n";
  }
  if (!r.errors.empty()) {
    out += "\nMisclassified\n";
    for (const Misclassification& e : r.errors) {
      out += "  line " + std::to_string(e.line) + ": \"" + e.text + "\" expected " + e.expected +
             ", got " + e.predicted + " (" + Fixed(e.confidence, 0, 3) + ")\n";
    }
  }
  return out;
}

nlohmann::json ToJson(const EvaluationReport& r) {
  nlohmann::json report = nlohmann::json::object();
  for (const IntentMetrics& m : r.intents) {
    nlohmann::json j = MetricsJson(m);
    nlohmann::json confused = nlohmann::json::object();
    const auto k = static_cast<std::size_t>(std::find(r.labels.begin(), r.labels.end(), m.name) -
                                            r.labels.begin());
    for (std::size_t c = 0; c < r.labels.size(); ++c) {
      if (c != k && r.confusion[k][c] > 0) confused[r.labels[c]] = r.confusion[k][c];
    }
    j["confused_with"] = confused;
    report[m.name] = j;
  }
  report["accuracy"] = r.accuracy;
  report["macro avg"] = MetricsJson(r.macro_avg);
  report["weighted avg"] = MetricsJson(r.weighted_avg);
  nlohmann::json errors = nlohmann::json::array();
  for (const Misclassification& e : r.errors) {
    errors.push_back(
        {{"text", e.text},
         {"line", e.line},
         {"intent", e.expected},
         {"intent_prediction", {{"name", e.predicted}, {"confidence", e.confidence}}}});
  }
  // Entities as Rasa's <extractor>_report.json: per entity name, then "micro avg".
  nlohmann::json entity_report = nlohmann::json::object();
  for (const IntentMetrics& m : r.entity.entities) entity_report[m.name] = MetricsJson(m);
  if (!r.entity.entities.empty()) entity_report["micro avg"] = MetricsJson(r.entity.micro_avg);
  nlohmann::json j = {{"test_file", r.test_file}, {"total", r.total},
                      {"correct", r.correct},     {"report", report},
                      {"labels", r.labels},       {"confusion_matrix", r.confusion},
                      {"errors", errors},         {"entity_report", entity_report}};
  if (r.out_of_scope_total > 0) {
    j["out_of_scope"] = {{"total", r.out_of_scope_total}, {"rejected", r.out_of_scope_rejected}};
  }
  return j;
}

}  // namespace rad::dialogue
