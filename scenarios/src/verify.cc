#include "rad/scenarios/verify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"
#include "rad/controller/controller_config.h"
#include "rad/controller/waypoints.h"
#include "rad/scenarios/event_json.h"
#include "rad/scenarios/writers.h"

namespace rad::scenarios {
namespace {

using verification::Frame;
using verification::kNumSignals;
using verification::kSignals;
using verification::Signal;
using verification::SignalKind;

// Rows and events are stamped to the 1 ms tick: within half a tick they are the same tick [s].
constexpr double kHalfTickS = 5e-4;
// Frames of context printed before a violation, and the violation's own.
constexpr int kTraceFrames = 4;

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

// The column of each signal in `header`, -1 when absent; `time` gets the time_s column.
std::array<int, kNumSignals> SignalColumns(const std::vector<std::string>& header, int* time) {
  std::array<int, kNumSignals> columns{};
  columns.fill(-1);
  *time = -1;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (header[c] == "time_s") *time = c;
    if (const auto s = verification::FindSignal(header[c])) columns[static_cast<int>(*s)] = c;
  }
  return columns;
}

double ParseCell(const std::string& cell, const verification::SignalInfo& info, bool* ok) {
  *ok = true;
  if (info.kind == SignalKind::kState || info.kind == SignalKind::kBand) {
    const int v = verification::EnumValue(info.kind, cell);
    *ok = v >= 0;
    return v;
  }
  if (info.signal == Signal::kWaypoint) {
    if (cell == "none") return -1.0;
    const int w = WaypointIndex(cell);
    *ok = w >= 0;
    return w;
  }
  if (cell.empty() || cell == "nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  *ok = end != cell.c_str() && *end == '\0';
  return v;
}

std::string FormatValue(Signal s, double v) {
  const verification::SignalInfo& info = kSignals[static_cast<int>(s)];
  if (std::isnan(v)) return "unknown";
  switch (info.kind) {
    case SignalKind::kState:
      return std::string(ToString(static_cast<ControllerState>(static_cast<int>(v))));
    case SignalKind::kBand:
      return std::string(ToString(static_cast<ForceBand>(static_cast<int>(v))));
    case SignalKind::kBool:
      return v > 0.5 ? "true" : "false";
    case SignalKind::kNumber:
      break;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string TraceLine(const Frame& f, const verification::Property& p) {
  std::string line = FormatTime(f.time_s) + " s:";
  for (Signal s : p.signals) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on the chain of + here.
    line += ' ';
    line += kSignals[static_cast<int>(s)].name;
    line += '=';
    line += FormatValue(s, f[s]);
  }
  std::string events;
  for (int i = 0; i < kNumEventTypes; ++i) {
    if ((f.events & (1U << i)) != 0) {
      events += (events.empty() ? "" : ", ") + std::string(ToString(static_cast<EventType>(i)));
    }
  }
  for (int i = 0; i < kNumRequests; ++i) {
    if ((f.requests & (1U << i)) != 0) {
      events +=
          (events.empty() ? "" : ", ") + verification::RequestAtomName(static_cast<Request>(i));
    }
  }
  if (!events.empty()) line += " | " + events;
  return line;
}

}  // namespace

bool TrialVerdict::Holds() const {
  return std::all_of(properties.begin(), properties.end(), [](const PropertyVerdict& p) {
    return p.violations == 0 && p.online_violations <= 0;
  });
}

std::vector<Event> ParseEventsJsonl(const std::string& text, const std::string& name) {
  std::vector<Event> events;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.is_object() && j.value("type", "") == "chat") continue;
      events.push_back(EventFromJson(j));
    } catch (const std::exception& e) {
      throw std::runtime_error(name + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  return events;
}

std::vector<Signal> LoggedSignals(const std::string& timeseries_csv) {
  const std::string header = timeseries_csv.substr(0, timeseries_csv.find('\n'));
  int time = -1;
  const auto columns = SignalColumns(SplitCsv(header), &time);
  std::vector<Signal> out;
  for (int i = 0; i < kNumSignals; ++i) {
    if (columns[i] >= 0) out.push_back(static_cast<Signal>(i));
  }
  return out;
}

std::vector<Frame> FramesFromLogs(const std::string& timeseries_csv, const std::string& name,
                                  const std::vector<Event>& events) {
  std::istringstream in(timeseries_csv);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(name + ": empty (no header)");
  const std::vector<std::string> header = SplitCsv(line);
  int time_column = -1;
  const auto columns = SignalColumns(header, &time_column);
  if (time_column < 0) throw std::runtime_error(name + ":1: no time_s column in the header");
  std::vector<Frame> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error(name + ":" + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    }
    Frame f;
    f.value.fill(std::numeric_limits<double>::quiet_NaN());
    char* end = nullptr;
    f.time_s = std::strtod(cells[time_column].c_str(), &end);
    if (end == cells[time_column].c_str() || !std::isfinite(f.time_s) ||
        (!rows.empty() && f.time_s < rows.back().time_s)) {
      throw std::runtime_error(name + ":" + std::to_string(number) + ": bad or decreasing time '" +
                               cells[time_column] + "'");
    }
    for (int s = 0; s < kNumSignals; ++s) {
      if (columns[s] < 0) continue;
      bool ok = true;
      f.value[s] = ParseCell(cells[columns[s]], kSignals[s], &ok);
      if (!ok) {
        throw std::runtime_error(name + ":" + std::to_string(number) + ": '" + cells[columns[s]] +
                                 "' is not a value of " + std::string(kSignals[s].name));
      }
    }
    rows.push_back(f);
  }
  // Merge: every row is a frame; an event between rows gets a frame of its own, its signals
  // held from the frame before (from the first row before any row).
  std::vector<Frame> out;
  out.reserve(rows.size() + 16);
  std::size_t e = 0;
  auto held = [&](double t) {
    Frame f = !out.empty() ? out.back() : !rows.empty() ? rows.front() : Frame{};
    if (out.empty() && rows.empty()) f.value.fill(std::numeric_limits<double>::quiet_NaN());
    f.time_s = t;
    f.events = 0;
    f.requests = 0;
    f.acted = 0;
    return f;
  };
  auto add_events_at = [&](Frame* f) {
    while (e < events.size() && events[e].time_s <= f->time_s + kHalfTickS) f->Add(events[e++]);
  };
  for (const Frame& row : rows) {
    while (e < events.size() && events[e].time_s < row.time_s - kHalfTickS) {
      Frame f = held(events[e].time_s);
      add_events_at(&f);
      out.push_back(f);
    }
    Frame f = row;
    add_events_at(&f);
    out.push_back(f);
  }
  while (e < events.size()) {
    Frame f = held(events[e].time_s);
    add_events_at(&f);
    out.push_back(f);
  }
  return out;
}

TrialVerdict CheckFrames(const verification::PropertySet& properties,
                         const verification::Constants& constants, const std::vector<Frame>& frames,
                         const std::vector<Event>& events, bool online_monitored) {
  verification::Monitor monitor(properties, constants);
  TrialVerdict v;
  v.frames = static_cast<int>(frames.size());
  for (int i = 0; i < monitor.size(); ++i) {
    PropertyVerdict p;
    p.name = monitor.property(i).name;
    p.on_violation = std::string(ToString(monitor.property(i).on_violation));
    p.online_violations = online_monitored ? 0 : -1;
    v.properties.push_back(p);
  }
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (monitor.Step(frames[k]) == 0) continue;
    for (int n = 0; n < monitor.new_count(); ++n) {
      const int i = monitor.new_violations()[n];
      PropertyVerdict& p = v.properties[i];
      ++p.violations;
      if (static_cast<int>(p.details.size()) >= kMaxDetails) continue;
      ViolationDetail d;
      d.time_s = frames[k].time_s;
      const std::size_t from = k >= kTraceFrames ? k - kTraceFrames : 0;
      for (std::size_t j = from; j <= k; ++j) {
        d.trace.push_back(TraceLine(frames[j], monitor.property(i)));
      }
      p.details.push_back(std::move(d));
    }
  }
  if (online_monitored) {
    for (const Event& e : events) {
      if (const auto* pv = e.As<ev::PropertyViolated>()) {
        if (pv->property >= 0 && pv->property < monitor.size()) {
          ++v.properties[pv->property].online_violations;
        }
      }
    }
  }
  return v;
}

