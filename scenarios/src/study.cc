#include "rad/scenarios/study.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"
#include "rad/scenarios/writers.h"
#include "scenario_schema.h"

namespace rad::scenarios {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// A uniform variate in [0, 1) from 53 bits of the engine: the same on every platform.
double Canonical(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::string Shortest(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

bool IsName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  });
}

Distribution ParseDistribution(const YAML::Node& node, const std::string& file,
                               const std::string& key) {
  Distribution d;
  if (node.IsScalar()) {
    try {
      d.a = node.as<double>();
      d.kind = Distribution::Kind::kFixed;
      if (!std::isfinite(d.a)) throw YamlError(file, node, "'" + key + "' must be finite");
    } catch (const YAML::BadConversion&) {
      d.kind = Distribution::Kind::kChoice;
      d.choices = {{node.Scalar(), 1.0}};
    }
    return d;
  }
  YamlMap m(node, file, key);
  const char* const kinds[] = {"uniform", "normal", "uniform_int", "choice"};
  int found = 0;
  for (const char* k : kinds) found += m.Has(k) ? 1 : 0;
  if (found != 1) {
    throw YamlError(file, node,
                    "'" + key +
                        "' must be a number, a name, or one of {uniform: [lo, hi]}, "
                        "{normal: {mean, sd, min, max}}, {uniform_int: [lo, hi]}, "
                        "{choice: {name: weight, ...}}");
  }
  if (m.Has("uniform") || m.Has("uniform_int")) {
    const bool integer = m.Has("uniform_int");
    const std::string k = integer ? "uniform_int" : "uniform";
    const std::vector<double> v = m.Doubles(k, {0.0, 0.0}, 2);
    if (!(v[0] <= v[1])) throw YamlError(file, m.Node(k), "'" + key + "': lo above hi");
    d.kind = integer ? Distribution::Kind::kUniformInt : Distribution::Kind::kUniform;
    d.a = v[0];
    d.b = v[1];
  } else if (m.Has("normal")) {
    YamlMap n = m.Map("normal");
    d.kind = Distribution::Kind::kNormal;
    d.a = n.Double("mean", 0.0);
    d.b = n.Double("sd", 1.0, 0.0);
    d.min = n.Double("min", -1e300);
    d.max = n.Double("max", 1e300);
    n.Finish();
    if (!(d.min <= d.max)) throw YamlError(file, m.Node("normal"), "'" + key + "': min above max");
  } else {
    const YAML::Node c = m.Node("choice");
    if (!c.IsMap() || c.size() == 0) {
      throw YamlError(file, c, "'" + key + "': choice takes {name: weight, ...}");
    }
    YamlMap cm(c, file, key + ".choice");
    double total = 0.0;
    for (const auto& kv : c) {
      const std::string name = kv.first.Scalar();
      const double w = cm.Double(name, 0.0, 0.0);
      d.choices.emplace_back(name, w);
      total += w;
    }
    cm.Finish();
    if (!(total > 0.0)) throw YamlError(file, c, "'" + key + "': the weights sum to zero");
    for (auto& [name, w] : d.choices) w /= total;
    d.kind = Distribution::Kind::kChoice;
  }
  m.Finish();
  return d;
}

// The keys a population or a snag may sample: the scenario schema's own.
std::vector<std::string> Keys(const auto& table, std::initializer_list<const char*> extra,
                              std::initializer_list<const char*> skip) {
  std::vector<std::string> out;
  for (const auto& f : table.fields()) {
    if (std::find(skip.begin(), skip.end(), f.key) == skip.end()) out.push_back(f.key);
  }
  for (const char* e : extra) out.emplace_back(e);
  return out;
}

// Every key of a section down to its leaves, nested ones dotted (comfort.tolerance_n.forearm).
template <typename S>
std::vector<std::string> LeafKeys(const FieldTable<S>& table) {
  std::vector<FieldDoc> rows;
  table.Document(S{}, "", &rows);
  std::vector<std::string> out;
  out.reserve(rows.size());
  for (const FieldDoc& r : rows) out.push_back(r.key);
  return out;
}

// `value` at the dotted `key` under `node`, creating the mappings on the way.
void SetDotted(YAML::Node node, const std::string& key, const YAML::Node& value) {
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    YAML::Node child = node[key.substr(start, dot - start)];
    node.reset(child);  // rebinds: operator= would overwrite the parent's content
    start = dot + 1;
  }
  node[key.substr(start)] = value;
}

