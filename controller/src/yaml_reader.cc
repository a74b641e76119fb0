#include "rad/common/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rad {
namespace {

// yaml-cpp marks are 0-based; a default mark has line -1.
int Line(const YAML::Mark& m) { return m.line >= 0 ? m.line + 1 : 0; }
int Column(const YAML::Mark& m) { return m.column >= 0 ? m.column + 1 : 0; }

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

// Length of the UTF-8 sequence starting at text[i], or 0 when it is malformed (overlong forms,
// surrogates and code points above U+10FFFF included).
std::size_t Utf8Length(const std::string& text, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  if (c < 0xC2 || c > 0xF4) return 0;  // continuation byte, overlong lead or beyond U+10FFFF
  const std::size_t n = c <= 0xDF ? 2 : (c <= 0xEF ? 3 : 4);
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
  }
  if (c == 0xE0 && b(1) < 0xA0) return 0;  // overlong
  if (c == 0xED && b(1) > 0x9F) return 0;  // surrogate
  if (c == 0xF0 && b(1) < 0x90) return 0;  // overlong
  if (c == 0xF4 && b(1) > 0x8F) return 0;  // above U+10FFFF
  return n;
}

// YAML text is printable UTF-8 (tab and line breaks allowed): anything else is binary data.
void CheckText(const std::string& text, const std::string& source_name) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = Utf8Length(text, i);
    if (n == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      throw ConfigError(source_name, line, column,
                        "binary data, not a YAML text file (byte " + std::to_string(c) +
                            " is not printable UTF-8)");
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

}  // namespace

YAML::Node LoadYamlString(const std::string& text, const std::string& source_name) {
  CheckText(text, source_name);
  try {
    YAML::Node node = YAML::Load(text);
    if (!node.IsDefined() || node.IsNull()) {
      throw ConfigError(source_name, 1, 1, "the file is empty (expected a YAML mapping)");
    }
    return node;
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name, Line(e.mark), Column(e.mark), "malformed YAML: " + e.msg);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path, 0, 0, "is a folder, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "cannot open the file (does it exist, is it readable?)");
  std::ostringstream text;
  text << in.rdbuf();
  return LoadYamlString(text.str(), path);
}

ConfigError YamlError(const std::string& file, const YAML::Node& node, const std::string& what) {
  const YAML::Mark m = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  return {file, Line(m), Column(m), what};
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ErrorAt(node_, (path_.empty() ? std::string("the document") : "'" + path_ + "'") +
                             " must be a mapping of keys to values, found " + Describe(node_));
  }
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

ConfigError YamlMap::ErrorAt(const YAML::Node& at, const std::string& what) const {
  return YamlError(file_, at.IsDefined() ? at : node_, what);
}

bool YamlMap::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlMap::Node(const std::string& key) {
  known_.insert(key);
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

YAML::Node YamlMap::Required(const std::string& key) {
  YAML::Node n = Node(key);
  if (!n.IsDefined() || n.IsNull()) {
    throw ErrorAt(node_, "missing required key '" + KeyPath(key) + "'");
  }
  return n;
}

double YamlMap::Double(const std::string& key, double fallback, double lo, double hi) {
  YAML::Node n = Node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    throw ErrorAt(n, "'" + KeyPath(key) + "' must be a finite number, found " + Describe(n));
  }
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "'" << KeyPath(key) << "' = " << v << " is out of range [" << lo << ", " << hi << "]";
    throw ErrorAt(n, msg.str());
  }
  return v;
}

int YamlMap::Int(const std::string& key, int fallback, int lo, int hi) {
  YAML::Node n = Node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    throw ErrorAt(n, "'" + KeyPath(key) + "' must be a whole number, found " + Describe(n));
  }
  if (v < lo || v > hi) {
    throw ErrorAt(n, "'" + KeyPath(key) + "' = " + std::to_string(v) + " is out of range [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

bool YamlMap::Bool(const std::string& key, bool fallback) {
  YAML::Node n = Node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    throw ErrorAt(n, "'" + KeyPath(key) + "' must be true or false, found " + Describe(n));
  }
  return v;
}

std::string YamlMap::String(const std::string& key, const std::string& fallback) {
  YAML::Node n = Node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) {
    throw ErrorAt(n, "'" + KeyPath(key) + "' must be text, found " + Describe(n));
  }
  return n.Scalar();
}

std::string YamlMap::Choice(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& choices) {
  std::string v = String(key, fallback);
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw ErrorAt(Node(key), "'" + KeyPath(key) + "' = '" + v + "' is not one of: " + list);
}

std::vector<double> YamlMap::Doubles(const std::string& key, const std::vector<double>& fallback,
                                     std::size_t length, double lo, double hi) {
  YAML::Node n = Node(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsSequence() || n.size() != length) {
    throw ErrorAt(n, "'" + KeyPath(key) + "' must be a list of " + std::to_string(length) +
                         " numbers, found " + Describe(n));
  }
  std::vector<double> out;
  out.reserve(length);
  for (std::size_t i = 0; i < length; ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v)) {
      throw ErrorAt(n[i], "'" + KeyPath(key) + "[" + std::to_string(i) +
                              "]' must be a finite number, found " + Describe(n[i]));
    }
    if (v < lo || v > hi) {
      std::ostringstream msg;
      msg << "'" << KeyPath(key) << "[" << i << "]' = " << v << " is out of range [" << lo << ", "
          << hi << "]";
      throw ErrorAt(n[i], msg.str());
    }
    out.push_back(v);
  }
  return out;
}

YamlMap YamlMap::Map(const std::string& key) { return {Node(key), file_, KeyPath(key)}; }

void YamlMap::Finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (known_.count(key) == 0) {
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      throw YamlError(file_, kv.first,
                      "unknown key '" + KeyPath(key) + "'" +
                          (list.empty() ? std::string() : " (known keys here: " + list + ")"));
    }
  }
}

YAML::Node MergeYaml(const YAML::Node& base, const YAML::Node& over) {
  if (!over.IsDefined() || over.IsNull()) return YAML::Clone(base);
  // A key the base leaves to its default: an invalid node (IsMap would throw).
  if (!base.IsDefined() || !base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    out[key] = MergeYaml(base[key], kv.second);
  }
  return out;
}

}  // namespace rad