std::vector<std::filesystem::path> FindTrialDirs(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  auto is_trial = [](const std::filesystem::path& p) {
    return std::filesystem::is_regular_file(p / "timeseries.csv") &&
           std::filesystem::is_regular_file(p / "events.jsonl");
  };
  if (is_trial(dir)) return {dir};
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory() && is_trial(it->path())) out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TrialVerdict VerifyTrialDir(const std::filesystem::path& dir,
                            const verification::PropertySet& properties) {
  const std::filesystem::path resolved = dir / "scenario.resolved.yaml";
  const YAML::Node root = LoadYamlFile(resolved.string());
  YamlMap top(root, resolved.string());
  YamlMap controller_map = top.Map("controller");
  const ControllerConfig config = ParseControllerConfig(controller_map);
  const std::vector<Event> events =
      ParseEventsJsonl(ReadFileText(dir / "events.jsonl"), (dir / "events.jsonl").string());
  const std::string csv = ReadFileText(dir / "timeseries.csv");
  const std::vector<Signal> logged = LoggedSignals(csv);
  for (const verification::Property& p : properties.properties) {
    for (Signal s : p.signals) {
      if (std::find(logged.begin(), logged.end(), s) == logged.end()) {
        throw ConfigError(p.file, p.line, p.column,
                          "property '" + p.name + "' reads " +
                              std::string(kSignals[static_cast<int>(s)].name) + ", which " +
                              (dir / "timeseries.csv").string() + " has no column for");
      }
    }
  }
  // The online verdicts count when the run monitored this very list of properties.
  bool same_set = false;
  if (std::filesystem::is_regular_file(dir / "verification.json")) {
    try {
      const nlohmann::json j = nlohmann::json::parse(ReadFileText(dir / "verification.json"));
      std::vector<std::string> names;
      for (const auto& p : j.at("properties")) names.push_back(p.at("name").get<std::string>());
      same_set = names.size() == properties.properties.size();
      for (std::size_t i = 0; same_set && i < names.size(); ++i) {
        same_set = names[i] == properties.properties[i].name;
      }
    } catch (const std::exception&) {
      same_set = false;  // unreadable: the logs alone decide
    }
  }
  TrialVerdict v =
      CheckFrames(properties, verification::ConfigConstants(config),
                  FramesFromLogs(csv, (dir / "timeseries.csv").string(), events), events, same_set);
  v.trial = dir.filename().string();
  v.set = dir.parent_path().filename().string();
  return v;
}

