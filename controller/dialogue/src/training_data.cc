#include "rad/dialogue/training_data.h"

#include <algorithm>
#include <filesystem>

#include "data_util.h"
#include "rad/common/yaml_reader.h"

namespace rad::dialogue {
namespace {

using internal::LineOf;

// Rasa 3's built-in components that rad does not implement but replaces by its own: tokenizers
// by the whitespace tokenizer, featurizers by the n-gram counts, classifiers by the linear one,
// DIET and the CRF by the linear entity extractor; the others are not needed for parsing.
bool IsRasaStandIn(std::string_view name) {
  static constexpr std::string_view kNames[] = {"SpacyNLP",
                                                "MitieNLP",
                                                "LanguageModelFeaturizer",
                                                "SpacyTokenizer",
                                                "MitieTokenizer",
                                                "JiebaTokenizer",
                                                "SpacyFeaturizer",
                                                "MitieFeaturizer",
                                                "ConveRTFeaturizer",
                                                "LexicalSyntacticFeaturizer",
                                                "RegexFeaturizer",
                                                "DIETClassifier",
                                                "CRFEntityExtractor",
                                                "MitieIntentClassifier",
                                                "SklearnIntentClassifier",
                                                "KeywordIntentClassifier",
                                                "MitieEntityExtractor",
                                                "SpacyEntityExtractor",
                                                "DucklingEntityExtractor",
                                                "ResponseSelector",
                                                "LogisticRegressionClassifier"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

// Without a config.yml (or with an empty pipeline): the whole pipeline, as Rasa's default one.
NluConfig DefaultNluConfig(const std::string& file) {
  NluConfig c;
  c.file = file;
  c.out_of_scope_gate = true;
  c.entity_extractor = true;
  c.regex_entities = true;
  c.synonyms = true;
  return c;
}
using internal::ScalarOrThrow;
using internal::Trim;

// Reads an `intents:` or `entities:` list: names, or single-key maps of a name to its options
// (`- greet: {use_entities: []}`), as Rasa allows.
std::vector<std::pair<std::string, int>> NameList(const std::string& file, const YAML::Node& list,
                                                  const std::string& what) {
  std::vector<std::pair<std::string, int>> out;
  if (!list.IsDefined() || list.IsNull()) return out;
  if (!list.IsSequence()) throw YamlError(file, list, "'" + what + "' must be a list of names");
  for (const YAML::Node& n : list) {
    if (n.IsMap() && n.size() == 1) {
      const YAML::Node key = n.begin()->first;
      out.emplace_back(ScalarOrThrow(file, key, "a name in '" + what + "'"), LineOf(key));
    } else {
      out.emplace_back(ScalarOrThrow(file, n, "a name in '" + what + "'"), LineOf(n));
    }
  }
  return out;
}

}  // namespace

Domain ParseDomain(const std::string& text, const std::string& file) {
  const YAML::Node root = LoadYamlString(text, file);
  YamlMap top(root, file);
  internal::CheckVersion(top);
  Domain d;
  d.file = file;
  const YAML::Node intents = top.Required("intents");
  const YAML::Node entities = top.Node("entities");
  const YAML::Node responses = top.Node("responses");
  const YAML::Node actions = top.Node("actions");
  // Rasa's other domain keys: a lab's project may have them; the dressing dialogue is in code.
  for (const char* other : {"session_config", "slots", "forms", "config", "e2e_actions"}) {
    top.Node(other);
  }
  top.Finish();

  if (!intents.IsSequence()) throw YamlError(file, intents, "'intents' must be a list of names");
  for (const auto& [name, line] : NameList(file, intents, "intents")) {
    if (d.intent_lines.count(name) != 0) {
      throw ConfigError(file, line, 0, "intent '" + name + "' is listed twice");
    }
    d.intents.push_back(name);
    d.intent_lines[name] = line;
  }
  for (const auto& [name, line] : NameList(file, entities, "entities")) d.entities.push_back(name);

  if (responses.IsDefined() && !responses.IsNull() && !responses.IsMap())
    throw YamlError(file, responses, "'responses' must map utter_* names to texts");
  d.responses_line = LineOf(responses);
  for (const auto& kv : responses) {
    const std::string name = ScalarOrThrow(file, kv.first, "a response name");
    if (name.rfind("utter_", 0) != 0) {
      throw YamlError(file, kv.first, "response '" + name + "' must be named utter_*");
    }
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      throw YamlError(file, kv.first,
                      "response '" + name + "' must be a list of '- text:' entries");
    }
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < kv.second.size(); ++i) {
      YamlMap variant(kv.second[i], file, "responses." + name + "[" + std::to_string(i) + "]");
      // Rich responses of a lab's domain: accepted, the dressing dialogue speaks text only.
      bool rich = false;
      for (const char* other : {"custom", "image", "attachment"}) rich = rich || variant.Has(other);
      for (const char* other : {"buttons", "custom", "image", "attachment", "condition", "channel",
                                "metadata", "quick_replies", "elements", "id"}) {
        variant.Node(other);
      }
      if (rich && !variant.Has("text")) {
        variant.Finish();
        continue;
      }
      const YAML::Node t = variant.Required("text");
      variant.Finish();
      const std::string s = ScalarOrThrow(file, t, "'text'");
      if (Trim(s).empty()) throw YamlError(file, t, "response '" + name + "' has an empty text");
      texts.push_back(s);
    }
    d.responses[name] = std::move(texts);
    d.response_lines[name] = LineOf(kv.first);
  }

