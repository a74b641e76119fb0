#include "rad/controller/dressing_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rad/verification/controller_frame.h"

namespace rad {
namespace {

Eigen::Vector3d V3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Unit vector of `v`, or `fallback` when `v` is too short to have a direction.
Eigen::Vector3d UnitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 1e-6 ? Eigen::Vector3d(v / n) : fallback;
}

}  // namespace

DressingController::DressingController(const ControllerConfig& config,
                                       const PandaKinematics& kinematics)
    : config_(config),
      kinematics_(kinematics),
      force_(config.force),
      sink_(now_, force_, events_),
      impedance_(config.impedance),
      motion_(config.motion.max_accel_mps2),
      pose_(config.motion),
      snags_(sink_),
      strategy_(MakeSnagStrategy(config.snag, "<controller config>")),
      stops_for_hazards_(strategy_->StopsForHazards()),
      pose_loss_(config.motion.pose_abort_s, sink_),
      force_sensor_(force_, sink_, stops_for_hazards_),
      force_bands_(force_sensor_, snags_, sink_, stops_for_hazards_),
      pain_reports_(config.pain) {
  person_force_n_.fill(std::numeric_limits<double>::quiet_NaN());
  ValidateControllerConfig(config_, "<controller config>");
  q_home_ = ToVector(config_.motion.q_home);
  home_position_ = kinematics_.Forward(q_home_).translation();
  for (Hazard* h : {static_cast<Hazard*>(&pose_loss_), static_cast<Hazard*>(&force_sensor_),
                    static_cast<Hazard*>(&force_bands_), static_cast<Hazard*>(&pain_reports_)}) {
    AddHazard(h);
  }
}

void DressingController::AddHazard(Hazard* hazard) {
  if (num_hazards_ == kMaxHazards) throw std::length_error("DressingController: too many hazards");
  hazards_[num_hazards_++] = hazard;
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
  pass_ = 1;
  returning_ = false;
  snags_.Reset();
  abort_reason_ = AbortReason::kNone;
  exit_phase_ = ExitPhase::kOpening;
  exit_is_abort_ = false;
  compliant_ = false;
  gripper_ = GripperAction::kNone;
  gripper_sent_ = GripperAction::kNone;
  path_offset_.setZero();
  autonomous_active_ = false;
  pose_.Reset();
  for (std::size_t i = 0; i < num_hazards_; ++i) hazards_[i]->Reset();
  telemetry_ = ControllerTelemetry{};
  path_progress_m_ = 0.0;
  hazardous_last_tick_ = false;
  if (monitor_ != nullptr) monitor_->Reset();
}

void DressingController::AttachMonitor(verification::Monitor* monitor) {
  monitor_ = monitor;
  if (monitor_ != nullptr) monitor_->Reset();
}

bool DressingController::MutantIgnoresHazard() const {
  switch (mutation_) {
    case Mutation::kPauseOneTickLate:
      return !hazardous_last_tick_;
    case Mutation::kAdvanceDuringHazard:
      return state_ == ControllerState::kAligning || state_ == ControllerState::kDressing ||
             state_ == ControllerState::kReapproaching;
    default:
      return false;
  }
}

void DressingController::EnterState(ControllerState next) {
  if (next == state_) return;
  // Stopped, the brakes hold the arm: no impedance mode, compliant or stiff, applies any more.
  if (next == ControllerState::kEmergencyStopped) compliant_ = false;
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
  const auto& [hand, wrist, elbow, shoulder] = pose_.keypoints();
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
  if (returning_) {  // down the arm: from the waypoint above the target to it
    const int to = std::min(target_waypoint_, kShoulder - 1);
    return UnitOr(WaypointPosition(to) - WaypointPosition(to + 1), -Eigen::Vector3d::UnitX());
  }
  const int to = std::max(target_waypoint_, 1);
  return UnitOr(WaypointPosition(to) - WaypointPosition(to - 1), Eigen::Vector3d::UnitX());
}

ControllerState DressingController::PathState() const {
  // Only the first approach to the hand is the alignment; a return pass dresses back down.
  return target_waypoint_ == kHandAlign && !returning_ ? ControllerState::kAligning
                                                       : ControllerState::kDressing;
}

bool DressingController::MoveTo(const Eigen::Vector3d& target, double speed) {
  return motion_.Step(target, speed, dt_);
}

