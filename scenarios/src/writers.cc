#include "rad/scenarios/writers.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rad/common/yaml_reader.h"
#include "rad/controller/waypoints.h"
#include "rad/scenarios/event_json.h"

namespace rad::scenarios {
namespace {

std::string Printf(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Printf(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return std::string(buffer, static_cast<std::size_t>(std::clamp(n, 0, 511)));
}

const char* WaypointLabel(int w) { return WaypointName(w, "none"); }

// The time column of events.log [s], to the tick: "    22.258 s  ".
std::string Stamp(double t_s) { return Printf("%10s s  ", FormatTime(t_s).c_str()); }

// Merges events and chat lines by time; at equal times events come first (the prompt is
// emitted before its text is shown; a reply is typed before the event that acts on it, but is
// only received at the tick that acts on it, so the order within a tick is kept as logged).
template <typename OnEvent, typename OnChat>
void Merge(const std::vector<Event>& events, const std::vector<ChatLine>& chat, OnEvent on_event,
           OnChat on_chat) {
  std::size_t i = 0, k = 0;
  while (i < events.size() || k < chat.size()) {
    if (k >= chat.size() || (i < events.size() && events[i].time_s <= chat[k].time_s)) {
      on_event(events[i++]);
    } else {
      on_chat(chat[k++]);
    }
  }
}

std::string Note(TableKind kind) {
  std::string note;
  for (const auto& d : ColumnDefinitions()) {
    if (d.table != kind) continue;
    note += (note.empty() ? "" : " ") + d.column + ": " + d.definition + ".";
  }
  return note;
}

// Ranges are written with kRangeDash in the table data; each format substitutes its own dash.
std::string Substitute(std::string s, const std::string& dash) {
  for (std::size_t p = s.find(kRangeDash); p != std::string::npos;
       p = s.find(kRangeDash, p + dash.size())) {
    s.replace(p, 1, dash);
  }
  return s;
}

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string TexEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
      case '%':
      case '#':
      case '_':
      case '$':
        out += '\\';
        out += c;
        break;
      case '>':
        out += "$>$";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string JsonText(const nlohmann::json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_array() && j.size() == 2) {
    if (j[0].is_null()) return "none";
    return JsonText(j[0]) + "-" + JsonText(j[1]);
  }
  if (j.is_number_float()) return Printf("%.4g", j.get<double>());
  return j.dump();
}

std::string YamlText(const YAML::Node& n) {
  if (n.IsSequence() && n.size() == 2) return n[0].Scalar() + "-" + n[1].Scalar();
  return n.Scalar();
}

}  // namespace

std::string FormatFixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  return Printf("%.*f", decimals, v);
}

std::string ReadFileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read (missing?)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteFileAtomic(const std::filesystem::path& path, const std::string& content) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  // A temporary name of this process and call: processes sharing a folder (a study's shards as
  // a job array) may write the same file at the same time, and each rename must find its own.
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid()) + "." +
                                    std::to_string(counter.fetch_add(1));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

std::string FormatEventsLog(const std::vector<Event>& events, const std::vector<ChatLine>& chat,
                            const EventTextContext& context) {
  std::string out;
  Merge(
      events, chat,
      [&](const Event& e) { out += Stamp(e.time_s) + FormatEvent(e, context) + "\n"; },
      [&](const ChatLine& c) {
        out += Stamp(c.time_s) +
               (c.speaker == "robot" ? "robot says: \"" : "participant types: \"") + c.text + "\"" +
               (c.felt.empty() ? "" : " (felt: " + c.felt + ")") + "\n";
      });
  return out;
}

std::string FormatEventsJsonl(const std::vector<Event>& events, const std::vector<ChatLine>& chat,
                              const EventTextContext& context) {
  std::string out;
  Merge(
      events, chat,
      [&](const Event& e) {
        nlohmann::ordered_json j = EventToJson(e);
        j["text"] = FormatEvent(e, context);
        out += j.dump() + "\n";
      },
      [&](const ChatLine& c) {
        nlohmann::ordered_json j{{"time_s", RoundToTick(c.time_s)},
                                 {"type", "chat"},
                                 {"speaker", c.speaker},
                                 {"text", c.text}};
        if (!c.felt.empty()) j["felt"] = c.felt;
        out += j.dump() + "\n";
      });
  return out;
}