std::map<std::string, Distribution> ParseFactors(const YAML::Node& node, const std::string& file,
                                                 const std::string& where,
                                                 const std::vector<std::string>& allowed) {
  std::map<std::string, Distribution> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsMap()) throw YamlError(file, node, "'" + where + "' must be a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      std::string what = "unknown key '";
      what.append(where).append(".").append(key).append("' (known: ").append(list).append(")");
      throw YamlError(file, kv.first, what);
    }
    std::string name = where;
    name.append(".").append(key);
    out[key] = ParseDistribution(kv.second, file, name);
  }
  return out;
}

// The factors of trial `index`, drawn in a fixed order from its own stream.
struct Draw {
  std::map<std::string, std::string> participant;
  std::vector<std::map<std::string, std::string>> snags;
  std::map<std::string, double> factors;
};

Draw DrawTrial(const StudySpec& spec, int index) {
  std::mt19937_64 rng(SplitMix(spec.seed * 0x100000001B3ULL + static_cast<std::uint64_t>(index)));
  Draw d;
  for (const auto& [key, dist] : spec.participant) {
    std::mt19937_64 copy = rng;
    d.participant[key] = dist.SampleName(rng);
    d.factors[key] = dist.Sample(copy);
  }
  const int count = std::max(0, static_cast<int>(std::lround(spec.snags_per_trial.Sample(rng))));
  d.factors["snags_per_trial"] = count;
  std::map<std::string, double> sums;
  for (int j = 0; j < count; ++j) {
    std::map<std::string, std::string> snag;
    for (const auto& [key, dist] : spec.snag) {
      std::mt19937_64 copy = rng;
      snag[key] = dist.SampleName(rng);
      sums[key] += dist.Sample(copy);
    }
    d.snags.push_back(std::move(snag));
  }
  for (const auto& [key, sum] : sums) d.factors["snag." + key] = sum / count;
  // Ordered along the path, as a trial set wants them.
  std::stable_sort(d.snags.begin(), d.snags.end(), [](const auto& a, const auto& b) {
    return std::stod(a.at("path_fraction")) < std::stod(b.at("path_fraction"));
  });
  return d;
}

YAML::Node Scalar(const std::string& text) {
  // Numbers stay numbers in the generated set; names stay strings.
  YAML::Node n = YAML::Load(text);
  return n.IsScalar() ? n : YAML::Node(text);
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

// Ranks with ties averaged, for Spearman's correlation.
std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

double Spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3) return std::nan("");
  const std::vector<double> rx = Ranks(x);
  const std::vector<double> ry = Ranks(y);
  const double mx = Mean(rx);
  const double my = Mean(ry);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : std::nan("");
}

nlohmann::json ReadStudyJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": missing (is the study finished?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

// One trial's outcome, as the study counts it.
struct TrialOutcome {
  double completed = 0.0;
  double aborted = 0.0;
  double estop = 0.0;
  std::string abort_reason;
  double person_peak_n = 0.0;
  double above_limit_s = 0.0;
  double snags = 0.0;
  double resolution_s = std::nan("");  // mean over the trial's resolved snags
  double prompts = 0.0;
  double duration_s = 0.0;
  double violations = 0.0;
};

// `time_limit_s`: the study's cut-off; an abort the trial was still in at it is the runner's.
TrialOutcome ReadOutcome(const std::filesystem::path& dir, double time_limit_s) {
  const nlohmann::json s = ReadStudyJson(dir / "summary.json");
  TrialOutcome o;
  const std::string outcome = s.value("outcome", "unfinished");
  o.completed = outcome == "completed" ? 1.0 : 0.0;
  o.aborted = outcome == "aborted" ? 1.0 : 0.0;
  o.estop = outcome == "emergency_stop" ? 1.0 : 0.0;
  o.abort_reason = s.value("abort_reason", "none");
  o.person_peak_n = s.value("person_peak_n", 0.0);
  for (const auto& [key, value] : s.items()) {
    if (key.rfind("person_", 0) == 0 && key.size() > 14 &&
        key.compare(key.size() - 14, 14, "_above_limit_s") == 0 && value.is_number()) {
      o.above_limit_s += value.get<double>();
    }
  }
  o.snags = s.value("snags", 0);
  if (s.contains("recovery_durations_s") && !s["recovery_durations_s"].empty()) {
    o.resolution_s = Mean(s["recovery_durations_s"].get<std::vector<double>>());
  }
  o.prompts = s.value("snag_prompts", 0);
  o.duration_s = s.value("duration_s", 0.0);
  // Still running at the cut-off: the runner asked for the abort (as a person would), so the
  // cause is the time limit, not the person.
  if (o.aborted > 0.0 && o.abort_reason == "user_request" && o.duration_s >= time_limit_s) {
    o.abort_reason = "time_limit";
  }
  if (s.contains("property_violations")) {
    for (const auto& [name, n] : s["property_violations"].items()) o.violations += n.get<double>();
  }
  return o;
}

