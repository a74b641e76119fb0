// rad run | paper | diff | validate | report: the scenario runner on the command line.
#include <array>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "data_paths.h"
#include "plots.h"
#include "rad/common/config_error.h"
#include "rad/runner/batch.h"
#include "rad/runner/realtime_trial.h"
#include "rad/scenarios/run_diff.h"
#include "rad/scenarios/scenario.h"
#ifdef RAD_HAVE_ROS
#include "rad/ros/trial_bag.h"
#endif
#if defined(RAD_WITH_SPEECH)
#include "rad/speech/recognizer.h"
#endif

namespace rad::app {
namespace {

// Loads every file; prints one line per file (ok with counts, or file:line:column: message).
int RunValidate(const std::vector<std::string>& files) {
  int code = 0;
  for (const std::string& file : files) {
    try {
      const scenarios::TrialSet set = scenarios::LoadTrialSet(file);
      std::size_t snags = 0;
      for (const auto& t : set.trials) snags += t.snags.size();
      std::cout << file << ": ok, set '" << set.name << "', " << set.trials.size() << " trials, "
                << snags << " snags scheduled\n";
    } catch (const ConfigError& e) {
      std::cerr << e.what() << "\n";
      code = 2;
    }
  }
  return code;
}

struct RunArgs {
  std::vector<std::string> files;
  std::string out = "results/run";
  int jobs = 1;
  std::string trial;
  std::string speaker;  // recorded phrases: the speaker's adapted model (rad asr adapt)
  long long seed = -1;
  std::string render = "none";
  std::string camera = "side";
  std::string quality = "fast";
  int max_trials = -1;
  bool quiet = false;
  bool realtime = false;
  int overrun_limit = 10;
  std::string baseline;    // --baseline: a run to diff the new one against
  std::string tolerance;   // --tolerance: the diff's bands
  std::string properties;  // --properties: the safety properties (default: the shipped ones)
  bool rosbag = false;     // --rosbag: each trial's trial.bag beside its other outputs
};

// rad diff, and --baseline after a run: 0 nothing changed beyond tolerance, 1 something did.
// Bad input (missing folders, different sets or trials, a bad tolerance file) throws
// ConfigError: exit 2.
int DiffAndReport(const std::string& baseline, const std::string& run,
                  const std::string& tolerance_file) {
  const scenarios::DiffTolerance tolerance = tolerance_file.empty()
                                                 ? scenarios::DiffTolerance{}
                                                 : scenarios::LoadDiffTolerance(tolerance_file);
  const scenarios::RunDiff diff = scenarios::DiffRuns(baseline, run, tolerance);
  std::cout << scenarios::FormatRunDiff(diff, baseline, run);
  return diff.changes.empty() ? 0 : 1;
}

void AddCommonOptions(CLI::App* cmd, RunArgs* a) {
  cmd->add_option("--out", a->out, "Output folder")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Trials run at once, one simulation per thread")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--render", a->render,
                  "none, stills (PNG at key events) or video (MP4 per trial)")
      ->check(CLI::IsMember({"none", "stills", "video"}))
      ->capture_default_str();
  cmd->add_option("--camera", a->camera, "Render camera: side, front or arm")
      ->capture_default_str();
  cmd->add_option("--quality", a->quality, "Render quality: fast or paper")
      ->check(CLI::IsMember({"fast", "paper"}))
      ->capture_default_str();
  cmd->add_option("--max-trials", a->max_trials, "Run only the first N trials of each set")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", a->quiet, "No progress display");
  cmd->add_option("--speaker", a->speaker,
                  "Recorded phrases (audio:FILE) are heard with this speaker's adapted model "
                  "(rad asr adapt's folder)")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--rosbag", a->rosbag,
                "Also write each trial as a ROS 1 bag (trial.bag: joint states, wrench, force on "
                "the person, keypoints, tf, state, events, chat; simulated time stamps)");
  cmd->add_option("--baseline", a->baseline,
                  "After the run, compare it with this earlier run (as rad diff; exit 1 when a "
                  "figure changed beyond tolerance)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--tolerance", a->tolerance, "With --baseline: the bands (YAML, see rad diff)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--properties", a->properties,
                  "Safety properties monitored in every trial's tick and checked over its logs "
                  "(YAML; default models/verification/properties.yaml)")
      ->check(CLI::ExistingFile);
}