nlohmann::ordered_json VerdictJson(const TrialVerdict& v) {
  nlohmann::ordered_json j;
  j["set"] = v.set;
  j["trial"] = v.trial;
  j["holds"] = v.Holds();
  j["frames"] = v.frames;
  j["properties"] = nlohmann::ordered_json::array();
  for (const PropertyVerdict& p : v.properties) {
    nlohmann::ordered_json o;
    o["name"] = p.name;
    o["on_violation"] = p.on_violation;
    o["holds"] = p.violations == 0 && p.online_violations <= 0;
    o["violations"] = p.violations;
    if (p.online_violations >= 0) o["online_violations"] = p.online_violations;
    o["first_violations"] = nlohmann::ordered_json::array();
    for (const ViolationDetail& d : p.details) {
      o["first_violations"].push_back({{"time_s", RoundToTick(d.time_s)}, {"trace", d.trace}});
    }
    j["properties"].push_back(o);
  }
  return j;
}

std::string FormatVerificationTable(const std::vector<TrialVerdict>& verdicts,
                                    const verification::PropertySet& properties) {
  std::string out = "# Verification\n\n";
  int holding = 0;
  for (const TrialVerdict& v : verdicts) holding += v.Holds() ? 1 : 0;
  out += std::to_string(holding) + " of " + std::to_string(verdicts.size()) +
         " trials satisfy every property (" + properties.file + ").\n\n";
  out +=
      "| Property | On violation | Trials checked | Trials violating | Violations (logs) | "
      "Violations (online) |\n|---|---|---|---|---|---|\n";
  std::vector<std::string> firsts;
  for (std::size_t i = 0; i < properties.properties.size(); ++i) {
    const verification::Property& p = properties.properties[i];
    int violating = 0;
    int offline = 0;
    int online = 0;
    bool monitored = false;
    for (const TrialVerdict& v : verdicts) {
      if (i >= v.properties.size()) continue;
      const PropertyVerdict& pv = v.properties[i];
      offline += pv.violations;
      if (pv.online_violations >= 0) {
        monitored = true;
        online += pv.online_violations;
      }
      violating += (pv.violations > 0 || pv.online_violations > 0) ? 1 : 0;
      if (!pv.details.empty() && firsts.size() < 10) {
        firsts.push_back("- `" + p.name + "` in " + v.set + "/" + v.trial + " at " +
                         FormatTime(pv.details.front().time_s) +
                         " s: " + pv.details.front().trace.back());
      }
    }
    out += "| " + p.name + " | " + std::string(ToString(p.on_violation)) + " | " +
           std::to_string(verdicts.size()) + " | " + std::to_string(violating) + " | " +
           std::to_string(offline) + " | " + (monitored ? std::to_string(online) : "-") + " |\n";
  }
  if (!firsts.empty()) out += "\nFirst violations:\n\n";
  for (const std::string& f : firsts) out += f + "\n";
  out +=
      "\nViolations (logs): runs of logged frames (a row every sample period and at every tick "
      "with an event) where the property is false, checked after the trial. Violations "
      "(online): the same properties checked at every 1 ms control tick while the trial ran; "
      "- when the trial ran without them. Each trial's verification.json has the traces.\n";
  return out;
}

}  // namespace rad::scenarios
