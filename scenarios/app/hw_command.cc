// rad hw: the real arm. `--dry-run` checks configuration, thresholds and reachability without
// moving (works on any build); `--robot IP` runs a dressing session on the Panda with the chatbot
// in this terminal, or, against `rad sim serve --scenario`, with the served trial's simulated
// participant typing over the person link (`--participant served`) and the trial's outputs
// written as `rad run` writes them (needs a build with libfranka). See hw/README.md.
#include <atomic>
#include <chrono>
#include <csignal>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "data_paths.h"
#include "rad/common/config_error.h"
#include "rad/controller/controller_config.h"
#include "rad/controller/kinematics.h"
#include "rad/hw/dry_run.h"
#include "rad/hw/fixed_pose.h"
#include "rad/hw/franka_config.h"
#include "rad/scenarios/event_json.h"
#include "rad/scenarios/scenario.h"
#if defined(RAD_HW_WITH_FRANKA)
#include "rad/dialogue/dialogue_manager.h"
#include "rad/dialogue/training_data.h"
#include "rad/hw/franka_backend.h"
#include "rad/hw/realtime_loop.h"
#include "rad/runner/served_trial.h"
#include "rad/runner/served_world.h"
#include "rad/runner/trial_runner.h"
#include "rad/verification/monitor.h"
#endif
#if defined(RAD_HW_WITH_FRANKA) && defined(RAD_WITH_SPEECH)
#include "rad/speech/recognizer.h"
#endif

namespace rad::app {
namespace {

struct HwArgs {
  std::string robot_ip;
  std::string scenario;
  std::string controller_file;  // instead of a scenario: a bare controller YAML
  std::string trial;
  std::string pose_file = Data().hw_config + "/seated_pose.yaml";
  std::string robot_file = Data().hw_config + "/franka.yaml";
  std::string out_dir = "results/hw";
  std::string dialogue_dir = Data().models + "/dialogue";
  std::string participant = "terminal";  // terminal | served
  int participant_port = 1339;           // runner::kPersonLinkPort
  bool pose_given = false;               // --pose on the command line
  bool dry_run = false;
};

// One configuration to check or run: a trial of the scenario, or the bare controller file.
struct Setup {
  std::string label;
  ControllerConfig controller;
};

std::vector<Setup> LoadSetups(const HwArgs& a) {
  std::vector<Setup> out;
  if (!a.controller_file.empty()) {
    out.push_back({a.controller_file, LoadControllerConfig(a.controller_file)});
    return out;
  }
  const scenarios::TrialSet set = scenarios::LoadTrialSet(a.scenario);
  for (const scenarios::TrialSpec& t : set.trials) {
    if (!a.trial.empty() && t.id != a.trial) continue;
    out.push_back({set.name + "/" + t.id, t.controller});
  }
  if (out.empty()) {
    throw ConfigError(a.scenario, 0, 0,
                      a.trial.empty() ? "the scenario has no trials"
                                      : "no trial named '" + a.trial + "' in the scenario");
  }
  return out;
}

hw::DryRunInput MakeInput(const HwArgs& a, const ControllerConfig& controller) {
  hw::DryRunInput in;
  in.controller = controller;
  in.robot = hw::LoadFrankaOptions(a.robot_file);
  if (!a.robot_ip.empty()) in.robot.robot_ip = a.robot_ip;
  in.pose = hw::LoadPersonPose(a.pose_file);
  return in;
}

int RunDryRun(const HwArgs& a) {
  const PandaKinematics kin = PandaKinematics::FromUrdfFile(Data().models + "/panda.urdf");
  const std::vector<Setup> setups = LoadSetups(a);
  std::cout << "rad hw --dry-run: nothing moves. Pose " << a.pose_file << ", robot settings "
            << a.robot_file << "\n";
  bool all_ok = true;
  for (std::size_t i = 0; i < setups.size(); ++i) {
    const hw::DryRunReport report = hw::DryRun(MakeInput(a, setups[i].controller), kin);
    all_ok = all_ok && report.ok();
    if (i == 0 || !report.ok()) {
      std::cout << "\n== " << setups[i].label << " ==\n" << hw::FormatReport(report);
    } else {
      std::cout << "== " << setups[i].label << ": every check passed\n";
    }
  }
  std::cout << "\n"
            << (all_ok ? "Dry run passed: the configuration is fit for the arm."
                       : "Dry run FAILED: fix the failing checks before running on the arm.")
            << "\n";
  return all_ok ? 0 : 2;
}

#if defined(RAD_HW_WITH_FRANKA)

std::atomic<bool> g_interrupted{false};
void OnHwInterrupt(int) { g_interrupted.store(true); }

// Lines typed by the person, read on their own thread so the session never waits on stdin.
class TerminalInput {
 public:
  TerminalInput() {
    reader_ = std::thread([this] {
      std::string line;
      while (std::getline(std::cin, line)) {
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.push_back(line);
      }
    });
    reader_.detach();  // std::getline cannot be interrupted; the process ends it
  }
  std::optional<std::string> Next() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (lines_.empty()) return std::nullopt;
    std::string s = std::move(lines_.front());
    lines_.pop_front();
    return s;
  }

