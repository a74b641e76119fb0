#include "rad/scenarios/run_diff.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "rad/common/config_error.h"
#include "rad/common/field_table.h"
#include "rad/common/yaml_reader.h"

namespace rad::scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadRunJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), 0, 0, "cannot open (is this a run folder?)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw ConfigError(path.string(), 0, 0, std::string("not valid JSON: ") + e.what());
  }
}

// The trial folders of one set: those holding a summary.json.
std::set<std::string> TrialsOf(const fs::path& set_dir) {
  std::set<std::string> trials;
  for (const auto& entry : fs::directory_iterator(set_dir)) {
    if (entry.is_directory() && fs::exists(entry.path() / "summary.json")) {
      trials.insert(entry.path().filename().string());
    }
  }
  return trials;
}

// Sets: the keys of the run's summary.json, each a folder of trials.
std::map<std::string, std::set<std::string>> Layout(const fs::path& run, const json& summary) {
  if (!summary.is_object()) {
    throw ConfigError((run / "summary.json").string(), 0, 0, "expected an object of sets");
  }
  std::map<std::string, std::set<std::string>> sets;
  for (const auto& [name, figures] : summary.items()) {
    const fs::path dir = run / name;
    if (!fs::is_directory(dir)) {
      throw ConfigError(dir.string(), 0, 0, "set '" + name + "' has no folder");
    }
    sets[name] = TrialsOf(dir);
  }
  return sets;
}

std::string Names(const std::set<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::set<std::string> Minus(const std::set<std::string>& a, const std::set<std::string>& b) {
  std::set<std::string> d;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(d, d.begin()));
  return d;
}

class Comparer {
 public:
  Comparer(const DiffTolerance& t, RunDiff* out) : tolerance_(t), out_(out) {}

  // `key`: the summary key the tolerance is looked up by; `figure`: its printed name.
  void Compare(const std::string& where, const std::string& key, const std::string& figure,
               const json& a, const json& b) {
    if (a.is_object() && b.is_object()) {
      std::set<std::string> keys;
      for (const auto& [k, v] : a.items()) keys.insert(k);
      for (const auto& [k, v] : b.items()) keys.insert(k);
      for (const auto& k : keys) {
        std::string name = figure;
        if (!name.empty()) name += ".";
        name += k;
        if (!a.contains(k) || !b.contains(k)) {
          Change(where, name, a.contains(k) ? a[k] : json(), b.contains(k) ? b[k] : json(),
                 "present in both");
          continue;
        }
        Compare(where, k, name, a[k], b[k]);
      }
      return;
    }
    if (a.is_array() && b.is_array()) {
      if (a.size() != b.size()) {
        ++out_->figures_compared;
        Change(where, figure, a, b, "same length");
        return;
      }
      for (std::size_t i = 0; i < a.size(); ++i) {
        Compare(where, key, figure + "[" + std::to_string(i) + "]", a[i], b[i]);
      }
      return;
    }
    ++out_->figures_compared;
    if (a.is_number() && b.is_number() && !(a.is_number_integer() && b.is_number_integer())) {
      const double band = Band(key, a.get<double>());
      if (!(std::abs(a.get<double>() - b.get<double>()) <= band)) {
        Change(where, figure, a, b, BandText(band));
      }
      return;
    }
    if (a.is_number_integer() && b.is_number_integer()) {
      const auto it = tolerance_.figures.find(key);
      const double band = it == tolerance_.figures.end() ? 0.0 : it->second;
      if (!(std::abs(a.get<double>() - b.get<double>()) <= band)) {
        Change(where, figure, a, b, band == 0.0 ? "exact" : BandText(band));
      }
      return;
    }
    if (a != b) Change(where, figure, a, b, "exact");
  }

 private:
  [[nodiscard]] double Band(const std::string& key, double baseline) const {
    if (const auto it = tolerance_.figures.find(key); it != tolerance_.figures.end()) {
      return it->second;
    }
    if (key.ends_with("_n")) return tolerance_.force_n;
    if (key.ends_with("_s")) return tolerance_.time_s;
    return tolerance_.relative * std::abs(baseline);
  }

  static std::string BandText(double band) {
    std::ostringstream s;
    s << "within " << band;
    return s.str();
  }

