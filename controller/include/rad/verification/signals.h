// What a safety property can speak of: one frame of the controller's signals and the events and
// requests of that frame. Online a frame is one control tick (built at the end of
// DressingController::Tick); offline it is one row of a trial's timeseries.csv with the events of
// events.jsonl at that time (rad verify). Both feed the same Monitor.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rad/common/body_regions.h"
#include "rad/controller/events.h"

namespace rad::verification {

// How a signal's value reads in a formula.
enum class SignalKind : std::uint8_t {
  kNumber = 0,  // compared with numbers and constants
  kBool,        // 0 or 1; used as a formula on its own
  kState,       // a ControllerState, compared with state names (`state == snag_hold`)
  kBand,        // a ForceBand, compared with band names (`band == hazardous`)
};

enum class Signal : std::uint8_t {
  kForce = 0,       // force_n: filtered end-effector force magnitude [N]
  kBand,            // band: normal, potential, hazardous
  kState,           // state: the controller state after the tick
  kCompliant,       // compliant: the impedance is in compliance mode
  kSpeedFactor,     // speed_factor [fraction of the dressing speed]
  kPathProgress,    // path_progress_m: distance the reference has advanced along the path [m]
  kEeSpeed,         // ee_speed_mps: measured end-effector speed [m/s]
  kReferenceSpeed,  // reference_speed_mps [m/s]
  kCommandTorque,   // command_torque_nm: norm of the commanded joint torques [Nm]
  kHomeDistance,    // home_distance_m: the reference (commanded point) to home [m]
  kRecovering,      // recovering: autonomous recovery is running (its 40 s clock runs)
  kWaypoint,        // waypoint: last waypoint reached, -1 none
  kPersonHand,      // person_hand_force_n ... person_shoulder_torso_force_n: force on the
  kPersonForearm,   //   person per body region (kBodyRegions' order) [N]; NaN when unknown
  kPersonElbow,     //   (the real arm does not measure it)
  kPersonUpperArm,
  kPersonShoulderTorso,
};
inline constexpr int kNumSignals = 17;
static_assert(static_cast<int>(Signal::kPersonHand) + kBodyRegionCount == kNumSignals);

struct SignalInfo {
  Signal signal;
  std::string_view name;  // as written in formulas and in timeseries.csv's header
  SignalKind kind;
};
// Every signal, in Signal's order.
extern const std::array<SignalInfo, kNumSignals> kSignals;
std::optional<Signal> FindSignal(std::string_view name);
// The number a state or band name stands for in a frame (its ControllerState or ForceBand), -1
// when `name` is none of `kind`'s names (or `kind` has no names).
int EnumValue(SignalKind kind, std::string_view name);

// One frame. Values are doubles (enums as their number, booleans 0 or 1); `events` has bit
// (1 << EventType) set for every event of that tick, `requests` bit (1 << Request) for every
// request received in it and `acted` for every request the controller acted on.
struct Frame {
  double time_s = 0.0;  // [s]
  std::array<double, kNumSignals> value{};
  std::uint32_t events = 0;
  std::uint16_t requests = 0;
  std::uint16_t acted = 0;

  [[nodiscard]] double operator[](Signal s) const { return value[static_cast<int>(s)]; }
  double& operator[](Signal s) { return value[static_cast<int>(s)]; }
  void AddEvent(EventType t) { events |= 1U << static_cast<unsigned>(t); }
  void AddRequest(Request r, bool was_acted) {
    const auto bit = static_cast<std::uint16_t>(1U << static_cast<unsigned>(r));
    requests = static_cast<std::uint16_t>(requests | bit);
    if (was_acted) acted = static_cast<std::uint16_t>(acted | bit);
  }
  // Sets the event flag of `e`, and the request flag of a request_received event.
  void Add(const Event& e);
};
static_assert(kNumEventTypes <= 32 && kNumRequests <= 16);

// The names of the formula atoms true in a frame where request `r` was received
// ("heard_report_pain"), and where the controller acted on it ("acted_report_pain").
std::string RequestAtomName(Request r);
std::string ActedAtomName(Request r);

}  // namespace rad::verification
