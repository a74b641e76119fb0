// Helpers shared by the Rasa file readers (internal to rad::dialogue).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "rad/common/yaml_reader.h"

namespace rad::dialogue::internal {

inline int LineOf(const YAML::Node& n) {
  return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

inline std::string Trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

inline std::string ScalarOrThrow(const std::string& file, const YAML::Node& n,
                                 const std::string& what) {
  if (!n.IsDefined() || !n.IsScalar()) throw YamlError(file, n, what + " must be a text value");
  return n.Scalar();
}

inline void CheckVersion(YamlMap& top) {
  if (!top.Has("version")) return;
  const std::string v = top.String("version", "3.1");
  if (v.empty() || v[0] != '3') {
    throw top.ErrorAt(top.node()["version"],
                      "version '" + v + "' is not a Rasa 3 format version (use \"3.1\")");
  }
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "cannot open the file (does it exist, is it readable?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rad::dialogue::internal
