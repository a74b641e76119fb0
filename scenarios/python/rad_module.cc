// `import rad`: the scenario runner, the chatbot and the controller's configuration from Python
// (pybind11). Trials run in C++ with the GIL released; what they logged comes back as Python
// objects: the time series as a numpy record array with timeseries.csv's column names, events
// and summaries as dicts with the keys of events.jsonl and summary.json.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rad/common/body_regions.h"
#include "rad/common/config_error.h"
#include "rad/controller/controller_config.h"
#include "rad/controller/waypoints.h"
#include "rad/dialogue/rasa_json.h"
#include "rad/runner/batch.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/event_json.h"
#include "rad/scenarios/html_report.h"
#include "rad/scenarios/metrics.h"
#include "rad/scenarios/scenario.h"
#include "rad/scenarios/verify.h"
#include "rad/scenarios/writers.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace rad::python {
namespace {

// rad.ConfigError, a ValueError carrying file, line and column.
PyObject* g_config_error = nullptr;

[[noreturn]] void RaiseConfigError(const ConfigError& e) {
  py::object error = py::reinterpret_borrow<py::object>(g_config_error)(e.what());
  error.attr("file") = e.file();
  error.attr("line") = e.line();
  error.attr("column") = e.column();
  PyErr_SetObject(g_config_error, error.ptr());
  throw py::error_already_set();
}

// JSON as Python values; objects keep their keys' order.
template <class Json>
py::object ToPython(const Json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
    case nlohmann::json::value_t::binary:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(ToPython(v));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = ToPython(v);
      return out;
    }
  }
  return py::none();
}

// A YAML scalar as the Python value it reads as: bool, int, float or str.
py::object YamlToPython(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict out;
    for (const auto& kv : n) out[py::str(kv.first.as<std::string>())] = YamlToPython(kv.second);
    return out;
  }
  if (n.IsSequence()) {
    py::list out;
    for (const auto& v : n) out.append(YamlToPython(v));
    return out;
  }
  if (!n.IsScalar()) return py::none();
  const std::string& s = n.Scalar();
  if (s == "true" || s == "false") return py::bool_(s == "true");
  try {
    std::size_t used = 0;
    const long long i = std::stoll(s, &used);
    if (used == s.size()) return py::int_(i);
  } catch (const std::exception&) {  // not an integer
  }
  try {
    std::size_t used = 0;
    const double d = std::stod(s, &used);
    if (used == s.size()) return py::float_(d);
  } catch (const std::exception&) {  // not a number
  }
  return py::str(s);
}

// The robot model, the trained chatbot and the properties, loaded once per models folder.
std::shared_ptr<const runner::SharedModels> Models(const std::string& dir) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const runner::SharedModels>> cache;
  const std::string key = dir.empty() ? RAD_MODELS_DIR : dir;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    try {
      slot = runner::SharedModels::Load(key);
    } catch (const ConfigError& e) {
      cache.erase(key);
      RaiseConfigError(e);
    }
  }
  return slot;
}

