#include "rad/sim/pose_sensor.h"

#include <cmath>

namespace rad::sim {

SimPoseSource::SimPoseSource(const PoseSensorConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {
  // Frames still in flight plus a margin; the newest delivered one is always kept.
  const auto in_flight = static_cast<std::size_t>(std::ceil(config.latency_s * config.rate_hz));
  frames_.resize(in_flight + 4);
}

void SimPoseSource::Reset(std::uint64_t seed) {
  rng_.Seed(seed);
  for (PersonPose& f : frames_) f = PersonPose{};
  captured_ = 0;
  started_ = false;
  next_capture_s_ = 0.0;
  last_seen_ = PersonPose{};
}

void SimPoseSource::Capture(double time_s, const Keypoints& truth) {
  if (!started_) {
    next_capture_s_ = time_s;
    started_ = true;
  }
  if (time_s + 1e-9 < next_capture_s_) return;
  next_capture_s_ += 1.0 / config_.rate_hz;
  PersonPose& f = frames_[static_cast<std::size_t>(captured_) % frames_.size()];
  ++captured_;
  f.stamp_s = time_s;
  auto noisy = [this](const Eigen::Vector3d& p) {
    const double s = config_.noise_std_m;
    const auto& b = config_.bias_m;
    return Eigen::Vector3d(p.x() + b[0] + s * rng_.Normal(), p.y() + b[1] + s * rng_.Normal(),
                           p.z() + b[2] + s * rng_.Normal());
  };
  // Noise is drawn for every frame so that dropouts do not shift the random sequence.
  f.hand = noisy(truth.hand);
  f.wrist = noisy(truth.wrist);
  f.elbow = noisy(truth.elbow);
  f.shoulder = noisy(truth.shoulder);
  f.valid = rng_.Uniform() >= config_.dropout_probability;
}

PersonPose SimPoseSource::Latest(double time_s) {
  const std::size_t n = frames_.size();
  for (long k = captured_ - 1; k >= 0 && k >= captured_ - static_cast<long>(n); --k) {
    const PersonPose& f = frames_[static_cast<std::size_t>(k) % n];
    if (f.stamp_s + config_.latency_s <= time_s + 1e-9) {
      if (f.valid) {
        last_seen_ = f;
        return f;
      }
      PersonPose lost = last_seen_;
      lost.stamp_s = f.stamp_s;
      lost.valid = false;
      return lost;
    }
  }
  return PersonPose{};
}

}  // namespace rad::sim