std::string FormatTimeseriesCsv(const std::vector<TimeSample>& samples, int num_snags) {
  std::string out =
      "time_s,fx_n,fy_n,fz_n,force_n,ee_speed_mps,speed_factor,state,waypoint,band,compliant,"
      "recovering,path_progress_m,reference_speed_mps,command_torque_nm,home_distance_m";
  for (int i = 0; i < num_snags; ++i) out += Printf(",snag_%d_tension_n", i + 1);
  for (const BodyRegionInfo& r : kBodyRegions) {
    out += ",person_" + std::string(r.name) + "_force_n";
  }
  out += ",caught_on,skin_sliding_speed_mps\n";
  for (const TimeSample& s : samples) {
    out +=
        Printf("%s,%.4f,%.4f,%.4f,%.4f,%.5f,%.3f,%s,%s", FormatTime(s.time_s).c_str(),
               s.force_xyz_n[0], s.force_xyz_n[1], s.force_xyz_n[2], s.force_n, s.ee_speed_mps,
               s.speed_factor, std::string(ToString(s.state)).c_str(), WaypointLabel(s.waypoint));
    out += Printf(",%s,%d,%d,%.6f,%.5f,%.4f,%.6f", std::string(ToString(s.band)).c_str(),
                  s.compliant ? 1 : 0, s.recovering ? 1 : 0, s.path_progress_m,
                  s.reference_speed_mps, s.command_torque_nm, s.home_distance_m);
    for (int i = 0; i < num_snags; ++i) {
      const double t = i < static_cast<int>(s.snag_tensions_n.size()) ? s.snag_tensions_n[i] : 0.0;
      out += Printf(",%.4f", t);
    }
    for (double f : s.person_force_n) out += Printf(",%.4f", f);
    const bool caught = s.caught_region >= 0 && s.caught_region < kBodyRegionCount;
    out += Printf(",%s,%.4f\n",
                  caught ? std::string(kBodyRegions[s.caught_region].name).c_str() : "none",
                  s.skin_sliding_mps);
  }
  return out;
}

std::vector<Table> BuildTables(const std::vector<SetSummary>& sets,
                               const FirstSnagEvents& first_snag) {
  std::vector<Table> tables;
  if (first_snag.found) {
    Table t;
    t.title = "Table 2: key events of the first escalated snag resolved with help (trial " +
              first_snag.trial_id + ")";
    t.header = {"Event", "Time (s)", "Since escalation (s)"};
    const double e0 = first_snag.escalated_s;
    auto row = [&](const std::string& what, double time) {
      t.rows.push_back({what, FormatTime(time), FormatTime(time - e0)});
    };
    row("Potential snag detected (" + FormatFixed(first_snag.potential_force_n, 2) + " N)",
        first_snag.potential_s);
    row("Escalated snag (" + FormatFixed(first_snag.escalated_force_n, 2) + " N)", e0);
    row("Robot paused", first_snag.paused_s);
    row("Switched to compliance mode", first_snag.compliance_s);
    row("User prompted via the chatbot", first_snag.prompted_s);
    row("User confirmed the adjustment", first_snag.confirmed_s);
    row("Resumed dressing", first_snag.resumed_s);
    t.note =
        "Time: trial clock from the start of the trial. Since escalation: time minus the "
        "escalation time. Recovery duration reported by the controller: " +
        FormatTime(first_snag.recovery_s) +
        " s (escalation to resolution); force at "
        "resolution: " +
        FormatFixed(first_snag.resolved_force_n, 2) + " N (filtered magnitude).";
    tables.push_back(t);
  }
  for (const SetSummary& set : sets) {
    const TableLayout& layout = LayoutFor(set.kind);
    Table t;
    t.title = layout.title + " (" + set.name + ")";
    t.header = layout.header;
    for (const auto& row : layout.rows) {
      std::vector<std::string> cells{row.front()};
      for (std::size_t i = 1; i < row.size(); ++i) {
        cells.push_back(row[i] == "-" ? "-" : SetFigure(row[i]).cell(set));
      }
      t.rows.push_back(cells);
    }
    if (!layout.per_trial.empty()) {
      for (std::size_t i = 0; i < set.trials.size(); ++i) {
        std::vector<std::string> cells{std::to_string(i + 1)};
        for (const auto& [key, figure] : layout.per_trial) {
          cells.push_back(TrialFigure(figure).cell(set.trials[i]));
        }
        t.rows.push_back(cells);
      }
    }
    t.note = Note(set.kind);
    if (layout.mean_recovery_note) {
      t.note += " Mean recovery here: " + FormatFixed(set.MeanRecoveryS(), 2) + " s.";
    }
    tables.push_back(t);
  }
  return tables;
}

