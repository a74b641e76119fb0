// Rasa 3 training files, read strictly: nlu.yml (intents and their examples), domain.yml (intents,
// utter_* responses, actions) and config.yml (pipeline options and the fallback thresholds).
// Every error is a ConfigError naming file and line.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rad/common/config_error.h"

namespace rad::dialogue {

// The intents the dialogue manager understands; data files may use no others.
inline constexpr const char* kIntentNames[] = {
    "start_dressing",  "garment_ready", "snag_assist", "snag_fixed",  "cannot_resolve",
    "try_autonomous",  "abort_task",    "more_gentle", "report_pain", "pause_dressing",
    "resume_dressing", "speed_ok",      "affirm",      "deny"};
inline constexpr int kNumIntents = 14;
// What the classifier answers when it is unsure (Rasa's FallbackClassifier name).
inline constexpr const char* kFallbackIntent = "nlu_fallback";

struct NluExample {
  std::string text;
  int line = 0;  // 1-based line in the file
};

struct NluIntent {
  std::string name;
  int line = 0;  // line of the `- intent:` entry
  std::vector<NluExample> examples;
};

struct NluData {
  std::string file;
  std::vector<NluIntent> intents;  // in file order
  [[nodiscard]] std::size_t NumExamples() const;
};

struct Domain {
  std::string file;
  std::vector<std::string> intents;
  std::map<std::string, int> intent_lines;                    // intent -> line in the file
  int responses_line = 0;                                     // line of the `responses:` key
  std::map<std::string, std::vector<std::string>> responses;  // utter_* -> text variants
  std::map<std::string, int> response_lines;                  // utter_* -> line in the file
  std::vector<std::string> actions;
};

// Options read from config.yml, with Rasa's names where Rasa has one.
struct NluConfig {
  std::string file;
  int word_min_ngram = 1;  // CountVectorsFeaturizer, analyzer: word
  int word_max_ngram = 2;
  int char_min_ngram = 1;  // CountVectorsFeaturizer, analyzer: char_wb
  int char_max_ngram = 4;
  int epochs = 40;             // LinearIntentClassifier: passes over the data
  double learning_rate = 0.5;  // initial step, decays as 1 / (1 + epoch * decay)
  double learning_rate_decay = 0.1;
  double l2 = 1e-4;                  // weight decay per epoch
  double fallback_threshold = 0.3;   // FallbackClassifier: threshold
  double ambiguity_threshold = 0.1;  // FallbackClassifier: ambiguity_threshold
};

// Parsers of file text; `file` names the source in messages. @throws ConfigError.
NluData ParseNlu(const std::string& text, const std::string& file);
Domain ParseDomain(const std::string& text, const std::string& file);
NluConfig ParseNluConfig(const std::string& text, const std::string& file);

// The same from files. @throws ConfigError (also for a missing or unreadable file).
NluData LoadNluFile(const std::string& path);
Domain LoadDomainFile(const std::string& path);
NluConfig LoadNluConfigFile(const std::string& path);

struct DialogueData {
  NluData nlu;
  Domain domain;
  NluConfig config;
};

// The utter_* responses the dialogue manager speaks; a domain must define them all.
std::span<const std::string_view> RequiredResponses();

// Checks the files against each other: every intent known, declared in the domain and given
// examples; every response the manager uses present. @throws ConfigError naming file and line.
void CheckConsistency(const NluData& nlu, const Domain& domain);

// Loads <dir>/nlu.yml, <dir>/domain.yml and <dir>/config.yml and checks them. @throws ConfigError.
DialogueData LoadDialogueData(const std::string& dir);

}  // namespace rad::dialogue
