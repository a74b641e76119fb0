#include "rad/runner/fault_injector.h"

#include <limits>

namespace rad::runner {

using scenarios::FaultKind;

void FaultInjector::ApplyToState(ArmState* state) {
  const double t = state->time_s;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const auto& f = faults_[i];
    if (!f.ActiveAt(t)) continue;
    Wrench& w = state->O_F_ext_hat_K;
    switch (f.kind) {
      case FaultKind::kForceNan:
        w.fill(std::numeric_limits<double>::quiet_NaN());
        break;
      case FaultKind::kForceInf:
        w.fill(std::numeric_limits<double>::infinity());
        break;
      case FaultKind::kForceStuck:
        if (!stuck_set_[i]) {
          stuck_[i] = w;
          stuck_set_[i] = true;
        }
        w = stuck_[i];
        break;
      case FaultKind::kForceDropout:
        w.fill(0.0);
        break;
      case FaultKind::kForceBiasStep:
        w[2] += f.value;
        break;
      default:
        break;
    }
  }
}

void FaultInjector::ApplyToPose(double time_s, PersonPose* pose) const {
  for (const auto& f : faults_) {
    if (!f.ActiveAt(time_s)) continue;
    if (f.kind == FaultKind::kPoseLoss) pose->valid = false;
    if (f.kind == FaultKind::kPoseJump) {
      for (Eigen::Vector3d* k : {&pose->hand, &pose->wrist, &pose->elbow, &pose->shoulder}) {
        k->y() += f.value;
      }
    }
  }
}

bool FaultInjector::Silenced(double time_s) const {
  for (const auto& f : faults_) {
    if (f.kind == FaultKind::kChatSilence && f.ActiveAt(time_s)) return true;
  }
  return false;
}

bool FaultInjector::EmergencyStopDue(double time_s) {
  if (estop_done_) return false;
  for (const auto& f : faults_) {
    if (f.kind == FaultKind::kEmergencyStop && time_s >= f.at_s) {
      estop_done_ = true;
      return true;
    }
  }
  return false;
}

}  // namespace rad::runner
