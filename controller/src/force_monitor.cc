#include "rad/controller/force_monitor.h"

#include <cmath>
#include <numbers>

namespace rad {
namespace {

// Run lengths saturate instead of overflowing on a fault that lasts for weeks [samples].
int Increment(int run) { return run < 1'000'000'000 ? run + 1 : run; }

}  // namespace

ForceMonitor::ForceMonitor(const ForceMonitorConfig& config) : config_(config) {}

void ForceMonitor::Reset() {
  band_ = ForceBand::kNormal;
  filtered_n_ = 0.0;
  primed_ = false;
  invalid_run_ = 0;
  frozen_run_ = 0;
  last_raw_ = {};
}

ForceBand ForceMonitor::Classify(double f, ForceBand current) const {
  const double h = config_.hysteresis_n;
  if (f > config_.hazardous_n) return ForceBand::kHazardous;
  switch (current) {
    case ForceBand::kHazardous:
      if (f >= config_.hazardous_n - h) return ForceBand::kHazardous;
      return f >= config_.potential_snag_n - h ? ForceBand::kPotential : ForceBand::kNormal;
    case ForceBand::kPotential:
      return f >= config_.potential_snag_n - h ? ForceBand::kPotential : ForceBand::kNormal;
    case ForceBand::kNormal:
      break;
  }
  return f > config_.potential_snag_n ? ForceBand::kPotential : ForceBand::kNormal;
}

ForceMonitor::Sample ForceMonitor::Update(const Wrench& wrench, double dt) {
  Sample s;
  s.previous = band_;
  const double magnitude =
      std::sqrt(wrench[0] * wrench[0] + wrench[1] * wrench[1] + wrench[2] * wrench[2]);
  s.valid = std::isfinite(magnitude);
  if (s.valid) {
    invalid_run_ = 0;
    const std::array<double, 3> raw{wrench[0], wrench[1], wrench[2]};
    frozen_run_ = primed_ && raw == last_raw_ ? Increment(frozen_run_) : 0;
    last_raw_ = raw;
    if (config_.lowpass_cutoff_hz > 0.0 && primed_ && dt > 0.0) {
      const double tau = 1.0 / (2.0 * std::numbers::pi * config_.lowpass_cutoff_hz);
      filtered_n_ += (dt / (dt + tau)) * (magnitude - filtered_n_);
    } else {
      filtered_n_ = magnitude;
    }
    primed_ = true;
    band_ = Classify(filtered_n_, band_);
  } else {
    invalid_run_ = Increment(invalid_run_);  // hold the last valid magnitude and band
  }
  s.force_n = filtered_n_;
  s.band = band_;
  s.changed = s.band != s.previous;
  return s;
}

}  // namespace rad
