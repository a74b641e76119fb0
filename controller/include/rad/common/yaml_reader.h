// Strict reading of YAML input: every key is checked for type and range, unknown keys are
// rejected, and every error names file, line and column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "rad/common/config_error.h"

namespace rad {

// Parses the file at `path`. @throws ConfigError for a missing, unreadable, empty, binary or
// malformed file.
YAML::Node LoadYamlFile(const std::string& path);
// Parses `text`; `source_name` stands for the file in messages. @throws ConfigError.
YAML::Node LoadYamlString(const std::string& text, const std::string& source_name);

// Deep merge: `over`'s mappings key by key into `base`'s, anything else replaced; a null or
// missing `over` keeps `base`. Both are left unchanged.
YAML::Node MergeYaml(const YAML::Node& base, const YAML::Node& over);

// An error located at `node` in `file`.
ConfigError YamlError(const std::string& file, const YAML::Node& node, const std::string& what);

// A YAML mapping read key by key. Keys never asked for are unknown: `Finish()` rejects them.
class YamlMap {
 public:
  // @throws ConfigError when `node` is not a mapping (a null node reads as an empty map).
  YamlMap(const YAML::Node& node, std::string file, std::string path = "");

  [[nodiscard]] bool Has(const std::string& key) const;
  // Scalars; the value, when present, must parse and lie in [lo, hi].
  double Double(const std::string& key, double fallback,
                double lo = -std::numeric_limits<double>::max(),
                double hi = std::numeric_limits<double>::max());
  int Int(const std::string& key, int fallback, int lo = std::numeric_limits<int>::min(),
          int hi = std::numeric_limits<int>::max());
  bool Bool(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  // A string that must be one of `choices`.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  // A fixed-length list of numbers, each in [lo, hi].
  std::vector<double> Doubles(const std::string& key, const std::vector<double>& fallback,
                              std::size_t length, double lo = -std::numeric_limits<double>::max(),
                              double hi = std::numeric_limits<double>::max());
  // A required key: @throws ConfigError when absent.
  YAML::Node Required(const std::string& key);
  // A nested mapping (absent: an empty one).
  YamlMap Map(const std::string& key);
  // The raw node of `key` (marks it as known); null when absent.
  YAML::Node Node(const std::string& key);

  // @throws ConfigError for the first key that was never asked for, listing the known ones.
  void Finish() const;

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] ConfigError ErrorAt(const YAML::Node& at, const std::string& what) const;
  [[nodiscard]] std::string KeyPath(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> known_;
};

}  // namespace rad
