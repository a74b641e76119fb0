// rad study: many randomized, paired trials per arm, resumable, with the answer and its
// uncertainty (study.json, report.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.h"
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
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// 0 when every trial ran, 1 when some failed, 2 for bad input (a malformed study, a folder that
// holds another study).
int RunStudy(const StudyArgs& a) {
  scenarios::StudySpec spec = scenarios::LoadStudy(a.file);
  if (a.trials > 0) spec.trials_per_arm = a.trials;
  const std::filesystem::path out = a.out.empty()
                                        ? std::filesystem::path("results/studies") / spec.name
                                        : std::filesystem::path(a.out);
  // The folder remembers its study: resuming with another file (or another --trials) would mix
  // two studies' trials.
  const std::string text =
      ReadText(a.file) + "# trials_per_arm used: " + std::to_string(spec.trials_per_arm) + "\n";
  const std::filesystem::path stamp = out / "study.yaml";
  if (std::filesystem::exists(stamp) && ReadText(stamp.string()) != text) {
    std::cerr << "rad: " << out.string() << " holds another study (or other --trials): "
              << "pick another --out, or remove it to start over\n";
    return 2;
  }
  std::vector<scenarios::TrialSet> sets = scenarios::StudySets(spec);
  int total = 0;
  int missing = 0;
  for (auto& set : sets) {
    total += static_cast<int>(set.trials.size());
    std::erase_if(set.trials, [&](const scenarios::TrialSpec& t) {
      return scenarios::TrialFinished(out / set.name / t.id);
    });
    missing += static_cast<int>(set.trials.size());
  }
  const int done = total - missing;
  scenarios::WriteFileAtomic(stamp, text);
  std::cout << "study " << spec.name << ": " << spec.arms.size() << " arms x "
            << spec.trials_per_arm << " trials; " << done << " already done, " << missing
            << " to run, in " << out.string() << "/\n";
  int failures = 0;
  if (missing > 0) {
    runner::BatchOptions options;
    options.run.models_dir = RAD_MODELS_DIR;
    options.run.out_dir = out;
    options.jobs = a.jobs;
    options.progress = !a.quiet;
    options.keep_records = false;
    const auto models = runner::SharedModels::Load(RAD_MODELS_DIR);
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
  if (failures > 0) {
    std::cerr << "rad: " << failures << " trials failed; run again to retry them\n";
    return 1;
  }
  const nlohmann::ordered_json results = scenarios::StudyResults(spec, out);
  scenarios::WriteFileAtomic(out / "study.json", results.dump(2) + "\n");
  scenarios::WriteFileAtomic(out / "report.md", scenarios::FormatStudyReport(spec, results));
  std::cout << "results in " << out.string() << "/ (study.json, report.md, one folder per arm "
            << "and trial)\n";
  for (const auto& arm : results["arms"]) {
    std::cout << "  " << arm["name"].get<std::string>() << ": completed "
              << 100.0 * arm["completion_rate"].get<double>() << " %, person peak median "
              << arm["person_peak_n"]["median"].get<double>() << " N, prompts "
              << arm["prompts_mean"].get<double>() << " per trial\n";
  }
  return 0;
}

}  // namespace

void AddStudyCommands(CLI::App& app, Handler* handler) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* study = app.add_subcommand(
      "study",
      "Run a study: paired randomized trials per arm (resumable: run it again to finish what is "
      "missing), then study.json and report.md");
  study->add_option("file", args->file, "Study file (YAML, scenarios/studies/)")
      ->required()
      ->check(CLI::ExistingFile);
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
