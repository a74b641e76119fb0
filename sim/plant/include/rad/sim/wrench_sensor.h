// The real robot's external-wrench estimate as the controller sees it: the true wrench plus a
// constant bias and white noise, through a first-order low-pass.
//   y[k] = y[k-1] + alpha (x[k] + b + n[k] - y[k-1]),  alpha = dt / (dt + 1 / (2 pi f_c))
#pragma once

#include <array>
#include <cstdint>

#include "rad/sim/rng.h"
#include "rad/sim/sim_config.h"

namespace rad::sim {

class WrenchSensorModel {
 public:
  explicit WrenchSensorModel(const ForceSensorConfig& config = {}, std::uint64_t seed = 1);

  // Restarts the filter at `initial` (no start-up transient) and reseeds the noise.
  void Reset(const std::array<double, 6>& initial, std::uint64_t seed);
  // One sample `dt_s` after the previous one. Allocation-free.
  const std::array<double, 6>& Update(const std::array<double, 6>& truth, double dt_s);
  [[nodiscard]] const std::array<double, 6>& output() const { return y_; }
  [[nodiscard]] const ForceSensorConfig& config() const { return config_; }

 private:
  ForceSensorConfig config_;
  Rng rng_;
  std::array<double, 6> y_{};
};

}  // namespace rad::sim
