#include "rad/controller/dressing_controller.h"

#include <algorithm>
#include <cmath>

namespace rad {
namespace {

Eigen::Vector3d V3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Unit vector of `v`, or `fallback` when `v` is too short to have a direction.
Eigen::Vector3d UnitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 1e-6 ? Eigen::Vector3d(v / n) : fallback;
}

}  // namespace

const char* WaypointName(int waypoint) {
  switch (waypoint) {
    case kHandAlign:
      return "HAND";
    case kWrist:
      return "LWRS";
    case kElbow:
      return "LELB";
    case kShoulder:
      return "LSHO";
    default:
      return "NONE";
  }
}

DressingController::DressingController(const ControllerConfig& config,
                                       const PandaKinematics& kinematics)
    : config_(config),
      kinematics_(kinematics),
      force_(config.force),
      impedance_(config.impedance),
      motion_(config.motion.max_accel_mps2) {
  ValidateControllerConfig(config_, "<controller config>");
  q_home_ = ToVector(config_.motion.q_home);
  home_position_ = kinematics_.Forward(q_home_).translation();
}

void DressingController::Reset(const ArmState& state) {
  q_ = ToVector(state.q);
  dq_ = ToVector(state.dq);
  gripper_grasped_ = state.gripper_grasped;
  kinematics_.ForwardAndJacobian(q_, &tip_, &jacobian_);
  motion_.Reset(tip_.translation());
  // The garment is held as it was handed over: the orientation at the start is kept throughout.
  dressing_orientation_ = Eigen::Quaterniond(tip_.rotation());
  target_.orientation = dressing_orientation_;
  target_.position = tip_.translation();
  impedance_.Reset(ImpedanceMode::kTrajectory);
  force_.Reset();
  events_.Clear();
  now_ = state.time_s;
  last_time_ = -1.0;
  state_ = ControllerState::kIdle;
  paused_from_ = ControllerState::kIdle;
  state_since_ = now_;
  speed_factor_ = 1.0;
  target_waypoint_ = kHandAlign;
  last_waypoint_ = -1;
  snag_ = Snag{};
  snag_count_ = 0;
  abort_reason_ = AbortReason::kNone;
  exit_phase_ = ExitPhase::kOpening;
  exit_is_abort_ = false;
  compliant_ = false;
  gripper_ = GripperAction::kNone;
  gripper_sent_ = GripperAction::kNone;
  path_offset_.setZero();
  autonomous_active_ = false;
  pose_seen_ = false;
  pose_stamp_s_ = -1.0;
  pose_lost_since_ = -1.0;
  pose_fault_reported_ = false;
  telemetry_ = ControllerTelemetry{};
}

void DressingController::EnterState(ControllerState next) {
  if (next == state_) return;
  Emit(ev::StateChanged{next, state_});
  state_ = next;
  state_since_ = now_;
}

void DressingController::Prompt(PromptKind kind) { Emit(ev::PromptRequested{kind}); }

void DressingController::SetCompliance(bool on) {
  if (on == compliant_) return;
  compliant_ = on;
  if (on) {
    impedance_.SetMode(ImpedanceMode::kCompliance, now_);
    Emit(ev::ComplianceOn{});
  } else {
    // The reference restarts where the arm is, so stiffening again pulls nowhere.
    motion_.Reset(tip_.translation());
    impedance_.SetMode(ImpedanceMode::kTrajectory, now_);
    Emit(ev::ComplianceOff{});
  }
}

void DressingController::HoldHere() { motion_.Halt(); }

bool DressingController::IsMoving() const {
  switch (state_) {
    case ControllerState::kAligning:
    case ControllerState::kDressing:
    case ControllerState::kRetracting:
    case ControllerState::kReapproaching:
    case ControllerState::kAbortSafe:
    case ControllerState::kAbortHome:
      return true;
    case ControllerState::kFinishing:
      return exit_phase_ == ExitPhase::kSafe || exit_phase_ == ExitPhase::kHome;
    default:
      return false;
  }
}

bool DressingController::AtRest() const {
  return dq_.cwiseAbs().maxCoeff() < config_.motion.rest_speed_radps;
}

