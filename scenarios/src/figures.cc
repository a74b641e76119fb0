// The figures and tables of the paper, each declared once: summary.json, the tables in
// md/csv/tex and the column definitions under them all come from these declarations.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rad/scenarios/metrics.h"

namespace rad::scenarios {
namespace {

using TrialFig = Figure<TrialSummary>;

constexpr const char* kPersonPeakDefinition =
    "peak force on the person in the simulated world (contacts of the sleeve and the robot, and "
    "snags anchored on the limb), highest over hand, forearm, elbow, upper arm and "
    "shoulder/torso; each trial's summary.json has every region's peak and its time above the "
    "ISO/TS 15066 quasi-static limit";
using SetFig = Figure<SetSummary>;

// Figures in summary.json carry 4 decimals: enough for ms and cN, and stable across platforms.
double Round4(double v) { return std::round(v * 1e4) / 1e4; }

nlohmann::json RangeJson(const Range& r) {
  if (r.empty()) return nlohmann::json::array({nullptr, nullptr});
  return nlohmann::json::array({Round4(r.min), Round4(r.max)});
}

nlohmann::json NumberOrNull(double v) {
  if (!std::isfinite(v)) return nullptr;
  return Round4(v);
}

std::string Fixed2(double v) {
  if (!std::isfinite(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string RangeCell(const Range& r) {
  if (r.empty()) return "-";
  return Fixed2(r.min) + kRangeDash + Fixed2(r.max);
}

std::string TitleCase(const std::string& s) {
  if (s == "completed") return "Completed";
  if (s == "aborted") return "Aborted";
  if (s == "emergency_stop") return "Emergency Stop";
  if (s == "unfinished") return "Unfinished";
  return s;
}

TrialFig Count(const char* key, int TrialSummary::*member, const char* definition) {
  return {key, "count", definition,
          [=](const TrialSummary& t) { return nlohmann::json(t.*member); },
          [=](const TrialSummary& t) { return std::to_string(t.*member); }};
}

TrialFig MinMax(const char* key, Range TrialSummary::*member, const char* unit,
                const char* definition) {
  return {key, unit, definition, [=](const TrialSummary& t) { return RangeJson(t.*member); },
          [=](const TrialSummary& t) { return RangeCell(t.*member); }};
}

TrialFig Text(const char* key, std::string TrialSummary::*member, const char* definition) {
  return {key, "", definition, [=](const TrialSummary& t) { return nlohmann::json(t.*member); },
          [=](const TrialSummary& t) { return t.*member; }};
}

// The force on the person: the highest over the regions, then per region its peak and the time
// above its ISO/TS 15066 quasi-static limit (rad/common/body_regions.h).
void AddPersonFigures(std::vector<TrialFig>* out) {
  using T = TrialSummary;
  out->push_back({"person_peak_n", "N", "peak force on the person, highest over the body regions",
                  [](const T& t) { return nlohmann::json(Round4(t.PersonPeakN())); },
                  [](const T& t) { return Fixed2(t.PersonPeakN()); }});
  for (int r = 0; r < kBodyRegionCount; ++r) {
    const std::string name(kBodyRegions[r].name);
    std::string above = "time the force on the person's " + name + " spent above ";
    above += Fixed2(kBodyRegions[r].quasi_static_limit_n);
    above += " N (ISO/TS 15066 quasi-static)";
    out->push_back({"person_" + name + "_peak_n", "N", "peak force on the person's " + name,
                    [r](const T& t) { return nlohmann::json(Round4(t.person_peak_n[r])); },
                    [r](const T& t) { return Fixed2(t.person_peak_n[r]); }});
    out->push_back({"person_" + name + "_above_limit_s", "s", above,
                    [r](const T& t) { return nlohmann::json(Round4(t.person_above_limit_s[r])); },
                    [r](const T& t) { return Fixed2(t.person_above_limit_s[r]); }});
  }
}

std::vector<TrialFig> BuildTrialFigures() {
  using T = TrialSummary;
  std::vector<TrialFig> out{
      Text("id", &T::id, "the trial's id"),
      {"mode", "", "the trial's strategy mode",
       [](const T& t) { return nlohmann::json(std::string(ToString(t.mode))); },
       [](const T& t) { return std::string(ToString(t.mode)); }},
      {"outcome", "", "the terminal state: completed, aborted, emergency_stop or unfinished",
       [](const T& t) { return nlohmann::json(t.outcome); },
       [](const T& t) { return TitleCase(t.outcome); }},
      Text("abort_reason", &T::abort_reason, "why the last abort started, or none"),
      {"duration_s", "s", "time of the last event or logged sample",
       [](const T& t) { return nlohmann::json(Round4(t.duration_s)); },
       [](const T& t) { return Fixed2(t.duration_s); }},
      Count("snags", &T::snags, "snag episodes (potential threshold crossed upwards)"),
      Count("potential_snags", &T::potential_snags, "snags that never crossed the hazardous one"),
      Count("potential_resolved", &T::potential_resolved,
            "potential snags that ended resolved (force back in the normal band)"),
      Count("escalated_snags", &T::escalated_snags, "snags that crossed the hazardous threshold"),
      Count("escalated_resolved", &T::escalated_resolved, "escalated snags declared resolved"),
      Count("escalated_aborted", &T::escalated_aborted,
            "escalated snags still open when an abort started"),
      Count("hazardous_entries", &T::hazardous_entries, "entries into the hazardous force band"),
      Count("aborts", &T::aborts, "aborts started (any reason)"),
      Count("attempts", &T::attempts, "autonomous retract-and-retry cycles started"),
      Count("resolved_attempts", &T::resolved_attempts, "attempts in snags that were resolved"),
      Count("timeouts", &T::timeouts, "escalated snags the recovery gave up on"),
      Count("timeout_attempts", &T::timeout_attempts, "attempts in snags that timed out"),
      MinMax("potential_force_n", &T::potential_force_n, "N",
             "peak filtered force of each potential snag, min-max"),
      MinMax("potential_time_s", &T::potential_time_s, "s",
             "start to resolution of each resolved potential snag, min-max"),
      MinMax("resolved_force_n", &T::resolved_force_n, "N",
             "peak filtered force of each resolved escalated snag, min-max"),
      MinMax("resolved_time_s", &T::resolved_time_s, "s",
             "escalation to resolution of each resolved escalated snag, min-max"),
      MinMax("aborted_force_n", &T::aborted_force_n, "N",
             "peak filtered force of each escalated snag open at an abort, min-max"),
      MinMax("aborted_time_s", &T::aborted_time_s, "s",
             "escalation to the start of the abort of each of those, min-max"),
      MinMax("timeout_force_n", &T::timeout_force_n, "N",
             "peak filtered force of each timed-out snag, min-max"),
      MinMax("timeout_time_s", &T::timeout_time_s, "s",
             "escalation to the timeout event of each timed-out snag, min-max"),
      MinMax("escalated_force_n", &T::escalated_force_n, "N",
             "peak filtered force of each escalated snag, min-max"),
      {"recovery_durations_s", "s", "escalation to resolution of each resolved escalated snag",
       [](const T& t) {
         nlohmann::json rec = nlohmann::json::array();
         for (double d : t.recovery_durations_s) rec.push_back(Round4(d));
         return rec;
       },
       [](const T& t) { return std::to_string(t.recovery_durations_s.size()); }},
      Count("trajectory_hri_pauses", &T::trajectory_pauses, "waypoints reached (a hold at each)"),
      Count("pain_hri_pauses", &T::pain_pauses, "prompts after a pain report"),
      Count("speed_check_hri_pauses", &T::speed_check_pauses, "prompts after a speed reduction"),
      Count("snag_prompts", &T::snag_prompts, "prompts asking the person to assist or abort"),
      Count("replies", &T::replies, "requests the controller received"),
      Text("waypoint_reached", &T::waypoint_reached, "the furthest waypoint reached, or none"),
  };
  AddPersonFigures(&out);
  return out;
}

std::vector<SetFig> BuildSetFigures() {
  std::vector<SetFig> out{
      {"trials", "count", "trials run in the set",
       [](const SetSummary& s) { return nlohmann::json(s.trials.size()); },
       [](const SetSummary& s) { return std::to_string(s.trials.size()); }},
      {"mean_recovery_s", "s", "mean escalation-to-resolution time of the resolved escalated snags",
       [](const SetSummary& s) { return NumberOrNull(s.MeanRecoveryS()); },
       [](const SetSummary& s) { return Fixed2(s.MeanRecoveryS()); }},
  };
  for (const TrialFig& f : TrialFigures()) {
    out.push_back({f.key, f.unit, f.definition,
                   [json = f.json](const SetSummary& s) { return json(s.total); },
                   [cell = f.cell](const SetSummary& s) { return cell(s.total); }});
  }
  return out;
}

std::vector<TableLayout> BuildLayouts() {
  using K = TableKind;
  TableLayout human;
  human.kind = K::kHumanIntervention;
  human.title = "Table 4: human-assisted snag resolution";
  human.header = {"",       "Trials",    "Snags",    "Pot. Snags",     "Esc. Snags",
                  "Aborts", "Force (N)", "Time (s)", "Person peak (N)"};
  human.rows = {
      {"All", "trials", "snags", "potential_snags", "escalated_snags", "aborts", "-", "-",
       "person_peak_n"},
      {"Potential Snags", "-", "-", "potential_snags", "-", "-", "potential_force_n",
       "potential_time_s", "-"},
      {"Esc. Snags (Resolved)", "-", "-", "-", "escalated_resolved", "-", "resolved_force_n",
       "resolved_time_s", "-"},
      {"Aborted Tasks", "-", "-", "-", "escalated_aborted", "aborts", "aborted_force_n",
       "aborted_time_s", "-"},
  };
  human.set_keys = {"trials",
                    "snags",
                    "potential_snags",
                    "escalated_snags",
                    "escalated_resolved",
                    "aborts",
                    "potential_force_n",
                    "potential_time_s",
                    "resolved_force_n",
                    "resolved_time_s",
                    "aborted_force_n",
                    "aborted_time_s",
                    "mean_recovery_s",
                    "person_peak_n"};
  human.mean_recovery_note = true;
  human.columns = {
      {K::kHumanIntervention, "Trials", "trials", "trials run in the set"},
      {K::kHumanIntervention, "Snags", "snags",
       "snag episodes: each starts when the filtered force rises from the normal band above "
       "the potential threshold (15 N), or straight above the hazardous one"},
      {K::kHumanIntervention, "Pot. Snags", "potential_snags",
       "snags whose force never crossed the hazardous threshold (35 N)"},
      {K::kHumanIntervention, "Esc. Snags", "escalated_snags",
       "snags whose force crossed the hazardous threshold (35 N)"},
      {K::kHumanIntervention, "Aborts", "aborts",
       "trials in which an abort started (any reason); the breakdown row counts escalated snags "
       "still open when it started"},
      {K::kHumanIntervention, "Esc. Snags (Resolved)", "escalated_resolved",
       "escalated snags the controller declared resolved (person freed it, or a retried path "
       "went through with the force back in the normal band)"},
      {K::kHumanIntervention, "Force (N)", "*_force_n",
       "min-max over the snags of the row of each snag's peak filtered force, from its start to "
       "its resolution or abort"},
      {K::kHumanIntervention, "Time (s)", "*_time_s",
       "min-max over the snags of the row of: potential, start to resolution; escalated "
       "resolved, escalation to resolution; aborted, escalation to the start of the abort"},
      {K::kHumanIntervention, "Mean recovery (s)", "mean_recovery_s",
       "mean escalation-to-resolution time of the resolved escalated snags"},
      {K::kHumanIntervention, "Person peak (N)", "person_peak_n", kPersonPeakDefinition},
  };

  TableLayout autonomous;
  autonomous.kind = K::kAutonomousRecovery;
  autonomous.title = "Table 5: autonomous snag mitigation";
  autonomous.header = {"",         "Trials",    "Snags",    "Pot. Res.",      "Esc. Snags",
                       "Attempts", "Force (N)", "Time (s)", "Person peak (N)"};
  autonomous.rows = {
      {"All", "trials", "snags", "potential_resolved", "escalated_snags", "attempts", "-", "-",
       "person_peak_n"},
      {"Pot. Snags", "-", "-", "potential_resolved", "-", "-", "potential_force_n",
       "potential_time_s", "-"},
      {"Esc. Resolved", "-", "-", "-", "escalated_resolved", "resolved_attempts",
       "resolved_force_n", "resolved_time_s", "-"},
      {"Timeout Cases", "-", "-", "-", "timeouts", "timeout_attempts", "timeout_force_n",
       "timeout_time_s", "-"},
  };
  autonomous.set_keys = {"trials",
                         "snags",
                         "potential_resolved",
                         "escalated_snags",
                         "attempts",
                         "escalated_resolved",
                         "resolved_attempts",
                         "timeouts",
                         "timeout_attempts",
                         "potential_force_n",
                         "potential_time_s",
                         "resolved_force_n",
                         "resolved_time_s",
                         "timeout_force_n",
                         "timeout_time_s",
                         "mean_recovery_s",
                         "person_peak_n"};
  autonomous.mean_recovery_note = true;
  autonomous.columns = {
      {K::kAutonomousRecovery, "Trials", "trials", "trials run in the set"},
      {K::kAutonomousRecovery, "Snags", "snags", "snag episodes, as in the human table"},
      {K::kAutonomousRecovery, "Pot. Res.", "potential_resolved",
       "snags that never crossed 35 N and ended with the force back in the normal band"},
      {K::kAutonomousRecovery, "Esc. Snags", "escalated_snags", "snags that crossed 35 N"},
      {K::kAutonomousRecovery, "Attempts", "attempts",
       "autonomous retract-and-retry cycles started, over all snags; the breakdown rows split "
       "them by the snag they belong to (resolved_attempts, timeout_attempts)"},
      {K::kAutonomousRecovery, "Esc. Resolved", "escalated_resolved",
       "escalated snags resolved by the recovery"},
      {K::kAutonomousRecovery, "Timeout Cases", "timeouts",
       "escalated snags on which the recovery gave up after its timeout (40 s)"},
      {K::kAutonomousRecovery, "Force (N)", "*_force_n",
       "min-max of each snag's peak filtered force, as in the human table"},
      {K::kAutonomousRecovery, "Time (s)", "*_time_s",
       "potential: start to resolution; resolved: escalation to resolution; timeout: escalation "
       "to the timeout event"},
      {K::kAutonomousRecovery, "Mean recovery (s)", "mean_recovery_s",
       "mean escalation-to-resolution time of the resolved escalated snags"},
      {K::kAutonomousRecovery, "Person peak (N)", "person_peak_n", kPersonPeakDefinition},
  };

  TableLayout pain;
  pain.kind = K::kPain;
  pain.title = "Table 6: dressing with pain feedback";
  pain.header = {"Trial",
                 "Trajectory HRI Pauses",
                 "Pain HRI Pauses",
                 "Speed Check HRI Pauses",
                 "Waypoints Reached",
                 "Task Status",
                 "Person peak (N)"};
  pain.per_trial = {{"trajectory_hri_pauses", "trajectory_hri_pauses"},
                    {"pain_hri_pauses", "pain_hri_pauses"},
                    {"speed_check_hri_pauses", "speed_check_hri_pauses"},
                    {"waypoint_reached", "waypoint_reached"},
                    {"status", "outcome"},
                    {"person_peak_n", "person_peak_n"}};
  pain.columns = {
      {K::kPain, "Trajectory HRI Pauses", "trajectory_hri_pauses",
       "waypoints reached (hand alignment, LWRS, LELB, LSHO): the robot holds at each for a pose "
       "update"},
      {K::kPain, "Pain HRI Pauses", "pain_hri_pauses",
       "prompts asking, after a pain report, whether to go gentler or abort"},
      {K::kPain, "Speed Check HRI Pauses", "speed_check_hri_pauses",
       "prompts asking, after a speed reduction, whether the new speed is comfortable"},
      {K::kPain, "Waypoints Reached", "waypoint_reached", "the furthest waypoint reached"},
      {K::kPain, "Task Status", "status",
       "the terminal state: completed, aborted, emergency_stop, or unfinished (cut off)"},
      {K::kPain, "Person peak (N)", "person_peak_n", kPersonPeakDefinition},
  };

  TableLayout baseline;
  baseline.kind = K::kBaseline;
  baseline.title = "Table 7: no control strategy";
  baseline.header = {"Trial", "Escalated Snags (>35N)", "Force Range (N)", "Outcome",
                     "Person peak (N)"};
  baseline.per_trial = {{"escalated_snags", "escalated_snags"},
                        {"force_n", "escalated_force_n"},
                        {"outcome", "outcome"},
                        {"person_peak_n", "person_peak_n"}};
  baseline.columns = {
      {K::kBaseline, "Escalated Snags (>35N)", "escalated_snags",
       "snag episodes whose force crossed 35 N (an episode ends when the force is back in the "
       "normal band)"},
      {K::kBaseline, "Force Range (N)", "force_n",
       "min-max over the escalated snags of each one's peak filtered force"},
      {K::kBaseline, "Outcome", "outcome", "the terminal state, as in the pain table"},
      {K::kBaseline, "Person peak (N)", "person_peak_n", kPersonPeakDefinition},
  };
  return {human, autonomous, pain, baseline};
}

template <typename T>
const Figure<T>& Find(const std::vector<Figure<T>>& figures, const std::string& key) {
  for (const Figure<T>& f : figures) {
    if (f.key == key) return f;
  }
  throw std::out_of_range("no figure '" + key + "'");
}

}  // namespace

const std::vector<Figure<TrialSummary>>& TrialFigures() {
  static const std::vector<TrialFig> kFigures = BuildTrialFigures();
  return kFigures;
}

const std::vector<Figure<SetSummary>>& SetFigures() {
  static const std::vector<SetFig> kFigures = BuildSetFigures();
  return kFigures;
}

const Figure<TrialSummary>& TrialFigure(const std::string& key) {
  return Find(TrialFigures(), key);
}

const Figure<SetSummary>& SetFigure(const std::string& key) { return Find(SetFigures(), key); }

const TableLayout& LayoutFor(TableKind kind) {
  static const std::vector<TableLayout> kLayouts = BuildLayouts();
  for (const TableLayout& l : kLayouts) {
    if (l.kind == kind) return l;
  }
  throw std::out_of_range("no table layout");
}

nlohmann::json SetSummaryJson(const SetSummary& set) {
  const TableLayout& layout = LayoutFor(set.kind);
  nlohmann::json j;
  j["trials"] = set.trials.size();
  for (const std::string& key : layout.set_keys) j[key] = SetFigure(key).json(set);
  if (!layout.per_trial.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const TrialSummary& t : set.trials) {
      nlohmann::json row;
      for (const auto& [key, figure] : layout.per_trial) row[key] = TrialFigure(figure).json(t);
      list.push_back(row);
    }
    j["trials"] = list;
  }
  return j;
}

nlohmann::json TrialSummaryJson(const TrialSummary& t) {
  nlohmann::json j;
  for (const auto& f : TrialFigures()) j[f.key] = f.json(t);
  return j;
}

const std::vector<ColumnDefinition>& ColumnDefinitions() {
  static const std::vector<ColumnDefinition> kDefs = [] {
    std::vector<ColumnDefinition> all;
    for (TableKind k : {TableKind::kHumanIntervention, TableKind::kAutonomousRecovery,
                        TableKind::kPain, TableKind::kBaseline}) {
      const auto& c = LayoutFor(k).columns;
      all.insert(all.end(), c.begin(), c.end());
    }
    return all;
  }();
  return kDefs;
}

}  // namespace rad::scenarios
