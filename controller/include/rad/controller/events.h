// Typed, timestamped events leaving the control tick, and the requests entering it. Events carry
// data, not prose: the dialogue turns them into replies and the runner into logs and tables.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string_view>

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
  kUserRequest,      // the person asked
  kRecoveryTimeout,  // autonomous recovery gave up (40 s by default)
  kMinimumSpeed,     // a gentler speed was asked below the minimum
  kNoReply,          // the person did not answer in time
  kSensorFault,      // the force reading was invalid for too long
  kPoseLost,         // the person's pose was lost for too long while moving
};
std::string_view ToString(AbortReason r);

enum class EventType : std::uint8_t {
  kStateChanged = 0,  // a: new state, b: previous state
  kBandCrossed,       // a: new band, b: previous band; force_n: filtered magnitude
  kSnagStarted,       // a potential snag begins (15 N crossed upwards); index: snag number
  kSnagEscalated,     // the hazardous threshold crossed during a snag; index: snag number
  kSnagResolved,      // a snag ended with the force back in the normal band; value: duration [s]
  kPaused,            // the motion stopped (any cause); a: state that caused it
  kComplianceOn,      // compliance mode entered
  kComplianceOff,     // trajectory mode back
  kPromptRequested,   // a: PromptKind
  kRequestReceived,   // a: Request; b: 1 if acted on, 0 if ignored in this state
  kRecoveryAttempt,   // autonomous retract-and-retry started; index: attempt number in this snag
  kRecoveryTimeout,   // gave up; value: seconds since the escalation
  kResumed,           // the motion went on
  kSpeedChanged,      // value: new speed factor; value2: previous
  kWaypointReached,   // index: waypoint (0 hand alignment, 1 LWRS, 2 LELB, 3 LSHO)
  kGripper,           // a: GripperAction
  kAbortStarted,      // a: AbortReason
  kSafePoseReached,
  kHomeReached,
  kEmergencyStop,
  kSensorFault,   // a: 0 force invalid (NaN/Inf), 1 pose lost, 2 force reading frozen
  kRobotStopped,  // the backend reported a stop; a: RobotMode
};
std::string_view ToString(EventType t);

struct Event {
  double time_s = 0.0;  // backend time of the tick [s]
  EventType type = EventType::kStateChanged;
  std::uint8_t a = 0;  // small payload, meaning per type (see EventType)
  std::uint8_t b = 0;
  std::int32_t index = -1;  // snag, attempt or waypoint number, per type
  double force_n = 0.0;     // filtered end-effector force magnitude at the tick [N]
  double value = 0.0;       // per type (durations [s], speed factors)
  double value2 = 0.0;
};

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