// The time series as a numpy record array, one field per column of timeseries.csv.
py::object Timeseries(const std::vector<scenarios::TimeSample>& samples, int num_snags) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  py::list arrays, names;
  const auto column = [&](const char* name, auto get) {
    py::array_t<double> a(n);
    auto m = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) m(i) = get(samples[static_cast<std::size_t>(i)]);
    arrays.append(a);
    names.append(name);
  };
  const auto text = [&](const char* name, auto get) {
    py::list values;
    for (const auto& s : samples) values.append(py::str(get(s)));
    arrays.append(py::module_::import("numpy").attr("array")(values, "U"));
    names.append(name);
  };
  using S = scenarios::TimeSample;
  column("time_s", [](const S& s) { return s.time_s; });
  column("fx_n", [](const S& s) { return s.force_xyz_n[0]; });
  column("fy_n", [](const S& s) { return s.force_xyz_n[1]; });
  column("fz_n", [](const S& s) { return s.force_xyz_n[2]; });
  column("force_n", [](const S& s) { return s.force_n; });
  column("ee_speed_mps", [](const S& s) { return s.ee_speed_mps; });
  column("speed_factor", [](const S& s) { return s.speed_factor; });
  text("state", [](const S& s) { return std::string(ToString(s.state)); });
  text("waypoint", [](const S& s) { return std::string(WaypointName(s.waypoint, "none")); });
  text("band", [](const S& s) { return std::string(ToString(s.band)); });
  column("compliant", [](const S& s) { return s.compliant ? 1.0 : 0.0; });
  column("recovering", [](const S& s) { return s.recovering ? 1.0 : 0.0; });
  column("path_progress_m", [](const S& s) { return s.path_progress_m; });
  column("reference_speed_mps", [](const S& s) { return s.reference_speed_mps; });
  column("command_torque_nm", [](const S& s) { return s.command_torque_nm; });
  column("home_distance_m", [](const S& s) { return s.home_distance_m; });
  std::vector<std::string> snag_names, region_names;
  for (int k = 0; k < num_snags; ++k)
    snag_names.push_back("snag_" + std::to_string(k + 1) + "_tension_n");
  for (int k = 0; k < num_snags; ++k) {
    column(snag_names[k].c_str(), [k](const S& s) {
      return k < static_cast<int>(s.snag_tensions_n.size()) ? s.snag_tensions_n[k] : 0.0;
    });
  }
  for (const BodyRegionInfo& r : kBodyRegions)
    region_names.push_back("person_" + std::string(r.name) + "_force_n");
  for (std::size_t k = 0; k < kBodyRegions.size(); ++k) {
    column(region_names[k].c_str(), [k](const S& s) { return s.person_force_n[k]; });
  }
  text("caught_on", [](const S& s) {
    const bool caught = s.caught_region >= 0 && s.caught_region < kBodyRegionCount;
    return caught ? std::string(kBodyRegions[s.caught_region].name) : std::string("none");
  });
  column("skin_sliding_speed_mps", [](const S& s) { return s.skin_sliding_mps; });
  return py::module_::import("numpy").attr("rec").attr("fromarrays")(arrays,
                                                                     py::arg("names") = names);
}

struct PyTrialResult {
  std::string set, id, outcome, error;
  double wall_time_s = 0.0;
  py::object summary, events, chat, timeseries, verdict;
};

// `dir`: where the trial's files went; its summary.json is the summary (the writer adds the
// safety verdict's counts to the figures).
PyTrialResult Convert(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                      const runner::TrialResult& r, const fs::path& dir) {
  PyTrialResult out;
  out.set = set.name;
  out.id = trial.id;
  out.error = r.error;
  out.wall_time_s = r.wall_time_s;
  out.outcome = r.error.empty() ? r.summary.outcome : "error";
  const auto written = nlohmann::ordered_json::parse(
      r.error.empty() ? scenarios::ReadFileText(dir / set.name / trial.id / "summary.json")
                      : std::string(),
      nullptr, false);
  out.summary =
      written.is_object() ? ToPython(written) : ToPython(scenarios::TrialSummaryJson(r.summary));
  py::list events;
  for (const Event& e : r.record.events) events.append(ToPython(scenarios::EventToJson(e)));
  out.events = events;
  py::list chat;
  for (const scenarios::ChatLine& c : r.record.chat) {
    py::dict line;
    line["time_s"] = c.time_s;
    line["speaker"] = c.speaker;
    line["text"] = c.text;
    if (!c.felt.empty()) line["felt"] = c.felt;  // a pain report the comfort model raised
    chat.append(line);
  }
  out.chat = chat;
  out.timeseries = Timeseries(r.record.samples, static_cast<int>(trial.snags.size()));
  out.verdict = ToPython(scenarios::VerdictJson(r.verdict));
  return out;
}

