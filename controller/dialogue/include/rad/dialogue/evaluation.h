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

// Entities are scored as exact spans: a found entity is right when its entity name, start and
// end match an annotated one (a different value, from a synonym, does not matter).
struct EntityEvaluation {
  std::vector<IntentMetrics> entities;  // per entity name, in order of first annotation
  IntentMetrics micro_avg;              // over all spans
  int annotated = 0;                    // spans in the test file
  int found = 0;                        // spans the extractor returned
  int correct = 0;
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
  EntityEvaluation entity;
  // Test examples of out_of_scope answered out_of_scope or nlu_fallback: both leave the robot
  // as it is. Zero when the file has none.
  int out_of_scope_total = 0;
  int out_of_scope_rejected = 0;
};

// Classifies every example of `test` (a fallback counts as wrong) and compares its entities.
EvaluationReport Evaluate(const IntentClassifier& model, const NluData& test);

// A readable table: per-intent metrics, accuracy, averages, confusion matrix, errors.
std::string FormatReport(const EvaluationReport& report);
nlohmann::json ToJson(const EvaluationReport& report);

}  // namespace rad::dialogue
