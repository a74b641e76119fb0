// Typed, timestamped events leaving the control tick, and the requests entering it. Events carry
// data, not prose: the dialogue turns them into replies and the runner into logs and tables.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "rad/controller/arm_types.h"

namespace rad {

// What the person (through the dialogue) or the operator asks the controller to do.
enum class Request : std::uint8_t {
  kStartDressing = 0,  // begin: ask for the garment
  kGarmentReady,       // the garment is in the gripper
  kSnagAssist,         // the person will free the fabric
  kSnagFixed,          // the person has freed it
  kCannotResolve,      // the person cannot free it
  kTryAutonomous,      // let the robot try on its own
  kAbort,              // abort the task safely
  kMoreGentle,         // lower the speed
  kReportPain,         // the person is in pain or discomfort
  kPause,              // hold still
  kResume,             // go on after a pause
  kSpeedOk,            // the current speed is fine
  kEmergencyStop,      // halt now, no further motion
};
inline constexpr int kNumRequests = 13;
std::string_view ToString(Request r);

// Controller states; the tick's telemetry and every state-change event carry one.
enum class ControllerState : std::uint8_t {
  kIdle = 0,            // at home, waiting for a dressing request
  kAwaitGarment,        // gripper open, waiting for the garment
  kGrasping,            // closing the gripper on the garment
  kAligning,            // moving to the hand-alignment pose
  kDressing,            // pulling the sleeve toward the next waypoint
  kWaypointPause,       // holding at a waypoint for a pose update
  kUserPaused,          // the person asked to pause
  kSnagHold,            // stopped after a hazardous force, before compliance
  kSnagPrompt,          // compliant, waiting for the person's choice
  kSnagAssisting,       // compliant while the person frees the fabric
  kSnagFollowUp,        // asked whether to abort or try autonomously
  kRecoveryCompliance,  // autonomous: brief compliance to release tension
  kRetracting,          // autonomous: retracting along the path
  kReapproaching,       // autonomous: re-approaching on an adjusted path
  kPainPrompt,          // paused after a pain report, waiting for gentler or abort
  kSpeedCheck,          // paused after a speed reduction, asking whether it is better
  kFinishing,           // dressing done: releasing the garment, going home
  kAbortOpening,        // abort: opening the gripper
  kAbortSafe,           // abort: moving to the safe pose
  kAbortHome,           // abort: moving home
  kCompleted,           // terminal: dressed, at home, at rest
  kAborted,             // terminal: aborted, at home, at rest
  kEmergencyStopped,    // terminal: halted by the emergency stop
};
inline constexpr int kNumControllerStates = 23;
std::string_view ToString(ControllerState s);
bool IsTerminal(ControllerState s);

enum class ForceBand : std::uint8_t { kNormal = 0, kPotential = 1, kHazardous = 2 };
std::string_view ToString(ForceBand b);

enum class PromptKind : std::uint8_t {
  kPlaceGarment = 0,    // put the garment in the gripper and confirm
  kSnagAssistOrAbort,   // a snag: will you help, or shall I abort?
  kSnagFollowUp,        // stuck: abort, or shall I try myself?
  kPainGentlerOrAbort,  // pain: gentler, or abort?
  kSpeedCheck,          // speed reduced: better, or stop?
  kPaused,              // paused: say when to resume
};
std::string_view ToString(PromptKind p);

enum class AbortReason : std::uint8_t {
  kNone = 0,
  kUserRequest,       // the person asked
  kRecoveryTimeout,   // autonomous recovery gave up (40 s by default)
  kMinimumSpeed,      // a gentler speed was asked below the minimum
  kNoReply,           // the person did not answer in time
  kSensorFault,       // the force reading was invalid for too long
  kPoseLost,          // the person's pose was lost for too long while moving
  kPropertyViolated,  // a safety property marked `stop` turned false (verification/)
};
std::string_view ToString(AbortReason r);

// A sensor the controller relies on stopped giving usable readings.
enum class SensorFaultKind : std::uint8_t {
  kForceInvalid = 0,  // the force reading is NaN or infinite
  kPoseLost = 1,      // the person's pose is older than the pose timeout
  kForceFrozen = 2,   // the force reading has not changed for too long
};
std::string_view ToString(SensorFaultKind k);
std::string_view ToString(GripperAction a);
std::string_view ToString(RobotMode m);

// One enumerator per payload of EventData, in the same order.
enum class EventType : std::uint8_t {
  kStateChanged = 0,
  kBandCrossed,
  kSnagStarted,
  kSnagEscalated,
  kSnagResolved,
  kPaused,
  kComplianceOn,
  kComplianceOff,
  kPromptRequested,
  kRequestReceived,
  kRecoveryAttempt,
  kRecoveryTimeout,
  kResumed,
  kSpeedChanged,
  kWaypointReached,
  kGripper,
  kAbortStarted,
  kSafePoseReached,
  kHomeReached,
  kEmergencyStop,
  kSensorFault,
  kRobotStopped,
  kPropertyViolated,
};
inline constexpr int kNumEventTypes = 23;
std::string_view ToString(EventType t);

// The payload of each event type. Every payload lists its fields once, in `Fields`, as
// (name, member) pairs: the JSON writer and reader (rad::scenarios) and the tests walk that list.
// Names carry their unit; a name ending in `_s` is a time or duration [s], written to the tick.
namespace ev {

// Payload without fields.
template <EventType kT>
struct Empty {
  static constexpr EventType kType = kT;
  template <class Self, class V>
  static void Fields(Self& /*p*/, V&& /*v*/) {}
  bool operator==(const Empty&) const = default;
};

struct StateChanged {
  static constexpr EventType kType = EventType::kStateChanged;
  ControllerState state = ControllerState::kIdle;     // the state entered
  ControllerState previous = ControllerState::kIdle;  // the state left
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("state", p.state);
    v("previous", p.previous);
  }
  bool operator==(const StateChanged&) const = default;
};

// The filtered force moved into another band; Event::force_n is its magnitude.
struct BandCrossed {
  static constexpr EventType kType = EventType::kBandCrossed;
  ForceBand band = ForceBand::kNormal;
  ForceBand previous = ForceBand::kNormal;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("band", p.band);
    v("previous", p.previous);
  }
  bool operator==(const BandCrossed&) const = default;
};