std::string Percent(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * v << " %";
  return s.str();
}

// One paired difference in plain words: "12.0 points fewer completed dressings (95 % CI -18.0 to
// -6.5)", or "no resolved difference in ..." when its interval contains 0.
std::string DifferenceWords(const nlohmann::ordered_json& d, double scale, const std::string& unit,
                            const std::string& what, const std::string& more,
                            const std::string& fewer, int digits) {
  const double e = d["difference"].get<double>() * scale;
  const double lo = d["ci95"][0].get<double>() * scale;
  const double hi = d["ci95"][1].get<double>() * scale;
  const std::string ci = "95 % CI " + FormatFixed(lo, digits) + " to " + FormatFixed(hi, digits);
  if (lo > 0.0 || hi < 0.0) {
    return FormatFixed(std::abs(e), digits) + unit + " " + (e > 0.0 ? more : fewer) + " " + what +
           " (" + ci + ")";
  }
  return "no resolved difference in " + what + " (" + (e >= 0.0 ? "+" : "") +
         FormatFixed(e, digits) + unit + ", " + ci + ")";
}

// The report's findings, in plain words and computed from the results only: what each arm does
// against the first arm, which arms are on the Pareto front and which factors matter most.
std::string Findings(const StudySpec& spec, const nlohmann::ordered_json& r) {
  std::string out = "## Findings\n\n";
  const auto& arms = r["arms"];
  auto best = [&](const char* key, bool highest) {
    std::size_t k = 0;
    for (std::size_t a = 1; a < arms.size(); ++a) {
      const double x = arms[a][key], y = arms[k][key];
      if (highest ? x > y : x < y) k = a;
    }
    return k;
  };
  const std::size_t most_done = best("completion_rate", true);
  const std::size_t least_done = best("completion_rate", false);
  const std::size_t least_asked = best("prompts_mean", false);
  const double lo = arms[least_done]["completion_rate"], hi = arms[most_done]["completion_rate"];
  out += "- **Completion** " +
         (lo == hi ? "is " + Percent(hi) + " in every arm"
                   : "ranges from " + Percent(lo) + " (" +
                         arms[least_done]["name"].get<std::string>() + ") to " + Percent(hi) +
                         " (" + arms[most_done]["name"].get<std::string>() + ")") +
         "; the fewest prompts per trial: " + arms[least_asked]["name"].get<std::string>() + " (" +
         FormatFixed(arms[least_asked]["prompts_mean"], 2) + ").\n";
  for (const auto& a : arms) {
    const double estop = a["emergency_stop_rate"];
    if (estop > 0.0) {
      out += "- **" + a["name"].get<std::string>() + "** needed the emergency stop in " +
             Percent(estop) + " of its trials.\n";
    }
  }
  for (const auto& d : r["paired_differences"]) {
    out += "- Against **" + d["against"].get<std::string>() + "** on the same trials, **" +
           d["arm"].get<std::string>() + "** had " +
           DifferenceWords(d["completion_rate"], 100.0, " points", "completed dressings", "more",
                           "fewer", 1) +
           "; " + DifferenceWords(d["prompts"], 1.0, "", "prompts per trial", "more", "fewer", 2) +
           "; " +
           DifferenceWords(d["person_peak_n"], 1.0, " N", "peak force on the person", "higher",
                           "lower", 1) +
           "; " +
           DifferenceWords(d["task_time_s"], 1.0, " s", "task time", "longer", "shorter", 1) +
           ".\n";
  }
  std::string front, off;
  for (const auto& a : arms) {
    const std::string name = a["name"];
    const bool on = std::find(r["pareto_front"].begin(), r["pareto_front"].end(), name) !=
                    r["pareto_front"].end();
    std::string& list = on ? front : off;
    list += (list.empty() ? "" : ", ") + name;
  }
  out += "- **Pareto front** (safety, burden, completion): " + front + "." +
         (off.empty() ? std::string()
                      : " Off it: " + off +
                            " (for each, another arm is at least as good on all three and better"
                            " on one).") +
         "\n";
  auto strongest = [&](const char* key) -> std::string {
    std::string name;
    double rho = 0.0;
    for (const auto& f : r["sensitivity"]) {
      if (f[key].is_null() || std::abs(f[key].get<double>()) <= std::abs(rho)) continue;
      rho = f[key];
      name = f["factor"];
    }
    return name.empty() ? "no sampled factor" : name + " (rho " + FormatFixed(rho, 2) + ")";
  };
  out += "- The sampled factor most associated with the peak force on the person is " +
         strongest("rho_person_peak_n") + "; with completion, " + strongest("rho_completed") +
         ".\n";
  out += "\nAn interval is a 95 % paired bootstrap interval over the " +
         std::to_string(spec.trials_per_arm) +
         " trials; a difference whose interval contains 0 is not resolved by this study.\n\n";
  return out;
}

}  // namespace

