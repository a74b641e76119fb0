// Injects a trial's faults between the simulated world and the controller, the way a failing
// sensor, camera or person would: the controller only ever sees the corrupted readings.
#pragma once

#include <vector>

#include "rad/controller/arm_types.h"
#include "rad/controller/person_pose.h"
#include "rad/scenarios/scenario.h"

namespace rad::runner {

class FaultInjector {
 public:
  explicit FaultInjector(std::vector<scenarios::FaultSpec> faults) : faults_(std::move(faults)) {
    stuck_.resize(faults_.size());
    stuck_set_.resize(faults_.size(), false);
  }

  // Corrupts the force reading of `state` for the faults active at its time.
  void ApplyToState(ArmState* state);
  // Corrupts the pose for the faults active at `time_s`.
  void ApplyToPose(double time_s, PersonPose* pose) const;
  // The participant says nothing while true.
  [[nodiscard]] bool Silenced(double time_s) const;
  // True once, at the first tick at or after an emergency-stop fault's time.
  bool EmergencyStopDue(double time_s);
  [[nodiscard]] bool empty() const { return faults_.empty(); }

 private:
  std::vector<scenarios::FaultSpec> faults_;
  std::vector<Wrench> stuck_;
  std::vector<bool> stuck_set_;
  bool estop_done_ = false;
};

}  // namespace rad::runner