// A potential snag begins: the force rose out of the normal band.
struct SnagStarted {
  static constexpr EventType kType = EventType::kSnagStarted;
  int snag = -1;  // snag number in the trial, from 0
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("snag", p.snag);
  }
  bool operator==(const SnagStarted&) const = default;
};

// The hazardous threshold was crossed during a snag.
struct SnagEscalated {
  static constexpr EventType kType = EventType::kSnagEscalated;
  int snag = -1;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("snag", p.snag);
  }
  bool operator==(const SnagEscalated&) const = default;
};

// A snag ended with the force back in the normal band.
struct SnagResolved {
  static constexpr EventType kType = EventType::kSnagResolved;
  int snag = -1;
  double duration_s = 0.0;    // from the start (potential) or the escalation (escalated) [s]
  int attempts = 0;           // autonomous retract-and-retry cycles in this snag
  double peak_force_n = 0.0;  // peak filtered force over the snag [N]
  bool escalated = false;     // the hazardous threshold was crossed
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("snag", p.snag);
    v("duration_s", p.duration_s);
    v("attempts", p.attempts);
    v("peak_force_n", p.peak_force_n);
    v("escalated", p.escalated);
  }
  bool operator==(const SnagResolved&) const = default;
};

// The motion stopped (any cause).
struct Paused {
  static constexpr EventType kType = EventType::kPaused;
  ControllerState cause = ControllerState::kIdle;  // the state the controller was in
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("cause", p.cause);
  }
  bool operator==(const Paused&) const = default;
};

using ComplianceOn = Empty<EventType::kComplianceOn>;
using ComplianceOff = Empty<EventType::kComplianceOff>;  // trajectory mode back

struct PromptRequested {
  static constexpr EventType kType = EventType::kPromptRequested;
  PromptKind prompt = PromptKind::kPlaceGarment;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("prompt", p.prompt);
  }
  bool operator==(const PromptRequested&) const = default;
};

struct RequestReceived {
  static constexpr EventType kType = EventType::kRequestReceived;
  Request request = Request::kStartDressing;
  bool acted = false;  // false: ignored in this state
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("request", p.request);
    v("acted", p.acted);
  }
  bool operator==(const RequestReceived&) const = default;
};

// An autonomous retract-and-retry cycle started.
struct RecoveryAttempt {
  static constexpr EventType kType = EventType::kRecoveryAttempt;
  int snag = -1;
  int attempt = 0;  // attempt number in this snag, from 1
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("snag", p.snag);
    v("attempt", p.attempt);
  }
  bool operator==(const RecoveryAttempt&) const = default;
};

// The autonomous recovery gave up.
struct RecoveryTimeout {
  static constexpr EventType kType = EventType::kRecoveryTimeout;
  int snag = -1;
  double since_escalation_s = 0.0;  // [s]
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("snag", p.snag);
    v("since_escalation_s", p.since_escalation_s);
  }
  bool operator==(const RecoveryTimeout&) const = default;
};

using Resumed = Empty<EventType::kResumed>;  // the motion went on

struct SpeedChanged {
  static constexpr EventType kType = EventType::kSpeedChanged;
  double speed_factor = 1.0;  // share of the dressing speed
  double previous_speed_factor = 1.0;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("speed_factor", p.speed_factor);
    v("previous_speed_factor", p.previous_speed_factor);
  }
  bool operator==(const SpeedChanged&) const = default;
};

struct WaypointReached {
  static constexpr EventType kType = EventType::kWaypointReached;
  int waypoint = -1;  // 0 hand alignment, 1 LWRS, 2 LELB, 3 LSHO
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("waypoint", p.waypoint);
  }
  bool operator==(const WaypointReached&) const = default;
};

struct Gripper {
  static constexpr EventType kType = EventType::kGripper;
  GripperAction action = GripperAction::kNone;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("action", p.action);
  }
  bool operator==(const Gripper&) const = default;
};