double Distribution::Sample(std::mt19937_64& rng) const {
  const double u1 = Canonical(rng);
  const double u2 = Canonical(rng);
  switch (kind) {
    case Kind::kFixed:
      return a;
    case Kind::kUniform:
      return a + (b - a) * u1;
    case Kind::kNormal: {
      const double z = std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(kTwoPi * u2);
      return std::clamp(a + b * z, min, max);
    }
    case Kind::kUniformInt:
      return std::min(b, std::floor(a + (b - a + 1.0) * u1));
    case Kind::kChoice: {
      double acc = 0.0;
      for (std::size_t i = 0; i < choices.size(); ++i) {
        acc += choices[i].second;
        if (u1 < acc || i + 1 == choices.size()) {
          char* end = nullptr;
          const double v = std::strtod(choices[i].first.c_str(), &end);
          return *end == '\0' ? v : static_cast<double>(i);
        }
      }
      return 0.0;
    }
  }
  return 0.0;
}

std::string Distribution::SampleName(std::mt19937_64& rng) const {
  if (kind != Kind::kChoice) return Shortest(Sample(rng));
  const double u1 = Canonical(rng);
  (void)Canonical(rng);  // the same two variates as Sample
  double acc = 0.0;
  for (const auto& [name, w] : choices) {
    acc += w;
    if (u1 < acc) return name;
  }
  return choices.back().first;
}

StudySpec ParseStudy(const YAML::Node& root, const std::string& file) {
  StudySpec s;
  s.file = file;
  YamlMap m(root, file);
  s.name = m.String("study", "");
  if (!IsName(s.name)) {
    throw YamlError(file, m.Has("study") ? m.Node("study") : root,
                    "'study' must name the study (letters, digits, _ and -)");
  }
  s.description = m.String("description", "");
  s.seed = static_cast<std::uint64_t>(m.Int("seed", 1, 0));
  s.trials_per_arm = m.Int("trials_per_arm", 10, 1, 1000000);
  s.time_limit_s = m.Double("time_limit_s", 200.0, 1.0, 1e5);
  s.controller = YAML::Clone(m.Node("controller"));
  if (s.controller.IsDefined() && !s.controller.IsNull() && !s.controller.IsMap()) {
    throw YamlError(file, s.controller, "'controller' must be a mapping");
  }
  s.sim = YAML::Clone(m.Node("sim"));
  detail::CheckSimOverride(s.sim, file);
  s.participant =
      ParseFactors(m.Node("population"), file, "population", LeafKeys(ParticipantFields()));
  YamlMap hazards = m.Map("hazards");
  const YAML::Node count = hazards.Node("snags_per_trial");
  s.snags_per_trial = count.IsDefined() && !count.IsNull()
                          ? ParseDistribution(count, file, "hazards.snags_per_trial")
                          : Distribution{};  // no hazards: no snags
  s.snag = ParseFactors(hazards.Node("snag"), file, "hazards.snag",
                        Keys(SnagFields(), {"path_fraction"}, {}));
  if (!s.snag.contains("path_fraction")) {
    Distribution where;
    where.kind = Distribution::Kind::kUniform;
    where.a = 0.1;
    where.b = 0.9;
    s.snag["path_fraction"] = where;
  }
  hazards.Finish();
  const YAML::Node arms = m.Required("arms");
  if (!arms.IsSequence() || arms.size() == 0) {
    throw YamlError(file, arms, "'arms' must list at least one arm");
  }
  std::set<std::string> names;
  for (const YAML::Node& a : arms) {
    YamlMap am(a, file, "arms[]");
    StudyArm arm;
    arm.name = am.String("name", "");
    if (!IsName(arm.name) || !names.insert(arm.name).second) {
      throw YamlError(file, am.Has("name") ? am.Node("name") : a,
                      "every arm needs a unique 'name' (letters, digits, _ and -)");
    }
    const std::string mode =
        am.Choice("mode", "human", {"human", "autonomous", "hybrid", "pain", "baseline"});
    for (StrategyMode sm : {StrategyMode::kHuman, StrategyMode::kAutonomous, StrategyMode::kHybrid,
                            StrategyMode::kPain, StrategyMode::kBaseline}) {
      if (ToString(sm) == mode) arm.mode = sm;
    }
    arm.controller = YAML::Clone(am.Node("controller"));
    am.Finish();
    s.arms.push_back(std::move(arm));
  }
  m.Finish();
  return s;
}