 private:
  std::thread reader_;
  std::mutex mutex_;
  std::deque<std::string> lines_;
};

int RunSession(const HwArgs& a) {
  const PandaKinematics kin = PandaKinematics::FromUrdfFile(Data().models + "/panda.urdf");
  const std::vector<Setup> setups = LoadSetups(a);
  if (setups.size() > 1) {
    std::cerr << "rad hw: the scenario has " << setups.size()
              << " trials; choose one with --trial ID\n";
    return 2;
  }
  const hw::DryRunInput input = MakeInput(a, setups[0].controller);
  const hw::DryRunReport report = hw::DryRun(input, kin);
  if (!report.ok()) {
    std::cout << hw::FormatReport(report);
    std::cerr << "rad hw: the dry run failed; the arm was not moved\n";
    return 2;
  }
  const std::filesystem::path out = a.out_dir;
  std::filesystem::create_directories(out);
  {
    std::ofstream cfg(out / "config.resolved.yaml");
    YAML::Node n;
    n["controller"] = ToYaml(input.controller);
    n["robot"] = hw::ToYaml(input.robot);
    cfg << n << "\n";
  }

  const dialogue::DialogueData data = dialogue::LoadDialogueData(a.dialogue_dir);
  RequestQueue requests;
  dialogue::DialogueManager chat(dialogue::IntentClassifier::Train(data.nlu, data.config),
                                 data.domain, &requests);
  DressingController controller(input.controller, kin);
  // The shipped safety properties run in the arm's tick too (the force on the person is not
  // measured here: those atoms read as unknown); violations are events in events.jsonl.
  verification::Monitor monitor(
      verification::LoadPropertySet(Data().models + "/" + verification::kShippedPropertiesFile),
      verification::ConfigConstants(input.controller));
  controller.AttachMonitor(&monitor);
  hw::FixedPoseSource pose(input.pose);
  hw::FrankaBackend robot(input.robot, &kin);
  std::cout << "Connecting to the Panda at " << input.robot.robot_ip << " ...\n";
  robot.Configure();
  robot.Start();
  ArmState state;
  robot.Read(&state);
  controller.Reset(state);

  std::signal(SIGINT, OnHwInterrupt);
  std::ofstream events(out / "events.jsonl");
  std::ofstream transcript(out / "chat.txt");
  TerminalInput input_lines;
  const auto start = std::chrono::steady_clock::now();
  auto now_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::cout << "Session started. Type to the robot (for example \"help me with my jacket\"); "
               "Ctrl-C stops the arm.\n";
  hw::RealtimeLoop loop(&robot, &controller, &pose, &requests, input.loop);
  const hw::LoopStats stats = loop.Run(
      [&](const Event& e) {
        events << scenarios::EventToJson(e).dump() << "\n";
        for (const std::string& reply : chat.OnEvent(e)) {
          std::cout << "robot: " << reply << "\n" << std::flush;
          transcript << "[" << FormatTime(e.time_s) << " s] robot: " << reply << "\n";
        }
      },
      [&] {
        if (g_interrupted.load()) loop.RequestStop();
        while (std::optional<std::string> line = input_lines.Next()) {
          const dialogue::Turn turn = chat.OnUserText(now_s(), *line);
          transcript << "[" << FormatTime(turn.time_s) << " s] person: " << *line << "\n";
          if (!turn.reply.empty()) {
            std::cout << "robot: " << turn.reply << "\n" << std::flush;
            transcript << "[" << FormatTime(turn.time_s) << " s] robot: " << turn.reply << "\n";
          }
        }
      });
  std::signal(SIGINT, SIG_DFL);
  hw::WriteLatencyJson(stats, (out / "latency.json").string());
  std::cout << "\n" << hw::Summary(stats) << "\n";
  for (const std::string& w : stats.warnings) std::cout << "warning: " << w << "\n";
  std::cout << "Outputs in " << out.string() << "\n";
  const bool clean = stats.stop_reason == hw::StopReason::kControllerFinished ||
                     stats.stop_reason == hw::StopReason::kStopRequested;
  return clean ? 0 : 1;
}

// The served trial's participant at the other end of the person link (rad sim serve --scenario):
// the controller and the chatbot here, the outputs under --out/SET/TRIAL as `rad run` writes them.
int RunServedSession(const HwArgs& a) {
  if (a.scenario.empty()) {
    std::cerr << "rad hw: --participant served needs the served trial's --scenario FILE\n";
    return 2;
  }
  const scenarios::TrialSet set = scenarios::LoadTrialSet(a.scenario);
  const scenarios::TrialSpec* trial = set.trials.size() == 1 ? &set.trials.front() : nullptr;
  for (const scenarios::TrialSpec& t : set.trials) {
    if (t.id == a.trial) trial = &t;
  }
  if (trial == nullptr) {
    std::cerr << "rad hw: choose the served trial with --trial ID\n";
    return 2;
  }
  std::cout << "Connecting to the served participant at " << a.robot_ip << ":" << a.participant_port
            << " ...\n";
  runner::PersonLink link(a.robot_ip, static_cast<std::uint16_t>(a.participant_port));
  if (link.set() != set.name || link.trial() != trial->id) {
    std::cerr << "rad hw: the world at " << a.robot_ip << " serves " << link.set() << "/"
              << link.trial() << ", not " << set.name << "/" << trial->id << "\n";
    return 2;
  }
  const auto models = runner::SharedModels::Load(Data().models);
  hw::DryRunInput input = MakeInput(a, trial->controller);
  // The dry run checks the person's keypoints at the start, from the world's hello (or --pose);
  // the session then sees the person through the world's simulated camera, over the link.
  if (!a.pose_given && link.start_pose().valid) input.pose = link.start_pose();
  const hw::DryRunReport report = hw::DryRun(input, models->kinematics);
  if (!report.ok()) {
    std::cout << hw::FormatReport(report);
    std::cerr << "rad hw: the dry run failed; the arm was not moved\n";
    return 2;
  }
  hw::FixedPoseSource fixed(input.pose);  // with --pose only
  hw::FrankaBackend robot(input.robot, &models->kinematics);
  std::cout << "Connecting to the Panda at " << input.robot.robot_ip << " ...\n";
  robot.Configure();
  robot.Start();
  runner::RunOptions options;
  options.models_dir = Data().models;
  options.out_dir = a.out_dir;
#if defined(RAD_WITH_SPEECH)
  options.listen = speech::MakeReplayListener(models->dialogue.nlu, models->classifier);
#endif
  std::cout << "Trial " << set.name << "/" << trial->id
            << " started: the simulated participant speaks for themselves.\n";
  const runner::TrialResult result = runner::RunServedTrial(
      set, *trial, *models, options, &robot, a.pose_given ? &fixed : nullptr, &link, input.loop,
      [](const std::string& line) { std::cout << line << "\n"
                                              << std::flush; });
  robot.Stop();
  if (!result.error.empty()) {
    std::cerr << "rad hw: " << result.error << "\n";
    return 1;
  }
  std::cout << "Outcome: " << result.summary.outcome << "; " << result.summary.escalated_snags
            << " snags escalated, " << result.summary.escalated_resolved << " resolved; "
            << "outputs in " << (std::filesystem::path(a.out_dir) / set.name / trial->id).string()
            << "\n";
  return 0;
}

#else

int RunSession(const HwArgs&) {
  std::cerr
      << "rad hw: this build of rad has no libfranka, so it cannot drive a real Panda.\n"
         "  libfranka (0.9 or later) is not packaged in Debian: build and install it from\n"
         "  https://github.com/frankaemika/libfranka (with libpoco-dev and libeigen3-dev),\n"
         "  then reconfigure rad with\n"
         "    cmake -S . -B build -DCMAKE_PREFIX_PATH=<libfranka prefix> -DRAD_WITH_FRANKA=ON\n"
         "  `rad hw --dry-run --scenario FILE` works without it.\n";
  return 2;
}

int RunServedSession(const HwArgs& a) { return RunSession(a); }

#endif

}  // namespace

