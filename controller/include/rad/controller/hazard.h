// A hazard detector: looks at one tick's readings and, when it sees its hazard, logs it and asks
// the controller to respond. The controller runs its detectors as a fixed list, in order, every
// tick, before the requests (controller/README.md: "Adding a hazard"); a report from the person
// (kRequestTable's kReport rows: pain, "more gentle") goes to the same list, where the request
// arrives. Check and OnReport allocate nothing.
#pragma once

#include "rad/controller/arm_types.h"
#include "rad/controller/events.h"
#include "rad/controller/force_monitor.h"
#include "rad/controller/pose_filter.h"

namespace rad {

// One tick's readings, as a detector sees them. The references are live: a response asked by a
// detector earlier in the list (an abort) shows in `state` for the ones after it.
struct HazardInput {
  double now_s;  // tick time [s]
  double dt_s;   // since the last tick [s]
  const ControllerState& state;
  const int& last_waypoint;    // last waypoint reached, -1 none
  const double& speed_factor;  // live speed factor [fraction of dressing speed]
  const Wrench& wrench;        // the raw end-effector wrench estimate
  const ForceMonitor& force;   // fed by ForceSensorHazard, first of the force detectors
  const PoseFilter& pose;      // updated before the list
};

// What a detector may ask of the controller.
class HazardResponse {
 public:
  // Stop in this tick, hold, and let the snag strategy answer (a snag starts if none is active).
  virtual void StopForSnag() = 0;
  // The safe abort sequence.
  virtual void Abort(AbortReason reason) = 0;
  // Hold where the motion is (logged as paused); interrupted dressing resumes there later.
  virtual void HoldForPerson() = 0;
  // Wait in pain_prompt and ask the person "gentler or abort".
  virtual void AskGentlerOrAbort() = 0;
  // Go on at `speed_factor` [fraction of dressing speed] once the person confirms it (the speed
  // check: waits in speed_check and asks).
  virtual void SlowDown(double speed_factor) = 0;

 protected:
  ~HazardResponse() = default;
};

class Hazard {
 public:
  Hazard() = default;
  Hazard(const Hazard&) = delete;
  Hazard& operator=(const Hazard&) = delete;
  virtual ~Hazard() = default;
  // Starts over (DressingController::Reset).
  virtual void Reset() {}
  // One tick. Allocation-free.
  virtual void Check(const HazardInput& in, HazardResponse& respond) = 0;
  // A report from the person, as the request table routes it (A::kReport), in the order the
  // requests arrive. Allocation-free; most detectors watch readings only and ignore it.
  virtual void OnReport(Request /*report*/, const HazardInput& /*in*/,
                        HazardResponse& /*respond*/) {}
};

}  // namespace rad
