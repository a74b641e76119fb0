#include "rad/verification/controller_frame.h"

namespace rad::verification {

void FillFrame(const ControllerTelemetry& t, const RegionForces& person_force_n, Frame* frame) {
  Frame& f = *frame;
  f.time_s = t.time_s;
  f[Signal::kForce] = t.force_n;
  f[Signal::kBand] = static_cast<double>(t.band);
  f[Signal::kState] = static_cast<double>(t.state);
  f[Signal::kCompliant] = t.mode == ImpedanceMode::kCompliance ? 1.0 : 0.0;
  f[Signal::kSpeedFactor] = t.speed_factor;
  f[Signal::kPathProgress] = t.path_progress_m;
  f[Signal::kEeSpeed] = t.ee_speed_mps;
  f[Signal::kReferenceSpeed] = t.reference_speed_mps;
  f[Signal::kCommandTorque] = t.command_torque_nm;
  f[Signal::kHomeDistance] = t.home_distance_m;
  f[Signal::kRecovering] = t.recovering ? 1.0 : 0.0;
  f[Signal::kWaypoint] = t.last_waypoint;
  for (int i = 0; i < kBodyRegionCount; ++i) {
    f.value[static_cast<int>(Signal::kPersonHand) + i] = person_force_n[i];
  }
}

}  // namespace rad::verification