StudySpec LoadStudy(const std::string& path) { return ParseStudy(LoadYamlFile(path), path); }

std::string StudyTrialId(int index) {
  char id[16];
  std::snprintf(id, sizeof id, "t%04d", index + 1);
  return id;
}

std::vector<TrialSet> StudySets(const StudySpec& spec, int first, int count) {
  first = std::clamp(first, 0, spec.trials_per_arm);
  const int last = count < 0 ? spec.trials_per_arm : std::min(spec.trials_per_arm, first + count);
  std::vector<Draw> draws;
  draws.reserve(last - first);
  for (int i = first; i < last; ++i) draws.push_back(DrawTrial(spec, i));
  std::vector<TrialSet> sets;
  for (const StudyArm& arm : spec.arms) {
    YAML::Node n;
    n["set"] = arm.name;
    n["description"] = spec.name + ": arm " + arm.name;
    YAML::Node controller = MergeYaml(spec.controller, arm.controller);
    n["controller"] = controller.IsDefined() && !controller.IsNull()
                          ? controller
                          : YAML::Node(YAML::NodeType::Map);
    if (spec.sim.IsDefined() && !spec.sim.IsNull()) n["sim"] = YAML::Clone(spec.sim);
    n["defaults"]["mode"] = std::string(ToString(arm.mode));
    n["defaults"]["time_limit_s"] = spec.time_limit_s;
    for (int i = first; i < last; ++i) {
      const Draw& d = draws[i - first];
      YAML::Node t;
      const std::string id = StudyTrialId(i);
      t["id"] = id;
      t["seed"] = SplitMix(spec.seed + 7919ULL * static_cast<std::uint64_t>(i + 1)) % 1000000007ULL;
      for (const auto& [key, value] : d.participant)
        SetDotted(t["participant"], key, Scalar(value));
      // A strategy that never retracts (human, pain, baseline): the same snag is one the person
      // frees (when asked, or on their own without prompts), as a retraction would elsewhere.
      const bool retracts =
          arm.mode == StrategyMode::kAutonomous || arm.mode == StrategyMode::kHybrid;
      YAML::Node snags(YAML::NodeType::Sequence);
      for (auto snag : d.snags) {
        if (!retracts && snag.contains("release") && snag["release"] == "retract") {
          snag["release"] = "person";
          snag.erase("retract_distance_m");
          snag.erase("release_probability");
        }
        if (!AsksAboutSnags(arm.mode)) {  // nobody is asked: no answer to give
          snag.erase("response");
          snag.erase("give_up_after_s");
        }
        YAML::Node sn;
        for (const auto& [key, value] : snag) {
          if (key == "path_fraction") {
            sn["at"]["path_fraction"] = Scalar(value);
          } else {
            sn[key] = Scalar(value);
          }
        }
        snags.push_back(sn);
      }
      t["snags"] = snags;
      n["trials"].push_back(t);
    }
    sets.push_back(ParseTrialSet(n, spec.file));
  }
  return sets;
}

