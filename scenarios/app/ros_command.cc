// rad ros run|chat: a session as a live ROS 1 node (topics, parameters: rad/ros/live_node.h).
//
// `rad ros run SCENARIO` plays a trial with its simulated participant, as `rad run` would, while
// publishing it; `rad ros chat` is `rad chat` with the person on /rad/person_says instead of the
// console. In both, text on /rad/person_says is said to the chatbot, a name on /rad/request goes
// to the controller, and /snag_recovery true asks the robot to free a snag itself. The session is
// paced by the wall clock (--rate: simulated seconds per second; 0: as fast as it goes). The
// first SIGINT or SIGTERM asks for a safe abort, the second presses the emergency stop; a node
// shut down from outside (rosnode kill) or a master that goes away asks for the safe abort too,
// and the session ends in the simulator.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "chat_console.h"
#include "commands.h"
#include "data_paths.h"
#include "live_pacing.h"
#include "rad/dialogue/text.h"
#include "rad/runner/session.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/metrics.h"
#include "rad/scenarios/scenario.h"
#ifdef RAD_HAVE_ROS
#include "rad/ros/live_node.h"
#endif

namespace rad::app {
namespace {

namespace fs = std::filesystem;

struct RosArgs {
  bool chat = false;     // rad ros chat: the person is on /rad/person_says
  std::string scenario;  // run: required; chat: default the built-in session
  std::string trial;     // default: the first
  std::string posture;
  std::string out;     // log the session as a trial into OUT/SET/TRIAL/
  std::string master;  // ROS master URI
  std::string ip;      // the address to advertise and bind
  std::string name = "rad";
  double master_timeout_s = 10.0;  // waiting for the master at the start [s]
  double rate = 1.0;               // simulated seconds per wall-clock second; 0: unpaced
  int wait_subscribers = 0;        // wait for this many subscribers on every topic first
  double wait_timeout_s = 30.0;
  int queue = 1000;
  double linger_s = 1.0;  // after the session: time for subscribers to get the rest [s]
  double sample_period_s = 0.01;
  bool quiet = false;
};

#ifdef RAD_HAVE_ROS

std::atomic<int> g_signals{0};
extern "C" void OnSignal(int /*signal*/) { g_signals.fetch_add(1); }

// The person of `rad ros chat`: their words come from the topic, through Session::Say.
class TopicPerson final : public runner::Person {
 public:
  std::vector<scenarios::ParticipantAction> Poll(double /*time_s*/) override { return {}; }
};

std::string FormatNumber(double x) {
  std::ostringstream out;
  out << x;  // 5, 0.5, 12.5: no trailing zeros
  return out.str();
}

std::optional<Request> RequestNamed(const std::string& name) {
  for (int i = 0; i < kNumRequests; ++i) {
    const auto r = static_cast<Request>(i);
    if (ToString(r) == name) return r;
  }
  return std::nullopt;
}

std::string RequestNames() {
  std::string out;
  for (int i = 0; i < kNumRequests; ++i) {
    if (i > 0) out += ", ";
    out += ToString(static_cast<Request>(i));
  }
  return out;
}

int RunRos(const RosArgs& args) {
  // From the start: a signal while the models load or the node registers still ends it safely.
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const scenarios::TrialSet set = SessionSet(args.scenario, "rad ros chat session");
  const std::optional<scenarios::TrialSpec> picked = PickTrial(set, args.trial, args.posture);
  if (!picked) return 2;
  const scenarios::TrialSpec& trial = *picked;

  const auto models = runner::SharedModels::Load(Data().models);
  runner::RunOptions options;
  options.models_dir = Data().models;
  options.out_dir = args.out;
  options.sample_period_s = args.sample_period_s;
  options.abort_grace_s = kAbortGraceS;
  std::unique_ptr<runner::Person> person;
  if (args.chat) person = std::make_unique<TopicPerson>();
  runner::Session session(set, trial, *models, options, std::move(person));
  sim::SimBackend& sim = session.sim();
  const DressingController& controller = session.controller();

  ros::NodeOptions node_options;
  node_options.master_uri = args.master;
  node_options.ip = args.ip;
  node_options.node_name = args.name;
  node_options.queue_size = args.queue;
  node_options.master_timeout_s = args.master_timeout_s;
  ros::LiveNode node(node_options, models->kinematics, controller.config().force);

  Console out(false);
  ConsoleHooks hooks(&out, &session, true);
  if (!args.quiet) session.set_hooks(&hooks);
  const auto note = [&](double t, const std::string& text) {
    if (!args.quiet) out.Line(t, Console::Style::kNote, "", text);
  };
  std::cerr << "rad ros: node /" << args.name << " on " << node.MasterUri() << ": "
            << (args.chat ? "chat" : "trial " + set.name + "/" + trial.id) << ", "
            << (args.rate > 0.0 ? FormatNumber(args.rate) + "x real time" : "unpaced") << "\n";

  if (args.wait_subscribers > 0) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(args.wait_timeout_s);
    while (node.MinSubscribers() < args.wait_subscribers) {
      if (g_signals.load() > 0) {
        std::cerr << "rad ros: signalled while waiting for subscribers; nothing ran\n";
        return 2;
      }
      if (std::chrono::steady_clock::now() >= deadline) {
        std::cerr << "rad: only " << node.MinSubscribers() << " of " << args.wait_subscribers
                  << " subscriber(s) on every topic after " << args.wait_timeout_s << " s\n";
        return 2;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  const ArmState first = session.Begin();
  const double t_start = first.time_s;
  const auto wall_start = std::chrono::steady_clock::now();
  const long chunk_ticks = std::max(1L, std::lround(kChunkS / sim.ControlPeriod()));
  int signals_seen = 0;
  bool aborting = false;
  bool node_lost = false;
  HelpingHands hands;
  auto ask_abort = [&](double t, const std::string& why) {
    if (aborting || IsTerminal(controller.telemetry().state)) return;
    aborting = true;
    note(t, why + ": asking the robot to abort safely");
    session.requests().Push(Request::kAbort);
  };
  const auto handle = [&](double t, const ros::Incoming& in) {
    switch (in.kind) {
      case ros::Incoming::Kind::kSay: {
        if (const std::string why = dialogue::CheckUserText(in.text); !why.empty()) {
          std::cerr << "rad ros: a message on /rad/person_says was not passed on: " << why << "\n";
          return;
        }
        session.Say(t, in.text);
        return;
      }
      case ros::Incoming::Kind::kRequest: {
        const std::optional<Request> r = RequestNamed(in.text);
        if (!r) {
          // Printed only when it is short, printable UTF-8: a hostile name stays off the console.
          const bool printable = dialogue::CheckUserText(in.text, 64).empty();
          std::cerr << "rad ros: ignored a /rad/request: "
                    << (printable ? "'" + in.text + "' is" : "an unprintable name is")
                    << " not a request (" << RequestNames() << ")\n";
          return;
        }
        note(t, "request from ROS: " + std::string(ToString(*r)));
        session.requests().Push(*r);
        return;
      }
      case ros::Incoming::Kind::kSnagRecovery:
        note(t, "/snag_recovery: the robot is asked to free the snag itself");
        session.requests().Push(Request::kTryAutonomous);
        return;
    }
  };

  for (long tick = 0;; ++tick) {
    const double t = session.state().time_s;
    if (tick % chunk_ticks == 0) {
      if (args.rate > 0.0) {  // keep simulated time at the wall clock's, scaled
        std::this_thread::sleep_until(
            wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>((t - t_start) / args.rate)));
      }
      const int signals = g_signals.load();
      if (signals > signals_seen) {
        signals_seen = signals;
        if (signals >= 2) {
          note(t, "signalled again: EMERGENCY STOP");
          sim.PressEmergencyStop();
        } else {
          ask_abort(t, "signalled (again for the emergency stop)");
        }
      }
      if (!node_lost && (!node.Ok() || !node.ParamsOk())) {
        node_lost = true;
        std::cerr << "rad ros: the ROS node was shut down or lost its master; the session ends "
                     "in the simulator\n";
        ask_abort(t, "ROS node lost");
      }
      if (!node_lost) {
        for (const ros::Incoming& in : node.Poll()) handle(t, in);
        node.Publish(session.record());
      }
    }
    if (args.chat && hands.Update(controller.telemetry().state, sim)) {
      note(t, "(the person starts working the fabric loose)");
    }
    if (!session.Step()) break;
  }
  session.End();
  if (!node_lost) node.Publish(session.record());

  const scenarios::TrialRecord& record = session.record();
  const auto summary =
      scenarios::SummarizeTrial(trial.id, trial.mode, record.events, record.samples);
  std::cerr << "rad ros: session over: " << summary.outcome << " after "
            << FormatTime(session.state().time_s) << " s, " << record.samples.size()
            << " samples published\n";
  if (!args.out.empty()) {
    runner::TrialResult result;
    session.WriteOutputs(set, &result);
    std::cerr << "rad ros: logged in " << (fs::path(args.out) / set.name / trial.id).string()
              << "/\n";
  }
  // Queued messages go out on roscpp's threads: slow subscribers get the tail while the node
  // lingers; a signal ends the wait (the session is already over).
  const int signals_at_end = g_signals.load();
  const auto linger_end = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(node_lost ? 0.0 : args.linger_s);
  while (std::chrono::steady_clock::now() < linger_end && g_signals.load() == signals_at_end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  out.Flush();
  return 0;
}

#else

int RunRos(const RosArgs& /*args*/) {
  std::cerr << "rad: rad ros needs rad built with ROS 1 (Debian's libroscpp-dev and message "
               "packages: ./scripts/setup.sh installs them; then rebuild)\n";
  return 2;
}

#endif

void AddOptions(CLI::App* cmd, RosArgs* a) {
  cmd->add_option("--trial", a->trial, "The scenario's trial (default: the first)");
  cmd->add_option("--posture", a->posture,
                  "The person's posture (models/person/postures.yaml), e.g. elbow_flexion");
  cmd->add_option("--out", a->out, "Also log the session as a trial into OUT/SET/TRIAL/");
  cmd->add_option("--master", a->master,
                  "The ROS master's URI (default: ROS_MASTER_URI, else http://localhost:11311)");
  cmd->add_option("--ip", a->ip,
                  "The address the node advertises, where its data connections listen "
                  "(default: ROS_IP, else 127.0.0.1: loopback)");
  cmd->add_option("--name", a->name, "The node's name")->capture_default_str();
  cmd->add_option("--master-timeout", a->master_timeout_s,
                  "Give up when no master answers for this long at the start [s]")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  cmd->add_option("--rate", a->rate,
                  "Simulated seconds per wall-clock second (0: as fast as it goes)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--wait-subscribers", a->wait_subscribers,
                  "Before starting, wait until every topic has this many subscribers")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--wait-timeout", a->wait_timeout_s,
                  "Give up waiting for the subscribers after this long [s]")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  cmd->add_option("--queue", a->queue, "Messages a slow subscriber may fall behind, per topic")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--linger", a->linger_s,
                  "After the session, keep the node up this long for subscribers to catch up (a "
                  "signal ends it) [s]")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--sample-period", a->sample_period_s, "Publishing (and logging) period [s]")
      ->check(CLI::Range(0.001, 1.0))
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "Do not print the conversation and the events");
}

}  // namespace

void AddRosCommands(CLI::App& app, Handler* handler) {
  CLI::App* ros = app.add_subcommand("ros", "Run a session as a live ROS 1 node");
  ros->require_subcommand(1);
  auto run_args = std::make_shared<RosArgs>();
  CLI::App* run = ros->add_subcommand(
      "run", "Play a trial with its simulated participant, publishing it on ROS topics");
  run->add_option("scenario", run_args->scenario, "The scenario file")
      ->required()
      ->check(CLI::ExistingFile);
  AddOptions(run, run_args.get());
  run->callback([run_args, handler] { *handler = [run_args] { return RunRos(*run_args); }; });

  auto chat_args = std::make_shared<RosArgs>();
  chat_args->chat = true;
  CLI::App* chat = ros->add_subcommand(
      "chat", "A session whose person talks on /rad/person_says (rad chat over ROS)");
  chat->add_option("--scenario", chat_args->scenario,
                   "Take the snags and settings from this scenario")
      ->check(CLI::ExistingFile);
  AddOptions(chat, chat_args.get());
  chat->callback([chat_args, handler] { *handler = [chat_args] { return RunRos(*chat_args); }; });
}

}  // namespace rad::app