struct AbortStarted {
  static constexpr EventType kType = EventType::kAbortStarted;
  AbortReason reason = AbortReason::kNone;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("reason", p.reason);
  }
  bool operator==(const AbortStarted&) const = default;
};

using SafePoseReached = Empty<EventType::kSafePoseReached>;
using HomeReached = Empty<EventType::kHomeReached>;
using EmergencyStop = Empty<EventType::kEmergencyStop>;

struct SensorFault {
  static constexpr EventType kType = EventType::kSensorFault;
  SensorFaultKind kind = SensorFaultKind::kForceInvalid;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("kind", p.kind);
  }
  bool operator==(const SensorFault&) const = default;
};

// The backend reported that the robot stopped itself.
struct RobotStopped {
  static constexpr EventType kType = EventType::kRobotStopped;
  RobotMode mode = RobotMode::kIdle;
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("mode", p.mode);
  }
  bool operator==(const RobotStopped&) const = default;
};

// A safety property turned false at this tick (the online monitor, rad/verification).
struct PropertyViolated {
  static constexpr EventType kType = EventType::kPropertyViolated;
  int property = -1;   // index in the trial's property set (EventTextContext names it)
  bool stops = false;  // the property is marked `stop`: the abort started
  template <class Self, class V>
  static void Fields(Self& p, V&& v) {
    v("property", p.property);
    v("stops", p.stops);
  }
  bool operator==(const PropertyViolated&) const = default;
};

}  // namespace ev

// In EventType order: the variant's index is the type.
using EventData =
    std::variant<ev::StateChanged, ev::BandCrossed, ev::SnagStarted, ev::SnagEscalated,
                 ev::SnagResolved, ev::Paused, ev::ComplianceOn, ev::ComplianceOff,
                 ev::PromptRequested, ev::RequestReceived, ev::RecoveryAttempt, ev::RecoveryTimeout,
                 ev::Resumed, ev::SpeedChanged, ev::WaypointReached, ev::Gripper, ev::AbortStarted,
                 ev::SafePoseReached, ev::HomeReached, ev::EmergencyStop, ev::SensorFault,
                 ev::RobotStopped, ev::PropertyViolated>;

namespace detail {
template <std::size_t... I>
constexpr bool TypesInOrder(std::index_sequence<I...> /*unused*/) {
  return ((static_cast<std::size_t>(std::variant_alternative_t<I, EventData>::kType) == I) && ...);
}
}  // namespace detail
static_assert(std::variant_size_v<EventData> == kNumEventTypes);
static_assert(detail::TypesInOrder(std::make_index_sequence<kNumEventTypes>{}),
              "EventData's alternatives must follow EventType's order");

// The payload of type `t`, its fields at their defaults.
EventData MakeEventData(EventType t);

struct Event {
  double time_s = 0.0;   // backend time of the tick [s]
  double force_n = 0.0;  // filtered end-effector force magnitude at the tick [N]
  EventData data;

  [[nodiscard]] EventType type() const { return static_cast<EventType>(data.index()); }
  // The payload if the event is of type T, else null.
  template <class T>
  [[nodiscard]] const T* As() const {
    return std::get_if<T>(&data);
  }
  bool operator==(const Event&) const = default;
};
// The real-time loop moves events through a lock-free queue by plain copies.
static_assert(std::is_trivially_copyable_v<Event>);

// Times are written rounded to the control tick (1 ms): backend time accumulates floating-point
// error (3.4169999999996903 for tick 3417), so outputs read what the tick count says.
inline constexpr double kTicksPerSecond = 1000.0;
double RoundToTick(double t_s);
// "22.258": a time or duration [s] as written in every output.
std::string FormatTime(double t_s);

// Fixed-capacity buffer the tick appends to and the caller drains between ticks. Overflow drops
// the newest event and counts it, so nothing in the tick allocates.
class EventBuffer {
 public:
  static constexpr std::size_t kCapacity = 64;
  void Push(const Event& e) {
    if (size_ < kCapacity) {
      events_[size_++] = e;
    } else {
      ++dropped_;
    }
  }
  void Clear() { size_ = 0; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] const Event& operator[](std::size_t i) const { return events_[i]; }
  [[nodiscard]] const Event* begin() const { return events_.data(); }
  [[nodiscard]] const Event* end() const { return events_.data() + size_; }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }

 private:
  std::array<Event, kCapacity> events_{};
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

// Lock-free single-producer single-consumer ring: the dialogue thread pushes requests, the
// control tick pops them. Capacity is a power of two; Push fails (returns false) when full.
template <typename T, std::size_t N>
class SpscQueue {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");

 public:
  bool Push(const T& v) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == N) return false;
    slots_[head & (N - 1)] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  bool Pop(T* v) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    *v = slots_[tail & (N - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }
  [[nodiscard]] bool Empty() const {
    return tail_.load(std::memory_order_acquire) == head_.load(std::memory_order_acquire);
  }

 private:
  std::array<T, N> slots_{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

using RequestQueue = SpscQueue<Request, 64>;

}  // namespace rad