  void Change(const std::string& where, const std::string& figure, const json& a, const json& b,
              const std::string& band) {
    out_->changes.push_back({where, figure, a.dump(), b.dump(), band});
  }

  const DiffTolerance& tolerance_;
  RunDiff* out_;
};

}  // namespace

DiffTolerance LoadDiffTolerance(const std::string& path) {
  constexpr double kMax = std::numeric_limits<double>::max();
  FieldTable<DiffTolerance> table;
  table.Double("force_n", &DiffTolerance::force_n, 0.0, kMax, "N", "band for keys ending _n")
      .Double("time_s", &DiffTolerance::time_s, 0.0, kMax, "s", "band for keys ending _s")
      .Double("relative", &DiffTolerance::relative, 0.0, kMax, "",
              "band for any other number, as a share of the baseline");
  YamlMap map(LoadYamlFile(path), path);
  DiffTolerance t;
  table.ReadFields(map, &t);
  // figures: {summary key: band}, any key a summary may hold.
  YamlMap figures = map.Map("figures");
  if (figures.node().IsMap()) {
    for (const auto& kv : figures.node()) {
      const std::string key = kv.first.Scalar();
      t.figures[key] = figures.Double(key, 0.0, 0.0, kMax);
    }
  }
  map.Finish();
  return t;
}

RunDiff DiffRuns(const fs::path& baseline, const fs::path& run, const DiffTolerance& tolerance) {
  for (const fs::path& dir : {baseline, run}) {
    if (!fs::is_directory(dir)) throw ConfigError(dir.string(), 0, 0, "no such run folder");
  }
  const json base_summary = ReadRunJson(baseline / "summary.json");
  const json run_summary = ReadRunJson(run / "summary.json");
  const auto base_sets = Layout(baseline, base_summary);
  const auto run_sets = Layout(run, run_summary);
  std::set<std::string> base_names;
  std::set<std::string> run_names;
  for (const auto& [name, trials] : base_sets) base_names.insert(name);
  for (const auto& [name, trials] : run_sets) run_names.insert(name);
  if (base_names != run_names) {
    std::string what = "the runs hold different sets:";
    if (const auto only = Minus(base_names, run_names); !only.empty()) {
      what += " only in the baseline: " + Names(only) + ";";
    }
    if (const auto only = Minus(run_names, base_names); !only.empty()) {
      what += " only in the run: " + Names(only) + ";";
    }
    what.pop_back();
    throw ConfigError(run.string(), 0, 0, what);
  }
  RunDiff diff;
  Comparer compare(tolerance, &diff);
  for (const auto& [name, base_trials] : base_sets) {
    const auto& run_trials = run_sets.at(name);
    if (base_trials != run_trials) {
      std::string what = "set '" + name + "' holds different trials:";
      if (const auto only = Minus(base_trials, run_trials); !only.empty()) {
        what += " missing from the run: " + Names(only) + ";";
      }
      if (const auto only = Minus(run_trials, base_trials); !only.empty()) {
        what += " not in the baseline: " + Names(only) + ";";
      }
      what.pop_back();
      throw ConfigError((run / name).string(), 0, 0, what);
    }
    compare.Compare(name, "", "", base_summary.at(name), run_summary.at(name));
    for (const auto& trial : base_trials) {
      const json a = ReadRunJson(baseline / name / trial / "summary.json");
      const json b = ReadRunJson(run / name / trial / "summary.json");
      std::string where = name;
      where += "/";
      where += trial;
      compare.Compare(where, "", "", a, b);
      ++diff.trials_compared;
    }
  }
  return diff;
}

std::string FormatRunDiff(const RunDiff& diff, const std::string& baseline_name,
                          const std::string& run_name) {
  std::ostringstream s;
  for (const FigureChange& c : diff.changes) {
    s << c.where << ": " << c.figure << " " << c.baseline << " -> " << c.run << " (" << c.band
      << ")\n";
  }
  s << run_name << " against " << baseline_name << ": " << diff.trials_compared << " trials, "
    << diff.figures_compared << " figures compared, ";
  if (diff.changes.empty()) {
    s << "nothing changed beyond tolerance\n";
  } else {
    s << diff.changes.size() << " changed beyond tolerance\n";
  }
  return s.str();
}

}  // namespace rad::scenarios
