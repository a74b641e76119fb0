// rad study: many randomized, paired trials per arm, resumable, with the answer and its
// uncertainty (study.json, report.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "data_paths.h"
#include "plots.h"
#include "rad/common/yaml_reader.h"
#include "rad/runner/batch.h"
#include "rad/scenarios/study.h"
#include "rad/scenarios/writers.h"

namespace rad::app {
namespace {

struct StudyArgs {
  std::string file;
  std::string out;
  int jobs = 1;
  int trials = -1;
  bool quiet = false;
  std::string shard;               // "K/N": run trial indices i with i % N == K - 1
  std::vector<std::string> merge;  // rad study merge OUT SHARD_DIR...
};

// "K/N" with 1 <= K <= N, or {1, 1} for none. @throws std::invalid_argument.
std::pair<int, int> ParseShard(const std::string& text) {
  if (text.empty()) return {1, 1};
  const auto slash = text.find('/');
  int k = 0;
  int n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    k = std::stoi(text.substr(0, slash));
    n = std::stoi(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard takes K/N (for example 2/8), not '" + text + "'");
  }
  if (n < 1 || k < 1 || k > n) {
    throw std::invalid_argument("--shard " + text + ": K must be between 1 and N");
  }
  return {k, n};
}

// Trials of this shard planned and run at once, per thread (see RunStudy).
constexpr int kTrialsPerChunk = 50;

// Trial NNNN of tNNNN.
int TrialIndex(const std::string& id) { return std::stoi(id.substr(1)) - 1; }

bool AllFinished(const scenarios::StudySpec& spec, const std::filesystem::path& out) {
  for (const auto& arm : spec.arms) {
    for (int i = 0; i < spec.trials_per_arm; ++i) {
      const std::string id = scenarios::StudyTrialId(i);
      if (!scenarios::TrialFinished(out / arm.name / id)) return false;
    }
  }
  return true;
}

// The study a folder holds, from its study.yaml (the file as run and the trials per arm used).
scenarios::StudySpec StudyOfFolder(const std::filesystem::path& dir, std::string* text) {
  const std::filesystem::path stamp = dir / "study.yaml";
  if (!std::filesystem::is_regular_file(stamp)) {
    throw std::runtime_error(dir.string() + ": no study.yaml (not a rad study folder)");
  }
  *text = scenarios::ReadFileText(stamp.string());
  scenarios::StudySpec spec =
      scenarios::ParseStudy(LoadYamlString(*text, stamp.string()), stamp.string());
  const std::string mark = "# trials_per_arm used: ";
  const auto at = text->rfind(mark);
  if (at != std::string::npos) spec.trials_per_arm = std::stoi(text->substr(at + mark.size()));
  return spec;
}

int WriteResults(const scenarios::StudySpec& spec, const std::filesystem::path& out) {
  const nlohmann::ordered_json results = scenarios::StudyResults(spec, out);
  scenarios::WriteFileAtomic(out / "study.json", results.dump(2) + "\n");
  scenarios::WriteFileAtomic(out / "report.md", scenarios::FormatStudyReport(spec, results));
  // The picture: per-arm distributions, the Pareto scatter, resolution times (a warning, not an
  // error, without python3-matplotlib).
  WritePlots({{out, out / "plots" / "study.png"}}, Data().scripts + "/plot_study.py", 1);
  WriteReport(out);
  std::cout << "results in " << out.string() << "/ (study.json, report.md, plots/study.png, one "
            << "folder per arm and trial)\n";
  for (const auto& arm : results["arms"]) {
    std::cout << "  " << arm["name"].get<std::string>() << ": completed "
              << 100.0 * arm["completion_rate"].get<double>() << " %, person peak median "
              << arm["person_peak_n"]["median"].get<double>() << " N, prompts "
              << arm["prompts_mean"].get<double>() << " per trial\n";
  }
  return 0;
}

// rad study merge OUT DIR...: the shards' finished trials into OUT, then the results.
int RunMerge(const std::vector<std::string>& dirs) {
  if (dirs.size() < 2) {
    std::cerr << "rad: study merge takes OUT and at least one shard folder\n";
    return 2;
  }
  const std::filesystem::path out = dirs[0];
  std::string text;
  const scenarios::StudySpec spec = StudyOfFolder(dirs[1], &text);
  for (std::size_t d = 2; d < dirs.size(); ++d) {
    std::string other;
    (void)StudyOfFolder(dirs[d], &other);
    if (other != text) {
      std::cerr << "rad: " << dirs[d] << " holds another study than " << dirs[1] << "\n";
      return 2;
    }
  }
  if (std::filesystem::exists(out / "study.yaml") &&
      scenarios::ReadFileText((out / "study.yaml").string()) != text) {
    std::cerr << "rad: " << out.string() << " holds another study\n";
    return 2;
  }
  scenarios::WriteFileAtomic(out / "study.yaml", text);
  int copied = 0;
  for (std::size_t d = 1; d < dirs.size(); ++d) {
    for (const auto& arm : spec.arms) {
      for (int i = 0; i < spec.trials_per_arm; ++i) {
        const std::string id = scenarios::StudyTrialId(i);
        const std::filesystem::path from = std::filesystem::path(dirs[d]) / arm.name / id;
        const std::filesystem::path to = out / arm.name / id;
        if (!scenarios::TrialFinished(from) || scenarios::TrialFinished(to)) continue;
        std::filesystem::remove_all(to);
        std::filesystem::create_directories(to.parent_path());
        std::filesystem::copy(from, to, std::filesystem::copy_options::recursive);
        ++copied;
      }
    }
  }
  std::cout << "merged " << copied << " trials into " << out.string() << "/\n";
  if (!AllFinished(spec, out)) {
    std::cerr << "rad: some trials are in no shard yet; run the missing shards and merge again\n";
    return 1;
  }
  return WriteResults(spec, out);
}

// 0 when every trial ran, 1 when some failed, 2 for bad input (a malformed study, a folder that
// holds another study).
int RunStudy(const StudyArgs& a) {
  if (!a.merge.empty()) return RunMerge(a.merge);
  if (a.file.empty()) {
    std::cerr << "rad: study takes a study file (or: rad study merge OUT DIR...)\n";
    return 2;
  }
  const std::pair<int, int> shard = ParseShard(a.shard);
  const int shard_k = shard.first;
  const int shard_n = shard.second;
  scenarios::StudySpec spec = scenarios::LoadStudy(a.file);
  if (a.trials > 0) spec.trials_per_arm = a.trials;
  const std::filesystem::path out = a.out.empty()
                                        ? std::filesystem::path("results/studies") / spec.name
                                        : std::filesystem::path(a.out);
  // The folder remembers its study: resuming with another file (or another --trials) would mix
  // two studies' trials.
  const std::string text = scenarios::ReadFileText(a.file) +
                           "# trials_per_arm used: " + std::to_string(spec.trials_per_arm) + "\n";
  const std::filesystem::path stamp = out / "study.yaml";
  if (std::filesystem::exists(stamp) && scenarios::ReadFileText(stamp.string()) != text) {
    std::cerr << "rad: " << out.string() << " holds another study (or other --trials): "
              << "pick another --out, or remove it to start over\n";
    return 2;
  }
  // The arms' overrides are checked before the folder is claimed: a file rejected here can be
  // fixed and run again into the same folder (the chunks below plan the rest as they go).
  (void)scenarios::StudySets(spec, 0, 1);
  // What is left to run: this shard's trial indices whose trial folder is not finished in any arm.
  int total = 0;
  int missing = 0;
  for (int i = 0; i < spec.trials_per_arm; ++i) {
    for (const auto& arm : spec.arms) {
      ++total;
      const std::string id = scenarios::StudyTrialId(i);
      if (i % shard_n == shard_k - 1 && !scenarios::TrialFinished(out / arm.name / id)) ++missing;
    }
  }
  const int done = total - missing;  // with a shard: the other shards' trials count as done
  scenarios::WriteFileAtomic(stamp, text);
  std::cout << "study " << spec.name << ": " << spec.arms.size() << " arms x "
            << spec.trials_per_arm << " trials; " << done << " already done or in other shards, "
            << missing << " to run, in " << out.string() << "/\n";
  int failures = 0;
  if (missing > 0) {
    runner::BatchOptions options;
    options.run.models_dir = Data().models;
    options.run.out_dir = out;
    options.jobs = a.jobs;
    options.keep_records = false;
    runner::ProgressMeter meter(missing, !a.quiet);
    options.meter = &meter;
    const auto models = runner::SharedModels::Load(Data().models);
    // Planned and run a chunk of trial indices at a time, so memory stays flat however many
    // trials a study has (planning all 1,000 x 5 of rq3 up front held 50 MB more than 100 x 5);
    // a chunk keeps every thread busy but for its last trials (~1 % of a chunk's time).
    const int chunk =
        std::max(1, kTrialsPerChunk * a.jobs * shard_n / static_cast<int>(spec.arms.size()));
    for (int first = 0; first < spec.trials_per_arm; first += chunk) {
      std::vector<scenarios::TrialSet> sets = scenarios::StudySets(spec, first, chunk);
      for (auto& set : sets) {
        std::erase_if(set.trials, [&](const scenarios::TrialSpec& t) {
          return TrialIndex(t.id) % shard_n != shard_k - 1 ||
                 scenarios::TrialFinished(out / set.name / t.id);
        });
      }
      const auto results = runner::RunSets(sets, *models, options);
      for (const auto& s : results) {
        for (std::size_t i = 0; i < s.results.size(); ++i) {
          if (!s.results[i].error.empty()) {
            std::cerr << "rad: " << s.set->name << "/" << s.trials[i]->id
                      << " failed: " << s.results[i].error << "\n";
            ++failures;
          }
        }
      }
    }
  }
  if (failures > 0) {
    std::cerr << "rad: " << failures << " trials failed; run again to retry them\n";
    return 1;
  }
  if (!AllFinished(spec, out)) {
    std::cout << "shard " << shard_k << "/" << shard_n << " done; the study's results come "
              << "once every shard has run (rad study merge OUT DIR... for separate folders)\n";
    return 0;
  }
  return WriteResults(spec, out);
}

}  // namespace

void AddStudyCommands(CLI::App& app, Handler* handler) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* study = app.add_subcommand(
      "study",
      "Run a study: paired randomized trials per arm (resumable: run it again to finish what is "
      "missing), then study.json and report.md");
  study->add_option("file", args->file, "Study file (YAML, scenarios/studies/)")
      ->check(CLI::ExistingFile);
  study->add_option("--shard", args->shard,
                    "K/N: run only trials i with i % N == K - 1 (every arm's), for a cluster "
                    "job array; merge the shards' folders with rad study merge");
  CLI::App* merge = study->add_subcommand(
      "merge", "Combine shards' folders: rad study merge OUT SHARD_DIR... (then the results)");
  merge->add_option("dirs", args->merge, "OUT, then the shards' folders")->required();
  study->add_option("--out", args->out, "Output folder (default results/studies/NAME)");
  study->add_option("--jobs", args->jobs, "Trials run at once, one simulation per thread")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  study->add_option("--trials", args->trials, "Trials per arm instead of the file's")
      ->check(CLI::PositiveNumber);
  study->add_flag("--quiet", args->quiet, "No progress display");
  study->callback([args, handler] { *handler = [args] { return RunStudy(*args); }; });
}

}  // namespace rad::app
