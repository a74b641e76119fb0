#include "rad/verification/signals.h"

namespace rad::verification {

const std::array<SignalInfo, kNumSignals> kSignals{{
    {Signal::kForce, "force_n", SignalKind::kNumber},
    {Signal::kBand, "band", SignalKind::kBand},
    {Signal::kState, "state", SignalKind::kState},
    {Signal::kCompliant, "compliant", SignalKind::kBool},
    {Signal::kSpeedFactor, "speed_factor", SignalKind::kNumber},
    {Signal::kPathProgress, "path_progress_m", SignalKind::kNumber},
    {Signal::kEeSpeed, "ee_speed_mps", SignalKind::kNumber},
    {Signal::kReferenceSpeed, "reference_speed_mps", SignalKind::kNumber},
    {Signal::kCommandTorque, "command_torque_nm", SignalKind::kNumber},
    {Signal::kHomeDistance, "home_distance_m", SignalKind::kNumber},
    {Signal::kRecovering, "recovering", SignalKind::kBool},
    {Signal::kWaypoint, "waypoint", SignalKind::kNumber},
    {Signal::kPersonHand, "person_hand_force_n", SignalKind::kNumber},
    {Signal::kPersonForearm, "person_forearm_force_n", SignalKind::kNumber},
    {Signal::kPersonElbow, "person_elbow_force_n", SignalKind::kNumber},
    {Signal::kPersonUpperArm, "person_upper_arm_force_n", SignalKind::kNumber},
    {Signal::kPersonShoulderTorso, "person_shoulder_torso_force_n", SignalKind::kNumber},
}};

std::optional<Signal> FindSignal(std::string_view name) {
  for (const SignalInfo& s : kSignals) {
    if (s.name == name) return s.signal;
  }
  return std::nullopt;
}

int EnumValue(SignalKind kind, std::string_view name) {
  if (kind == SignalKind::kState) {
    for (int i = 0; i < kNumControllerStates; ++i) {
      if (name == ToString(static_cast<ControllerState>(i))) return i;
    }
  } else if (kind == SignalKind::kBand) {
    for (int i = 0; i < 3; ++i) {
      if (name == ToString(static_cast<ForceBand>(i))) return i;
    }
  }
  return -1;
}

void Frame::Add(const Event& e) {
  AddEvent(e.type());
  if (const auto* r = e.As<ev::RequestReceived>()) AddRequest(r->request, r->acted);
}

std::string RequestAtomName(Request r) { return "heard_" + std::string(ToString(r)); }
std::string ActedAtomName(Request r) { return "acted_" + std::string(ToString(r)); }

}  // namespace rad::verification