std::string FormatTablesMarkdown(const std::vector<Table>& tables) {
  std::string out;
  for (const Table& t : tables) {
    out += "## " + t.title + "\n\n|";
    for (const auto& h : t.header) out += " " + h + " |";
    out += "\n|";
    for (std::size_t i = 0; i < t.header.size(); ++i) out += "---|";
    out += "\n";
    for (const auto& row : t.rows) {
      out += "|";
      for (const auto& c : row) {
        out += ' ';
        out += Substitute(c, "–");
        out += " |";
      }
      out += "\n";
    }
    out += "\n" + t.note + "\n\n";
  }
  return out;
}

std::string FormatTablesCsv(const std::vector<Table>& tables) {
  std::string out;
  for (const Table& t : tables) {
    out += CsvCell(t.title) + "\n";
    for (std::size_t i = 0; i < t.header.size(); ++i) {
      if (i > 0) out += ',';
      out += CsvCell(t.header[i]);
    }
    out += "\n";
    for (const auto& row : t.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (i > 0) out += ',';
        out += CsvCell(Substitute(row[i], "-"));
      }
      out += "\n";
    }
    out += CsvCell("Note: " + t.note) + "\n\n";
  }
  return out;
}

std::string FormatTablesTex(const std::vector<Table>& tables) {
  std::string out;
  for (const Table& t : tables) {
    out += "\\begin{table}[h!]\n\\centering\n\\caption{" + TexEscape(t.title) + "}\n";
    std::string spec = "|";
    for (std::size_t i = 0; i < t.header.size(); ++i) spec += "c|";
    out += "\\begin{tabular}{" + spec + "}\n";
    out += "\\hline\n";
    for (std::size_t i = 0; i < t.header.size(); ++i) {
      if (i > 0) out += " & ";
      out += "\\textbf{" + TexEscape(t.header[i]) + "}";
    }
    out += " \\\\ \\hline\n";
    for (const auto& row : t.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (i > 0) out += " & ";
        out += Substitute(TexEscape(row[i]), "--");
      }
      out += " \\\\ \\hline\n";
    }
    out += "\\end{tabular}\n\\par\\smallskip\\footnotesize " + TexEscape(t.note) + "\n";
    out += "\\end{table}\n\n";
  }
  return out;
}

nlohmann::json RunSummaryJson(const std::vector<SetSummary>& sets) {
  nlohmann::json j = nlohmann::json::object();
  for (const SetSummary& s : sets) j[s.name] = SetSummaryJson(s);
  return j;
}

nlohmann::json FiguresJson(const std::vector<SetSummary>& sets, const FirstSnagEvents& f) {
  nlohmann::json j = RunSummaryJson(sets);
  if (f.found) {
    auto r = [](double v) { return std::round(v * 1e4) / 1e4; };
    j["first_snag"] = {
        {"pause_after_escalation_s", r(f.paused_s - f.escalated_s)},
        {"compliance_after_pause_s", r(f.compliance_s - f.paused_s)},
        {"prompt_after_compliance_s", r(f.prompted_s - f.compliance_s)},
        {"resumed_after_confirmation_s", r(std::max(0.0, f.resumed_s - f.confirmed_s))},
        {"recovery_s", r(f.recovery_s)},
        {"resolved_force_n", r(f.resolved_force_n)},
    };
  }
  return j;
}

