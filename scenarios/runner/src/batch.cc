#include "rad/runner/batch.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

namespace rad::runner {

namespace {

#ifdef __GLIBC__
// A trial frees its simulator and logs (tens of MB) at its end, and glibc keeps such blocks in
// its heaps (its mmap threshold grows after the first large free): without this, a long batch's
// memory creeps up with the trial count (rq3: 188 MB after 100 trials, 332 MB after 1,000).
// Trimming only once 96 MB lay idle still gave 153 MB against 193 MB; after every trial the next
// trial faults its pages in again, which stayed within the VM's spread of the study's rate.
void ReturnFreedMemory() {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  malloc_trim(0);
}
#endif

}  // namespace

ProgressMeter::ProgressMeter(int total, bool enabled)
    : total_(total), enabled_(enabled), terminal_(isatty(2) != 0) {}

void ProgressMeter::Done(const std::string& label) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
  const double rate = elapsed > 0.0 ? done_ / elapsed : 0.0;
  if (terminal_) {
    std::fprintf(stderr, "\r[%d/%d] %-40s %5.2f trials/s, elapsed %5.0f s, about %4.0f s left   ",
                 done_, total_, label.c_str(), rate, elapsed, eta);
    if (done_ == total_) std::fprintf(stderr, "\n");
  } else if (done_ == total_ || elapsed - last_line_s_ >= kLogPeriodS) {
    last_line_s_ = elapsed;
    std::fprintf(stderr, "[%d/%d] %.2f trials/s, elapsed %.0f s, about %.0f s left\n", done_,
                 total_, rate, elapsed, eta);
  }
  std::fflush(stderr);
}

std::vector<SetResult> RunSets(const std::vector<scenarios::TrialSet>& sets,
                               const SharedModels& models, const BatchOptions& options) {
  std::vector<SetResult> out(sets.size());
  struct Job {
    std::size_t set;
    std::size_t slot;
  };
  std::vector<Job> jobs;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    out[s].set = &sets[s];
    int taken = 0;
    for (const auto& t : sets[s].trials) {
      if (!options.only_trial.empty() && t.id != options.only_trial) continue;
      if (options.max_trials_per_set > 0 && taken >= options.max_trials_per_set) break;
      out[s].trials.push_back(&t);
      ++taken;
    }
    out[s].results.resize(out[s].trials.size());
    for (std::size_t i = 0; i < out[s].trials.size(); ++i) jobs.push_back({s, i});
  }
  ProgressMeter own(static_cast<int>(jobs.size()), options.progress && options.meter == nullptr);
  ProgressMeter& progress = options.meter != nullptr ? *options.meter : own;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      const Job& job = jobs[j];
      const auto* trial = out[job.set].trials[job.slot];
      TrialResult& r = out[job.set].results[job.slot];
      r = RunTrial(sets[job.set], *trial, models, options.run);
      if (!options.keep_records) r.record = scenarios::TrialRecord{};  // on disk already
#ifdef __GLIBC__
      ReturnFreedMemory();
#endif
      progress.Done(sets[job.set].name + "/" + trial->id);
    }
  };
  const int n = std::max(1, std::min<int>(options.jobs, static_cast<int>(jobs.size())));
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();

  for (auto& s : out) {
    std::vector<scenarios::TrialSummary> summaries;
    for (const auto& r : s.results) summaries.push_back(r.summary);
    const auto mode = s.trials.empty() ? scenarios::StrategyMode::kHuman : s.trials[0]->mode;
    s.summary = scenarios::AggregateSet(s.set->name, scenarios::TableKindFor(mode), summaries);
  }
  return out;
}

std::vector<scenarios::ComparisonRow> WriteRun(const std::vector<SetResult>& sets,
                                               const std::filesystem::path& out_dir,
                                               const std::string& reference,
                                               const verification::PropertySet& properties) {
  std::vector<scenarios::TrialVerdict> verdicts;
  for (const auto& s : sets) {
    for (const auto& r : s.results) {
      if (r.error.empty()) verdicts.push_back(r.verdict);
    }
  }
  scenarios::WriteFileAtomic(out_dir / "verification.md",
                             scenarios::FormatVerificationTable(verdicts, properties));
  std::vector<scenarios::SetSummary> summaries;
  scenarios::FirstSnagEvents first;
  std::vector<std::string> unscripted;  // sets nothing was injected into or scheduled for
  for (const auto& s : sets) {
    summaries.push_back(s.summary);
    const bool scripted = std::any_of(s.trials.begin(), s.trials.end(), [](const auto* t) {
      return !t->snags.empty() || !t->pain.empty();
    });
    if (!scripted) {
      unscripted.push_back(s.set->name);
      // Table 2's intervals come from the human-intervention set's first assisted snag.
      if (s.summary.kind == scenarios::TableKind::kHumanIntervention) {
        unscripted.emplace_back("first_snag");
      }
    }
    if (first.found || s.summary.kind != scenarios::TableKind::kHumanIntervention) continue;
    for (std::size_t i = 0; i < s.trials.size() && !first.found; ++i) {
      first = scenarios::FindFirstAssistedSnag(s.trials[i]->id, s.results[i].record.events);
    }
  }
  return scenarios::WriteRunOutputs(out_dir, summaries, first, reference, unscripted);
}

}  // namespace rad::runner