// A trial folder written by rad run, paper, study or chat --out, read back in the shapes a run
// returns. @throws std::runtime_error naming the file that is missing or malformed.
PyTrialResult LoadTrial(const std::string& path) {
  const fs::path dir(path);
  const auto json_file = [&](const char* name) {
    auto j = nlohmann::ordered_json::parse(scenarios::ReadFileText(dir / name), nullptr, false);
    if (j.is_discarded()) throw std::runtime_error((dir / name).string() + ": not valid JSON");
    return j;
  };
  PyTrialResult out;
  out.id = dir.filename().string();
  out.set = dir.parent_path().filename().string();
  const auto summary = json_file("summary.json");
  out.summary = ToPython(summary);
  out.outcome = summary.is_object() && summary.contains("outcome") && summary["outcome"].is_string()
                    ? summary["outcome"].get<std::string>()
                    : "unknown";
  py::list events, chat;
  std::istringstream lines(scenarios::ReadFileText(dir / "events.jsonl"));
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    if (line.empty()) continue;
    auto j = nlohmann::ordered_json::parse(line, nullptr, false);
    if (!j.is_object()) {
      throw std::runtime_error((dir / "events.jsonl").string() + ":" + std::to_string(n) +
                               ": not a JSON object");
    }
    if (j.value("type", std::string()) == "chat") {
      j.erase("type");
      chat.append(ToPython(j));
    } else {
      j.erase("text");  // the log's sentence; a run's events carry the typed fields only
      events.append(ToPython(j));
    }
  }
  out.events = events;
  out.chat = chat;
  if (!fs::exists(dir / "timeseries.csv")) {
    throw std::runtime_error((dir / "timeseries.csv").string() + ": cannot read it");
  }
  const py::module_ numpy = py::module_::import("numpy");
  out.timeseries =
      numpy
          .attr("genfromtxt")((dir / "timeseries.csv").string(), py::arg("delimiter") = ",",
                              py::arg("names") = true, py::arg("dtype") = py::none(),
                              py::arg("encoding") = "utf-8")
          .attr("view")(numpy.attr("recarray"));
  out.verdict =
      fs::exists(dir / "verification.json") ? ToPython(json_file("verification.json")) : py::none();
  return out;
}

struct PySetResult {
  std::string name;
  std::vector<PyTrialResult> trials;
  py::object summary, tables;
};

// A folder for outputs nobody asked for, removed when done.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "rad-python-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a temporary folder");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<PySetResult> RunSets(const std::vector<scenarios::TrialSet>& sets, int jobs,
                                 const std::optional<std::string>& out,
                                 const std::optional<std::string>& trial,
                                 const std::optional<int>& max_trials,
                                 const std::optional<long long>& seed,
                                 const std::string& models_dir) {
  if (jobs < 1) throw py::value_error("jobs must be at least 1");
  const auto models = Models(models_dir);
  std::unique_ptr<ScratchDir> scratch;
  if (!out) scratch = std::make_unique<ScratchDir>();
  runner::BatchOptions options;
  options.run.models_dir = models_dir.empty() ? RAD_MODELS_DIR : models_dir;
  options.run.out_dir = out ? fs::path(*out) : scratch->path();
  options.run.seed_override = seed ? *seed : -1;
  options.jobs = jobs;
  options.only_trial = trial.value_or("");
  options.max_trials_per_set = max_trials.value_or(-1);
  options.progress = false;
  std::vector<runner::SetResult> results;
  {
    py::gil_scoped_release release;  // the trials run in C++ threads
    results = runner::RunSets(sets, *models, options);
    if (out) {
      runner::WriteRun(results, *out, "", models->properties);
      scenarios::WriteHtmlReport(*out);
    }
  }
  std::vector<PySetResult> converted;
  std::vector<scenarios::SetSummary> summaries;
  for (const runner::SetResult& s : results) {
    PySetResult p;
    p.name = s.set->name;
    for (std::size_t i = 0; i < s.results.size(); ++i) {
      p.trials.push_back(Convert(*s.set, *s.trials[i], s.results[i], options.run.out_dir));
    }
    p.summary = ToPython(scenarios::SetSummaryJson(s.summary));
    py::list tables;
    for (const scenarios::Table& t : scenarios::BuildTables({s.summary}, {})) {
      py::dict d;
      d["title"] = t.title;
      d["header"] = t.header;
      d["rows"] = t.rows;
      d["note"] = t.note;
      tables.append(d);
    }
    p.tables = tables;
    converted.push_back(std::move(p));
  }
  return converted;
}

scenarios::TrialSet LoadScenario(const std::string& path) {
  try {
    return scenarios::LoadTrialSet(path);
  } catch (const ConfigError& e) {
    RaiseConfigError(e);
  }
}