// Hardware-in-the-loop: each selected trial in turn, paced by the wall clock through the real
// robot's loop; latency.json lands next to each trial's outputs.
int RunRealtime(const std::vector<scenarios::TrialSet>& sets, const runner::SharedModels& models,
                const runner::BatchOptions& options) {
  int failures = 0;
  for (const auto& set : sets) {
    int taken = 0;
    for (const auto& trial : set.trials) {
      if (!options.only_trial.empty() && trial.id != options.only_trial) continue;
      if (options.max_trials_per_set > 0 && taken++ >= options.max_trials_per_set) break;
      std::cerr << "rad: " << set.name << "/" << trial.id << " in real time (up to "
                << trial.time_limit_s << " s)...\n";
      const auto r = runner::RunTrialRealtime(set, trial, models, options.run);
      if (!r.error.empty()) {
        std::cerr << "rad: " << set.name << "/" << trial.id << " failed: " << r.error << "\n";
        ++failures;
        continue;
      }
      const auto dir = options.run.out_dir / set.name / trial.id;
      std::cout << set.name << "/" << trial.id << ": " << r.summary.outcome << " after "
                << r.summary.duration_s << " s; outputs and latency.json in " << dir.string()
                << "\n";
    }
  }
  return failures > 0 ? 1 : 0;
}

// Runs the sets and writes every output; 0 when everything ran (and, with a reference, every
// figure is within it), 1 when a figure is outside the reference or a trial failed.
int RunAndReport(const std::vector<std::string>& files, const RunArgs& a,
                 const std::string& reference) {
  if (!a.baseline.empty() &&
      std::filesystem::weakly_canonical(a.baseline) == std::filesystem::weakly_canonical(a.out)) {
    std::cerr << "rad: --baseline is the output folder itself; pick another --out\n";
    return 2;
  }
  if (!a.tolerance.empty()) (void)scenarios::LoadDiffTolerance(a.tolerance);  // fail before running
  std::vector<scenarios::TrialSet> sets;
  sets.reserve(files.size());
  for (const auto& f : files) sets.push_back(scenarios::LoadTrialSet(f));  // ConfigError: exit 2
  if (!a.trial.empty()) {
    bool found = false;
    for (const auto& s : sets) {
      for (const auto& t : s.trials) found = found || t.id == a.trial;
    }
    if (!found) {
      std::cerr << "rad: no trial '" << a.trial << "' in the given scenario files\n";
      return 2;
    }
  }
  runner::BatchOptions options;
  options.run.models_dir = Data().models;
  options.run.out_dir = a.out;
  options.run.render = runner::ParseRenderMode(a.render);
  options.run.camera = a.camera;
  options.run.quality = a.quality;
  options.run.seed_override = a.seed;
  options.run.overrun_limit = a.overrun_limit;
  options.jobs = a.jobs;
  options.only_trial = a.trial;
  options.max_trials_per_set = a.max_trials;
  options.progress = !a.quiet;
  const auto models = runner::SharedModels::Load(Data().models, a.properties);
#if defined(RAD_WITH_SPEECH)
  // Recorded phrases ("audio:FILE") go through speech recognition.
  speech::RecognizerOptions ro;
  ro.speaker = a.speaker;
  options.run.listen = speech::MakeReplayListener(models->dialogue.nlu, models->classifier, ro);
#endif
  if (a.rosbag) {
#ifdef RAD_HAVE_ROS
    options.run.extra_output = [models](const std::filesystem::path& dir,
                                        const scenarios::TrialRecord& record) {
      ros::WriteTrialBag(dir / "trial.bag", record, models->kinematics);
    };
#else
    std::cerr << "rad: --rosbag needs rad built with ROS 1 (Debian's ROS 1 message packages: "
                 "./scripts/setup.sh installs them; then rebuild)\n";
    return 2;
#endif
  }
  if (a.realtime) return RunRealtime(sets, *models, options);
  const auto results = runner::RunSets(sets, *models, options);
  int failures = 0;
  for (const auto& s : results) {
    for (std::size_t i = 0; i < s.results.size(); ++i) {
      const auto& r = s.results[i];
      if (!r.error.empty()) {
        std::cerr << "rad: " << s.set->name << "/" << s.trials[i]->id << " failed: " << r.error
                  << "\n";
        ++failures;
      } else if (r.mujoco_warnings > 0) {
        std::cerr << "rad: " << s.set->name << "/" << s.trials[i]->id << ": " << r.mujoco_warnings
                  << " MuJoCo warnings\n";
      }
    }
  }
  const auto rows = runner::WriteRun(results, a.out, reference, models->properties);
  std::cout << "results in " << std::filesystem::path(a.out).string()
            << "/ (tables.md, summary.json, verification.md"
            << (reference.empty() ? "" : ", comparison.md") << ", one folder per set and trial)\n";
  int verified = 0;
  int violating = 0;
  for (const auto& s : results) {
    for (const auto& r : s.results) {
      if (!r.error.empty()) continue;
      ++verified;
      violating += r.verdict.Holds() ? 0 : 1;
    }
  }
  std::cout << "safety properties: " << verified - violating << " of " << verified
            << " trials satisfy all " << models->properties.properties.size()
            << (violating > 0 ? " (see verification.md)" : "") << "\n";
  for (const auto& s : results) {
    std::cout << "  " << s.set->name << ": " << s.results.size() << " trials\n";
  }
  if (!reference.empty()) {  // rad paper: plots of representative trials into DIR/plots/
    WritePlots(RepresentativeTrials(results, a.out), Data().scripts + "/plot_trial.py", a.jobs);
  }
  WriteReport(a.out);
  int code = failures > 0 ? 1 : 0;
  if (!reference.empty()) {
    std::cout << "comparison with the paper: " << ComparisonTally(rows) << "\n";
    if (!AllPass(rows)) code = 1;
  }
  if (!a.baseline.empty() && DiffAndReport(a.baseline, a.out, a.tolerance) != 0) code = 1;
  return code;
}

}  // namespace

