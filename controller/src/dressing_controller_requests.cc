// The request side of the dressing controller: dispatch through kRequestTable and the actions
// its rows name (pause, pain and speed, the person's snag replies).
#include "rad/controller/dressing_controller.h"

namespace rad {

void DressingController::ResumeDressing() {
  SetCompliance(false);
  Emit(EventType::kResumed);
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

void DressingController::PauseForUser() {
  if (state_ == ControllerState::kUserPaused) return;
  paused_from_ = state_;
  HoldHere();
  Emit(EventType::kPaused, static_cast<std::uint8_t>(state_));
  EnterState(ControllerState::kUserPaused);
  Prompt(PromptKind::kPaused);
}

void DressingController::ReduceSpeed() {
  const double next = speed_factor_ - config_.pain.speed_step;
  if (next < config_.pain.min_speed_factor - 1e-9) {
    StartAbort(AbortReason::kMinimumSpeed);
    return;
  }
  Emit(EventType::kSpeedChanged, 0, 0, -1, next, speed_factor_);
  speed_factor_ = next;
  EnterState(ControllerState::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
}

void DressingController::HandleRequest(Request r) {
  const RequestConditions now{.listening = stops_for_hazards_ || config_.pain.enabled,
                              .pain_enabled = config_.pain.enabled,
                              .moving = IsMoving()};
  const RequestRow* row = FindRequestRow(r, state_, now);
  if (row != nullptr) Act(row->action);
  Emit(EventType::kRequestReceived, static_cast<std::uint8_t>(r), row != nullptr ? 1 : 0);
}

void DressingController::Act(RequestAction action) {
  using A = RequestAction;
  switch (action) {
    case A::kEmergencyStop:
      Emit(EventType::kEmergencyStop);
      EnterState(ControllerState::kEmergencyStopped);
      break;
    case A::kAskForGarment:
      // Open for the garment, unless the gripper already holds it (nothing to drop).
      if (!gripper_grasped_) gripper_ = GripperAction::kOpen;
      EnterState(ControllerState::kAwaitGarment);
      Prompt(PromptKind::kPlaceGarment);
      break;
    case A::kGrasp:
      gripper_ = GripperAction::kGrasp;
      Emit(EventType::kGripper, static_cast<std::uint8_t>(GripperAction::kGrasp));
      EnterState(ControllerState::kGrasping);
      break;
    case A::kAbort:
      StartAbort(AbortReason::kUserRequest);
      break;
    case A::kPause:
      PauseForUser();
      break;
    case A::kResumePaused:
      Emit(EventType::kResumed);
      EnterState(paused_from_);
      break;
    case A::kResume:
      ResumeDressing();
      break;
    case A::kPainPause:
      paused_from_ = state_;
      [[fallthrough]];
    case A::kPainPrompt:
      HoldHere();
      Emit(EventType::kPaused, static_cast<std::uint8_t>(state_));
      EnterState(ControllerState::kPainPrompt);
      Prompt(PromptKind::kPainGentlerOrAbort);
      break;
    case A::kPauseGentler:
      paused_from_ = state_;
      HoldHere();
      Emit(EventType::kPaused, static_cast<std::uint8_t>(state_));
      [[fallthrough]];
    case A::kGentler:
      ReduceSpeed();
      break;
    case A::kSnagAssist:
      EnterState(ControllerState::kSnagAssisting);
      break;
    case A::kSnagFixed:
      SetCompliance(false);
      ResolveEscalatedSnag();
      ResumeDressing();
      break;
    case A::kSnagCannotResolve:
      EnterState(ControllerState::kSnagFollowUp);
      Prompt(PromptKind::kSnagFollowUp);
      break;
    case A::kSnagTryAutonomous:
      autonomous_active_ = true;
      recovery_clock_s_ = now_;  // the person handed over: the recovery clock starts now
      EnterState(ControllerState::kRecoveryCompliance);
      break;
  }
}

}  // namespace rad
