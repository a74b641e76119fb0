// nlu.yml: intents with examples (entity annotations in both of Rasa's forms), synonym, regex and
// lookup entries; and a project's data/ folder of such files.
#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "data_util.h"
#include "rad/dialogue/text.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {
namespace {

using internal::LineOf;
using internal::ScalarOrThrow;
using internal::Trim;

// Where an annotation went wrong: byte offset into the example and why.
struct AnnotationError {
  std::size_t at = 0;
  std::string why;
};

// Strips `[text](entity)`, `[text](entity:value)` and `[text]{"entity": ..., "value": ...,
// "role": ..., "group": ...}` from `ex`, filling `plain` and `entities`. A '[' not followed by such
// a closing part is kept as text, as Rasa does. @returns false and fills `err` on a broken one.
bool ParseAnnotations(std::string_view ex, std::string* plain, std::vector<NluEntity>* entities,
                      AnnotationError* err) {
  plain->clear();
  std::size_t i = 0;
  while (i < ex.size()) {
    const std::size_t open = ex.find('[', i);
    const std::size_t close = open == std::string_view::npos ? open : ex.find(']', open);
    const bool annotated = close != std::string_view::npos && close + 1 < ex.size() &&
                           (ex[close + 1] == '(' || ex[close + 1] == '{');
    if (!annotated) {
      if (open == std::string_view::npos) {
        plain->append(ex.substr(i));
        break;
      }
      plain->append(ex.substr(i, open + 1 - i));
      i = open + 1;
      continue;
    }
    plain->append(ex.substr(i, open - i));
    const std::string_view text = ex.substr(open + 1, close - open - 1);
    if (Trim(text).empty()) {
      *err = {open, "an entity annotation must mark some text: '[]' is empty"};
      return false;
    }
    NluEntity e;
    e.start = plain->size();
    plain->append(text);
    e.end = plain->size();
    e.value = std::string(text);
    const char closer = ex[close + 1] == '(' ? ')' : '}';
    const std::size_t stop = ex.find(closer, close + 2);
    if (stop == std::string_view::npos) {
      *err = {close + 1, std::string("the entity annotation is not closed with '") + closer + "'"};
      return false;
    }
    const std::string_view body = ex.substr(close + 2, stop - close - 2);
    if (closer == ')') {
      const std::size_t colon = body.find(':');
      e.entity = Trim(body.substr(0, colon));
      if (colon != std::string_view::npos) e.value = Trim(body.substr(colon + 1));
    } else {
      const nlohmann::json j = nlohmann::json::parse(std::string("{") + std::string(body) + "}",
                                                     nullptr, /*allow_exceptions=*/false);
      if (!j.is_object() || !j.contains("entity") || !j["entity"].is_string()) {
        *err = {close + 1, "the entity annotation must be a JSON object with an \"entity\" text"};
        return false;
      }
      for (const auto& [key, v] : j.items()) {
        if (key != "entity" && key != "value" && key != "role" && key != "group") {
          *err = {close + 1, "unknown key '" + key +
                                 "' in the entity annotation (known: entity, value, role, group)"};
          return false;
        }
        if (!v.is_string()) {
          *err = {close + 1, "'" + key + "' in the entity annotation must be a text"};
          return false;
        }
      }
      e.entity = j["entity"].get<std::string>();
      if (j.contains("value")) e.value = j["value"].get<std::string>();
      if (j.contains("role")) e.role = j["role"].get<std::string>();
      if (j.contains("group")) e.group = j["group"].get<std::string>();
    }
    if (e.entity.empty() || e.value.empty()) {
      *err = {close + 1, "the entity annotation needs an entity name and a value"};
      return false;
    }
    entities->push_back(std::move(e));
    i = stop + 1;
  }
  return true;
}

// The lines of an `examples` value: a block of `- ` lines, or a list of `- text:` maps.
struct RawExample {
  std::string text;
  int line;
  int column;  // of the text's first character (1-based; 0 when unknown)
};

std::vector<RawExample> ExampleLines(const std::string& file, const YAML::Node& examples,
                                     const std::vector<std::string_view>& file_lines,
                                     const std::string& owner) {
  std::vector<RawExample> out;
  if (examples.IsSequence()) {
    for (std::size_t k = 0; k < examples.size(); ++k) {
      YamlMap item(examples[k], file, owner + ".examples[" + std::to_string(k) + "]");
      const YAML::Node t = item.Required("text");
      item.Node("metadata");  // Rasa allows it; nothing in it is used
      item.Finish();
      out.push_back({Trim(ScalarOrThrow(file, t, "'text'")), LineOf(t), t.Mark().column + 1});
    }
    return out;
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
    // The column comes from the file's own line: the block's indentation is gone from `raw`.
    const auto idx = static_cast<std::size_t>(line - 1);
    const std::size_t dash = idx < file_lines.size() ? file_lines[idx].find(t) : std::string::npos;
    const int dash_col = dash == std::string::npos ? 1 : static_cast<int>(dash) + 1;
    if (t.rfind("- ", 0) != 0 && t != "-") {
      std::string why = owner;
      why += ": an example line must start with '- ', found '" + t + "'";
      throw ConfigError(file, line, dash_col, why);
    }
    const std::string ex = Trim(std::string_view(t).substr(1));
    const std::size_t lead = t.find_first_not_of(" \t", 1);  // where the text starts after '-'
    out.push_back({ex, line, dash_col + static_cast<int>(lead == std::string::npos ? 0 : lead)});
  }
  return out;
}

std::vector<std::string_view> SplitLines(const std::string& text) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.emplace_back(text.data() + start, end - start);
    start = end + 1;
  }
  return out;
}

