#include "rad/controller/force_monitor.h"

#include <cmath>
#include <numbers>

namespace rad {

ForceMonitor::ForceMonitor(const ForceMonitorConfig& config) : config_(config) {}

void ForceMonitor::Reset() {
  band_ = ForceBand::kNormal;
  filtered_n_ = 0.0;
  primed_ = false;
  invalid_run_ = 0;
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
    if (config_.lowpass_cutoff_hz > 0.0 && primed_ && dt > 0.0) {
      const double tau = 1.0 / (2.0 * std::numbers::pi * config_.lowpass_cutoff_hz);
      filtered_n_ += (dt / (dt + tau)) * (magnitude - filtered_n_);
    } else {
      filtered_n_ = magnitude;
    }
    primed_ = true;
    band_ = Classify(filtered_n_, band_);
  } else {
    ++invalid_run_;  // hold the last valid magnitude and band
  }
  s.force_n = filtered_n_;
  s.band = band_;
  s.changed = s.band != s.previous;
  return s;
}

}  // namespace rad