std::vector<ComparisonRow> Compare(const nlohmann::json& figures, const YAML::Node& reference,
                                   const std::string& file) {
  std::vector<ComparisonRow> rows;
  // Walks the reference; a mapping with `paper` is one figure.
  auto walk = [&](auto&& self, const YAML::Node& node, const nlohmann::json* ours,
                  const std::string& path) -> void {
    if (node.IsMap() && node["paper"].IsDefined()) {
      YamlMap m(node, file, path);
      const YAML::Node paper = m.Required("paper");
      const std::string rule = m.Choice("rule", "exact", {"exact", "band"});
      const std::vector<double> band = m.Doubles("band", {0.0, 0.0}, 2);
      m.String("why", "");
      m.Required("origin");
      const std::string origin = m.Choice("origin", "", {"protocol", "measured"});
      m.Finish();
      if (rule == "band" && !node["band"].IsDefined()) {
        throw m.ErrorAt(node, "'" + path + "' has rule band but no 'band'");
      }
      ComparisonRow row;
      row.figure = path;
      row.paper = YamlText(paper);
      row.rule = rule == "exact" ? "exact" : Printf("band [%g, %g]", band[0], band[1]);
      row.origin = origin;
      if (ours == nullptr) {
        row.ours = "missing";
      } else {
        row.ours = JsonText(*ours);
        if (rule == "exact") {
          if (ours->is_string()) {
            row.pass = ours->get<std::string>() == paper.Scalar();
          } else if (ours->is_number()) {
            double figure = 0.0;
            if (!paper.IsScalar() || !YAML::convert<double>::decode(paper, figure)) {
              throw m.ErrorAt(paper, "'" + path + ".paper' must be a number, as ours is");
            }
            row.pass = std::abs(ours->get<double>() - figure) < 1e-9;
          }
        } else {
          auto inside = [&](const nlohmann::json& v) {
            return v.is_number() && v.get<double>() >= band[0] - 1e-9 &&
                   v.get<double>() <= band[1] + 1e-9;
          };
          row.pass = ours->is_array()
                         ? ours->size() == 2 && inside((*ours)[0]) && inside((*ours)[1])
                         : inside(*ours);
        }
      }
      rows.push_back(row);
      return;
    }
    if (node.IsMap()) {
      for (const auto& kv : node) {
        const std::string key = kv.first.Scalar();
        const nlohmann::json* child =
            ours != nullptr && ours->is_object() && ours->contains(key) ? &(*ours)[key] : nullptr;
        self(self, kv.second, child,
             path.empty() ? key : std::string(path).append(".").append(key));
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        const nlohmann::json* child =
            ours != nullptr && ours->is_array() && i < ours->size() ? &(*ours)[i] : nullptr;
        self(self, node[i], child, path + "[" + std::to_string(i) + "]");
      }
    } else {
      throw YamlError(file, node, "'" + path + "' must be a figure (a mapping with 'paper')");
    }
  };
  if (!reference.IsMap()) throw YamlError(file, reference, "the reference must be a mapping");
  for (const auto& kv : reference) {
    const std::string table = kv.first.Scalar();
    if (table == "source") continue;
    if (!figures.contains(table)) continue;  // that set was not run
    walk(walk, kv.second, &figures[table], table);
  }
  return rows;
}

std::string ComparisonTally(const std::vector<ComparisonRow>& rows) {
  int passed = 0;
  int protocol = 0;
  int protocol_passed = 0;
  for (const auto& r : rows) {
    passed += r.pass ? 1 : 0;
    if (r.origin == "protocol") {
      ++protocol;
      protocol_passed += r.pass ? 1 : 0;
    }
  }
  const int measured = static_cast<int>(rows.size()) - protocol;
  return Printf("%d of %zu figures within the rule (protocol %d of %d, measured %d of %d)", passed,
                rows.size(), protocol_passed, protocol, passed - protocol_passed, measured);
}