std::map<std::string, double> StudyFactors(const StudySpec& spec, int index) {
  return DrawTrial(spec, index).factors;
}

bool TrialFinished(const std::filesystem::path& trial_dir) {
  // dialogue.jsonl is the last file a trial writes (runner::Session::WriteOutputs), each file
  // through a rename: with it the trial's outputs are complete.
  return std::filesystem::is_regular_file(trial_dir / "dialogue.jsonl") &&
         std::filesystem::is_regular_file(trial_dir / "summary.json");
}

Interval BootstrapMean(const std::vector<double>& x, int resamples, std::uint64_t seed) {
  Interval out;
  out.estimate = Mean(x);
  std::mt19937_64 rng(SplitMix(seed));
  std::vector<double> means;
  means.reserve(resamples);
  const auto n = static_cast<std::uint64_t>(x.size());
  for (int r = 0; r < resamples; ++r) {
    double sum = 0.0;
    for (std::uint64_t k = 0; k < n; ++k) sum += x[rng() % n];
    means.push_back(sum / static_cast<double>(n));
  }
  out.lo = Quantile(means, 0.025);
  out.hi = Quantile(means, 0.975);
  return out;
}

nlohmann::ordered_json StudyResults(const StudySpec& spec, const std::filesystem::path& dir) {
  constexpr int kResamples = 10000;
  std::vector<std::vector<TrialOutcome>> outcomes;
  for (const StudyArm& arm : spec.arms) {
    std::vector<TrialOutcome> v;
    for (int i = 0; i < spec.trials_per_arm; ++i) {
      const std::string id = StudyTrialId(i);
      v.push_back(ReadOutcome(dir / arm.name / id, spec.time_limit_s));
    }
    outcomes.push_back(std::move(v));
  }
  auto column = [](const std::vector<TrialOutcome>& v, double TrialOutcome::*field) {
    std::vector<double> out;
    for (const auto& o : v) {
      if (!std::isnan(o.*field)) out.push_back(o.*field);
    }
    return out;
  };
  nlohmann::ordered_json j;
  j["study"] = spec.name;
  j["trials_per_arm"] = spec.trials_per_arm;
  j["seed"] = spec.seed;
  j["arms"] = nlohmann::ordered_json::array();
  for (std::size_t a = 0; a < spec.arms.size(); ++a) {
    const auto& v = outcomes[a];
    nlohmann::ordered_json arm;
    arm["name"] = spec.arms[a].name;
    arm["mode"] = std::string(ToString(spec.arms[a].mode));
    arm["completion_rate"] = Mean(column(v, &TrialOutcome::completed));
    arm["abort_rate"] = Mean(column(v, &TrialOutcome::aborted));
    std::map<std::string, int> causes;
    for (const auto& o : v) {
      if (o.aborted > 0.0) ++causes[o.abort_reason];
    }
    arm["aborts_by_cause"] = causes;
    arm["emergency_stop_rate"] = Mean(column(v, &TrialOutcome::estop));
    const std::vector<double> peak = column(v, &TrialOutcome::person_peak_n);
    arm["person_peak_n"] = {{"median", Quantile(peak, 0.5)},
                            {"p95", Quantile(peak, 0.95)},
                            {"max", *std::max_element(peak.begin(), peak.end())}};
    arm["above_limit_s_mean"] = Mean(column(v, &TrialOutcome::above_limit_s));
    arm["snags_mean"] = Mean(column(v, &TrialOutcome::snags));
    const std::vector<double> res = column(v, &TrialOutcome::resolution_s);
    arm["resolution_s_median"] =
        res.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(Quantile(res, 0.5));
    arm["prompts_mean"] = Mean(column(v, &TrialOutcome::prompts));
    arm["task_time_s_median"] = Quantile(column(v, &TrialOutcome::duration_s), 0.5);
    arm["property_violations"] = std::accumulate(
        v.begin(), v.end(), 0.0, [](double s, const TrialOutcome& o) { return s + o.violations; });
    j["arms"].push_back(arm);
  }
  // Paired differences with the first arm: trial i against trial i.
  struct Metric {
    const char* name;
    double TrialOutcome::*field;
  };
  const Metric metrics[] = {{"completion_rate", &TrialOutcome::completed},
                            {"emergency_stop_rate", &TrialOutcome::estop},
                            {"person_peak_n", &TrialOutcome::person_peak_n},
                            {"prompts", &TrialOutcome::prompts},
                            {"task_time_s", &TrialOutcome::duration_s}};
  j["paired_differences"] = nlohmann::ordered_json::array();
  for (std::size_t a = 1; a < spec.arms.size(); ++a) {
    nlohmann::ordered_json d;
    d["arm"] = spec.arms[a].name;
    d["against"] = spec.arms[0].name;
    for (std::size_t k = 0; k < std::size(metrics); ++k) {
      std::vector<double> diff;
      diff.reserve(spec.trials_per_arm);
      for (int i = 0; i < spec.trials_per_arm; ++i) {
        diff.push_back(outcomes[a][i].*metrics[k].field - outcomes[0][i].*metrics[k].field);
      }
      const Interval ci = BootstrapMean(diff, kResamples, spec.seed + 31 * a + k);
      d[metrics[k].name] = {{"difference", ci.estimate}, {"ci95", {ci.lo, ci.hi}}};
    }
    j["paired_differences"].push_back(d);
  }
  // The Pareto front of safety (lower peak force on the person), burden (fewer prompts) and
  // completion (higher).
  j["pareto_front"] = nlohmann::ordered_json::array();
  std::vector<double> safety;  // mean peak force on the person per arm [N]
  safety.reserve(outcomes.size());
  for (const auto& v : outcomes) safety.push_back(Mean(column(v, &TrialOutcome::person_peak_n)));
  for (std::size_t a = 0; a < spec.arms.size(); ++a) {
    const auto& x = j["arms"][a];
    bool dominated = false;
    for (std::size_t b = 0; b < spec.arms.size() && !dominated; ++b) {
      if (b == a) continue;
      const auto& y = j["arms"][b];
      const double xp = x["prompts_mean"], yp = y["prompts_mean"];
      const double xc = x["completion_rate"], yc = y["completion_rate"];
      const bool no_worse = safety[b] <= safety[a] && yp <= xp && yc >= xc;
      const bool better = safety[b] < safety[a] || yp < xp || yc > xc;
      dominated = no_worse && better;
    }
    if (!dominated) j["pareto_front"].push_back(spec.arms[a].name);
  }
  // Sensitivity: which sampled factors move the outcome, pooled over the arms (Spearman's rank
  // correlation of each factor with the peak force on the person and with completion).
  std::vector<std::map<std::string, double>> per_trial;
  per_trial.reserve(spec.trials_per_arm);
  for (int i = 0; i < spec.trials_per_arm; ++i) per_trial.push_back(StudyFactors(spec, i));
  std::set<std::string> factor_names;
  for (const auto& f : per_trial) {
    for (const auto& [k, v] : f) factor_names.insert(k);
  }
  j["sensitivity"] = nlohmann::ordered_json::array();
  for (const std::string& name : factor_names) {
    std::vector<double> x, peak, done;
    for (std::size_t a = 0; a < spec.arms.size(); ++a) {
      for (int i = 0; i < spec.trials_per_arm; ++i) {
        const auto it = per_trial[i].find(name);
        if (it == per_trial[i].end()) continue;
        x.push_back(it->second);
        peak.push_back(outcomes[a][i].person_peak_n);
        done.push_back(outcomes[a][i].completed);
      }
    }
    const double r1 = Spearman(x, peak);
    const double r2 = Spearman(x, done);
    nlohmann::ordered_json f;
    f["factor"] = name;
    f["rho_person_peak_n"] = std::isnan(r1) ? nlohmann::ordered_json() : nlohmann::ordered_json(r1);
    f["rho_completed"] = std::isnan(r2) ? nlohmann::ordered_json() : nlohmann::ordered_json(r2);
    j["sensitivity"].push_back(f);
  }
  return j;
}

