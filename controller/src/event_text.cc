#include "rad/controller/event_text.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

#include "rad/controller/dressing_controller.h"

namespace rad {
namespace {

std::string Printf(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Printf(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return std::string(buffer, static_cast<std::size_t>(std::clamp(n, 0, 511)));
}

std::string Name(auto v) { return std::string(ToString(v)); }

// The log line of each payload; `f` is the event's force [N].
struct LogText {
  const EventTextContext& c;
  double f;
  std::string operator()(const ev::StateChanged& p) const {
    return "state " + Name(p.previous) + " -> " + Name(p.state);
  }
  std::string operator()(const ev::BandCrossed& p) const {
    if (p.band == ForceBand::kHazardous)
      return Printf("%.0f N crossed | force %.4f N", c.hazardous_n, f);
    return Printf("force band %s -> %s | force %.4f N", Name(p.previous).c_str(),
                  Name(p.band).c_str(), f);
  }
  std::string operator()(const ev::SnagStarted& p) const {
    return Printf("potential snag %d detected (%.0f N) | force %.4f N", p.snag, c.potential_snag_n,
                  f);
  }
  std::string operator()(const ev::SnagEscalated& p) const {
    return Printf("snag %d escalated above %.0f N | force %.4f N", p.snag, c.hazardous_n, f);
  }
  std::string operator()(const ev::SnagResolved& p) const {
    if (!p.escalated) {
      return Printf("potential snag %d over after %s s, peak %.4f N | force %.4f N", p.snag,
                    FormatTime(p.duration_s).c_str(), p.peak_force_n, f);
    }
    return Printf("snag %d resolved | force %.4f N | recovery duration %s s (%d attempts)", p.snag,
                  f, FormatTime(p.duration_s).c_str(), p.attempts);
  }
  std::string operator()(const ev::Paused& p) const {
    return "robot paused (was " + Name(p.cause) + ")";
  }
  std::string operator()(const ev::ComplianceOn& /*p*/) const {
    return "switched to compliance mode";
  }
  std::string operator()(const ev::ComplianceOff& /*p*/) const {
    return "switched back to trajectory mode";
  }
  std::string operator()(const ev::PromptRequested& p) const { return "prompt: " + Name(p.prompt); }
  std::string operator()(const ev::RequestReceived& p) const {
    return "request " + Name(p.request) + (p.acted ? " acted on" : " ignored in this state");
  }
  std::string operator()(const ev::RecoveryAttempt& p) const {
    return Printf("recovery attempt %d: retract and retry", p.attempt);
  }
  std::string operator()(const ev::RecoveryTimeout& p) const {
    return Printf("recovery gave up on snag %d, %s s after the escalation", p.snag,
                  FormatTime(p.since_escalation_s).c_str());
  }
  std::string operator()(const ev::Resumed& /*p*/) const { return "dressing resumed"; }
  std::string operator()(const ev::SpeedChanged& p) const {
    return Printf("speed factor %.2f -> %.2f", p.previous_speed_factor, p.speed_factor);
  }
  std::string operator()(const ev::WaypointReached& p) const {
    return std::string("waypoint ") + WaypointName(p.waypoint, "none") + " reached";
  }
  std::string operator()(const ev::Gripper& p) const {
    switch (p.action) {
      case GripperAction::kOpen:
        return "gripper opened";
      case GripperAction::kGrasp:
        return "gripper closing on the garment";
      default:
        return "gripper unchanged";
    }
  }
  std::string operator()(const ev::AbortStarted& p) const {
    return "abort started (" + Name(p.reason) + ")";
  }
  std::string operator()(const ev::SafePoseReached& /*p*/) const { return "safe pose reached"; }
  std::string operator()(const ev::HomeReached& /*p*/) const { return "home reached"; }
  std::string operator()(const ev::EmergencyStop& /*p*/) const {
    return Printf("EMERGENCY STOP | force %.4f N", f);
  }
  std::string operator()(const ev::SensorFault& p) const {
    switch (p.kind) {
      case SensorFaultKind::kForceInvalid:
        return "sensor fault: force reading invalid";
      case SensorFaultKind::kPoseLost:
        return "sensor fault: person pose lost";
      case SensorFaultKind::kForceFrozen:
        return "sensor fault: force reading frozen";
    }
    return "sensor fault";
  }
  std::string operator()(const ev::RobotStopped& p) const {
    return "the robot stopped itself (mode " + Name(p.mode) + ")";
  }
  std::string operator()(const ev::PropertyViolated& p) const {
    const bool named = p.property >= 0 && p.property < static_cast<int>(c.property_names.size());
    std::string out = "property ";
    out += named ? c.property_names[p.property] : "#" + std::to_string(p.property);
    out += p.stops ? " violated: safe stop" : " violated";
    return out;
  }
};

// The person's line of each payload; empty for the rest.
struct PersonText {
  const EventTextContext& c;
  double f;
  std::string operator()(const ev::WaypointReached& p) const {
    return std::string("· reached ") + WaypointForPerson(p.waypoint);
  }
  std::string operator()(const ev::SnagStarted& /*p*/) const {
    return Printf("! force %.1f N: above %.0f N, a possible snag", f, c.potential_snag_n);
  }
  std::string operator()(const ev::SnagEscalated& /*p*/) const {
    return Printf("! force %.1f N: above %.0f N, hazardous: stopping", f, c.hazardous_n);
  }
  std::string operator()(const ev::SnagResolved& p) const {
    return Printf("· force back to normal (%.1f N) after %.1f s", f, p.duration_s);
  }
  std::string operator()(const ev::SpeedChanged& p) const {
    return Printf("· speed %.0f%% -> %.0f%% of the dressing speed", 100.0 * p.previous_speed_factor,
                  100.0 * p.speed_factor);
  }
  std::string operator()(const ev::AbortStarted& p) const {
    return "aborting (" + Name(p.reason) + ")";
  }
  std::string operator()(const ev::SafePoseReached& /*p*/) const {
    return "· at the safe pose, away from you";
  }
  std::string operator()(const ev::EmergencyStop& /*p*/) const { return "EMERGENCY STOP"; }
  std::string operator()(const auto& /*p*/) const { return ""; }
};

}  // namespace

std::string FormatEvent(const Event& e, const EventTextContext& context) {
  return std::visit(LogText{context, e.force_n}, e.data);
}

std::string FormatEventForPerson(const Event& e, const EventTextContext& context) {
  return std::visit(PersonText{context, e.force_n}, e.data);
}

bool IsWarning(const Event& e) {
  switch (e.type()) {
    case EventType::kSnagStarted:
    case EventType::kSnagEscalated:
    case EventType::kAbortStarted:
    case EventType::kEmergencyStop:
      return true;
    default:
      return false;
  }
}

const char* WaypointForPerson(int waypoint) {
  static const char* const kNames[] = {"your hand", "your wrist", "your elbow", "your shoulder"};
  return waypoint >= 0 && waypoint < kNumWaypoints ? kNames[waypoint] : "the next point";
}

}  // namespace rad
