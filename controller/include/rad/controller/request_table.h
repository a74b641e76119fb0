// Which request does what in which state: the one table DressingController::HandleRequest
// dispatches through, tests/controller/strategy_table_test.cc drives, and the "Requests by state"
// table of controller/README.md is rendered from (a test keeps the README in step). The first row
// whose request, state and conditions match is acted on; a request matching no row is ignored
// (logged with acted = 0).
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "rad/controller/events.h"

namespace rad {

// A set of controller states, as a bit mask.
class StateSet {
 public:
  constexpr StateSet(std::initializer_list<ControllerState> states) {
    for (ControllerState s : states) bits_ |= Bit(s);
  }
  [[nodiscard]] constexpr bool Contains(ControllerState s) const { return (bits_ & Bit(s)) != 0; }

 private:
  static constexpr std::uint32_t Bit(ControllerState s) {
    return std::uint32_t{1} << static_cast<unsigned>(s);
  }
  std::uint32_t bits_ = 0;
};
static_assert(kNumControllerStates <= 32, "StateSet holds 32 states");

// What the controller does for a matched row.
enum class RequestAction : std::uint8_t {
  kEmergencyStop,      // halt: zero torque, terminal
  kAskForGarment,      // open the gripper (unless it holds the garment) and ask for it
  kGrasp,              // close the gripper on the garment
  kAbort,              // the safe abort sequence (at home: aborted at once)
  kPause,              // hold and ask when to resume
  kResumePaused,       // back to the state the pause interrupted
  kResume,             // trajectory stiffness, back to where the robot was going
  kReport,             // a report for the hazard detectors (Hazard::OnReport): pain, gentler
  kSnagAssist,         // stay compliant while the person frees the fabric
  kSnagFixed,          // the snag is resolved: trajectory stiffness, resume
  kSnagCannotResolve,  // ask "abort or shall I try myself"
  kSnagTryAutonomous,  // autonomous recovery, its clock starting now
};

// Conditions beyond the state, as bits of RequestRow::needs.
enum RequestNeeds : std::uint8_t {
  kNeedsNothing = 0,
  kNeedsListener = 1,  // ignored by the baseline (strategy none with the pain strategy off)
  kNeedsPain = 2,      // ignored with pain.enabled false
  kNeedsMotion = 4,    // only while the reference is moving (the exit sequence's travel)
};

struct RequestRow {
  Request request;
  StateSet states;
  std::uint8_t needs;  // RequestNeeds bits
  RequestAction action;
  // The state one tick later as the transition-table test reaches the row (a pause, pain or
  // snag interrupting dressing), and how the README says it when that is not the whole story.
  ControllerState next;
  std::string_view next_doc;
};

// What holds, besides the state, when a request arrives.
struct RequestConditions {
  bool listening = true;  // false for the baseline
  bool pain_enabled = true;
  bool moving = false;  // the reference is travelling
};

namespace request_table_detail {
using S = ControllerState;
using R = Request;
using A = RequestAction;
// Every state but the terminal ones.
inline constexpr StateSet kLive{
    S::kIdle,       S::kAwaitGarment,  S::kGrasping,     S::kAligning,
    S::kDressing,   S::kWaypointPause, S::kUserPaused,   S::kSnagHold,
    S::kSnagPrompt, S::kSnagAssisting, S::kSnagFollowUp, S::kRecoveryCompliance,
    S::kRetracting, S::kReapproaching, S::kPainPrompt,   S::kSpeedCheck,
    S::kFinishing,  S::kAbortOpening,  S::kAbortSafe,    S::kAbortHome};
// Holding the garment, not yet leaving: an abort opens the gripper first.
inline constexpr StateSet kHolding{
    S::kGrasping,   S::kAligning,      S::kDressing,      S::kWaypointPause, S::kUserPaused,
    S::kSnagHold,   S::kSnagPrompt,    S::kSnagAssisting, S::kSnagFollowUp,  S::kRecoveryCompliance,
    S::kRetracting, S::kReapproaching, S::kPainPrompt,    S::kSpeedCheck};
// Dressing motion a pause or a pain report interrupts.
inline constexpr StateSet kInterruptible{S::kAligning, S::kDressing, S::kWaypointPause};
// Where a pain report is heard (PainReportHazard decides what follows), and "more gentle".
inline constexpr StateSet kPainReportable{S::kAligning, S::kDressing, S::kWaypointPause,
                                          S::kUserPaused, S::kSpeedCheck};
inline constexpr StateSet kGentlerAskable{S::kAligning, S::kDressing, S::kWaypointPause,
                                          S::kPainPrompt, S::kSpeedCheck};
inline constexpr StateSet kSnagAsked{S::kSnagPrompt, S::kSnagAssisting, S::kSnagFollowUp};
inline constexpr std::uint8_t kL = kNeedsListener;
inline constexpr std::uint8_t kP = kNeedsPain;
}  // namespace request_table_detail

inline constexpr auto kRequestTable = [] {
  using namespace request_table_detail;  // NOLINT(google-build-using-namespace)
  return std::array<RequestRow, 17>{{
      {R::kEmergencyStop, kLive, kNeedsNothing, A::kEmergencyStop, S::kEmergencyStopped, ""},
      {R::kStartDressing, {S::kIdle}, kNeedsNothing, A::kAskForGarment, S::kAwaitGarment, ""},
      {R::kGarmentReady, {S::kIdle, S::kAwaitGarment}, kNeedsNothing, A::kGrasp, S::kGrasping, ""},
      {R::kPause, kInterruptible, kL, A::kPause, S::kUserPaused, ""},
      {R::kPause,
       {S::kRetracting, S::kReapproaching, S::kAbortSafe, S::kAbortHome},
       kL,
       A::kPause,
       S::kUserPaused,
       ""},
      {R::kPause,
       {S::kFinishing},
       kL | kNeedsMotion,
       A::kPause,
       S::kUserPaused,
       "user_paused (once travelling)"},
      {R::kResume, {S::kUserPaused}, kL, A::kResumePaused, S::kDressing, "the state it paused"},
      {R::kResume, {S::kSpeedCheck, S::kPainPrompt}, kL, A::kResume, S::kDressing, "where it was"},
      {R::kReportPain, kPainReportable, kL | kP, A::kReport, S::kPainPrompt, ""},
      {R::kMoreGentle, kGentlerAskable, kL | kP, A::kReport, S::kSpeedCheck,
       "speed_check (or abort below the minimum)"},
      {R::kSpeedOk, {S::kSpeedCheck, S::kPainPrompt}, kL, A::kResume, S::kDressing, "where it was"},
      {R::kSnagAssist,
       {S::kSnagPrompt, S::kSnagFollowUp},
       kL,
       A::kSnagAssist,
       S::kSnagAssisting,
       ""},
      {R::kSnagFixed, kSnagAsked, kL, A::kSnagFixed, S::kDressing, ""},
      {R::kCannotResolve,
       {S::kSnagPrompt, S::kSnagAssisting},
       kL,
       A::kSnagCannotResolve,
       S::kSnagFollowUp,
       ""},
      {R::kTryAutonomous, kSnagAsked, kL, A::kSnagTryAutonomous, S::kRecoveryCompliance, ""},
      {R::kAbort, {S::kIdle, S::kAwaitGarment}, kL, A::kAbort, S::kAborted, ""},
      {R::kAbort, kHolding, kL, A::kAbort, S::kAbortOpening, ""},
  }};
}();

// The first row matching `r` in `state` under `conditions`, nullptr when the request is ignored.
const RequestRow* FindRequestRow(Request r, ControllerState state,
                                 const RequestConditions& conditions);

// The "Requests by state" table of controller/README.md, rendered from kRequestTable.
std::string RequestTableMarkdown();

}  // namespace rad
