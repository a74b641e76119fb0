// One declaration per configuration section: each field's key, member, unit, range, default (read
// from the struct) and a one-line meaning. The table drives the strict parsing (YamlMap's rules
// and file:line:column errors), the resolved YAML written next to every result, and the key
// tables in the READMEs, so a tunable is spelled out once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rad/common/yaml_reader.h"

namespace rad {

// One row of a README key table.
struct FieldDoc {
  std::string key;  // dotted for nested sections, `list[].key` for list items
  std::string unit;
  std::string range;
  std::string default_value;
  std::string doc;
};

// How fixed-length lists are written back: block (one item a line) or flow (`[a, b, c]`).
enum class SeqStyle : std::uint8_t { kBlock, kFlow };

// The shortest text that reads back as `v` ("0.06", "1e-08", "300").
std::string ShortestNumber(double v);
// "[lo, hi]", with "any" for an unbounded side.
std::string RangeText(double lo, double hi);
// The markdown key table of `rows`.
std::string FieldsMarkdown(const std::vector<FieldDoc>& rows);
// `text` with each block between "<!-- fields: NAME -->" and "<!-- /fields -->" replaced by
// blocks.at(NAME). Names found in the text but not in `blocks` go to `unknown`.
std::string ReplaceFieldBlocks(const std::string& text,
                               const std::map<std::string, std::string>& blocks,
                               std::vector<std::string>* unknown);

template <typename S>
class FieldTable {
 public:
  // Reads the field from the map into the struct (the struct's value is the fallback).
  using Reader = std::function<void(YamlMap&, S&)>;
  // Writes the field's key into the mapping node.
  using Writer = std::function<void(YAML::Node&, const S&, SeqStyle)>;
  // Appends the field's README rows (nested sections append several) under a key prefix.
  using Documenter = std::function<void(const S&, const std::string&, std::vector<FieldDoc>*)>;
  // A rule over the section's fields, after they are read and before unknown keys are rejected.
  using Rule = std::function<void(S&, YamlMap&)>;

  struct Field {
    std::string key;
    Reader read;
    Writer write;
    Documenter document;
  };

  FieldTable& Double(const std::string& key, double S::*member, double lo, double hi,
                     const std::string& unit, const std::string& doc) {
    return Add(
        key, [=](YamlMap& m, S& s) { s.*member = m.Double(key, s.*member, lo, hi); },
        [=](YAML::Node& n, const S& s, SeqStyle) { n[key] = s.*member; },
        Row(key, unit, RangeText(lo, hi), doc,
            [=](const S& s) { return ShortestNumber(s.*member); }));
  }

  // Any integer member (int, std::uint64_t seeds), read as an int in [lo, hi].
  template <typename I>
  FieldTable& Int(const std::string& key, I S::*member, int lo, int hi, const std::string& unit,
                  const std::string& doc) {
    return Add(
        key,
        [=](YamlMap& m, S& s) {
          s.*member = static_cast<I>(m.Int(key, static_cast<int>(s.*member), lo, hi));
        },
        [=](YAML::Node& n, const S& s, SeqStyle) { n[key] = s.*member; },
        Row(key, unit, IntRange(lo, hi), doc,
            [=](const S& s) { return std::to_string(s.*member); }));
  }

  FieldTable& Bool(const std::string& key, bool S::*member, const std::string& doc) {
    return Add(
        key, [=](YamlMap& m, S& s) { s.*member = m.Bool(key, s.*member); },
        [=](YAML::Node& n, const S& s, SeqStyle) { n[key] = s.*member; },
        Row(key, "", "true, false", doc,
            [=](const S& s) { return std::string(s.*member ? "true" : "false"); }));
  }

  FieldTable& String(const std::string& key, std::string S::*member, const std::string& doc) {
    return Add(
        key, [=](YamlMap& m, S& s) { s.*member = m.String(key, s.*member); },
        [=](YAML::Node& n, const S& s, SeqStyle) { n[key] = s.*member; },
        Row(key, "", "text", doc, [=](const S& s) { return s.*member; }));
  }

  // A text member that must be one of `choices`.
  FieldTable& Choice(const std::string& key, std::string S::*member,
                     const std::vector<std::string>& choices, const std::string& doc) {
    return Add(
        key, [=](YamlMap& m, S& s) { s.*member = m.Choice(key, s.*member, choices); },
        [=](YAML::Node& n, const S& s, SeqStyle) { n[key] = s.*member; },
        Row(key, "", Join(choices), doc, [=](const S& s) { return s.*member; }));
  }

