// The paper's table figures computed from what a trial logged: its controller events and its
// time series. Nothing here reads the scenario or the reference; every figure is declared once
// (TrialFigures, SetFigures), and every table once (LayoutFor), which drive summary.json, the
// tables and the column definitions printed under them.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rad/common/body_regions.h"
#include "rad/controller/events.h"
#include "rad/scenarios/scenario.h"

namespace rad::scenarios {

// One row of timeseries.csv, recorded by the runner every sample period and at every tick with
// an event (so the signals are exact where events happened: rad verify reads them).
struct TimeSample {
  double time_s = 0.0;                  // [s]
  std::array<double, 3> force_xyz_n{};  // external force at the end effector, base frame [N]
  double force_n = 0.0;                 // filtered magnitude the controller uses [N]
  double ee_speed_mps = 0.0;            // measured end-effector speed [m/s]
  double speed_factor = 1.0;            // [fraction of the dressing speed]
  ControllerState state = ControllerState::kIdle;
  int waypoint = -1;  // last waypoint reached, -1 none
  ForceBand band = ForceBand::kNormal;
  bool compliant = false;               // compliance mode
  bool recovering = false;              // autonomous recovery running
  double path_progress_m = 0.0;         // reference advance along the path so far [m]
  double reference_speed_mps = 0.0;     // [m/s]
  double command_torque_nm = 0.0;       // norm of the commanded joint torques [Nm]
  double home_distance_m = 0.0;         // reference to home [m]
  std::vector<double> snag_tensions_n;  // tension of each scheduled snag, 0 when slack [N]
  RegionForces person_force_n{};        // force on the person per body region (kBodyRegions) [N]
  int caught_region = -1;         // the world's ground truth: region holding the sleeve, -1 none
  double skin_sliding_mps = 0.0;  // the sleeve's fastest sliding over the skin [m/s]
  // The robot and the person as the controller saw them (rosbags; not in timeseries.csv).
  std::array<double, 7> q{};              // joint positions [rad]
  std::array<double, 7> dq{};             // joint velocities [rad/s]
  std::array<double, 7> tau_j{};          // measured joint torques [N m]
  std::array<double, 3> torque_xyz_nm{};  // external torque at the end effector, base frame [N m]
  std::array<double, 16> o_t_ee{};        // end-effector pose, base frame, column-major [m]
  bool pose_valid = false;                // the camera saw the person
  std::array<double, 12> keypoints_m{};   // hand, wrist, elbow, shoulder (x, y, z), base frame [m]
};

// A closed interval of observed values; empty until the first Add.
struct Range {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  int count = 0;
  void Add(double v);
  void Merge(const Range& other);
  [[nodiscard]] bool empty() const { return count == 0; }
};

// One snag episode, reconstructed from the events (and the time series for its peak).
struct SnagRecord {
  enum class End : std::uint8_t { kOpen, kResolved, kAborted };
  int index = -1;
  double start_s = 0.0;        // potential threshold crossed upwards [s]
  double escalation_s = -1.0;  // hazardous threshold crossed, -1 never [s]
  double end_s = -1.0;         // resolved or abort started, -1 still open at the end [s]
  End end = End::kOpen;
  double peak_force_n = 0.0;      // highest filtered force from start to end [N]
  double resolved_force_n = 0.0;  // filtered force at the resolution event [N]
  double duration_s = 0.0;        // see ColumnDefinitions(): from start (potential) or escalation
  int attempts = 0;               // autonomous retract-and-retry cycles in this snag
  bool timed_out = false;         // the autonomous recovery gave up on it
  double timeout_after_s = 0.0;   // escalation to the timeout event [s]
  [[nodiscard]] bool escalated() const { return escalation_s >= 0.0; }
};

struct TrialSummary {
  std::string id;
  StrategyMode mode = StrategyMode::kHuman;
  std::vector<SnagRecord> snag_records;
  int snags = 0;
  int potential_snags = 0;
  int potential_resolved = 0;
  int escalated_snags = 0;
  int escalated_resolved = 0;
  int escalated_aborted = 0;
  int attempts = 0;
  int resolved_attempts = 0;
  int timeouts = 0;
  int timeout_attempts = 0;
  int hazardous_entries = 0;
  int aborts = 0;
  Range potential_force_n, potential_time_s;
  Range resolved_force_n, resolved_time_s;
  Range aborted_force_n, aborted_time_s;
  Range timeout_force_n, timeout_time_s;
  Range escalated_force_n;
  std::vector<double> recovery_durations_s;
  int trajectory_pauses = 0;
  int pain_pauses = 0;
  int speed_check_pauses = 0;
  int snag_prompts = 0;
  int replies = 0;
  int last_waypoint = -1;
  std::string waypoint_reached = "none";  // HAND, LWRS, LELB, LSHO or none
  std::string outcome = "unfinished";     // completed, aborted, emergency_stop, unfinished
  std::string abort_reason = "none";
  double duration_s = 0.0;
  // Per body region (kBodyRegions): the peak force on the person [N] and the time it spent
  // above the region's ISO/TS 15066 quasi-static limit [s]; see PersonForceFigures.
  RegionForces person_peak_n{};
  RegionForces person_above_limit_s{};
  [[nodiscard]] double PersonPeakN() const;  // the highest over the regions [N]
};

// The force on the person from a time series: per region its peak and the time above its
// quasi-static limit, each sample above it counting the interval to the next sample.
// @pre `samples` in time order.
void PersonForceFigures(const std::vector<TimeSample>& samples, RegionForces* peak_n,
                        RegionForces* above_limit_s);

// @pre `events` in time order. `samples` may be empty (peaks then come from the events alone).
TrialSummary SummarizeTrial(const std::string& id, StrategyMode mode,
                            const std::vector<Event>& events,
                            const std::vector<TimeSample>& samples);

// Which of the paper's tables a set fills.
enum class TableKind : std::uint8_t { kHumanIntervention, kAutonomousRecovery, kPain, kBaseline };
TableKind TableKindFor(StrategyMode mode);
std::string_view ToString(TableKind k);

struct SetSummary {
  std::string name;
  TableKind kind = TableKind::kHumanIntervention;
  std::vector<TrialSummary> trials;  // in the scenario's order
  TrialSummary total;                // counts summed, ranges merged, durations concatenated
  [[nodiscard]] double MeanRecoveryS() const;  // NaN when nothing was recovered
};
SetSummary AggregateSet(const std::string& name, TableKind kind,
                        const std::vector<TrialSummary>& trials);

// One figure: its summary.json key, unit, one-line meaning, how it is read from a summary `T`
// (a trial, or a set), and its text in a table cell.
template <typename T>
struct Figure {
  std::string key;
  std::string unit;        // N, s, count, or empty for text
  std::string definition;  // one line
  std::function<nlohmann::json(const T&)> json;
  std::function<std::string(const T&)> cell;  // ranges as min kRangeDash max, "-" when empty
};
// Separates the two ends of a range in a table cell; each table format writes its own dash.
inline constexpr const char* kRangeDash = "\x1f";

// Every figure of one trial, the keys of its summary.json.
const std::vector<Figure<TrialSummary>>& TrialFigures();
// Every figure of a set: `trials`, `mean_recovery_s`, and each trial figure of the set's total.
const std::vector<Figure<SetSummary>>& SetFigures();
// @throws std::out_of_range for an unknown key.
const Figure<TrialSummary>& TrialFigure(const std::string& key);
const Figure<SetSummary>& SetFigure(const std::string& key);

// Column definitions, the single source for table notes and documentation.
struct ColumnDefinition {
  TableKind table;
  std::string column;  // as printed in the table header
  std::string key;     // summary.json key
  std::string definition;
};

// How one of the paper's tables is laid out and what its summary.json holds.
struct TableLayout {
  TableKind kind;
  std::string title;                // before " (set name)"
  std::vector<std::string> header;  // the columns as printed
  // Set tables: rows of a label and one set-figure key (or "-") per further column.
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> set_keys;  // the set's summary.json figures
  // Per-trial tables: the trial's number, then these (summary.json key, trial-figure key).
  std::vector<std::pair<std::string, std::string>> per_trial;
  std::vector<ColumnDefinition> columns;  // printed under the table
  bool mean_recovery_note = false;        // adds the set's mean recovery to the note
};
const TableLayout& LayoutFor(TableKind kind);

// The figures of one set with the summary.json keys of its table kind.
nlohmann::json SetSummaryJson(const SetSummary& set);
// One trial's figures (per-trial summary.json).
nlohmann::json TrialSummaryJson(const TrialSummary& trial);

// Every table's column definitions, in table order.
const std::vector<ColumnDefinition>& ColumnDefinitions();

// Key events of the first escalated snag that was resolved with the person's help (Table 2).
struct FirstSnagEvents {
  bool found = false;
  std::string trial_id;
  double potential_s = 0.0, escalated_s = 0.0, paused_s = 0.0, compliance_s = 0.0, prompted_s = 0.0,
         confirmed_s = 0.0, resumed_s = 0.0;  // trial time [s]
  double potential_force_n = 0.0, escalated_force_n = 0.0, resolved_force_n = 0.0;  // [N]
  double recovery_s = 0.0;  // escalation to resolution, as the controller reported it [s]
};
FirstSnagEvents FindFirstAssistedSnag(const std::string& trial_id,
                                      const std::vector<Event>& events);

}  // namespace rad::scenarios