  if (actions.IsDefined() && !actions.IsNull()) {
    if (!actions.IsSequence()) throw YamlError(file, actions, "'actions' must be a list of names");
    for (const YAML::Node& n : actions) {
      const std::string name = ScalarOrThrow(file, n, "an action name");
      if (name.rfind("utter_", 0) == 0 && d.responses.count(name) == 0) {
        throw YamlError(file, n, "action '" + name + "' names a response that 'responses' lacks");
      }
      d.actions.push_back(name);
    }
  }
  return d;
}

NluConfig ParseNluConfig(const std::string& text, const std::string& file) {
  const YAML::Node root = LoadYamlString(text, file);
  YamlMap top(root, file);
  NluConfig c;
  c.file = file;
  top.String("recipe", "default.v1");
  top.String("assistant_id", "");
  top.Choice("language", "en", {"en"});
  const YAML::Node pipeline = top.Required("pipeline");
  top.Node("policies");  // dialogue policies: the dressing dialogue is fixed in code
  top.Finish();
  if (pipeline.IsNull()) return DefaultNluConfig(file);  // Rasa's empty pipeline: defaults
  if (!pipeline.IsSequence())
    throw YamlError(file, pipeline, "'pipeline' must be a list of components");

  bool tokenizer = false, words = false, chars = false, classifier = false;
  bool other_features = false;  // a Rasa featurizer rad stands in for
  for (std::size_t i = 0; i < pipeline.size(); ++i) {
    YamlMap comp(pipeline[i], file, "pipeline[" + std::to_string(i) + "]");
    const YAML::Node name_node = comp.Required("name");
    const std::string name = ScalarOrThrow(file, name_node, "'name'");
    auto once = [&](bool& flag) {
      if (flag) throw YamlError(file, name_node, "component '" + name + "' appears twice");
      flag = true;
    };
    if (name == "WhitespaceTokenizer") {
      once(tokenizer);
    } else if (name == "CountVectorsFeaturizer") {
      const std::string analyzer = comp.Choice("analyzer", "word", {"word", "char_wb"});
      // Rasa's other options of this featurizer: accepted, rad's counting is fixed.
      for (const char* other :
           {"lowercase", "OOV_token", "OOV_words", "use_shared_vocab", "strip_accents",
            "stop_words", "min_df", "max_df", "max_features"}) {
        comp.Node(other);
      }
      if (analyzer == "word") {
        once(words);
        c.word_min_ngram = comp.Int("min_ngram", 1, 1, 2);
        c.word_max_ngram = comp.Int("max_ngram", 1, c.word_min_ngram, 2);
      } else {
        once(chars);
        c.char_min_ngram = comp.Int("min_ngram", 1, 1, 6);
        c.char_max_ngram = comp.Int("max_ngram", 4, c.char_min_ngram, 6);
      }
    } else if (name == "LinearIntentClassifier") {
      once(classifier);
      c.epochs = comp.Int("epochs", c.epochs, 1, 1000);
      c.learning_rate = comp.Double("learning_rate", c.learning_rate, 1e-6, 10.0);
      c.learning_rate_decay = comp.Double("learning_rate_decay", c.learning_rate_decay, 0.0, 10.0);
      c.l2 = comp.Double("l2", c.l2, 0.0, 1.0);
    } else if (name == "FallbackClassifier") {
      c.fallback_threshold = comp.Double("threshold", c.fallback_threshold, 0.0, 1.0);
      c.ambiguity_threshold = comp.Double("ambiguity_threshold", c.ambiguity_threshold, 0.0, 1.0);
    } else if (name == "OutOfScopeClassifier") {
      c.out_of_scope_gate = true;
      c.out_of_scope_threshold = comp.Double("threshold", c.out_of_scope_threshold, 0.0, 1.0);
      c.out_of_scope_epochs = comp.Int("epochs", c.out_of_scope_epochs, 1, 1000);
    } else if (name == "LinearEntityExtractor") {
      c.entity_extractor = true;
      c.entity_epochs = comp.Int("epochs", c.entity_epochs, 1, 1000);
    } else if (name == "RegexEntityExtractor") {
      c.regex_entities = true;
      comp.Bool("use_lookup_tables", true);  // rad always uses both
      comp.Bool("use_regexes", true);
      comp.Bool("case_sensitive", false);
    } else if (name == "EntitySynonymMapper") {
      c.synonyms = true;
    } else if (IsRasaStandIn(name)) {
      // A lab's Rasa pipeline: rad's own component does the job (see README); options unread.
      if (name == "DIETClassifier" || name == "CRFEntityExtractor") c.entity_extractor = true;
      if (name.find("Tokenizer") != std::string::npos) tokenizer = true;
      if (name.find("Classifier") != std::string::npos) classifier = true;
      if (name.find("Featurizer") != std::string::npos) other_features = true;
      for (const auto& kv : pipeline[i]) comp.Node(kv.first.Scalar());
    } else {
      throw YamlError(file, name_node,
                      "unknown pipeline component '" + name +
                          "'; rad provides WhitespaceTokenizer, CountVectorsFeaturizer, "
                          "LinearIntentClassifier, FallbackClassifier, OutOfScopeClassifier, "
                          "LinearEntityExtractor, RegexEntityExtractor and EntitySynonymMapper, "
                          "and stands in for Rasa's other built-in components");
    }
    comp.Finish();
  }
  if (!tokenizer) throw YamlError(file, pipeline, "the pipeline needs a WhitespaceTokenizer");
  if (!classifier) throw YamlError(file, pipeline, "the pipeline needs a LinearIntentClassifier");
  if (!words && !chars && other_features) return c;  // rad's default n-grams stand in
  if (!words && !chars)
    throw YamlError(file, pipeline, "the pipeline needs a CountVectorsFeaturizer");
  if (!words) c.word_min_ngram = c.word_max_ngram = 0;
  if (!chars) {
    c.char_min_ngram = 1;
    c.char_max_ngram = 0;
  }
  return c;
}

Domain LoadDomainFile(const std::string& path) {
  return ParseDomain(internal::ReadFile(path), path);
}
NluConfig LoadNluConfigFile(const std::string& path) {
  return ParseNluConfig(internal::ReadFile(path), path);
}

void CheckProject(const NluData& nlu, const Domain& domain) {
  for (const NluIntent& intent : nlu.intents) {
    if (domain.intent_lines.count(intent.name) == 0) {
      // The file of a project's data/ folder that holds the intent names itself.
      throw ConfigError(intent.file.empty() ? nlu.file : intent.file, intent.line, intent.column,
                        "intent '" + intent.name + "' is not declared in " + domain.file);
    }
  }
  for (const std::string& name : domain.intents) {
    const bool trained = std::any_of(nlu.intents.begin(), nlu.intents.end(),
                                     [&name](const NluIntent& i) { return i.name == name; });
    if (!trained) {
      throw ConfigError(domain.file, domain.intent_lines.at(name), 0,
                        "intent '" + name + "' has no examples in " + nlu.file);
    }
  }
}

void CheckConsistency(const NluData& nlu, const Domain& domain) {
  CheckProject(nlu, domain);
  for (const char* name : kIntentNames) {
    if (domain.intent_lines.count(name) == 0) {
      throw ConfigError(domain.file, 1, 0,
                        std::string("the dialogue needs intent '") + name + "'; declare it");
    }
  }
  for (const std::string_view name : RequiredResponses()) {
    if (domain.responses.count(std::string(name)) == 0) {
      throw ConfigError(
          domain.file, domain.responses_line, 0,
          "the dialogue needs response '" + std::string(name) + "', which is missing");
    }
  }
}

DialogueData LoadNluProject(const std::string& dir) {
  DialogueData d{LoadNluData(dir), LoadDomainFile(dir + "/domain.yml"), {}};
  std::error_code ec;
  const std::string config = dir + "/config.yml";
  d.config =
      std::filesystem::exists(config, ec) ? LoadNluConfigFile(config) : DefaultNluConfig(config);
  CheckProject(d.nlu, d.domain);
  return d;
}

DialogueData LoadDialogueData(const std::string& dir) {
  DialogueData d = LoadNluProject(dir);
  CheckConsistency(d.nlu, d.domain);
  return d;
}

}  // namespace rad::dialogue
