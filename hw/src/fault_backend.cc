#include "rad/hw/fault_backend.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace rad::hw {

using Kind = InjectedFault::Kind;

FaultInjectingBackend::FaultInjectingBackend(ArmBackend* inner, PoseSource* inner_pose,
                                             std::vector<InjectedFault> faults,
                                             std::function<void()> press_emergency_stop)
    : inner_(inner),
      faults_(std::move(faults)),
      press_emergency_stop_(std::move(press_emergency_stop)),
      pose_(inner_pose, &faults_),
      stuck_(faults_.size()),
      stuck_set_(faults_.size(), 0) {
  if (inner_ == nullptr || inner_pose == nullptr) {
    throw std::invalid_argument("FaultInjectingBackend: no inner backend or pose source");
  }
}

BackendStatus FaultInjectingBackend::Read(ArmState* state) {
  BackendStatus status = inner_->Read(state);
  if (status == BackendStatus::kFault) return status;
  const double t = state->time_s;
  Wrench& w = state->O_F_ext_hat_K;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const InjectedFault& f = faults_[i];
    if (!f.ActiveAt(t)) continue;
    switch (f.kind) {
      case Kind::kForceNan:
        w.fill(std::numeric_limits<double>::quiet_NaN());
        break;
      case Kind::kForceInf:
        w.fill(std::numeric_limits<double>::infinity());
        break;
      case Kind::kForceStuck:
        if (stuck_set_[i] == 0) {
          stuck_[i] = w;
          stuck_set_[i] = 1;
        }
        w = stuck_[i];
        break;
      case Kind::kForceDropout:
        w.fill(0.0);
        break;
      case Kind::kForceBiasStep:
        w[2] += f.value;
        break;
      default:
        break;
    }
  }
  if (self_stopped_) {
    state->robot_mode = RobotMode::kUserStopped;
    state->dq = {};  // braked
    status = BackendStatus::kStopped;
  }
  // Pressed after this reading was taken: the next one shows the stop.
  for (const InjectedFault& f : faults_) {
    if (f.kind != Kind::kEmergencyStop || estop_done_ || t < f.at_s) continue;
    estop_done_ = true;
    if (press_emergency_stop_) {
      press_emergency_stop_();
    } else {
      inner_->Stop();
      self_stopped_ = true;
    }
  }
  return status;
}

BackendStatus FaultInjectingBackend::Write(const ArmCommand& command) {
  if (self_stopped_) return BackendStatus::kStopped;
  return inner_->Write(command);
}

PersonPose FaultInjectingBackend::FaultyPose::Latest(double time_s) {
  PersonPose pose = inner_->Latest(time_s);
  for (const InjectedFault& f : *faults_) {
    if (!f.ActiveAt(time_s)) continue;
    if (f.kind == Kind::kPoseLoss) pose.valid = false;
    if (f.kind == Kind::kPoseJump) {
      for (Eigen::Vector3d* k : {&pose.hand, &pose.wrist, &pose.elbow, &pose.shoulder}) {
        k->y() += f.value;
      }
    }
  }
  return pose;
}

}  // namespace rad::hw