// Examples seen so far (normalised text -> intent and place), to refuse one example under two
// intents across all files of a project.
using SeenExamples = std::map<std::string, std::pair<std::string, std::string>>;

void ParseNluInto(const std::string& text, const std::string& file, bool allow_no_nlu,
                  NluData* data, SeenExamples* seen) {
  const YAML::Node root = LoadYamlString(text, file);
  YamlMap top(root, file);
  internal::CheckVersion(top);
  // Dialogue training data a project may keep in the same files: not used by the NLU.
  for (const char* other : {"stories", "rules", "responses", "test_stories"}) top.Node(other);
  const YAML::Node list = allow_no_nlu ? top.Node("nlu") : top.Required("nlu");
  top.Finish();
  if (allow_no_nlu && (!list.IsDefined() || list.IsNull())) return;
  if (!list.IsSequence()) {
    throw YamlError(file, list,
                    "'nlu' must be a list of '- intent:', '- synonym:', '- regex:' or "
                    "'- lookup:' entries");
  }
  const std::vector<std::string_view> file_lines = SplitLines(text);
  std::vector<std::string> intents_here;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string where = "nlu[" + std::to_string(i) + "]";
    YamlMap item(entry, file, where);
    const char* kind = nullptr;
    for (const char* k : {"intent", "synonym", "regex", "lookup"}) {
      if (item.Has(k)) {
        if (kind != nullptr) {
          throw item.ErrorAt(entry[k], std::string("an entry is one of intent, synonym, regex or "
                                                   "lookup, not both '") +
                                           kind + "' and '" + k + "'");
        }
        kind = k;
      }
    }
    if (kind == nullptr) item.Required("intent");  // names the missing key
    const YAML::Node name = item.Node(kind);
    const std::string label = ScalarOrThrow(file, name, std::string("the ") + kind + " name");
    if (Trim(label).empty()) throw YamlError(file, name, std::string("empty ") + kind + " name");
    const YAML::Node examples = item.Node("examples");
    item.Node("metadata");  // Rasa allows it; nothing in it is used
    item.Finish();
    const std::string owner = std::string(kind) + " '" + label + "'";
    if (!examples.IsDefined() || examples.IsNull()) {
      throw YamlError(file, name, owner + " has no examples");
    }
    const std::vector<RawExample> lines = ExampleLines(file, examples, file_lines, owner);
    if (lines.empty()) throw YamlError(file, name, owner + " has no examples");

    if (std::string_view(kind) != "intent") {
      NluPatternSet set{label, LineOf(name), {}};
      for (const RawExample& r : lines) {
        if (r.text.empty()) throw ConfigError(file, r.line, r.column, owner + ": empty example");
        if (std::string_view(kind) == "synonym") {
          data->synonyms[AsciiLower(r.text)] = label;
          continue;
        }
        if (std::string_view(kind) == "regex") {
          try {
            const std::regex compiled(r.text, std::regex::ECMAScript);
          } catch (const std::regex_error& e) {
            throw ConfigError(
                file, r.line, r.column,
                owner + ": '" + r.text + "' is not a valid regular expression (" + e.what() + ")");
          }
        }
        set.items.push_back(r.text);
      }
      if (std::string_view(kind) != "synonym") {
        (std::string_view(kind) == "regex" ? data->regexes : data->lookups)
            .push_back(std::move(set));
      }
      continue;
    }

    if (std::find(intents_here.begin(), intents_here.end(), label) != intents_here.end()) {
      const NluIntent* prev = data->Find(label);
      throw YamlError(file, name,
                      "intent '" + label + "' is listed twice (first at line " +
                          std::to_string(prev != nullptr ? prev->line : 0) + ")");
    }
    intents_here.push_back(label);
    // The same intent in several files of a project is one intent: examples are appended.
    auto found = std::find_if(data->intents.begin(), data->intents.end(),
                              [&label](const NluIntent& n) { return n.name == label; });
    NluIntent* intent = found == data->intents.end() ? nullptr : &*found;
    if (intent == nullptr) {
      data->intents.push_back({label, LineOf(name), name.Mark().column + 1, file, {}});
      intent = &data->intents.back();
    }
    for (const RawExample& r : lines) {
      if (r.text.empty()) {
        throw ConfigError(file, r.line, r.column, "intent '" + label + "': empty example");
      }
      NluExample ex;
      ex.line = r.line;
      AnnotationError err;
      if (!ParseAnnotations(r.text, &ex.text, &ex.entities, &err)) {
        throw ConfigError(file, r.line, r.column + static_cast<int>(err.at),
                          "intent '" + label + "': " + err.why);
      }
      const std::string key = Normalise(ex.text);
      if (key.empty()) {
        throw ConfigError(file, r.line, r.column,
                          "intent '" + label + "': example '" + r.text + "' has no words");
      }
      const std::string place = file + ":" + std::to_string(r.line);
      const auto [it, fresh] = seen->emplace(key, std::make_pair(label, place));
      if (!fresh && it->second.first != label) {
        throw ConfigError(file, r.line, r.column,
                          "example '" + r.text + "' of intent '" + label +
                              "' is also an example of '" + it->second.first + "' (" +
                              it->second.second + ")");
      }
      // An annotated value other than the text is a synonym, as in Rasa.
      for (const NluEntity& e : ex.entities) {
        const std::string surface = AsciiLower(ex.text.substr(e.start, e.end - e.start));
        if (surface != AsciiLower(e.value)) data->synonyms[surface] = e.value;
      }
      intent->examples.push_back(std::move(ex));
    }
  }
}

}  // namespace

