// The request side of the dressing controller: dispatch through kRequestTable and the actions
// its rows name (pause, the person's snag replies; reports go to the hazard detectors), and what
// a detector may ask on a report (hold, the pain prompt, a slower speed).
#include "rad/controller/dressing_controller.h"

namespace rad {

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
      EnterState(PathState());
      break;
  }
  paused_from_ = ControllerState::kIdle;
}

void DressingController::PauseForUser() {
  if (state_ == ControllerState::kUserPaused) return;
  paused_from_ = state_;
  HoldHere();
  Emit(ev::Paused{state_});
  EnterState(ControllerState::kUserPaused);
  Prompt(PromptKind::kPaused);
}

void DressingController::HoldForPerson() {
  // Dressing motion is where a later resume goes back to; a pause or speed check keeps its own.
  if (request_table_detail::kInterruptible.Contains(state_)) paused_from_ = state_;
  HoldHere();
  Emit(ev::Paused{state_});
}

void DressingController::AskGentlerOrAbort() {
  EnterState(ControllerState::kPainPrompt);
  Prompt(PromptKind::kPainGentlerOrAbort);
}

void DressingController::SlowDown(double speed_factor) {
  if (mutation_ == Mutation::kRaiseSpeedAfterPain)
    speed_factor = 2.0 * speed_factor_ - speed_factor;
  Emit(ev::SpeedChanged{speed_factor, speed_factor_});
  speed_factor_ = speed_factor;
  EnterState(ControllerState::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
}

void DressingController::HandleRequest(Request r, const HazardInput& in) {
  const RequestConditions now{.listening = stops_for_hazards_ || config_.pain.enabled,
                              .pain_enabled = config_.pain.enabled,
                              .moving = IsMoving()};
  const RequestRow* row = FindRequestRow(r, state_, now);
  if (row != nullptr) Act(row->action, r, in);
  Emit(ev::RequestReceived{r, row != nullptr});
}

void DressingController::Act(RequestAction action, Request r, const HazardInput& in) {
  using A = RequestAction;
  switch (action) {
    case A::kEmergencyStop:
      Emit(ev::EmergencyStop{});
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
      Emit(ev::Gripper{GripperAction::kGrasp});
      EnterState(ControllerState::kGrasping);
      break;
    case A::kAbort:
      StartAbort(AbortReason::kUserRequest);
      break;
    case A::kPause:
      PauseForUser();
      break;
    case A::kResumePaused:
      Emit(ev::Resumed{});
      EnterState(paused_from_);
      break;
    case A::kResume:
      ResumeDressing();
      break;
    case A::kReport:
      for (std::size_t i = 0; i < num_hazards_; ++i) hazards_[i]->OnReport(r, in, *this);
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
