// Regression between two runs of the same trial sets: `rad diff BASELINE RUN`, and `rad run` /
// `rad paper` with `--baseline`. Compares every figure of each trial's summary.json and of the
// run's summary.json (the tables' figures), trial by trial, within per-figure tolerances.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rad::scenarios {

// How far a figure may move before it counts as changed. Counts, outcomes and states (integers,
// strings, booleans) are exact unless `figures` names them; forces (keys ending `_n`) and times
// (`_s`) get an absolute band; any other number a relative one.
struct DiffTolerance {
  double force_n = 0.5;                   // |run - baseline| allowed for a key ending in _n [N]
  double time_s = 0.25;                   // ... for a key ending in _s [s]
  double relative = 0.01;                 // ... for any other number, as a share of |baseline|
  std::map<std::string, double> figures;  // key (e.g. person_peak_n, snags) -> absolute band
};

// Reads a tolerance file (YAML: `force_n`, `time_s`, `relative`, `figures: {key: band}`).
// @throws ConfigError naming file:line:column on malformed YAML, unknown keys, negative bands.
[[nodiscard]] DiffTolerance LoadDiffTolerance(const std::string& path);

struct FigureChange {
  std::string where;     // "set/trial" or "set" (the run's summary)
  std::string figure;    // summary key, with [i] for an element of a range
  std::string baseline;  // the values as JSON text
  std::string run;
  std::string band;  // the tolerance applied, e.g. "exact" or "0.5"
};

struct RunDiff {
  int trials_compared = 0;
  int figures_compared = 0;
  std::vector<FigureChange> changes;
};

// Compares RUN against BASELINE: the same sets and trials (one folder each, with summary.json).
// @throws ConfigError when a folder or summary is missing or unreadable, or the two runs do not
// hold the same sets and trials (the message names what differs).
[[nodiscard]] RunDiff DiffRuns(const std::filesystem::path& baseline,
                               const std::filesystem::path& run, const DiffTolerance& tolerance);

// A report for people: one line per change and a closing tally.
[[nodiscard]] std::string FormatRunDiff(const RunDiff& diff, const std::string& baseline_name,
                                        const std::string& run_name);

}  // namespace rad::scenarios