std::string FormatStudyReport(const StudySpec& spec, const nlohmann::ordered_json& r) {
  std::string out = "# Study " + spec.name + "\n\n";
  if (!spec.description.empty()) out += spec.description + "\n\n";
  out += std::to_string(spec.trials_per_arm) +
         " paired trials per arm (trial i of every arm "
         "meets the same sampled participant and snags; study seed " +
         std::to_string(spec.seed) + ").\n\n";
  out += "![Force on the person, the Pareto scatter and resolution times](plots/study.png)\n\n";
  out += Findings(spec, r);
  out += "## Per arm\n\n";
  out +=
      "| Arm | Mode | Completed | Aborted | E-stop | Person peak median / p95 / max (N) | "
      "Above limit (s, mean) | Snags (mean) | Resolution (s, median) | Prompts (mean) | "
      "Task time (s, median) | Property violations |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& a : r["arms"]) {
    const auto& p = a["person_peak_n"];
    out += "| " + a["name"].get<std::string>() + " | " + a["mode"].get<std::string>() + " | " +
           Percent(a["completion_rate"]) + " | " + Percent(a["abort_rate"]) + " | " +
           Percent(a["emergency_stop_rate"]) + " | " + FormatFixed(p["median"], 1) + " / " +
           FormatFixed(p["p95"], 1) + " / " + FormatFixed(p["max"], 1) + " | " +
           FormatFixed(a["above_limit_s_mean"], 2) + " | " + FormatFixed(a["snags_mean"], 2) +
           " | " +
           (a["resolution_s_median"].is_null() ? std::string("-")
                                               : FormatFixed(a["resolution_s_median"], 1)) +
           " | " + FormatFixed(a["prompts_mean"], 2) + " | " +
           FormatFixed(a["task_time_s_median"], 1) + " | " +
           FormatFixed(a["property_violations"], 0) + " |\n";
  }
  out += "\nAborts by cause: ";
  std::string causes;
  for (const auto& a : r["arms"]) {
    if (a["aborts_by_cause"].empty()) continue;
    causes += (causes.empty() ? "" : "; ") + a["name"].get<std::string>() + " ";
    std::string list;
    for (const auto& [k, v] : a["aborts_by_cause"].items()) {
      list += (list.empty() ? "" : ", ") + k + " " + std::to_string(v.get<int>());
    }
    causes += list;
  }
  out += (causes.empty() ? "none" : causes) + ".\n\n## Paired differences\n\n";
  out += "Each arm against " + spec.arms[0].name +
         ", trial by trial: the mean difference and its 95 % bootstrap interval (10,000 "
         "resamples of the trials, seeded). An interval that excludes 0 is a difference the "
         "study resolves.\n\n";
  auto line = [](const std::string& what, const nlohmann::ordered_json& d, double scale,
                 const std::string& unit, int digits) {
    const double e = d["difference"].get<double>() * scale;
    const double lo = d["ci95"][0].get<double>() * scale;
    const double hi = d["ci95"][1].get<double>() * scale;
    const bool resolved = lo > 0.0 || hi < 0.0;
    return what + " " + (e >= 0 ? "+" : "") + FormatFixed(e, digits) + unit + " [" +
           FormatFixed(lo, digits) + ", " + FormatFixed(hi, digits) + "]" +
           (resolved ? "" : " (not resolved)");
  };
  for (const auto& d : r["paired_differences"]) {
    out += "- **" + d["arm"].get<std::string>() + "** against " + d["against"].get<std::string>() +
           ": " + line("completion", d["completion_rate"], 100.0, " points", 1) + "; " +
           line("emergency stops", d["emergency_stop_rate"], 100.0, " points", 1) + "; " +
           line("peak force on the person", d["person_peak_n"], 1.0, " N", 1) + "; " +
           line("prompts", d["prompts"], 1.0, " per trial", 2) + "; " +
           line("task time", d["task_time_s"], 1.0, " s", 1) + ".\n";
  }
  out +=
      "\n## Pareto front\n\nArms no other arm beats on all of lower peak force on the person, "
      "fewer prompts and more completed dressings: ";
  std::string front;
  for (const auto& n : r["pareto_front"])
    front += (front.empty() ? "" : ", ") + n.get<std::string>();
  out += front +
         ".\n\n## Sensitivity\n\nSpearman's rank correlation of each sampled factor with "
         "the peak force on the person and with completion, pooled over the arms:\n\n"
         "| Factor | rho (person peak) | rho (completed) |\n|---|---|---|\n";
  for (const auto& f : r["sensitivity"]) {
    out += "| " + f["factor"].get<std::string>() + " | " +
           (f["rho_person_peak_n"].is_null() ? std::string("-")
                                             : FormatFixed(f["rho_person_peak_n"], 2)) +
           " | " +
           (f["rho_completed"].is_null() ? std::string("-") : FormatFixed(f["rho_completed"], 2)) +
           " |\n";
  }
  return out;
}

}  // namespace rad::scenarios
