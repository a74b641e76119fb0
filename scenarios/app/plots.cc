#include "plots.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <iostream>
#include <set>

#include "rad/scenarios/html_report.h"

extern char** environ;

namespace rad::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPython = "/usr/bin/python3";  // Debian's, where python3-matplotlib lives
constexpr int kNoMatplotlib = 3;                     // plot_trial.py's exit code for that

// Starts `args` (args[0] is the program); returns the child's pid, or -1.
pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

// Waits for `pid`; its exit code, or -1 when it did not exit normally.
int Wait(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

bool Abnormal(const scenarios::TrialSummary& s) {
  return s.outcome == "aborted" || s.outcome == "emergency_stop" || s.timeouts > 0;
}

}  // namespace

std::vector<PlotJob> RepresentativeTrials(const std::vector<runner::SetResult>& sets,
                                          const fs::path& out_dir) {
  std::vector<PlotJob> jobs;
  for (const auto& s : sets) {
    std::set<std::size_t> picked;
    for (std::size_t i = 0; i < s.results.size(); ++i) {
      if (s.results[i].error.empty()) {
        picked.insert(i);
        break;
      }
    }
    for (std::size_t i = 0; i < s.results.size(); ++i) {
      if (s.results[i].error.empty() && Abnormal(s.results[i].summary)) {
        picked.insert(i);
        break;
      }
    }
    for (const std::size_t i : picked) {
      const std::string& id = s.trials[i]->id;
      jobs.push_back(
          {out_dir / s.set->name / id, out_dir / "plots" / (s.set->name + "_" + id + ".png")});
    }
  }
  return jobs;
}

int WritePlots(const std::vector<PlotJob>& jobs, const std::string& script, int parallel) {
  if (jobs.empty()) return 0;
  if (access(kPython, X_OK) != 0 || !fs::exists(script)) {
    std::cerr << "rad: warning: no plots (" << kPython << " or " << script << " is missing)\n";
    return 0;
  }
  if (Wait(Spawn({kPython, "-c", "import matplotlib"})) != 0) {
    std::cerr << "rad: warning: no plots: matplotlib is not importable by " << kPython
              << " (apt-get install python3-matplotlib)\n";
    return 0;
  }
  std::error_code ec;
  fs::create_directories(jobs.front().png.parent_path(), ec);
  int written = 0;
  bool missing_matplotlib = false;
  // Batches of `parallel` plots: each python process takes about a second to start matplotlib.
  const std::size_t batch = static_cast<std::size_t>(std::max(1, parallel));
  for (std::size_t first = 0; first < jobs.size(); first += batch) {
    std::vector<std::pair<pid_t, const PlotJob*>> running;
    for (std::size_t i = first; i < std::min(jobs.size(), first + batch); ++i) {
      const pid_t pid =
          Spawn({kPython, script, jobs[i].trial_dir.string(), "-o", jobs[i].png.string()});
      if (pid < 0) {
        std::cerr << "rad: warning: could not start " << kPython << " for " << jobs[i].png.string()
                  << "\n";
        continue;
      }
      running.emplace_back(pid, &jobs[i]);
    }
    for (const auto& [pid, job] : running) {
      const int code = Wait(pid);
      if (code == 0) {
        ++written;
      } else if (code == kNoMatplotlib) {
        missing_matplotlib = true;
      } else {
        std::cerr << "rad: warning: plotting " << job->trial_dir.string() << " failed (exit "
                  << code << ")\n";
      }
    }
  }
  if (missing_matplotlib) std::cerr << "rad: warning: some plots need matplotlib\n";
  if (written > 0) {
    std::cout << "plots: " << written << " in " << jobs.front().png.parent_path().string() << "/\n";
  }
  return written;
}

bool WriteReport(const std::filesystem::path& dir) {
  try {
    const scenarios::HtmlReportStats stats = scenarios::WriteHtmlReport(dir);
    std::cout << "report: " << (dir / "index.html").string() << " (" << stats.trial_pages
              << " trial pages, " << stats.images << " images, " << stats.videos << " videos)\n";
    return true;
  } catch (const std::exception& e) {
    std::cerr << "rad: warning: no HTML report: " << e.what() << "\n";
    return false;
  }
}

}  // namespace rad::app
