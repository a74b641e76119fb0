// Reading a trial set (the set's own keys, the defaults, each trial through its field table)
// and writing it back resolved.
#include "rad/scenarios/scenario.h"

#include <filesystem>
#include <set>
#include <string>
#include <utility>

#include "rad/common/yaml_reader.h"
#include "scenario_schema.h"

namespace rad::scenarios {
TrialSet ParseTrialSet(const YAML::Node& root, const std::string& file) {
  YamlMap top(root, file);
  TrialSet set;
  set.source_file = file;
  const YAML::Node name = top.Required("set");
  set.name = top.String("set", "");
  if (!detail::ValidName(set.name)) {
    throw top.ErrorAt(name, "'set' must be a name of letters, digits, '_' or '-'");
  }
  set.description = top.String("description", "");
  set.controller_yaml = top.Node("controller");
  YamlMap controller_map(set.controller_yaml, file, "controller");
  const ControllerConfig controller = ParseControllerConfig(controller_map);
  set.sim = top.Node("sim");
  detail::CheckSimOverride(set.sim, file);

  // What every trial starts from: the built-in defaults under the set's `defaults`.
  YamlMap defaults = top.Map("defaults");
  TrialSpec prototype;
  prototype.phrases = DefaultPhrases();
  YamlMap participant = defaults.Map("participant");
  ParticipantFields().Read(participant, &prototype.participant);
  YamlMap phrases = defaults.Map("phrases");
  PhraseFields().Read(phrases, &prototype.phrases);
  SnagSpec snag_defaults;
  YamlMap snag = defaults.Map("snag");
  SnagFields().Read(snag, &snag_defaults);  // no cross rules until a snag is complete
  const FieldTable<TrialSpec> fields = detail::BuildTrialFields(snag_defaults);
  // `defaults.mode` and `defaults.time_limit_s` are read by the trial's own rows (one range).
  for (const auto& f : fields.fields()) {
    if (f.key == "mode" || f.key == "time_limit_s") f.read(defaults, prototype);
  }
  defaults.Finish();

  const YAML::Node trials = top.Required("trials");
  if (!trials.IsSequence() || trials.size() == 0) {
    throw top.ErrorAt(trials, "'trials' must be a non-empty list");
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    YamlMap m(trials[i], file, "trials[" + std::to_string(i) + "]");
    TrialSpec t = prototype;
    t.source_file = file;
    t.source_line = trials[i].Mark().line + 1;
    fields.Read(m, &t);
    if (!ids.insert(t.id).second) {
      throw m.ErrorAt(m.Node("id"), "duplicate trial id '" + t.id + "'");
    }
    t.controller = controller;
    t.controller.snag.strategy = SnagStrategyFor(t.mode);
    t.controller.pain.enabled = PainEnabledFor(t.mode);
    detail::ValidateTrial(t, m);
    set.trials.push_back(std::move(t));
  }
  top.Finish();
  return set;
}

TrialSet ParseTrialSet(const std::string& text, const std::string& source_name) {
  return ParseTrialSet(LoadYamlString(text, source_name), source_name);
}

bool IsAudioPhrase(std::string_view phrase) { return phrase.starts_with(kAudioPhrasePrefix); }

std::string AudioPhrasePath(std::string_view phrase, const std::string& scenario_file) {
  const std::filesystem::path file(std::string(phrase.substr(kAudioPhrasePrefix.size())));
  if (file.is_absolute() || scenario_file.empty()) return file.string();
  return (std::filesystem::path(scenario_file).parent_path() / file).string();
}

TrialSet LoadTrialSet(const std::string& path) {
  TrialSet set = ParseTrialSet(LoadYamlFile(path), path);
  // A recording the participant would say must be there before any trial runs.
  for (const TrialSpec& t : set.trials) {
    for (const auto& [situation, alternatives] : t.phrases) {
      for (const std::string& a : alternatives) {
        if (!IsAudioPhrase(a)) continue;
        const std::string wav = AudioPhrasePath(a, path);
        if (a.size() == kAudioPhrasePrefix.size() || !std::filesystem::is_regular_file(wav)) {
          std::string why = "trial '" + t.id + "', phrase '" + situation;
          why += "': no recording at '" + wav + "'";
          throw ConfigError(path, 0, 0, why);
        }
      }
    }
  }
  return set;
}

YAML::Node ToYaml(const TrialSet& set) {
  YAML::Node n;
  n["set"] = set.name;
  if (!set.description.empty()) n["description"] = set.description;
  if (!set.trials.empty()) n["controller"] = rad::ToYaml(set.trials.front().controller);
  if (set.sim.IsDefined() && !set.sim.IsNull()) n["sim"] = YAML::Clone(set.sim);
  n["trials"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& t : set.trials) n["trials"].push_back(TrialFields().ToYaml(t));
  return n;
}

YAML::Node ResolvedTrialYaml(const TrialSet& set, const TrialSpec& trial) {
  YAML::Node n;
  n["set"] = set.name;
  if (!set.description.empty()) n["description"] = set.description;
  n["controller"] = rad::ToYaml(trial.controller);
  if (set.sim.IsDefined() && !set.sim.IsNull()) n["sim"] = YAML::Clone(set.sim);
  n["trials"].push_back(TrialFields().ToYaml(trial));
  return n;
}

std::string EmitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rad::scenarios