void DressingController::StartSnagResponse() {
  if (MutantIgnoresHazard()) return;
  if (!snags_.current().active) {
    snags_.Begin(now_,
                 force_.force_n());  // hazardous again after the last snag was over: a new one
    snags_.Escalate(now_);
  }
  Emit(ev::Paused{state_});
  HoldHere();
  hold_point_ = motion_.position();
  if (compliant_) SetCompliance(false);
  EnterState(ControllerState::kSnagHold);
}

void DressingController::StartHumanPrompt() {
  autonomous_active_ = false;
  snags_.current().human_asked = true;
  SetCompliance(true);
  Prompt(PromptKind::kSnagAssistOrAbort);
  EnterState(ControllerState::kSnagPrompt);
}

void DressingController::StartRobotRecovery() {
  if (!autonomous_active_) {
    autonomous_active_ = true;
    recovery_clock_s_ = snags_.current().escalation_s;
  }
  SetCompliance(true);
  EnterState(ControllerState::kRecoveryCompliance);
  CheckRecoveryTimeout();
}

void DressingController::StartAutonomousCycle() {
  Snag& snag = snags_.current();
  ++snag.attempts;
  Emit(ev::RecoveryAttempt{snag.index, snag.attempts});
  SetCompliance(false);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  path_offset_ = up * (config_.snag.adjust_step_m * snag.attempts);
  retract_point_ =
      tip_.translation() - PathDirection() * config_.snag.retract_distance_m + path_offset_;
  EnterState(ControllerState::kRetracting);
}

void DressingController::ResolveEscalatedSnag() {
  if (!snags_.current().active) return;
  snags_.Resolve(now_);
  autonomous_active_ = false;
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
  // Before the garment is held the arm may still be home; if it is not (a simulated scene
  // starts it at the hand), it goes home like any other abort.
  constexpr double kAtHomeM = 0.01;  // [m]
  if ((state_ == ControllerState::kIdle || state_ == ControllerState::kAwaitGarment) &&
      (motion_.position() - home_position_).norm() <= kAtHomeM) {
    EnterState(ControllerState::kAborted);  // at home, holding nothing
    return;
  }
  exit_is_abort_ = true;
  exit_phase_ = ExitPhase::kOpening;
  gripper_ = GripperAction::kOpen;
  Emit(ev::Gripper{GripperAction::kOpen});
  EnterState(ControllerState::kAbortOpening);
}

void DressingController::StartFinish() {
  autonomous_active_ = false;  // the sleeve is on: nothing is left to recover
  exit_is_abort_ = false;
  exit_phase_ = ExitPhase::kOpening;
  gripper_ = GripperAction::kOpen;
  Emit(ev::Gripper{GripperAction::kOpen});
  EnterState(ControllerState::kFinishing);
}

void DressingController::CheckRecoveryTimeout() {
  if (!autonomous_active_ || now_ - recovery_clock_s_ <= config_.snag.recovery_timeout_s) return;
  const Snag& snag = snags_.current();
  Emit(ev::RecoveryTimeout{snag.index, now_ - snag.escalation_s});
  if (strategy_->AsksPersonOnTimeout(snag)) {
    HoldHere();
    StartHumanPrompt();
    return;
  }
  StartAbort(AbortReason::kRecoveryTimeout);
}

bool DressingController::HazardBlocksPath() {
  // Level-triggered as well as edge-triggered: the path never advances into a hazardous force,
  // even when the force was already hazardous as the motion (re)started.
  if (!stops_for_hazards_ || force_.band() != ForceBand::kHazardous) return false;
  if (MutantIgnoresHazard()) return false;
  StartSnagResponse();
  return true;
}

