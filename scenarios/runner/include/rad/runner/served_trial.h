// A trial driven against a served world (rad::runner::ServedWorld behind `rad sim serve`): the
// controller and the chatbot run here against any ArmBackend (the Panda's protocol through
// libfranka in `rad hw --participant served`, or the world itself in the tests), the trial's
// participant runs in the world and types over the person link (served_world.h). The trial's
// outputs are written as RunTrial writes them, from what this side logged and the world reported.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "rad/controller/arm_backend.h"
#include "rad/controller/events.h"
#include "rad/controller/person_pose.h"
#include "rad/hw/realtime_loop.h"
#include "rad/runner/trial_runner.h"

namespace rad::runner {

// The driver's end of the person link.
class PersonLink {
 public:
  struct Said {
    double time_s = 0.0;  // the world's trial clock [s]
    std::string text;
    std::string felt;   // what made the participant say it (a pain report), else empty
    std::string audio;  // a recorded phrase: its WAV file (RunOptions::listen transcribes it)
  };
  struct World {
    bool valid = false;     // a report has come
    double time_s = 0.0;    // the world's trial clock [s]
    double progress = 0.0;  // share of the dressing path covered
    RegionForces person_force_n{};
    double sliding_mps = 0.0;
    double push_rad = 0.0;
    int holding = -1;
    int caught_region = -1;
    std::vector<double> snag_tension_n;
    PersonPose pose;  // the world's camera: its newest frame (stamp_s < 0: none yet)
  };

  // Connects and reads the world's hello. @throws std::runtime_error naming the address when
  // nothing answers within `timeout_s`, the hello is not the link's, or its version differs.
  PersonLink(const std::string& host, std::uint16_t port, double timeout_s = 5.0);
  ~PersonLink();
  PersonLink(const PersonLink&) = delete;
  PersonLink& operator=(const PersonLink&) = delete;

  [[nodiscard]] const std::string& set() const { return set_; }
  [[nodiscard]] const std::string& trial() const { return trial_; }
  // The person's keypoints at the start, as the world's hello gave them (valid false if not).
  [[nodiscard]] const PersonPose& start_pose() const { return start_pose_; }
  void SendStart();
  void SendEvent(const Event& e);
  // Takes in what has arrived, never waiting: the messages typed since the last call are
  // appended to `said`, `world` becomes the newest report. False once the world has gone.
  bool Poll(std::vector<Said>* said, World* world);
  // One line from the world, as Poll takes it: a message typed is appended to `said`, a report
  // replaces `world`; false when the line is not the link's (skipped; a report's field that is
  // missing or not a number keeps its default).
  static bool TakeLine(const std::string& line, std::vector<Said>* said, World* world);
  // Lines from the world that were not the link's (counted, skipped).
  [[nodiscard]] std::uint64_t malformed() const { return malformed_; }

 private:
  void SendLine(const std::string& line);
  int fd_ = -1;
  bool open_ = true;
  std::string in_;
  std::string set_;
  std::string trial_;
  PersonPose start_pose_;
  std::uint64_t malformed_ = 0;
};

// The world's camera, as the person link brings it: each new frame handed over from the
// conversation side, read by the control side without waiting (a frame being handed over is
// read at the next tick).
class LinkedPoseSource final : public PoseSource {
 public:
  void Set(const PersonPose& pose);  // conversation side
  PersonPose Latest(double time_s) override;

 private:
  std::mutex m_;
  PersonPose shared_;  // guarded by m_
  PersonPose cached_;  // the control side's copy
};

// Runs `trial` against `robot` (configured and started) with the person's pose from `pose` (null:
// the world's camera over the link, LinkedPoseSource), the participant at the other end of
// `link`. On the control side, the RealtimeLoop with `loop`; the
// trial's time limit then a safe abort as in RunTrial, an abort too when the world goes. Writes
// options.out_dir/SET/TRIAL/ (events, time series with the world's reports, summary, verification,
// dialogue.jsonl, latency.json). `print` (may be empty) gets the conversation as it happens.
// Never throws: a failure is reported in TrialResult::error.
TrialResult RunServedTrial(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                           const SharedModels& models, const RunOptions& options, ArmBackend* robot,
                           PoseSource* pose, PersonLink* link, const hw::LoopOptions& loop,
                           const std::function<void(const std::string&)>& print = {});

}  // namespace rad::runner
