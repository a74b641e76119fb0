#include "rad/sim/wrench_sensor.h"

#include <cmath>

namespace rad::sim {

WrenchSensorModel::WrenchSensorModel(const ForceSensorConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {}

void WrenchSensorModel::Reset(const std::array<double, 6>& initial, std::uint64_t seed) {
  rng_.Seed(seed);
  for (int i = 0; i < 6; ++i) {
    y_[i] = initial[i] + (i < 3 ? config_.bias_n[i] : config_.bias_nm[i - 3]);
  }
}

const std::array<double, 6>& WrenchSensorModel::Update(const std::array<double, 6>& truth,
                                                       double dt_s) {
  const double alpha =
      config_.cutoff_hz > 0.0 ? dt_s / (dt_s + 1.0 / (2.0 * M_PI * config_.cutoff_hz)) : 1.0;
  for (int i = 0; i < 6; ++i) {
    const bool force = i < 3;
    const double bias = force ? config_.bias_n[i] : config_.bias_nm[i - 3];
    const double std = force ? config_.noise_std_n : config_.noise_std_nm;
    const double x = truth[i] + bias + std * rng_.Normal();
    y_[i] += alpha * (x - y_[i]);
  }
  return y_;
}

}  // namespace rad::sim
