// Checking logged trials against the safety properties (rad verify, and verification.json after
// every trial): the frames are rebuilt from a trial's timeseries.csv and events.jsonl and fed to
// the same verification::Monitor the controller runs in its tick.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rad/controller/events.h"
#include "rad/verification/monitor.h"
#include "rad/verification/property.h"
#include "rad/verification/signals.h"

namespace rad::scenarios {

// The events of an events.jsonl text (chat lines skipped). @throws std::runtime_error naming
// `name`:line for a line that is not a well-formed event.
std::vector<Event> ParseEventsJsonl(const std::string& text, const std::string& name);

// One frame per row of `timeseries_csv`, plus one at each event time without a row (its
// signals held from the row before); every event flags the frame at its tick. Columns are found
// by name; a signal without a column reads as unknown (NaN). @throws std::runtime_error naming
// `name`:line for a malformed row or a missing time_s column.
std::vector<verification::Frame> FramesFromLogs(const std::string& timeseries_csv,
                                                const std::string& name,
                                                const std::vector<Event>& events);
// The signals a timeseries.csv header has a column for.
std::vector<verification::Signal> LoggedSignals(const std::string& timeseries_csv);

struct ViolationDetail {
  double time_s = 0.0;             // the frame where the property turned false [s]
  std::vector<std::string> trace;  // the property's signals and events at the frames up to it
};

struct PropertyVerdict {
  std::string name;
  std::string on_violation;    // record or stop
  int violations = 0;          // from the logs (runs of frames where it was false)
  int online_violations = -1;  // property_violated events the tick emitted; -1: not monitored
  std::vector<ViolationDetail> details;  // the first kMaxDetails violations
};
inline constexpr int kMaxDetails = 5;

struct TrialVerdict {
  std::string set;
  std::string trial;
  int frames = 0;
  std::vector<PropertyVerdict> properties;
  [[nodiscard]] bool Holds() const;
};

// Runs every property over `frames`. `events` (the trial's, for the online verdicts) may be
// empty. @throws ConfigError when a property reads a signal in neither `logged` nor the frames'
// source (a log without the column), naming the property.
TrialVerdict CheckFrames(const verification::PropertySet& properties,
                         const verification::Constants& constants,
                         const std::vector<verification::Frame>& frames,
                         const std::vector<Event>& events, bool online_monitored);

// A trial folder written by rad run (events.jsonl, timeseries.csv, scenario.resolved.yaml).
// @throws ConfigError or std::runtime_error naming the file that is missing or malformed.
TrialVerdict VerifyTrialDir(const std::filesystem::path& dir,
                            const verification::PropertySet& properties);
// Every trial folder under `dir` (a run, a set or one trial), sorted. Empty when there is none.
std::vector<std::filesystem::path> FindTrialDirs(const std::filesystem::path& dir);

nlohmann::ordered_json VerdictJson(const TrialVerdict& v);
// The run's verification table (Markdown): per property, trials checked, trials and
// violations, online and offline, and the first violations.
std::string FormatVerificationTable(const std::vector<TrialVerdict>& verdicts,
                                    const verification::PropertySet& properties);

}  // namespace rad::scenarios