Eigen::Vector3d DressingController::WaypointPosition(int waypoint) const {
  const Eigen::Vector3d offset = V3(config_.motion.cuff_offset_m);
  const auto& [hand, wrist, elbow, shoulder] = keypoints_;
  switch (waypoint) {
    case kHandAlign: {
      const Eigen::Vector3d axis = UnitOr(hand - wrist, Eigen::Vector3d::UnitX());
      return hand + axis * config_.motion.align_ahead_m + offset;
    }
    case kWrist:
      return wrist + offset;
    case kElbow:
      return elbow + offset;
    case kShoulder: {
      const Eigen::Vector3d axis = UnitOr(shoulder - elbow, Eigen::Vector3d::UnitX());
      return shoulder - axis * config_.motion.shoulder_margin_m + offset;
    }
    default:
      return home_position_;
  }
}

Eigen::Vector3d DressingController::PathDirection() const {
  const int to = std::max(target_waypoint_, 1);
  return UnitOr(WaypointPosition(to) - WaypointPosition(to - 1), Eigen::Vector3d::UnitX());
}

bool DressingController::MoveTo(const Eigen::Vector3d& target, double speed) {
  return motion_.Step(target, speed, dt_);
}

void DressingController::UpdatePose(const PersonPose& pose) {
  const bool usable = pose.valid && pose.stamp_s >= 0.0 && Finite(pose.hand) &&
                      Finite(pose.wrist) && Finite(pose.elbow) && Finite(pose.shoulder);
  if (usable && pose.stamp_s > pose_stamp_s_) {
    const std::array<Eigen::Vector3d, 4> raw{pose.hand, pose.wrist, pose.elbow, pose.shoulder};
    if (!pose_seen_) {
      keypoints_ = raw;
      pose_seen_ = true;
      pose_stamp_s_ = pose.stamp_s;
    } else {
      double jump = 0.0;
      for (int i = 0; i < 4; ++i) jump = std::max(jump, (raw[i] - keypoints_[i]).norm());
      if (jump <= config_.motion.pose_jump_reject_m) {
        // The path follows the person at a bounded speed, so noise and latency cannot jerk it.
        const double max_step = config_.motion.pose_follow_speed_mps * dt_;
        for (int i = 0; i < 4; ++i) {
          const Eigen::Vector3d d = raw[i] - keypoints_[i];
          const double n = d.norm();
          keypoints_[i] += n > max_step ? Eigen::Vector3d(d * (max_step / n)) : d;
        }
        pose_stamp_s_ = pose.stamp_s;
      }
    }
  }
  const bool fresh = pose_seen_ && now_ - pose_stamp_s_ <= config_.motion.pose_timeout_s;
  if (fresh) {
    pose_lost_since_ = -1.0;
    pose_fault_reported_ = false;
    return;
  }
  if (pose_lost_since_ < 0.0) pose_lost_since_ = now_;
  const bool needs_pose =
      state_ == ControllerState::kAligning || state_ == ControllerState::kDressing;
  if (needs_pose && !pose_fault_reported_) {
    Emit(ev::SensorFault{SensorFaultKind::kPoseLost});
    pose_fault_reported_ = true;
  }
  if (needs_pose && now_ - pose_lost_since_ > config_.motion.pose_abort_s) {
    StartAbort(AbortReason::kPoseLost);
  }
}

