// A ZED-like pose camera: frames at a fixed rate, each delivered `latency_s` after capture, with
// Gaussian noise on every keypoint and frames where the person is lost (dropouts). Seeded.
#pragma once

#include <cstdint>
#include <vector>

#include "rad/controller/person_pose.h"
#include "rad/sim/rng.h"
#include "rad/sim/scene_builder.h"
#include "rad/sim/sim_config.h"

namespace rad::sim {

class SimPoseSource final : public PoseSource {
 public:
  // Allocates the frame buffer for `config`'s rate and latency.
  explicit SimPoseSource(const PoseSensorConfig& config = {}, std::uint64_t seed = 1);

  // Forgets all frames; the first capture happens at the next Capture call.
  void Reset(std::uint64_t seed);
  // Called by the simulation every tick with the true keypoints; takes a frame when one is due.
  // Allocation-free.
  void Capture(double time_s, const Keypoints& truth);
  // Newest frame delivered by `time_s` (stamp = capture time). A dropout frame reports
  // valid = false with the last seen keypoints. Allocation-free.
  PersonPose Latest(double time_s) override;

  // Replaces the constant error of every keypoint (PoseSensorConfig::bias_m), base frame [m].
  void SetBias(const Eigen::Vector3d& bias_m) {
    config_.bias_m = {bias_m.x(), bias_m.y(), bias_m.z()};
  }
  [[nodiscard]] const PoseSensorConfig& config() const { return config_; }
  [[nodiscard]] long frames_captured() const { return captured_; }

 private:
  PoseSensorConfig config_;
  Rng rng_;
  std::vector<PersonPose> frames_;  // ring buffer, oldest overwritten
  long captured_ = 0;
  double next_capture_s_ = 0.0;
  bool started_ = false;
  PersonPose last_seen_{};
};

}  // namespace rad::sim