  // An enum member written as one of the names in `names` (name, value).
  template <typename E>
  FieldTable& Choice(const std::string& key, E S::*member,
                     const std::vector<std::pair<std::string, E>>& names, const std::string& doc) {
    std::vector<std::string> choices;
    choices.reserve(names.size());
    for (const auto& [name, value] : names) choices.push_back(name);
    auto name_of = [names](E e) {
      for (const auto& [name, value] : names) {
        if (value == e) return name;
      }
      return names.front().first;
    };
    return Add(
        key,
        [=](YamlMap& m, S& s) {
          const std::string v = m.Choice(key, name_of(s.*member), choices);
          for (const auto& [name, value] : names) {
            if (name == v) s.*member = value;
          }
        },
        [=](YAML::Node& n, const S& s, SeqStyle) { n[key] = name_of(s.*member); },
        Row(key, "", Join(choices), doc, [=](const S& s) { return name_of(s.*member); }));
  }

  // A fixed-length list of numbers, each in [lo, hi].
  template <std::size_t N>
  FieldTable& Doubles(const std::string& key, std::array<double, N> S::*member, double lo,
                      double hi, const std::string& unit, const std::string& doc) {
    return Add(
        key,
        [=](YamlMap& m, S& s) {
          const auto& d = s.*member;
          const std::vector<double> v = m.Doubles(key, {d.begin(), d.end()}, N, lo, hi);
          for (std::size_t i = 0; i < N; ++i) (s.*member)[i] = v[i];
        },
        [=](YAML::Node& n, const S& s, SeqStyle style) {
          const auto& a = s.*member;
          YAML::Node v(std::vector<double>(a.begin(), a.end()));
          if (style == SeqStyle::kFlow) v.SetStyle(YAML::EmitterStyle::Flow);
          n[key] = v;
        },
        Row(key, unit, std::to_string(N) + " x " + RangeText(lo, hi), doc, [=](const S& s) {
          std::string out;
          for (double x : s.*member) out += (out.empty() ? "" : ", ") + ShortestNumber(x);
          return "[" + out + "]";
        }));
  }

  // A nested mapping read by its own table (absent: the member keeps its defaults).
  template <typename T>
  FieldTable& Section(const std::string& key, T S::*member, const FieldTable<T>& table) {
    return Add(
        key,
        [=](YamlMap& m, S& s) {
          YamlMap sub = m.Map(key);
          table.Read(sub, &(s.*member));
        },
        [=](YAML::Node& n, const S& s, SeqStyle style) { n[key] = table.ToYaml(s.*member, style); },
        [=](const S& s, const std::string& prefix, std::vector<FieldDoc>* rows) {
          table.Document(s.*member, prefix + key + ".", rows);
        });
  }

  // The fields of a member struct at this level (flat keys, nested members).
  template <typename T>
  FieldTable& Inline(T S::*member, const FieldTable<T>& table) {
    for (const auto& f : table.fields()) {
      Add(
          f.key, [=](YamlMap& m, S& s) { f.read(m, s.*member); },
          [=](YAML::Node& n, const S& s, SeqStyle style) { f.write(n, s.*member, style); },
          [=](const S& s, const std::string& prefix, std::vector<FieldDoc>* rows) {
            f.document(s.*member, prefix, rows);
          });
    }
    return *this;
  }

