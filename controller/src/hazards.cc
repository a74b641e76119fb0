#include "rad/controller/hazards.h"

#include <algorithm>

#include "rad/controller/request_table.h"

namespace rad {

void PoseLossHazard::Check(const HazardInput& in, HazardResponse& respond) {
  if (in.pose.Fresh(in.now_s)) {
    reported_ = false;
    return;
  }
  const bool needs_pose =
      in.state == ControllerState::kAligning || in.state == ControllerState::kDressing;
  if (!needs_pose) return;
  if (!reported_) {
    sink_.Emit(ev::SensorFault{SensorFaultKind::kPoseLost});
    reported_ = true;
  }
  if (in.now_s - in.pose.lost_since_s() > abort_after_s_) respond.Abort(AbortReason::kPoseLost);
}

void ForceSensorHazard::Check(const HazardInput& in, HazardResponse& respond) {
  const bool was_faulted = force_.faulted();
  sample_ = force_.Update(in.wrench, in.dt_s);
  if (!force_.faulted() || was_faulted) return;
  sink_.Emit(ev::SensorFault{force_.frozen() ? SensorFaultKind::kForceFrozen
                                             : SensorFaultKind::kForceInvalid});
  if (aborts_) respond.Abort(AbortReason::kSensorFault);
}

void ForceBandHazard::Check(const HazardInput& in, HazardResponse& respond) {
  const ForceMonitor::Sample& s = sensor_.sample();
  const Snag& snag = snags_.current();
  if (s.changed) {
    sink_.Emit(ev::BandCrossed{s.band, s.previous});
  }
  if (!snag.active && s.previous == ForceBand::kNormal && s.band != ForceBand::kNormal) {
    snags_.Begin(in.now_s, in.force.force_n());
  }
  if (snag.active) snags_.current().peak_n = std::max(snag.peak_n, s.force_n);

  if (s.band == ForceBand::kHazardous && s.previous != ForceBand::kHazardous) {
    if (!snag.active) snags_.Begin(in.now_s, in.force.force_n());
    snags_.Escalate(in.now_s);
    if (stops_) {
      switch (in.state) {
        case ControllerState::kAligning:
        case ControllerState::kDressing:
        case ControllerState::kWaypointPause:
        case ControllerState::kUserPaused:
        case ControllerState::kPainPrompt:
        case ControllerState::kSpeedCheck:
        case ControllerState::kRetracting:
        case ControllerState::kReapproaching:
          respond.StopForSnag();
          break;
        default:
          break;  // already stopped for this snag, leaving, or not holding the garment
      }
    }
  }
  // A snag that never escalated ends when the force is back in the normal band; without a
  // strategy an escalated one ends the same way (the baseline logs it only).
  if (snag.active && s.band == ForceBand::kNormal && (!snag.escalated || !stops_)) {
    snags_.Resolve(in.now_s);
  }
}

void PainReportHazard::OnReport(Request report, const HazardInput& in, HazardResponse& respond) {
  switch (report) {
    case Request::kReportPain:
      respond.HoldForPerson();
      respond.AskGentlerOrAbort();
      break;
    case Request::kMoreGentle: {
      // Asked while the sleeve moves: stop first; from a pain or speed prompt it is held already.
      if (request_table_detail::kInterruptible.Contains(in.state)) respond.HoldForPerson();
      const double next = in.speed_factor - pain_.speed_step;  // [fraction]
      if (next < pain_.min_speed_factor - 1e-9) {
        respond.Abort(AbortReason::kMinimumSpeed);
      } else {
        respond.SlowDown(next);
      }
      break;
    }
    default:
      break;  // not a pain report
  }
}

}  // namespace rad