void AddHwCommands(CLI::App& app, Handler* handler) {
  auto args = std::make_shared<HwArgs>();
  CLI::App* hw = app.add_subcommand(
      "hw", "The real arm: a dressing session (--robot IP) or a check without moving (--dry-run)");
  hw->add_option("--robot", args->robot_ip, "The Panda's FCI address");
  hw->add_flag("--dry-run", args->dry_run,
               "Check configuration, thresholds and reachability; move nothing");
  auto* scenario = hw->add_option("--scenario", args->scenario, "Scenario (trial set) YAML")
                       ->check(CLI::ExistingFile);
  auto* controller = hw->add_option("--controller", args->controller_file,
                                    "A controller YAML instead of a scenario")
                         ->check(CLI::ExistingFile);
  scenario->excludes(controller);
  hw->add_option("--trial", args->trial, "Trial id of the scenario (a session needs one)");
  CLI::Option* pose =
      hw->add_option("--pose", args->pose_file, "The person's keypoints (YAML, robot base frame)")
          ->check(CLI::ExistingFile)
          ->capture_default_str();
  hw->add_option("--participant", args->participant,
                 "Who talks to the robot: someone at this terminal, or the simulated participant "
                 "of the trial `rad sim serve --scenario` serves at --robot")
      ->check(CLI::IsMember({"terminal", "served"}))
      ->capture_default_str();
  hw->add_option("--participant-port", args->participant_port,
                 "The served world's person link port (--participant served)")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  hw->add_option("--robot-config", args->robot_file,
                 "Robot settings: collision behaviour, gripper, filters (YAML)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  hw->add_option("--out", args->out_dir, "Where a session writes its outputs")
      ->capture_default_str();
  hw->add_option("--dialogue", args->dialogue_dir, "Folder with nlu.yml, domain.yml, config.yml")
      ->capture_default_str();
  hw->callback([args, handler, pose] {
    args->pose_given = pose->count() > 0;
    *handler = [args]() -> int {
      if (args->scenario.empty() && args->controller_file.empty()) {
        std::cerr << "rad hw: give --scenario FILE (or --controller FILE)\n";
        return 2;
      }
      if (args->dry_run) return RunDryRun(*args);
      if (args->robot_ip.empty()) {
        std::cerr << "rad hw: give --robot IP for a session, or --dry-run to check only\n";
        return 2;
      }
      return args->participant == "served" ? RunServedSession(*args) : RunSession(*args);
    };
  });
}

}  // namespace rad::app