std::size_t NluData::NumExamples() const {
  std::size_t n = 0;
  for (const NluIntent& i : intents) n += i.examples.size();
  return n;
}

const NluIntent* NluData::Find(std::string_view intent) const {
  for (const NluIntent& i : intents) {
    if (i.name == intent) return &i;
  }
  return nullptr;
}

NluData ParseNlu(const std::string& text, const std::string& file, bool allow_no_nlu) {
  NluData data;
  data.file = file;
  SeenExamples seen;
  ParseNluInto(text, file, allow_no_nlu, &data, &seen);
  if (data.intents.empty() && !allow_no_nlu) {
    const YAML::Node root = LoadYamlString(text, file);
    throw YamlError(file, root["nlu"], "'nlu' lists no intents");
  }
  return data;
}

NluData LoadNluFile(const std::string& path) { return ParseNlu(internal::ReadFile(path), path); }

NluData LoadNluData(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string single = dir + "/nlu.yml";
  std::error_code ec;
  if (fs::is_regular_file(single, ec) || !fs::is_directory(dir + "/data", ec)) {
    return LoadNluFile(single);  // names nlu.yml when neither exists
  }
  std::vector<std::string> files;
  for (fs::recursive_directory_iterator it(dir + "/data", ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file() && (ext == ".yml" || ext == ".yaml")) {
      files.push_back(it->path().string());
    }
  }
  std::sort(files.begin(), files.end());
  NluData data;
  data.file = dir + "/data";
  SeenExamples seen;
  for (const std::string& f : files) {
    ParseNluInto(internal::ReadFile(f), f, /*allow_no_nlu=*/true, &data, &seen);
  }
  if (data.intents.empty()) {
    throw ConfigError(data.file, 0, 0, "no file in the folder has an 'nlu:' list with intents");
  }
  return data;
}

}  // namespace rad::dialogue