void DressingController::HandleForce(const ForceMonitor::Sample& s) {
  const double f = s.force_n;
  if (s.changed) {
    Emit(ev::BandCrossed{s.band, s.previous});
  }
  auto start_snag = [&] { BeginSnag(); };
  if (!snag_.active && s.previous == ForceBand::kNormal && s.band != ForceBand::kNormal) {
    start_snag();
  }
  if (snag_.active) snag_.peak_n = std::max(snag_.peak_n, f);

  if (s.band == ForceBand::kHazardous && s.previous != ForceBand::kHazardous) {
    if (!snag_.active) start_snag();
    EscalateSnag();
    if (config_.snag.strategy != SnagStrategy::kNone) {
      switch (state_) {
        case ControllerState::kAligning:
        case ControllerState::kDressing:
        case ControllerState::kWaypointPause:
        case ControllerState::kUserPaused:
        case ControllerState::kPainPrompt:
        case ControllerState::kSpeedCheck:
        case ControllerState::kRetracting:
        case ControllerState::kReapproaching:
          StartSnagResponse();
          break;
        default:
          break;  // already stopped for this snag, leaving, or not holding the garment
      }
    }
  }

  // A snag that never escalated ends when the force is back in the normal band.
  if (snag_.active && !snag_.escalated && s.band == ForceBand::kNormal) {
    Emit(ev::SnagResolved{snag_.index, now_ - snag_.start_s, snag_.attempts, snag_.peak_n, false});
    snag_.active = false;
  }
  // Without a strategy an escalated snag ends the same way (the baseline logs it only).
  if (snag_.active && snag_.escalated && s.band == ForceBand::kNormal &&
      config_.snag.strategy == SnagStrategy::kNone) {
    Emit(ev::SnagResolved{snag_.index, now_ - snag_.escalation_s, snag_.attempts, snag_.peak_n,
                          true});
    snag_.active = false;
  }
}

void DressingController::BeginSnag() {
  snag_ = Snag{};
  snag_.active = true;
  snag_.index = snag_count_++;
  snag_.start_s = now_;
  snag_.peak_n = force_.force_n();
  Emit(ev::SnagStarted{snag_.index});
}

void DressingController::EscalateSnag() {
  if (snag_.escalated) return;
  snag_.escalated = true;
  snag_.escalation_s = now_;
  Emit(ev::SnagEscalated{snag_.index});
}

void DressingController::StartSnagResponse() {
  if (!snag_.active) {
    BeginSnag();  // hazardous again after the last snag was declared over: a new one
    EscalateSnag();
  }
  Emit(ev::Paused{state_});
  HoldHere();
  hold_point_ = motion_.position();
  if (compliant_) SetCompliance(false);
  EnterState(ControllerState::kSnagHold);
}

void DressingController::StartHumanPrompt() {
  autonomous_active_ = false;
  snag_.human_asked = true;
  SetCompliance(true);
  Prompt(PromptKind::kSnagAssistOrAbort);
  EnterState(ControllerState::kSnagPrompt);
}

void DressingController::StartAutonomousCycle() {
  ++snag_.attempts;
  Emit(ev::RecoveryAttempt{snag_.index, snag_.attempts});
  SetCompliance(false);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  path_offset_ = up * (config_.snag.adjust_step_m * snag_.attempts);
  retract_point_ =
      tip_.translation() - PathDirection() * config_.snag.retract_distance_m + path_offset_;
  EnterState(ControllerState::kRetracting);
}

void DressingController::ResolveEscalatedSnag() {
  if (!snag_.active) return;
  Emit(
      ev::SnagResolved{snag_.index, now_ - snag_.escalation_s, snag_.attempts, snag_.peak_n, true});
  snag_.active = false;
  autonomous_active_ = false;
}

void DressingController::ResumeDressing() {
  SetCompliance(false);
  Emit(ev::Resumed{});
  switch (paused_from_) {
    case ControllerState::kAligning:
    case ControllerState::kDressing:
    case ControllerState::kWaypointPause:
      EnterState(paused_from_);
      break;
    default:
      EnterState(target_waypoint_ == kHandAlign ? ControllerState::kAligning
                                                : ControllerState::kDressing);
      break;
  }
  paused_from_ = ControllerState::kIdle;
}

void DressingController::StartAbort(AbortReason reason) {
  switch (state_) {
    case ControllerState::kAbortOpening:
    case ControllerState::kAbortSafe:
    case ControllerState::kAbortHome:
    case ControllerState::kCompleted:
    case ControllerState::kAborted:
    case ControllerState::kEmergencyStopped:
      return;
    default:
      break;
  }
  abort_reason_ = reason;
  autonomous_active_ = false;
  Emit(ev::AbortStarted{reason});
  if (compliant_) SetCompliance(false);
  HoldHere();
  if (state_ == ControllerState::kIdle || state_ == ControllerState::kAwaitGarment) {
    EnterState(ControllerState::kAborted);  // still at home, holding nothing
    return;
  }
  exit_is_abort_ = true;
  exit_phase_ = ExitPhase::kOpening;
  gripper_ = GripperAction::kOpen;
  Emit(ev::Gripper{GripperAction::kOpen});
  EnterState(ControllerState::kAbortOpening);
}

