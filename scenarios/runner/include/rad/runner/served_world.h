// The dressing world served behind the robot's protocol (`rad sim serve --scenario`): a trial's
// simulated scene and its simulated participant, who lives here with the world they feel and act
// on, and talks to the trial's driver (`rad hw --participant served`, RunServedTrial) over the
// person link. The driver has the controller and the chatbot; whatever drives the arm, the
// participant feels the sleeve, frees snags by hand and presses the emergency stop in here.
//
// The person link: JSON objects, one per line, over TCP on loopback (port kPersonLinkPort unless
// told otherwise), one driver at a time:
//   world -> driver  {"type":"hello","version":1,"set":S,"trial":T,      on connecting
//                     "start_pose":{"hand":[x,y,z],"wrist":..,"elbow":..,"shoulder":..}}
//                    {"type":"say","time_s":t,"text":"...","felt":"..."} the participant types
//                    (a recorded phrase: "text" empty, "audio" its WAV path on this machine)
//                    {"type":"world","time_s":t,"progress":p,"person_force_n":[5 regions],
//                     "sliding_mps":v,"push_rad":a,"holding":i,"caught_region":r,
//                     "snag_tension_n":[...],"pose":{"valid":b,"stamp_s":t,
//                     "hand":[x,y,z],"wrist":..,"elbow":..,"shoulder":..}}  every report period
//                    {"type":"error","message":"..."}                      a line it refused
//   driver -> world  {"type":"start"}                 the trial starts: the participant's clock
//                    {"type":"event","event":{...}}   a controller event (events.jsonl's object)
// (the person's keypoints at the start, robot base frame [m]); a report's "pose" is the simulated
// camera's newest frame (noise, latency, dropouts), so the driver sees the person move as
// `rad run` does.
// Times are the trial's on the world's side: control periods since the driver's start (the
// participant waits until then, as a participant does until the trial begins); an event is
// stamped with that clock when it arrives (within a control period or two of its tick). A malformed
// line gets an error reply and changes nothing; a line longer than kMaxLinkLine closes the
// connection.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rad/controller/arm_backend.h"
#include "rad/runner/session.h"
#include "rad/scenarios/scenario.h"
#include "rad/sim/sim_backend.h"

namespace rad::runner {

inline constexpr std::uint16_t kPersonLinkPort = 1339;  // beside the robot's 1337 and 1338
inline constexpr int kPersonLinkVersion = 1;
inline constexpr std::size_t kMaxLinkLine = 64 * 1024;  // [bytes]

struct ServedWorldOptions {
  std::string models_dir;                       // the models folder (scene, person)
  std::string bind_address = "127.0.0.1";       // IPv4 address the person link listens on
  std::uint16_t link_port = kPersonLinkPort;    // 0 picks a free one (tests)
  double report_period_s = 0.01;                // world reports to the driver [s]
  std::function<void(const std::string&)> log;  // connections, what the participant says
};

struct PersonLinkStats {
  std::uint64_t connections = 0;
  std::uint64_t lines_in = 0;  // lines the world took
  std::uint64_t refused = 0;   // lines answered with an error
  std::uint64_t says = 0;      // participant messages sent
  std::uint64_t unheard = 0;   // said with no driver connected, or in a chat_silence fault
  std::uint64_t reports = 0;   // world reports sent
};

// An ArmBackend: the trial's simulator, with the participant's period after every Read (on the
// caller's thread: the robot server's loop, or a test's). Build it, Configure it, hand it to the
// robot server, StartLink.
class ServedWorld final : public ArmBackend {
 public:
  // @throws ConfigError when the trial's world cannot be built.
  ServedWorld(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
              const ServedWorldOptions& options);
  ~ServedWorld() override;
  ServedWorld(const ServedWorld&) = delete;
  ServedWorld& operator=(const ServedWorld&) = delete;

  void Configure() override {
    sim_.Configure();
    num_snags_ = sim_.SnagCount();
  }
  void Start() override { sim_.Start(); }
  BackendStatus Read(ArmState* state) override;
  BackendStatus Write(const ArmCommand& command) override { return sim_.Write(command); }
  void Stop() noexcept override { sim_.Stop(); }
  [[nodiscard]] double ControlPeriod() const override { return sim_.ControlPeriod(); }
  [[nodiscard]] std::string LastError() const override { return sim_.LastError(); }

  // Binds the person link and serves it on its own thread. @throws std::runtime_error naming
  // the address when it cannot bind.
  void StartLink();
  void StopLink() noexcept;
  [[nodiscard]] std::uint16_t link_port() const { return port_; }
  [[nodiscard]] PersonLinkStats stats() const;
  [[nodiscard]] bool driver_connected() const {
    std::lock_guard lock(m_);
    return connected_;
  }
  [[nodiscard]] sim::SimBackend& sim() { return sim_; }
  [[nodiscard]] const scenarios::TrialSpec& trial() const { return trial_; }

  // One line from the driver, as the link takes it: true when taken, else `error` says why
  // (the link's error reply). Any thread; the fuzz target calls it on a world never started.
  bool TakeLine(const std::string& line, std::string* error);

 private:
  struct Inbound {
    bool start = false;  // else: an event
    Event event;
  };
  void LinkThread();
  void PersonPeriod(double sim_time_s);

  std::string set_name_;
  scenarios::TrialSpec trial_;
  ServedWorldOptions options_;
  sim::SimBackend sim_;
  std::unique_ptr<Person> person_;
  int num_snags_ = 0;
  double trial_s_ = -1.0;  // the trial's clock, < 0 before the driver's start [s]
  double next_report_s_ = 0.0;

  mutable std::mutex m_;  // guards inbox_, outbox_, connected_, stats_
  std::deque<Inbound> inbox_;
  std::deque<std::string> outbox_;
  bool connected_ = false;
  PersonLinkStats stats_;

  int listen_fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread link_thread_;
};

}  // namespace rad::runner
