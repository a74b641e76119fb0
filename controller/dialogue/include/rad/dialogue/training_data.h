// Rasa 3 training files, read strictly: nlu.yml (intents and their examples with entity
// annotations, synonym, regex and lookup entries), domain.yml (intents, entities, utter_*
// responses, actions, and Rasa's other keys accepted unread) and config.yml (pipeline options and
// the fallback thresholds). A project may use any intent names; the dressing dialogue needs its
// own fourteen and ignores the rest. Every error is a ConfigError naming file and line.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rad/common/config_error.h"

namespace rad::dialogue {

// The intents the dialogue manager acts on; a project may hold others (they are classified and
// reported, the dialogue ignores them).
inline constexpr const char* kIntentNames[] = {
    "start_dressing",  "garment_ready", "snag_assist", "snag_fixed",  "cannot_resolve",
    "try_autonomous",  "abort_task",    "more_gentle", "report_pain", "pause_dressing",
    "resume_dressing", "speed_ok",      "affirm",      "deny"};
inline constexpr int kNumIntents = 14;
// What the classifier answers when it is unsure (Rasa's FallbackClassifier name).
inline constexpr const char* kFallbackIntent = "nlu_fallback";
// Rasa's conventional name for messages outside the assistant's domain. With an
// OutOfScopeClassifier in the pipeline its examples train the scope gate, not the intent model.
inline constexpr const char* kOutOfScopeIntent = "out_of_scope";

// An entity annotated in an example, `[text](entity)` or `[text]{"entity": e, "value": v}`.
struct NluEntity {
  std::string entity;
  std::string value;      // the annotated text unless a value or synonym is given
  std::size_t start = 0;  // byte offsets into the example's plain text, [start, end)
  std::size_t end = 0;
  std::string role, group;  // Rasa's optional role and group
};

struct NluExample {
  std::string text;  // plain text, annotations removed
  int line = 0;      // 1-based line in the file
  std::vector<NluEntity> entities;
};

struct NluIntent {
  std::string name;
  int line = 0;      // line of the `- intent:` entry
  int column = 0;    // of its name
  std::string file;  // where it is first listed (a project's data/ folder has several files)
  std::vector<NluExample> examples;
};

// A `regex:` or `lookup:` entry: patterns (regex) or literal phrases (lookup) for one name.
struct NluPatternSet {
  std::string name;  // the entity it finds when the name is an entity
  int line = 0;
  std::vector<std::string> items;
};

struct NluData {
  std::string file;                // the file, or the folder the files came from
  std::vector<NluIntent> intents;  // in file order
  // Synonyms: lower-cased surface text -> value (`synonym:` entries and annotated values).
  std::map<std::string, std::string> synonyms;
  std::vector<NluPatternSet> regexes;
  std::vector<NluPatternSet> lookups;
  [[nodiscard]] std::size_t NumExamples() const;
  [[nodiscard]] const NluIntent* Find(std::string_view intent) const;
};

struct Domain {
  std::string file;
  std::vector<std::string> intents;
  std::map<std::string, int> intent_lines;  // intent -> line in the file
  std::vector<std::string> entities;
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
  // OutOfScopeClassifier: a gate trained on the out_of_scope examples against all the others;
  // a message whose out-of-scope probability reaches the threshold is answered out_of_scope.
  bool out_of_scope_gate = false;
  double out_of_scope_threshold = 0.6;
  int out_of_scope_epochs = 20;
  bool entity_extractor = false;  // LinearEntityExtractor (also CRFEntityExtractor, DIETClassifier)
  int entity_epochs = 10;
  bool regex_entities = false;  // RegexEntityExtractor: regex and lookup entries as entities
  bool synonyms = false;        // EntitySynonymMapper
};

// Parsers of file text; `file` names the source in messages. @throws ConfigError.
// ParseNlu reads the `nlu:` key; a file without one (stories, rules) gives no intents when
// `allow_no_nlu`, and is an error otherwise.
NluData ParseNlu(const std::string& text, const std::string& file, bool allow_no_nlu = false);
Domain ParseDomain(const std::string& text, const std::string& file);
NluConfig ParseNluConfig(const std::string& text, const std::string& file);

// The same from files. @throws ConfigError (also for a missing or unreadable file).
NluData LoadNluFile(const std::string& path);
Domain LoadDomainFile(const std::string& path);
NluConfig LoadNluConfigFile(const std::string& path);

// The training data of a project folder: <dir>/nlu.yml, or else every .yml/.yaml file under
// <dir>/data (sorted by path; files without `nlu:` are skipped), merged. @throws ConfigError.
NluData LoadNluData(const std::string& dir);

struct DialogueData {
  NluData nlu;
  Domain domain;
  NluConfig config;
};

// The utter_* responses the dialogue manager speaks; a domain must define them all.
std::span<const std::string_view> RequiredResponses();

// Checks the files against each other: every intent declared in the domain and given examples.
// @throws ConfigError naming file and line.
void CheckProject(const NluData& nlu, const Domain& domain);

// CheckProject, and the dressing dialogue's needs: its fourteen intents and every response the
// manager uses present. @throws ConfigError naming file and line.
void CheckConsistency(const NluData& nlu, const Domain& domain);

// Any Rasa 3 project: its training data (LoadNluData), <dir>/domain.yml and <dir>/config.yml
// (rad's defaults when absent), checked by CheckProject. For `rad nlu parse|evaluate`.
DialogueData LoadNluProject(const std::string& dir);

// The dressing dialogue's folder: LoadNluProject, then CheckConsistency. @throws ConfigError.
DialogueData LoadDialogueData(const std::string& dir);

}  // namespace rad::dialogue
