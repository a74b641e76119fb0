// A hazard detector: looks at one tick's readings and, when it sees its hazard, logs it and asks
// the controller to respond. The controller runs its detectors as a fixed list, in order, every
// tick, before the requests (controller/README.md: "Adding a hazard"). Check allocates nothing.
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
  const int& last_waypoint;   // last waypoint reached, -1 none
  const Wrench& wrench;       // the raw end-effector wrench estimate
  const ForceMonitor& force;  // fed by ForceSensorHazard, first of the force detectors
  const PoseFilter& pose;     // updated before the list
};

// What a detector may ask of the controller.
class HazardResponse {
 public:
  // Stop in this tick, hold, and let the snag strategy answer (a snag starts if none is active).
  virtual void StopForSnag() = 0;
  // The safe abort sequence.
  virtual void Abort(AbortReason reason) = 0;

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
};

}  // namespace rad