void DressingController::StartFinish() {
  exit_is_abort_ = false;
  exit_phase_ = ExitPhase::kOpening;
  gripper_ = GripperAction::kOpen;
  Emit(ev::Gripper{GripperAction::kOpen});
  EnterState(ControllerState::kFinishing);
}

void DressingController::PauseForUser() {
  if (state_ == ControllerState::kUserPaused) return;
  paused_from_ = state_;
  HoldHere();
  Emit(ev::Paused{state_});
  EnterState(ControllerState::kUserPaused);
  Prompt(PromptKind::kPaused);
}

void DressingController::ReduceSpeed() {
  const double next = speed_factor_ - config_.pain.speed_step;
  if (next < config_.pain.min_speed_factor - 1e-9) {
    StartAbort(AbortReason::kMinimumSpeed);
    return;
  }
  Emit(ev::SpeedChanged{next, speed_factor_});
  speed_factor_ = next;
  EnterState(ControllerState::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
}

void DressingController::HandleRequest(Request r) {
  const ControllerState before = state_;
  bool acted = true;
  const bool baseline = config_.snag.strategy == SnagStrategy::kNone && !config_.pain.enabled;
  const bool in_snag = state_ == ControllerState::kSnagPrompt ||
                       state_ == ControllerState::kSnagAssisting ||
                       state_ == ControllerState::kSnagFollowUp;
  const bool exiting =
      state_ == ControllerState::kFinishing || state_ == ControllerState::kAbortOpening ||
      state_ == ControllerState::kAbortSafe || state_ == ControllerState::kAbortHome;
  // Motion states a pain report or a pause can interrupt.
  const bool interruptible = state_ == ControllerState::kAligning ||
                             state_ == ControllerState::kDressing ||
                             state_ == ControllerState::kWaypointPause;

  if (r == Request::kEmergencyStop) {
    if (!IsTerminal(state_)) {
      Emit(ev::EmergencyStop{});
      EnterState(ControllerState::kEmergencyStopped);
    } else {
      acted = false;
    }
  } else if (IsTerminal(state_) ||
             (baseline && r != Request::kStartDressing && r != Request::kGarmentReady)) {
    acted = false;  // over, or no strategy: the robot keeps going whatever the person says
  } else {
    switch (r) {
      case Request::kStartDressing:
        if (state_ == ControllerState::kIdle) {
          // Open for the garment, unless the gripper already holds it (nothing to drop).
          if (!gripper_grasped_) gripper_ = GripperAction::kOpen;
          EnterState(ControllerState::kAwaitGarment);
          Prompt(PromptKind::kPlaceGarment);
        } else {
          acted = false;
        }
        break;
      case Request::kGarmentReady:
        if (state_ == ControllerState::kIdle || state_ == ControllerState::kAwaitGarment) {
          gripper_ = GripperAction::kGrasp;
          Emit(ev::Gripper{GripperAction::kGrasp});
          EnterState(ControllerState::kGrasping);
        } else {
          acted = false;
        }
        break;
      case Request::kAbort:
        if (exiting) {
          acted = false;
        } else {
          StartAbort(AbortReason::kUserRequest);
        }
        break;
      case Request::kPause:
        if (IsMoving() || state_ == ControllerState::kWaypointPause) {
          PauseForUser();
        } else {
          acted = false;
        }
        break;
      case Request::kResume:
        if (state_ == ControllerState::kUserPaused) {
          Emit(ev::Resumed{});
          EnterState(paused_from_);
        } else if (state_ == ControllerState::kSpeedCheck ||
                   state_ == ControllerState::kPainPrompt) {
          ResumeDressing();
        } else {
          acted = false;
        }
        break;
      case Request::kReportPain:
        if (config_.pain.enabled && (interruptible || state_ == ControllerState::kUserPaused ||
                                     state_ == ControllerState::kSpeedCheck)) {
          if (interruptible) paused_from_ = state_;
          HoldHere();
          Emit(ev::Paused{state_});
          EnterState(ControllerState::kPainPrompt);
          Prompt(PromptKind::kPainGentlerOrAbort);
        } else {
          acted = false;
        }
        break;
      case Request::kMoreGentle:
        if (config_.pain.enabled &&
            (state_ == ControllerState::kPainPrompt || state_ == ControllerState::kSpeedCheck)) {
          ReduceSpeed();
        } else if (config_.pain.enabled && interruptible) {
          paused_from_ = state_;
          HoldHere();
          Emit(ev::Paused{state_});
          ReduceSpeed();
        } else {
          acted = false;
        }
        break;
      case Request::kSpeedOk:
        if (state_ == ControllerState::kSpeedCheck || state_ == ControllerState::kPainPrompt) {
          ResumeDressing();
        } else {
          acted = false;
        }
        break;
      case Request::kSnagAssist:
        if (state_ == ControllerState::kSnagPrompt || state_ == ControllerState::kSnagFollowUp) {
          EnterState(ControllerState::kSnagAssisting);
        } else {
          acted = false;
        }
        break;
      case Request::kSnagFixed:
        if (in_snag) {
          SetCompliance(false);
          ResolveEscalatedSnag();
          ResumeDressing();
        } else {
          acted = false;
        }
        break;
      case Request::kCannotResolve:
        if (state_ == ControllerState::kSnagPrompt || state_ == ControllerState::kSnagAssisting) {
          EnterState(ControllerState::kSnagFollowUp);
          Prompt(PromptKind::kSnagFollowUp);
        } else {
          acted = false;
        }
        break;
      case Request::kTryAutonomous:
        if (in_snag) {
          autonomous_active_ = true;
          recovery_clock_s_ = now_;  // the person handed over: the recovery clock starts now
          EnterState(ControllerState::kRecoveryCompliance);
        } else {
          acted = false;
        }
        break;
      case Request::kEmergencyStop:
        break;
    }
  }
  (void)before;
  Emit(ev::RequestReceived{r, acted});
}

void DressingController::CheckRecoveryTimeout() {
  if (!autonomous_active_ || now_ - recovery_clock_s_ <= config_.snag.recovery_timeout_s) return;
  Emit(ev::RecoveryTimeout{snag_.index, now_ - snag_.escalation_s});
  if (config_.snag.strategy == SnagStrategy::kHybrid && !snag_.human_asked) {
    HoldHere();
    StartHumanPrompt();
    return;
  }
  StartAbort(AbortReason::kRecoveryTimeout);
}

bool DressingController::HazardBlocksPath() {
  // Level-triggered as well as edge-triggered: the path never advances into a hazardous force,
  // even when the force was already hazardous as the motion (re)started.
  if (config_.snag.strategy == SnagStrategy::kNone || force_.band() != ForceBand::kHazardous) {
    return false;
  }
  StartSnagResponse();
  return true;
}

void DressingController::StepState() {
  const auto& mo = config_.motion;
  const bool pose_fresh = pose_seen_ && now_ - pose_stamp_s_ <= mo.pose_timeout_s;
  switch (state_) {
    case ControllerState::kUserPaused:
      if (TimeInState() > mo.pause_timeout_s) StartAbort(AbortReason::kNoReply);
      break;
    case ControllerState::kIdle:
    case ControllerState::kAwaitGarment:
    case ControllerState::kCompleted:
    case ControllerState::kAborted:
    case ControllerState::kEmergencyStopped:
      break;
    case ControllerState::kGrasping:
      if (TimeInState() >= config_.gripper.grasp_time_s) {
        target_waypoint_ = kHandAlign;
        EnterState(ControllerState::kAligning);
      }
      break;
    case ControllerState::kAligning:
    case ControllerState::kDressing: {
      if (HazardBlocksPath()) break;
      if (!pose_seen_) break;  // nowhere to go yet
      const bool align = state_ == ControllerState::kAligning;
      const double speed = !pose_fresh ? 0.0
                           : align     ? mo.transit_speed_mps
                                       : mo.dressing_speed_mps * speed_factor_;
      const bool arrived = MoveTo(WaypointPosition(target_waypoint_) + path_offset_, speed);
      if (snag_.active && snag_.escalated && snag_.attempts > 0 &&
          force_.band() == ForceBand::kNormal) {
        ResolveEscalatedSnag();  // the retried path went through
      }
      CheckRecoveryTimeout();
      if (state_ != ControllerState::kAligning && state_ != ControllerState::kDressing) break;
      if (arrived && pose_fresh) {
        last_waypoint_ = target_waypoint_;
        path_offset_.setZero();
        Emit(ev::WaypointReached{last_waypoint_});
        EnterState(ControllerState::kWaypointPause);
      }
      break;
    }
    case ControllerState::kWaypointPause:
      if (TimeInState() >= mo.waypoint_pause_s) {
        if (last_waypoint_ >= kShoulder) {
          StartFinish();
        } else {
          target_waypoint_ = last_waypoint_ + 1;
          EnterState(ControllerState::kDressing);
        }
      }
      break;
    case ControllerState::kSnagHold: {
      if (TimeInState() < config_.snag.hold_before_compliance_s) break;
      const SnagStrategy st = config_.snag.strategy;
      const bool ask = st == SnagStrategy::kHuman ||
                       (st == SnagStrategy::kHybrid &&
                        (snag_.attempts >= config_.snag.hybrid_max_attempts || snag_.human_asked));
      if (ask) {
        StartHumanPrompt();
      } else {
        if (!autonomous_active_) {
          autonomous_active_ = true;
          recovery_clock_s_ = snag_.escalation_s;
        }
        SetCompliance(true);
        EnterState(ControllerState::kRecoveryCompliance);
        CheckRecoveryTimeout();
      }
      break;
    }
    case ControllerState::kSnagPrompt:
    case ControllerState::kSnagAssisting:
    case ControllerState::kSnagFollowUp:
    case ControllerState::kPainPrompt:
    case ControllerState::kSpeedCheck:
      if (TimeInState() > config_.snag.reply_timeout_s) StartAbort(AbortReason::kNoReply);
      break;
    case ControllerState::kRecoveryCompliance:
      if (!compliant_) SetCompliance(true);
      CheckRecoveryTimeout();
      if (state_ == ControllerState::kRecoveryCompliance &&
          TimeInState() >= config_.snag.recovery_compliance_s) {
        StartAutonomousCycle();
      }
      break;
    case ControllerState::kRetracting:
      CheckRecoveryTimeout();
      if (state_ == ControllerState::kRetracting && MoveTo(retract_point_, mo.retract_speed_mps)) {
        EnterState(ControllerState::kReapproaching);
      }
      break;
    case ControllerState::kReapproaching:
      CheckRecoveryTimeout();
      if (HazardBlocksPath()) break;
      if (state_ == ControllerState::kReapproaching &&
          MoveTo(hold_point_ + path_offset_, mo.dressing_speed_mps * speed_factor_)) {
        if (force_.band() == ForceBand::kNormal) ResolveEscalatedSnag();
        Emit(ev::Resumed{});
        EnterState(target_waypoint_ == kHandAlign ? ControllerState::kAligning
                                                  : ControllerState::kDressing);
      }
      break;
    case ControllerState::kFinishing:
    case ControllerState::kAbortOpening:
    case ControllerState::kAbortSafe:
    case ControllerState::kAbortHome:
      switch (exit_phase_) {
        case ExitPhase::kOpening:
          HoldHere();
          if (TimeInState() >= config_.gripper.open_time_s) {
            safe_position_ = motion_.position() + V3(mo.safe_retreat_m);
            exit_phase_ = ExitPhase::kSafe;
            if (exit_is_abort_) EnterState(ControllerState::kAbortSafe);
          }
          break;
        case ExitPhase::kSafe:
          if (MoveTo(safe_position_, mo.transit_speed_mps)) {
            Emit(ev::SafePoseReached{});
            exit_phase_ = ExitPhase::kHome;
            if (exit_is_abort_) EnterState(ControllerState::kAbortHome);
          }
          break;
        case ExitPhase::kHome:
          if (MoveTo(home_position_, mo.transit_speed_mps)) {
            Emit(ev::HomeReached{});
            exit_phase_ = ExitPhase::kSettling;
          }
          break;
        case ExitPhase::kSettling:
          if (AtRest()) {
            EnterState(exit_is_abort_ ? ControllerState::kAborted : ControllerState::kCompleted);
          }
          break;
      }
      break;
  }
}

ArmCommand DressingController::Tick(const ArmState& state, const PersonPose& pose,
                                    RequestQueue* requests) {
  now_ = state.time_s;
  dt_ = last_time_ < 0.0 ? 1e-3 : std::clamp(now_ - last_time_, 1e-6, 0.1);
  last_time_ = now_;
  q_ = ToVector(state.q);
  dq_ = ToVector(state.dq);
  gripper_grasped_ = state.gripper_grasped;
  if (!q_.allFinite()) q_ = ToVector(config_.motion.q_home);  // never feed NaN to kinematics
  if (!dq_.allFinite()) dq_.setZero();
  kinematics_.ForwardAndJacobian(q_, &tip_, &jacobian_);

  // The robot stopped itself: nothing the controller commands moves it any more.
  if (!IsTerminal(state_)) {
    if (state.robot_mode == RobotMode::kUserStopped) {
      Emit(ev::EmergencyStop{});
      EnterState(ControllerState::kEmergencyStopped);
    } else if (state.robot_mode == RobotMode::kReflex ||
               state.robot_mode == RobotMode::kCommunicationLost) {
      Emit(ev::RobotStopped{state.robot_mode});
      EnterState(ControllerState::kEmergencyStopped);
    }
  }

  UpdatePose(pose);
  const bool was_faulted = force_.faulted();
  const ForceMonitor::Sample sample = force_.Update(state.O_F_ext_hat_K, dt_);
  if (force_.faulted() && !was_faulted) {
    Emit(ev::SensorFault{force_.frozen() ? SensorFaultKind::kForceFrozen
                                         : SensorFaultKind::kForceInvalid});
    if (config_.snag.strategy != SnagStrategy::kNone) StartAbort(AbortReason::kSensorFault);
  }
  HandleForce(sample);
  if (requests != nullptr) {
    Request r{};
    while (requests->Pop(&r)) HandleRequest(r);
  }
  StepState();
  // A transition made this tick may have entered a path state while the force is hazardous.
  if (state_ == ControllerState::kAligning || state_ == ControllerState::kDressing ||
      state_ == ControllerState::kReapproaching) {
    HazardBlocksPath();
  }

  ArmCommand command;
  if (state_ == ControllerState::kEmergencyStopped) {
    command.motion_finished = true;  // zero torque: the robot's brakes hold it
  } else {
    target_.position = motion_.position();
    target_.orientation = dressing_orientation_;
    const Vector7d coriolis = ToVector(state.coriolis);
    command.tau_J_d =
        impedance_.Compute(now_, q_, dq_, tip_, jacobian_,
                           coriolis.allFinite() ? coriolis : Vector7d::Zero(), target_, q_home_);
    command.motion_finished = IsTerminal(state_) && AtRest();
  }
  if (gripper_ != gripper_sent_) {
    command.gripper = gripper_;
    gripper_sent_ = gripper_;
  }

  telemetry_.time_s = now_;
  telemetry_.state = state_;
  telemetry_.band = force_.band();
  telemetry_.force_n = force_.force_n();
  telemetry_.speed_factor = speed_factor_;
  telemetry_.ee_speed_mps = (jacobian_.topRows<3>() * dq_).norm();
  telemetry_.reference_speed_mps = motion_.speed();
  telemetry_.target_waypoint =
      (state_ == ControllerState::kAligning || state_ == ControllerState::kDressing)
          ? target_waypoint_
          : -1;
  telemetry_.last_waypoint = last_waypoint_;
  telemetry_.snag_count = snag_count_;
  telemetry_.attempt = snag_.active ? snag_.attempts : 0;
  telemetry_.mode = compliant_ ? ImpedanceMode::kCompliance : ImpedanceMode::kTrajectory;
  telemetry_.ee_position = tip_.translation();
  telemetry_.reference_position = motion_.position();
  return command;
}

}  // namespace rad