scenarios::TrialSet ParseScenario(const std::string& text, const std::string& name) {
  try {
    return scenarios::ParseTrialSet(text, name);
  } catch (const ConfigError& e) {
    RaiseConfigError(e);
  }
}

// The controller's configuration after defaults and validation, from YAML text or a dict.
py::object ValidateController(const py::object& config) {
  std::string text;
  if (py::isinstance<py::str>(config)) {
    text = config.cast<std::string>();
  } else if (config.is_none()) {
    text = "{}";
  } else {
    // A dict as JSON, which YAML reads.
    text = py::module_::import("json").attr("dumps")(config).cast<std::string>();
  }
  try {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw ConfigError("<controller>", e.mark.line + 1, e.mark.column + 1, e.msg);
    }
    YamlMap map(root, "<controller>");
    const ControllerConfig c = ParseControllerConfig(map);
    ValidateControllerConfig(c, "<controller>");
    return YamlToPython(ToYaml(c));
  } catch (const ConfigError& e) {
    RaiseConfigError(e);
  }
}

}  // namespace
}  // namespace rad::python

PYBIND11_MODULE(rad, m) {
  using namespace rad::python;  // NOLINT(google-build-using-namespace)
  m.doc() = "rad: simulation and evaluation harness for robot-assisted dressing";
  m.attr("__version__") = RAD_VERSION;
  static py::exception<rad::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  g_config_error = config_error.ptr();

  py::class_<rad::scenarios::TrialSet>(m, "TrialSet", "A scenario file: a set of trials")
      .def_readonly("name", &rad::scenarios::TrialSet::name)
      .def_readonly("description", &rad::scenarios::TrialSet::description)
      .def_readonly("source_file", &rad::scenarios::TrialSet::source_file)
      .def_property_readonly("trial_ids",
                             [](const rad::scenarios::TrialSet& s) {
                               std::vector<std::string> ids;
                               for (const auto& t : s.trials) ids.push_back(t.id);
                               return ids;
                             })
      .def("__len__", [](const rad::scenarios::TrialSet& s) { return s.trials.size(); })
      .def("__repr__", [](const rad::scenarios::TrialSet& s) {
        return "<rad.TrialSet " + s.name + ": " + std::to_string(s.trials.size()) + " trials>";
      });

  py::class_<PyTrialResult>(m, "TrialResult", "What one trial logged")
      .def_readonly("set", &PyTrialResult::set)
      .def_readonly("id", &PyTrialResult::id)
      .def_readonly("outcome", &PyTrialResult::outcome)
      .def_readonly("error", &PyTrialResult::error, "Why the trial could not run; empty if it ran")
      .def_readonly("wall_time_s", &PyTrialResult::wall_time_s)
      .def_readonly("summary", &PyTrialResult::summary, "The trial's summary.json, as a dict")
      .def_readonly("events", &PyTrialResult::events, "events.jsonl's events, as dicts")
      .def_readonly("chat", &PyTrialResult::chat, "The conversation: time_s, speaker, text")
      .def_readonly("timeseries", &PyTrialResult::timeseries,
                    "timeseries.csv as a numpy record array (ts['force_n'], ts.time_s)")
      .def_readonly("verdict", &PyTrialResult::verdict, "verification.json, as a dict")
      .def("__repr__", [](const PyTrialResult& r) {
        return "<rad.TrialResult " + r.set + "/" + r.id + ": " + r.outcome + ">";
      });

  py::class_<PySetResult>(m, "SetResult", "The trials of one set, its summary and tables")
      .def_readonly("name", &PySetResult::name)
      .def_readonly("trials", &PySetResult::trials)
      .def_readonly("summary", &PySetResult::summary, "The set's entry of summary.json")
      .def_readonly("tables", &PySetResult::tables, "Its tables: title, header, rows, note")
      .def("__repr__", [](const PySetResult& r) {
        return "<rad.SetResult " + r.name + ": " + std::to_string(r.trials.size()) + " trials>";
      });

  m.def("load_trial", &LoadTrial, py::arg("path"),
        "A trial folder written by a run (OUT/SET/TRIAL), read back as a TrialResult");
  m.def(
      "load_run",
      [](const std::string& path) {
        std::vector<fs::path> dirs;
        for (const auto& set : fs::directory_iterator(path)) {
          if (!set.is_directory()) continue;
          for (const auto& trial : fs::directory_iterator(set.path())) {
            if (fs::exists(trial.path() / "summary.json")) dirs.push_back(trial.path());
          }
        }
        std::sort(dirs.begin(), dirs.end());
        std::vector<PyTrialResult> trials;
        trials.reserve(dirs.size());
        for (const fs::path& d : dirs) trials.push_back(LoadTrial(d.string()));
        return trials;
      },
      py::arg("path"), "Every trial of a results folder (OUT/SET/TRIAL), in set and trial order");
  m.def("load_scenario", &LoadScenario, py::arg("path"),
        "Loads and validates a scenario file; a rad.ConfigError names file, line and column");
  m.def("parse_scenario", &ParseScenario, py::arg("text"), py::arg("name") = "<string>",
        "The same, from YAML text");
  m.def(
      "run_set",
      [](const rad::scenarios::TrialSet& set, int jobs, const std::optional<std::string>& out,
         const std::optional<std::string>& trial, const std::optional<int>& max_trials,
         const std::optional<long long>& seed, const std::string& models) {
        if (trial) {
          bool found = false;
          for (const auto& t : set.trials) found = found || t.id == *trial;
          if (!found) throw py::key_error("no trial '" + *trial + "' in " + set.source_file);
        }
        return RunSets({set}, jobs, out, trial, max_trials, seed, models).front();
      },
      py::arg("set"), py::arg("jobs") = 1, py::arg("out") = py::none(),
      py::arg("trial") = py::none(), py::arg("max_trials") = py::none(),
      py::arg("seed") = py::none(), py::arg("models") = "",
      "Runs a set's trials (`jobs` at once, the GIL released). With `out`, writes what rad run "
      "writes there; without, the files go to a temporary folder that is removed");
  m.def(
      "run_sets",
      [](const std::vector<rad::scenarios::TrialSet>& sets, int jobs,
         const std::optional<std::string>& out, const std::optional<int>& max_trials,
         const std::optional<long long>& seed, const std::string& models) {
        return RunSets(sets, jobs, out, std::nullopt, max_trials, seed, models);
      },
      py::arg("sets"), py::arg("jobs") = 1, py::arg("out") = py::none(),
      py::arg("max_trials") = py::none(), py::arg("seed") = py::none(), py::arg("models") = "",
      "Several sets in one run, as rad run with several files");
  m.def(
      "run_trial",
      [](const rad::scenarios::TrialSet& set, const std::optional<std::string>& trial,
         const std::optional<std::string>& out, const std::optional<long long>& seed,
         const std::string& models) {
        if (set.trials.empty()) throw py::value_error(set.source_file + " has no trials");
        const std::string id = trial.value_or(set.trials.front().id);
        bool found = false;
        for (const auto& t : set.trials) found = found || t.id == id;
        if (!found) throw py::key_error("no trial '" + id + "' in " + set.source_file);
        auto result = RunSets({set}, 1, out, id, std::nullopt, seed, models).front();
        return result.trials.front();
      },
      py::arg("set"), py::arg("trial") = py::none(), py::arg("out") = py::none(),
      py::arg("seed") = py::none(), py::arg("models") = "",
      "Runs one trial (default: the first) and returns what it logged");

  py::module_ nlu = m.def_submodule("nlu", "The chatbot's language understanding");
  nlu.def(
      "parse",
      [](const std::string& text, const std::string& models) {
        const auto shared = Models(models);
        return ToPython(rad::dialogue::ToRasaJson(shared->classifier.Parse(text)));
      },
      py::arg("text"), py::arg("models") = "",
      "Rasa's POST /model/parse answer for `text`: intent, entities, intent_ranking");

  py::module_ controller = m.def_submodule("controller", "The dressing controller's settings");
  controller.def(
      "default_config", [] { return ValidateController(py::none()); },
      "Every setting with its default, as a dict (controller/README.md says what each means)");
  controller.def("validate", &ValidateController, py::arg("config"),
                 "The settings after defaults and validation, from YAML text or a dict; "
                 "rad.ConfigError for an unknown key or a value out of range");
}