void DressingController::StepState() {
  const auto& mo = config_.motion;
  const bool pose_fresh = pose_.Fresh(now_);
  // The recovery clock runs through every pause of an autonomous recovery (a pain report, a
  // waypoint, the person's pause), not only through its own states: it gives up on time.
  switch (state_) {
    case ControllerState::kWaypointPause:
    case ControllerState::kUserPaused:
    case ControllerState::kSnagHold:
    case ControllerState::kPainPrompt:
    case ControllerState::kSpeedCheck:
      CheckRecoveryTimeout();
      break;
    default:
      break;
  }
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
      if (!pose_.seen()) break;  // nowhere to go yet
      const bool align = state_ == ControllerState::kAligning;
      const double speed = !pose_fresh ? 0.0
                           : align     ? mo.transit_speed_mps
                                       : mo.dressing_speed_mps * speed_factor_;
      const bool arrived = MoveTo(WaypointPosition(target_waypoint_) + path_offset_, speed);
      const Snag& snag = snags_.current();
      if (snag.active && snag.escalated && snag.attempts > 0 &&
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
        if (returning_ && last_waypoint_ <= kHandAlign) {
          returning_ = false;  // back at the hand: the next pass starts
          ++pass_;
          target_waypoint_ = kWrist;
        } else if (returning_) {
          target_waypoint_ = last_waypoint_ - 1;
        } else if (last_waypoint_ >= kShoulder && pass_ < mo.passes) {
          returning_ = true;
          target_waypoint_ = kElbow;
        } else if (last_waypoint_ >= kShoulder) {
          StartFinish();
          break;
        } else {
          target_waypoint_ = last_waypoint_ + 1;
        }
        EnterState(ControllerState::kDressing);
      }
      break;
    case ControllerState::kSnagHold:
      if (TimeInState() < config_.snag.hold_before_compliance_s) break;
      if (strategy_->AfterHold(snags_.current()) == SnagResponder::kPerson) {
        StartHumanPrompt();
      } else {
        StartRobotRecovery();
      }
      break;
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
        EnterState(PathState());
      }
      break;
    case ControllerState::kFinishing:
    case ControllerState::kAbortOpening:
    case ControllerState::kAbortSafe:
    case ControllerState::kAbortHome:
      StepExit();
      break;
  }
}

void DressingController::StepExit() {
  const auto& mo = config_.motion;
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
        exit_phase_ = exit_is_abort_ && mutation_ == Mutation::kSkipHomeOnAbort
                          ? ExitPhase::kSettling
                          : ExitPhase::kHome;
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
}

ArmCommand DressingController::Tick(const ArmState& state, const PersonPose& pose,
                                    RequestQueue* requests) {
  const std::size_t first_event = events_.size();
  const Eigen::Vector3d reference_before = motion_.position();
  const bool on_path_before = state_ == ControllerState::kAligning ||
                              state_ == ControllerState::kDressing ||
                              state_ == ControllerState::kReapproaching;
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

  pose_.Update(pose, now_, dt_);
  const HazardInput in{now_,   dt_,  state_, last_waypoint_, speed_factor_, state.O_F_ext_hat_K,
                       force_, pose_};
  for (std::size_t i = 0; i < num_hazards_; ++i) hazards_[i]->Check(in, *this);
  if (requests != nullptr) {
    Request r{};
    while (requests->Pop(&r)) HandleRequest(r, in);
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

  const bool on_path = state_ == ControllerState::kAligning ||
                       state_ == ControllerState::kDressing ||
                       state_ == ControllerState::kReapproaching;
  if (on_path_before || on_path) path_progress_m_ += (motion_.position() - reference_before).norm();
  hazardous_last_tick_ = force_.band() == ForceBand::kHazardous;
  UpdateTelemetry(command);
  if (monitor_ != nullptr) RunMonitor(first_event);
  telemetry_.events = static_cast<int>(events_.size() - first_event);
  return command;
}

void DressingController::UpdateTelemetry(const ArmCommand& command) {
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
  telemetry_.snag_count = snags_.count();
  telemetry_.attempt = snags_.current().active ? snags_.current().attempts : 0;
  telemetry_.mode = compliant_ ? ImpedanceMode::kCompliance : ImpedanceMode::kTrajectory;
  telemetry_.ee_position = tip_.translation();
  telemetry_.reference_position = motion_.position();
  telemetry_.path_progress_m = path_progress_m_;
  telemetry_.home_distance_m = (motion_.position() - home_position_).norm();
  telemetry_.command_torque_nm = ToVector(command.tau_J_d).norm();
  telemetry_.recovering = autonomous_active_;
}

void DressingController::RunMonitor(std::size_t first_event) {
  verification::Frame& f = frame_;
  f = verification::Frame{};
  verification::FillFrame(telemetry_, person_force_n_, &f);
  for (std::size_t i = first_event; i < events_.size(); ++i) f.Add(events_[i]);
  if (monitor_->Step(f) == 0) return;
  bool stop = false;
  for (int k = 0; k < monitor_->new_count(); ++k) {
    const int p = monitor_->new_violations()[k];
    const bool stops = monitor_->property(p).on_violation == verification::OnViolation::kStop;
    Emit(ev::PropertyViolated{p, stops});
    stop = stop || stops;
  }
  if (stop) StartAbort(AbortReason::kPropertyViolated);
}

}  // namespace rad