std::string FormatComparison(const std::vector<ComparisonRow>& rows) {
  std::string out = "# Comparison with the paper\n\n";
  out += ComparisonTally(rows) + ".\n\n";
  out += "| Figure | Replay | Paper | Rule | Origin | Result |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out += "| " + r.figure + " | " + r.ours + " | " + r.paper + " | " + r.rule + " | " + r.origin +
           " | " + (r.pass ? "pass" : "FAIL") + " |\n";
  }
  out +=
      "\nexact: the replay's value equals the paper's. band [lo, hi]: the replay's value, or "
      "both ends of its range, lie within [lo, hi]. Ranges are written min-max.\n"
      "protocol: the scenario or the configuration fixes the figure (scheduled snags and how each "
      "is built, the participant's scripted answers and timings, configured timeouts, the band "
      "that defines a potential snag, scheduled pain reports), so matching the paper shows the "
      "protocol was run. measured: the figure comes out of the simulation (peak forces, times set "
      "by the robot's motion, retraction cycles, what the participant feels). "
      "results/reference/paper.yaml says which is which; in a set with no injected snag and no "
      "scheduled pain report (scenarios/emergent/) every figure is measured.\n";
  return out;
}

bool AllPass(const std::vector<ComparisonRow>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.pass; });
}

TrialSummary WriteTrialOutputs(const std::filesystem::path& dir, const TrialSet& set,
                               const TrialSpec& trial, const TrialRecord& record,
                               const verification::PropertySet* properties, bool online,
                               TrialVerdict* verdict) {
  const std::filesystem::path out = dir / set.name / trial.id;
  EventTextContext context{
      trial.controller.force.potential_snag_n, trial.controller.force.hazardous_n, {}};
  if (properties != nullptr) {
    for (const auto& p : properties->properties) context.property_names.push_back(p.name);
  }
  const std::string csv = FormatTimeseriesCsv(record.samples, static_cast<int>(trial.snags.size()));
  WriteFileAtomic(out / "events.log", FormatEventsLog(record.events, record.chat, context));
  WriteFileAtomic(out / "events.jsonl", FormatEventsJsonl(record.events, record.chat, context));
  WriteFileAtomic(out / "timeseries.csv", csv);
  WriteFileAtomic(out / "scenario.resolved.yaml", EmitYaml(ResolvedTrialYaml(set, trial)));
  TrialSummary summary = SummarizeTrial(trial.id, trial.mode, record.events, record.samples);
  nlohmann::json json = TrialSummaryJson(summary);
  if (properties != nullptr) {
    // The logs as written, read back: the same frames `rad verify` checks later.
    TrialVerdict v =
        CheckFrames(*properties, verification::ConfigConstants(trial.controller),
                    FramesFromLogs(csv, (out / "timeseries.csv").string(), record.events),
                    record.events, online);
    v.set = set.name;
    v.trial = trial.id;
    WriteFileAtomic(out / "verification.json", VerdictJson(v).dump(2) + "\n");
    nlohmann::json counts = nlohmann::json::object();
    for (const PropertyVerdict& p : v.properties) {
      counts[p.name] = std::max(p.violations, p.online_violations);
    }
    json["property_violations"] = counts;
    if (verdict != nullptr) *verdict = std::move(v);
  }
  WriteFileAtomic(out / "summary.json", json.dump(2) + "\n");
  return summary;
}

std::vector<ComparisonRow> WriteRunOutputs(const std::filesystem::path& dir,
                                           const std::vector<SetSummary>& sets,
                                           const FirstSnagEvents& first_snag,
                                           const std::string& reference_path,
                                           const std::vector<std::string>& unscripted) {
  const std::vector<Table> tables = BuildTables(sets, first_snag);
  WriteFileAtomic(dir / "tables.md", "# Tables\n\n" + FormatTablesMarkdown(tables));
  WriteFileAtomic(dir / "tables.csv", FormatTablesCsv(tables));
  WriteFileAtomic(dir / "tables.tex", FormatTablesTex(tables));
  WriteFileAtomic(dir / "summary.json", RunSummaryJson(sets).dump(2) + "\n");
  if (reference_path.empty()) return {};
  std::vector<ComparisonRow> rows =
      Compare(FiguresJson(sets, first_snag), LoadYamlFile(reference_path), reference_path);
  for (ComparisonRow& r : rows) {
    const std::string table = r.figure.substr(0, r.figure.find('.'));
    if (std::find(unscripted.begin(), unscripted.end(), table) != unscripted.end()) {
      r.origin = "measured";
    }
  }
  WriteFileAtomic(dir / "comparison.md", FormatComparison(rows));
  return rows;
}

}  // namespace rad::scenarios
