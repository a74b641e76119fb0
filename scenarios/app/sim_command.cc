// rad sim serve: the simulated dressing scene behind the Panda's own network protocol
// (research interface 5, rad::robot_server), so that libfranka programs, `rad hw --robot` among
// them, connect to it as to a robot. With --scenario, the trial's world and its simulated
// participant (rad::runner::ServedWorld), who talks to `rad hw --participant served` over the
// person link. Listens on loopback unless --bind says otherwise; serves until SIGINT or SIGTERM
// or --duration; exit 2 for a bad scenario or an address it cannot use.
#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "commands.h"
#include "data_paths.h"
#include "rad/common/config_error.h"
#include "rad/controller/kinematics.h"
#include "rad/hw/franka_wire.h"
#include "rad/hw/robot_server.h"
#include "rad/runner/served_world.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"
#include "rad/sim/sim_backend.h"
#include "rad/sim/sim_config.h"

namespace rad::app {
namespace {

std::atomic<bool> g_serve_stop{false};
void OnServeSignal(int /*signal*/) { g_serve_stop = true; }

struct ServeOptions {
  std::string scenario;
  std::string trial;
  std::string bind = "127.0.0.1";
  int port = hw::wire::kCommandPort;
  int link_port = runner::kPersonLinkPort;
  double duration_s = 0.0;
  int lost_limit = 20;
  std::string pose_out;
};

// The simulated person's keypoints at the start, as a `rad hw --pose` file.
bool WritePose(const sim::Keypoints& k, const std::string& path) {
  std::ofstream out(path);
  auto row = [&](const char* name, const Eigen::Vector3d& v, const char* what) {
    out << name << ": [" << v.x() << ", " << v.y() << ", " << v.z() << "]  # " << what << "\n";
  };
  out << "# The simulated person's left arm at the start (rad sim serve), robot base frame [m].\n";
  row("hand", k.hand, "middle of the hand");
  row("wrist", k.wrist, "LWRS");
  row("elbow", k.elbow, "LELB");
  row("shoulder", k.shoulder, "LSHO");
  out.close();
  return !out.fail();
}

int RunServe(const ServeOptions& o) {
  // Without a scenario: the shipped scene and nobody to talk to; with one: the trial's world.
  std::unique_ptr<sim::SimBackend> bare;
  std::unique_ptr<runner::ServedWorld> served;
  std::string world = "the shipped scene (models/scene/sim.yaml)";
  auto log = [](const std::string& line) { std::cerr << line << "\n"; };
  try {
    if (o.scenario.empty()) {
      bare = std::make_unique<sim::SimBackend>(
          sim::LoadSimConfig(Data().models + "/scene/sim.yaml", Data().models));
    } else {
      const scenarios::TrialSet set = scenarios::LoadTrialSet(o.scenario);
      const scenarios::TrialSpec* trial = &set.trials.front();
      if (!o.trial.empty()) {
        trial = nullptr;
        for (const auto& t : set.trials) {
          if (t.id == o.trial) trial = &t;
        }
        if (trial == nullptr) {
          std::cerr << "rad sim serve: " << o.scenario << " has no trial '" << o.trial << "'\n";
          return 2;
        }
      }
      runner::ServedWorldOptions wo;
      wo.models_dir = Data().models;
      wo.bind_address = o.bind;
      wo.link_port = static_cast<std::uint16_t>(o.link_port);
      wo.log = log;
      served = std::make_unique<runner::ServedWorld>(set, *trial, wo);
      world = o.scenario + ", trial " + trial->id + " (posture, snags, person motions, and the " +
              "participant)";
    }
  } catch (const ConfigError& e) {
    std::cerr << "rad sim serve: " << e.what() << "\n";
    return 2;
  }
  ArmBackend* arm = served ? static_cast<ArmBackend*>(served.get()) : bare.get();
  sim::SimBackend& sim = served ? served->sim() : *bare;
  try {
    arm->Configure();
    if (served) served->StartLink();
  } catch (const std::exception& e) {
    std::cerr << "rad sim serve: " << e.what() << "\n";
    return 2;
  }
  if (!o.pose_out.empty() && !WritePose(sim.StartKeypoints(), o.pose_out)) {
    std::cerr << "rad sim serve: cannot write " << o.pose_out << "\n";
    return 2;
  }
  // The Jacobian for Cartesian motion generators (libfranka's Cartesian examples).
  const PandaKinematics kinematics = PandaKinematics::FromUrdfFile(Data().models + "/panda.urdf");
  hw::RobotServerOptions so;
  so.kinematics = &kinematics;
  so.bind_address = o.bind;
  so.command_port = static_cast<std::uint16_t>(o.port);
  so.lost_limit = o.lost_limit;
  so.log = log;
  hw::RobotServer server(arm, so);
  try {
    server.Start();
  } catch (const std::exception& e) {
    std::cerr << "rad " << e.what() << "\n";
    return 2;
  }
  std::cout << "Serving a simulated Panda (research interface " << hw::wire::kVersion << ") on "
            << o.bind << ":" << server.command_port() << ", " << world
            << ". Connect with `rad hw --robot " << o.bind << "` or a libfranka program";
  if (served) {
    std::cout << "; the participant talks on the person link, " << o.bind << ":"
              << served->link_port() << " (`rad hw --robot " << o.bind << " --scenario "
              << o.scenario << " --trial " << served->trial().id << " --participant served`)";
  }
  std::cout << ". Ctrl-C stops.\n" << std::flush;
  g_serve_stop = false;
  std::signal(SIGINT, OnServeSignal);
  std::signal(SIGTERM, OnServeSignal);
  const auto start = std::chrono::steady_clock::now();
  while (!g_serve_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double up =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o.duration_s > 0.0 && up >= o.duration_s) break;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  server.Stop();
  if (served) {
    served->StopLink();
    const runner::PersonLinkStats p = served->stats();
    std::cout << "Person link: " << p.connections << " drivers, " << p.lines_in << " lines taken, "
              << p.refused << " refused; the participant said " << p.says << " things ("
              << p.unheard << " unheard)\n";
  }
  const hw::RobotServerStats s = server.stats();
  std::cout << "Served " << s.states_sent << " states, " << s.motions << " motions; commands "
            << s.commands_received << " in time, " << s.commands_lost << " lost; " << s.reflexes
            << " reflexes, " << s.malformed << " malformed messages refused; peak force on the "
            << "end effector during motions " << s.peak_force_n << " N; round trip (state out, "
            << "command in) median " << s.round_trip_p50_us << " us, p99 " << s.round_trip_p99_us
            << " us over " << s.round_trips << "\n";
  return 0;
}

}  // namespace

void AddSimCommands(CLI::App& app, Handler* handler) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* simc = app.add_subcommand("sim", "The simulated robot");
  simc->require_subcommand(1);
  CLI::App* serve = simc->add_subcommand(
      "serve",
      "Serve the simulated dressing scene as a Panda on the network (libfranka 0.9's "
      "protocol, research interface 5)");
  serve->add_option("--scenario", o->scenario, "Scenario file whose trial sets up the world")
      ->check(CLI::ExistingFile);
  serve->add_option("--trial", o->trial, "Trial id (default: the first)");
  serve->add_option("--bind", o->bind, "IPv4 address to listen on")->capture_default_str();
  serve->add_option("--port", o->port, "TCP command port (0: any free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve
      ->add_option("--link-port", o->link_port,
                   "TCP port of the person link, with --scenario (0: any free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve->add_option("--duration", o->duration_s, "Stop after this many seconds (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  serve
      ->add_option("--lost-limit", o->lost_limit,
                   "Commands lost in a row before the communication reflex (the robot's is 20)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  serve->add_option("--pose-out", o->pose_out,
                    "Write the simulated person's start keypoints here, as a `rad hw --pose` file");
  serve->callback([o, handler] { *handler = [o] { return RunServe(*o); }; });
}

}  // namespace rad::app
