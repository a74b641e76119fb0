// Plots of representative trials after a replay: scripts/plot_trial.py run with Debian's
// /usr/bin/python3 (python3-matplotlib). A missing python or matplotlib is a warning, not an error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rad/runner/batch.h"

namespace rad::app {

// One trial worth a plot: its folder and the PNG to write.
struct PlotJob {
  std::filesystem::path trial_dir;  // DIR/SET/TRIAL
  std::filesystem::path png;        // DIR/plots/SET_TRIAL.png
};

// The first trial of each set that ran, and the first whose trial aborted, timed out or was
// emergency-stopped (when it is not already the first), in set order.
std::vector<PlotJob> RepresentativeTrials(const std::vector<runner::SetResult>& sets,
                                          const std::filesystem::path& out_dir);

// Draws `jobs` with `script`, up to `parallel` at once. Prints one line per plot written and a
// warning when plotting is not possible; returns the number of plots written.
int WritePlots(const std::vector<PlotJob>& jobs, const std::string& script, int parallel);

// Writes DIR/index.html (and a page per trial) and says where; a failure is a warning, the
// results stay as written. False on a failure.
bool WriteReport(const std::filesystem::path& dir);

}  // namespace rad::app