void AddRunCommands(CLI::App& app, Handler* handler) {
  auto report_dir = std::make_shared<std::string>();
  CLI::App* report = app.add_subcommand(
      "report", "Write (again) the HTML report of a run, a paper replay or a study folder");
  report->add_option("dir", *report_dir, "The results folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->callback([report_dir, handler] {
    *handler = [report_dir] { return WriteReport(*report_dir) ? 0 : 2; };
  });

  auto run_args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Replay a scenario's trials headlessly");
  run->add_option("scenario", run_args->files, "Scenario file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--trial", run_args->trial, "Run only this trial id");
  run->add_flag("--realtime", run_args->realtime,
                "Hardware-in-the-loop: pace the simulator by the wall clock through the robot's "
                "1 kHz loop (one trial at a time; writes latency.json)");
  run->add_option("--overrun-limit", run_args->overrun_limit,
                  "With --realtime: missed deadlines within 0.1 s that stop the run safely (the "
                  "robot's rule is 10; a shared machine may need more)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  run->add_option("--seed", run_args->seed, "Replace every trial's seed")
      ->check(CLI::NonNegativeNumber);
  AddCommonOptions(run, run_args.get());
  run->callback([run_args, handler] {
    *handler = [run_args] { return RunAndReport(run_args->files, *run_args, ""); };
  });

  auto paper_args = std::make_shared<RunArgs>();
  paper_args->out = "results/paper";
  auto emergent = std::make_shared<bool>(false);
  CLI::App* paper = app.add_subcommand(
      "paper", "Replay the paper's four trial sets and compare the tables with the published ones");
  AddCommonOptions(paper, paper_args.get());
  paper->add_flag("--emergent", *emergent,
                  "The same four protocols with no injected snags and no scheduled pain "
                  "(scenarios/emergent/): every hazard arises in the simulation; default --out "
                  "results/emergent");
  paper->callback([paper_args, emergent, paper, handler] {
    *handler = [paper_args, emergent, paper] {
      const std::string dir = (*emergent ? Data().emergent : Data().paper) + "/";
      if (paper->count("--out") == 0) {
        paper_args->out = *emergent ? "results/emergent" : "results/paper";
      }
      std::vector<std::string> files;
      for (const char* name : {"human_intervention", "autonomous_recovery", "pain", "baseline"}) {
        files.push_back(dir + name + ".yaml");
      }
      return RunAndReport(files, *paper_args, Data().reference);
    };
  });

  auto diff_args = std::make_shared<std::array<std::string, 3>>();  // baseline, run, tolerance
  CLI::App* diff = app.add_subcommand(
      "diff",
      "Compare two runs of the same trial sets figure by figure and trial by trial; exit 0 when "
      "nothing changed beyond tolerance, 1 when something did, 2 on bad input");
  diff->add_option("baseline", (*diff_args)[0], "The earlier run's folder (--out of rad run/paper)")
      ->required();
  diff->add_option("run", (*diff_args)[1], "The run to check")->required();
  diff->add_option("--tolerance", (*diff_args)[2],
                   "YAML bands: force_n [N], time_s [s], relative (other numbers), figures: "
                   "{summary key: band}; counts and outcomes are exact unless listed")
      ->check(CLI::ExistingFile);
  diff->callback([diff_args, handler] {
    *handler = [diff_args] {
      return DiffAndReport((*diff_args)[0], (*diff_args)[1], (*diff_args)[2]);
    };
  });

  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* validate =
      app.add_subcommand("validate", "Check scenario files; errors name file:line:column");
  validate->add_option("files", *files, "Scenario files (YAML)")->required();
  validate->callback([files, handler] { *handler = [files] { return RunValidate(*files); }; });
}

}  // namespace rad::app
