#include "rad/controller/events.h"

#include <cmath>
#include <cstdio>

namespace rad {

std::string_view ToString(Request r) {
  switch (r) {
    case Request::kStartDressing:
      return "start_dressing";
    case Request::kGarmentReady:
      return "garment_ready";
    case Request::kSnagAssist:
      return "snag_assist";
    case Request::kSnagFixed:
      return "snag_fixed";
    case Request::kCannotResolve:
      return "cannot_resolve";
    case Request::kTryAutonomous:
      return "try_autonomous";
    case Request::kAbort:
      return "abort";
    case Request::kMoreGentle:
      return "more_gentle";
    case Request::kReportPain:
      return "report_pain";
    case Request::kPause:
      return "pause";
    case Request::kResume:
      return "resume";
    case Request::kSpeedOk:
      return "speed_ok";
    case Request::kEmergencyStop:
      return "emergency_stop";
  }
  return "unknown";
}

std::string_view ToString(ControllerState s) {
  switch (s) {
    case ControllerState::kIdle:
      return "idle";
    case ControllerState::kAwaitGarment:
      return "await_garment";
    case ControllerState::kGrasping:
      return "grasping";
    case ControllerState::kAligning:
      return "aligning";
    case ControllerState::kDressing:
      return "dressing";
    case ControllerState::kWaypointPause:
      return "waypoint_pause";
    case ControllerState::kUserPaused:
      return "user_paused";
    case ControllerState::kSnagHold:
      return "snag_hold";
    case ControllerState::kSnagPrompt:
      return "snag_prompt";
    case ControllerState::kSnagAssisting:
      return "snag_assisting";
    case ControllerState::kSnagFollowUp:
      return "snag_follow_up";
    case ControllerState::kRecoveryCompliance:
      return "recovery_compliance";
    case ControllerState::kRetracting:
      return "retracting";
    case ControllerState::kReapproaching:
      return "reapproaching";
    case ControllerState::kPainPrompt:
      return "pain_prompt";
    case ControllerState::kSpeedCheck:
      return "speed_check";
    case ControllerState::kFinishing:
      return "finishing";
    case ControllerState::kAbortOpening:
      return "abort_opening";
    case ControllerState::kAbortSafe:
      return "abort_safe";
    case ControllerState::kAbortHome:
      return "abort_home";
    case ControllerState::kCompleted:
      return "completed";
    case ControllerState::kAborted:
      return "aborted";
    case ControllerState::kEmergencyStopped:
      return "emergency_stopped";
  }
  return "unknown";
}

bool IsTerminal(ControllerState s) {
  return s == ControllerState::kCompleted || s == ControllerState::kAborted ||
         s == ControllerState::kEmergencyStopped;
}

std::string_view ToString(ForceBand b) {
  switch (b) {
    case ForceBand::kNormal:
      return "normal";
    case ForceBand::kPotential:
      return "potential";
    case ForceBand::kHazardous:
      return "hazardous";
  }
  return "unknown";
}

std::string_view ToString(PromptKind p) {
  switch (p) {
    case PromptKind::kPlaceGarment:
      return "place_garment";
    case PromptKind::kSnagAssistOrAbort:
      return "snag_assist_or_abort";
    case PromptKind::kSnagFollowUp:
      return "snag_follow_up";
    case PromptKind::kPainGentlerOrAbort:
      return "pain_gentler_or_abort";
    case PromptKind::kSpeedCheck:
      return "speed_check";
    case PromptKind::kPaused:
      return "paused";
  }
  return "unknown";
}

std::string_view ToString(AbortReason r) {
  switch (r) {
    case AbortReason::kNone:
      return "none";
    case AbortReason::kUserRequest:
      return "user_request";
    case AbortReason::kRecoveryTimeout:
      return "recovery_timeout";
    case AbortReason::kMinimumSpeed:
      return "minimum_speed";
    case AbortReason::kNoReply:
      return "no_reply";
    case AbortReason::kSensorFault:
      return "sensor_fault";
    case AbortReason::kPoseLost:
      return "pose_lost";
    case AbortReason::kPropertyViolated:
      return "property_violated";
  }
  return "unknown";
}

std::string_view ToString(EventType t) {
  switch (t) {
    case EventType::kStateChanged:
      return "state_changed";
    case EventType::kBandCrossed:
      return "band_crossed";
    case EventType::kSnagStarted:
      return "snag_started";
    case EventType::kSnagEscalated:
      return "snag_escalated";
    case EventType::kSnagResolved:
      return "snag_resolved";
    case EventType::kPaused:
      return "paused";
    case EventType::kComplianceOn:
      return "compliance_on";
    case EventType::kComplianceOff:
      return "compliance_off";
    case EventType::kPromptRequested:
      return "prompt_requested";
    case EventType::kRequestReceived:
      return "request_received";
    case EventType::kRecoveryAttempt:
      return "recovery_attempt";
    case EventType::kRecoveryTimeout:
      return "recovery_timeout";
    case EventType::kResumed:
      return "resumed";
    case EventType::kSpeedChanged:
      return "speed_changed";
    case EventType::kWaypointReached:
      return "waypoint_reached";
    case EventType::kGripper:
      return "gripper";
    case EventType::kAbortStarted:
      return "abort_started";
    case EventType::kSafePoseReached:
      return "safe_pose_reached";
    case EventType::kHomeReached:
      return "home_reached";
    case EventType::kEmergencyStop:
      return "emergency_stop";
    case EventType::kSensorFault:
      return "sensor_fault";
    case EventType::kRobotStopped:
      return "robot_stopped";
    case EventType::kPropertyViolated:
      return "property_violated";
  }
  return "unknown";
}

std::string_view ToString(SensorFaultKind k) {
  switch (k) {
    case SensorFaultKind::kForceInvalid:
      return "force_invalid";
    case SensorFaultKind::kPoseLost:
      return "pose_lost";
    case SensorFaultKind::kForceFrozen:
      return "force_frozen";
  }
  return "unknown";
}

std::string_view ToString(GripperAction a) {
  switch (a) {
    case GripperAction::kNone:
      return "none";
    case GripperAction::kGrasp:
      return "grasp";
    case GripperAction::kOpen:
      return "open";
  }
  return "unknown";
}

std::string_view ToString(RobotMode m) {
  switch (m) {
    case RobotMode::kIdle:
      return "idle";
    case RobotMode::kMove:
      return "move";
    case RobotMode::kReflex:
      return "reflex";
    case RobotMode::kUserStopped:
      return "user_stopped";
    case RobotMode::kCommunicationLost:
      return "communication_lost";
  }
  return "unknown";
}

namespace {

template <std::size_t... I>
EventData MakeData(std::size_t index, std::index_sequence<I...> /*unused*/) {
  EventData d;
  ((index == I ? (d.emplace<I>(), true) : false) || ...);
  return d;
}

}  // namespace

EventData MakeEventData(EventType t) {
  return MakeData(static_cast<std::size_t>(t), std::make_index_sequence<kNumEventTypes>{});
}

// Dividing by the tick count per second (not multiplying by 1e-3) gives the double nearest to
// the whole millisecond, which prints as written; + 0.0 turns -0 into 0.
double RoundToTick(double t_s) { return std::round(t_s * kTicksPerSecond) / kTicksPerSecond + 0.0; }

std::string FormatTime(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", RoundToTick(t_s));
  return buf;
}

}  // namespace rad
