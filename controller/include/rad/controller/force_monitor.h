// Classifies the end-effector force into the study's bands: normal (<= 15 N), potential snag
// (15-35 N), hazardous (> 35 N), with hysteresis so that noise near a threshold does not chatter.
#pragma once

#include <array>

#include "rad/controller/arm_types.h"
#include "rad/controller/events.h"

namespace rad {

struct ForceMonitorConfig {
  double potential_snag_n = 15.0;  // lower edge of the potential-snag band [N]
  double hazardous_n = 35.0;       // lower edge of the hazardous band [N]
  double hysteresis_n = 0.5;       // a band is left only this far below its edge [N]
  double lowpass_cutoff_hz = 0.0;  // first-order filter on the magnitude; 0 disables it [Hz]
  int max_invalid_samples = 10;    // consecutive NaN/Inf readings tolerated before a fault
  // Consecutive bit-identical force readings tolerated before a fault; 0 disables the check. A
  // live estimate (the Panda's, or the simulated one) carries noise and never repeats exactly,
  // so a long exact repeat means a frozen or zeroed stream, blind to any snag [samples].
  int max_frozen_samples = 200;
};

class ForceMonitor {
 public:
  struct Sample {
    double force_n = 0.0;  // filtered magnitude of the translational force [N]
    ForceBand band = ForceBand::kNormal;
    ForceBand previous = ForceBand::kNormal;
    bool changed = false;  // band != previous
    bool valid = true;     // this reading was finite (else the last valid one is held)
  };

  explicit ForceMonitor(const ForceMonitorConfig& config = {});
  void Reset();
  // Feeds one wrench reading (only its force part is used) taken `dt` [s] after the last one.
  Sample Update(const Wrench& wrench, double dt);

  [[nodiscard]] ForceBand band() const { return band_; }
  [[nodiscard]] double force_n() const { return filtered_n_; }
  // True once more than `max_invalid_samples` consecutive readings were invalid.
  [[nodiscard]] bool invalid() const { return invalid_run_ > config_.max_invalid_samples; }
  // True once more than `max_frozen_samples` consecutive readings repeated the one before.
  [[nodiscard]] bool frozen() const {
    return config_.max_frozen_samples > 0 && frozen_run_ > config_.max_frozen_samples;
  }
  [[nodiscard]] bool faulted() const { return invalid() || frozen(); }
  [[nodiscard]] const ForceMonitorConfig& config() const { return config_; }
  // The band of a magnitude given the band it is in now (the hysteresis rule).
  [[nodiscard]] ForceBand Classify(double force_n, ForceBand current) const;

 private:
  ForceMonitorConfig config_;
  ForceBand band_ = ForceBand::kNormal;
  double filtered_n_ = 0.0;
  bool primed_ = false;
  int invalid_run_ = 0;
  int frozen_run_ = 0;
  std::array<double, 3> last_raw_{};  // the previous finite force reading [N]
};

}  // namespace rad
