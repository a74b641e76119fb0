// Held-out evaluation in the manner of `rasa test nlu`: accuracy, per-intent precision, recall,
// F1 and support, macro and weighted averages, and a confusion matrix.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rad/dialogue/intent_classifier.h"

namespace rad::dialogue {

struct IntentMetrics {
  std::string name;
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  int support = 0;  // test examples of this intent
};

struct Misclassification {
  std::string text;
  int line = 0;
  std::string expected;
  std::string predicted;
  double confidence = 0.0;
};

struct EvaluationReport {
  std::string test_file;
  int total = 0;
  int correct = 0;
  double accuracy = 0.0;
  std::vector<IntentMetrics> intents;  // test intents in file order
  IntentMetrics macro_avg, weighted_avg;
  std::vector<std::string> labels;          // rows and columns: intents, then nlu_fallback
  std::vector<std::vector<int>> confusion;  // [expected][predicted]
  std::vector<Misclassification> errors;
};

// Classifies every example of `test` (a fallback counts as wrong).
EvaluationReport Evaluate(const IntentClassifier& model, const NluData& test);

// A readable table: per-intent metrics, accuracy, averages, confusion matrix, errors.
std::string FormatReport(const EvaluationReport& report);
nlohmann::json ToJson(const EvaluationReport& report);

}  // namespace rad::dialogue
