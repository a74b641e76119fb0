#include "rad/dialogue/training_data.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "rad/common/yaml_reader.h"
#include "rad/dialogue/text.h"

namespace rad::dialogue {
namespace {

int LineOf(const YAML::Node& n) {
  return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

bool IsKnownIntent(const std::string& name) {
  return std::any_of(std::begin(kIntentNames), std::end(kIntentNames),
                     [&name](const char* k) { return name == k; });
}

std::string KnownIntentList() {
  std::string s;
  for (const char* k : kIntentNames) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

std::string Trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::string ScalarOrThrow(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (!n.IsDefined() || !n.IsScalar()) throw YamlError(file, n, what + " must be a text value");
  return n.Scalar();
}

void CheckVersion(YamlMap& top) {
  if (!top.Has("version")) return;
  const std::string v = top.String("version", "3.1");
  if (v.empty() || v[0] != '3') {
    throw top.ErrorAt(top.node()["version"],
                      "version '" + v + "' is not a Rasa 3 format version (use \"3.1\")");
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "cannot open the file (does it exist, is it readable?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::size_t NluData::NumExamples() const {
  std::size_t n = 0;
  for (const NluIntent& i : intents) n += i.examples.size();
  return n;
}

NluData ParseNlu(const std::string& text, const std::string& file) {
  const YAML::Node root = LoadYamlString(text, file);
  YamlMap top(root, file);
  CheckVersion(top);
  const YAML::Node list = top.Required("nlu");
  top.Finish();
  if (!list.IsSequence())
    throw YamlError(file, list, "'nlu' must be a list of '- intent:' entries");

  NluData data;
  data.file = file;
  std::map<std::string, std::string> seen_examples;  // normalised text -> intent
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    YamlMap item(entry, file, "nlu[" + std::to_string(i) + "]");
    for (const char* other : {"synonym", "regex", "lookup"}) {
      if (item.Has(other)) {
        throw item.ErrorAt(entry[other], std::string("'") + other +
                                             "' entries are not supported: rad has no entities");
      }
    }
    NluIntent intent;
    const YAML::Node name = item.Required("intent");
    intent.name = ScalarOrThrow(file, name, "the intent name");
    intent.line = LineOf(name);
    if (!IsKnownIntent(intent.name)) {
      throw YamlError(
          file, name,
          "unknown intent '" + intent.name + "'; the dialogue knows " + KnownIntentList());
    }
    for (const NluIntent& prev : data.intents) {
      if (prev.name == intent.name) {
        throw YamlError(file, name,
                        "intent '" + intent.name + "' is listed twice (first at line " +
                            std::to_string(prev.line) + ")");
      }
    }
    const YAML::Node examples = item.Node("examples");
    item.Node("metadata");  // Rasa allows it; nothing in it is used
    item.Finish();
    if (!examples.IsDefined() || examples.IsNull()) {
      throw YamlError(file, name, "intent '" + intent.name + "' has no examples");
    }
    const std::string block = ScalarOrThrow(file, examples, "'examples'");
    // A block scalar (`examples: |`) starts on the line after its indicator.
    const bool block_scalar = block.find('\n') != std::string::npos;
    int line = LineOf(examples) + (block_scalar ? 1 : 0);
    std::istringstream lines(block);
    std::string raw;
    for (; std::getline(lines, raw); ++line) {
      const std::string t = Trim(raw);
      if (t.empty()) continue;
      if (t.rfind("- ", 0) != 0 && t != "-") {
        throw ConfigError(file, line, 0,
                          "intent '" + intent.name +
                              "': an example line must start with '- ', found '" + t + "'");
      }
      const std::string ex = Trim(std::string_view(t).substr(1));
      if (ex.empty()) {
        throw ConfigError(file, line, 0, "intent '" + intent.name + "': empty example");
      }
      const std::string key = Normalise(ex);
      if (key.empty()) {
        throw ConfigError(file, line, 0,
                          "intent '" + intent.name + "': example '" + ex + "' has no words");
      }
      const auto [it, fresh] = seen_examples.emplace(key, intent.name);
      if (!fresh && it->second != intent.name) {
        throw ConfigError(file, line, 0,
                          "example '" + ex + "' of intent '" + intent.name +
                              "' is also an example of '" + it->second + "'");
      }
      intent.examples.push_back({ex, line});
    }
    if (intent.examples.empty()) {
      throw YamlError(file, name, "intent '" + intent.name + "' has no examples");
    }
    data.intents.push_back(std::move(intent));
  }
  if (data.intents.empty()) throw YamlError(file, list, "'nlu' lists no intents");
  return data;
}

Domain ParseDomain(const std::string& text, const std::string& file) {
  const YAML::Node root = LoadYamlString(text, file);
  YamlMap top(root, file);
  CheckVersion(top);
  Domain d;
  d.file = file;
  const YAML::Node intents = top.Required("intents");
  const YAML::Node entities = top.Node("entities");
  const YAML::Node responses = top.Required("responses");
  const YAML::Node actions = top.Node("actions");
  top.Node("session_config");  // Rasa's session settings: the manager keeps one session
  top.Finish();

  if (!intents.IsSequence()) throw YamlError(file, intents, "'intents' must be a list of names");
  for (const YAML::Node& n : intents) {
    const std::string name = ScalarOrThrow(file, n, "an intent in 'intents'");
    if (!IsKnownIntent(name)) {
      throw YamlError(file, n,
                      "unknown intent '" + name + "'; the dialogue knows " + KnownIntentList());
    }
    if (d.intent_lines.count(name) != 0) {
      throw YamlError(file, n, "intent '" + name + "' is listed twice");
    }
    d.intents.push_back(name);
    d.intent_lines[name] = LineOf(n);
  }
  if (entities.IsDefined() && !entities.IsNull() &&
      !(entities.IsSequence() && entities.size() == 0)) {
    throw YamlError(file, entities, "'entities' must be empty: rad extracts no entities");
  }

  if (!responses.IsMap())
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
  if (!pipeline.IsSequence())
    throw YamlError(file, pipeline, "'pipeline' must be a list of components");

  bool tokenizer = false, words = false, chars = false, classifier = false;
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
    } else {
      throw YamlError(file, name_node,
                      "unknown pipeline component '" + name +
                          "'; rad provides WhitespaceTokenizer, CountVectorsFeaturizer, "
                          "LinearIntentClassifier and FallbackClassifier");
    }
    comp.Finish();
  }
  if (!tokenizer) throw YamlError(file, pipeline, "the pipeline needs a WhitespaceTokenizer");
  if (!classifier) throw YamlError(file, pipeline, "the pipeline needs a LinearIntentClassifier");
  if (!words && !chars)
    throw YamlError(file, pipeline, "the pipeline needs a CountVectorsFeaturizer");
  if (!words) c.word_min_ngram = c.word_max_ngram = 0;
  if (!chars) {
    c.char_min_ngram = 1;
    c.char_max_ngram = 0;
  }
  return c;
}

NluData LoadNluFile(const std::string& path) { return ParseNlu(ReadFile(path), path); }
Domain LoadDomainFile(const std::string& path) { return ParseDomain(ReadFile(path), path); }
NluConfig LoadNluConfigFile(const std::string& path) {
  return ParseNluConfig(ReadFile(path), path);
}

void CheckConsistency(const NluData& nlu, const Domain& domain) {
  for (const NluIntent& intent : nlu.intents) {
    if (domain.intent_lines.count(intent.name) == 0) {
      throw ConfigError(nlu.file, intent.line, 0,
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

DialogueData LoadDialogueData(const std::string& dir) {
  DialogueData d{LoadNluFile(dir + "/nlu.yml"), LoadDomainFile(dir + "/domain.yml"),
                 LoadNluConfigFile(dir + "/config.yml")};
  CheckConsistency(d.nlu, d.domain);
  return d;
}

}  // namespace rad::dialogue
