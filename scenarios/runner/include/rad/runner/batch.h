// Runs trial sets on N threads (one simulation each), with progress on stderr, and turns the
// logged trials into the run's tables, summary and comparison with the paper.
#pragma once

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "rad/runner/trial_runner.h"
#include "rad/scenarios/metrics.h"

namespace rad::runner {

// Progress on stderr: on a terminal one line redrawn per finished trial; otherwise (a log file,
// a cluster job's output) a plain line at most every 30 s and at the end. One meter can span
// several RunSets calls (a study run in chunks) so its count, rate and time left stay whole.
class ProgressMeter {
 public:
  ProgressMeter(int total, bool enabled);
  void Done(const std::string& label);

 private:
  static constexpr double kLogPeriodS = 30.0;  // [s] between lines in a log
  int total_;
  bool enabled_;
  bool terminal_;
  int done_ = 0;
  double last_line_s_ = 0.0;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct BatchOptions {
  RunOptions run;
  int jobs = 1;                    // worker threads
  std::string only_trial;          // run just this trial id (empty: all)
  int max_trials_per_set = -1;     // > 0: the first N trials of each set (a quick subset)
  bool progress = true;            // progress on stderr (a ProgressMeter of this call's trials)
  ProgressMeter* meter = nullptr;  // set: count finished trials here instead (progress unused)
  // Keep each trial's record (events, samples) in memory after its files are written; a study
  // of thousands of trials does not, so its memory stays flat.
  bool keep_records = true;
};

struct SetResult {
  const scenarios::TrialSet* set = nullptr;
  std::vector<const scenarios::TrialSpec*> trials;  // the ones run, in file order
  std::vector<TrialResult> results;                 // same order
  scenarios::SetSummary summary;
};

// Runs every selected trial of `sets`. Results are in file order whatever the thread count, and
// every output file is byte-identical for any `jobs`.
std::vector<SetResult> RunSets(const std::vector<scenarios::TrialSet>& sets,
                               const SharedModels& models, const BatchOptions& options);

// Writes the run-level outputs (tables, summary.json, verification.md over `properties`,
// comparison.md when `reference` is set) and returns the comparison rows.
std::vector<scenarios::ComparisonRow> WriteRun(const std::vector<SetResult>& sets,
                                               const std::filesystem::path& out_dir,
                                               const std::string& reference,
                                               const verification::PropertySet& properties);

}  // namespace rad::runner