  // A list of mappings, each read by `table` from T{} (present: replaces the member's list).
  // `each` checks one item against the whole struct as it is read (may be empty).
  template <typename T>
  FieldTable& List(
      const std::string& key, std::vector<T> S::*member, const FieldTable<T>& table,
      const std::string& doc,
      std::type_identity_t<std::function<void(const S&, const T&, const YamlMap&)>> each = {}) {
    return Add(
        key,
        [=](YamlMap& m, S& s) {
          const YAML::Node list = m.Node(key);
          if (!list.IsDefined() || list.IsNull()) return;
          if (!list.IsSequence()) {
            throw m.ErrorAt(list, "'" + m.KeyPath(key) + "' must be a list of mappings");
          }
          (s.*member).clear();
          for (std::size_t i = 0; i < list.size(); ++i) {
            YamlMap item(list[i], m.file(), m.KeyPath(key) + "[" + std::to_string(i) + "]");
            T t{};
            table.Read(item, &t);
            if (each) each(s, t, item);
            (s.*member).push_back(std::move(t));
          }
        },
        [=](YAML::Node& n, const S& s, SeqStyle style) {
          YAML::Node list(YAML::NodeType::Sequence);
          for (const T& t : s.*member) list.push_back(table.ToYaml(t, style));
          n[key] = list;
        },
        [=](const S& s, const std::string& prefix, std::vector<FieldDoc>* rows) {
          rows->push_back(
              {prefix + key, "", "list", std::to_string((s.*member).size()) + " items", doc});
          table.Document(T{}, prefix + key + "[].", rows);
        });
  }

  // A field with its own reading and writing (a format the kinds above do not cover).
  FieldTable& Custom(const std::string& key, const std::string& unit, const std::string& range,
                     const std::string& doc, Reader read,
                     std::function<YAML::Node(const S&, SeqStyle)> write,
                     std::function<std::string(const S&)> default_text) {
    return Add(
        key, std::move(read),
        [=](YAML::Node& n, const S& s, SeqStyle style) { n[key] = write(s, style); },
        Row(key, unit, range, doc, std::move(default_text)));
  }

  // The field added last is written back only when `keep` holds (it reads as before).
  FieldTable& WrittenIf(std::function<bool(const S&)> keep) {
    Writer write = fields_.back().write;
    fields_.back().write = [=](YAML::Node& n, const S& s, SeqStyle style) {
      if (keep(s)) write(n, s, style);
    };
    return *this;
  }

  // A rule checked once the section's fields are read, before unknown keys are rejected.
  FieldTable& Check(Rule rule) {
    rules_.push_back(std::move(rule));
    return *this;
  }

  // Reads every field, applies the rules and rejects unknown keys. @throws ConfigError.
  void Read(YamlMap& map, S* s) const {
    ReadFields(map, s);
    map.Finish();
  }
  // As Read, without rejecting unknown keys (the caller reads more keys from `map`).
  void ReadFields(YamlMap& map, S* s) const {
    for (const Field& f : fields_) f.read(map, *s);
    for (const Rule& r : rules_) r(*s, map);
  }
  // The section as a mapping, keys in declaration order, readable back by Read.
  [[nodiscard]] YAML::Node ToYaml(const S& s, SeqStyle style = SeqStyle::kBlock) const {
    YAML::Node n(YAML::NodeType::Map);
    for (const Field& f : fields_) f.write(n, s, style);
    return n;
  }
  void Document(const S& defaults, const std::string& prefix, std::vector<FieldDoc>* rows) const {
    for (const Field& f : fields_) f.document(defaults, prefix, rows);
  }
  // The README key table, defaults taken from `defaults`.
  [[nodiscard]] std::string Markdown(const S& defaults = S{}) const {
    std::vector<FieldDoc> rows;
    Document(defaults, "", &rows);
    return FieldsMarkdown(rows);
  }
  [[nodiscard]] const std::vector<Field>& fields() const { return fields_; }

 private:
  FieldTable& Add(const std::string& key, Reader read, Writer write, Documenter document) {
    fields_.push_back({key, std::move(read), std::move(write), std::move(document)});
    return *this;
  }
  static Documenter Row(const std::string& key, const std::string& unit, const std::string& range,
                        const std::string& doc, std::function<std::string(const S&)> value) {
    return [=](const S& s, const std::string& prefix, std::vector<FieldDoc>* rows) {
      rows->push_back({prefix + key, unit, range, value(s), doc});
    };
  }
  static std::string Join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
    return out;
  }
  static std::string IntRange(int lo, int hi) {
    const auto side = [](int v, bool low) {
      const bool unbounded =
          low ? v == std::numeric_limits<int>::min() : v == std::numeric_limits<int>::max();
      return unbounded ? std::string("any") : std::to_string(v);
    };
    // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "[" + std::string&&.
    std::string out = "[";
    out += side(lo, true);
    out += ", ";
    out += side(hi, false);
    out += "]";
    return out;
  }

  std::vector<Field> fields_;
  std::vector<Rule> rules_;
};

}  // namespace rad
