// RealtimeLoop: runs a DressingController against any ArmBackend at the control rate (1 kHz) on a
// real-time thread, with one per-tick function shared by two drivers:
//  - wall-clock driver, for stepped backends (the simulator in hardware-in-the-loop, test fakes):
//    the loop sleeps to absolute deadlines (clock_nanosleep, CLOCK_MONOTONIC, TIMER_ABSTIME), then
//    Read -> Tick -> Write;
//  - backend-clock driver, for backends that own the clock (libfranka's Robot::control): the
//    backend calls the loop once per period from its own callback, and the loop runs the very same
//    Read -> Tick -> Write against the state and command the backend latched for that period.
// The real-time thread never blocks, allocates or does I/O: events leave it through a lock-free
// SPSC queue drained by the calling (non-real-time) thread; requests (chat) enter through the
// controller's RequestQueue. A burst of overruns, a backend fault, a backend exception or a stop
// the robot made itself ends the run with the controller in a terminal state. See hw/README.md.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rad/controller/arm_backend.h"
#include "rad/controller/dressing_controller.h"
#include "rad/controller/events.h"
#include "rad/controller/person_pose.h"
#include "rad/hw/latency_histogram.h"

namespace rad::hw {

struct LoopOptions {
  double period_s = 1e-3;        // wall-clock driver's control period [s]
  bool request_realtime = true;  // try SCHED_FIFO and mlockall; warn and go on when refused
  int fifo_priority = 80;        // SCHED_FIFO priority of the control thread [1, 99]
  int cpu = -1;                  // pin the control thread to this CPU; -1 leaves it free
  // Safe stop on an overrun burst: this many missed deadlines within overrun_window_s. A tick
  // that runs k periods past its deadline counts k misses (k packets the robot would not get).
  int overrun_limit = 10;         // [count], at most kMaxOverrunLimit
  double overrun_window_s = 0.1;  // [s]
  double max_duration_s = 0.0;    // end after this much wall time; 0 runs until the end [s]
  double drain_period_s = 0.002;  // the non-real-time side polls the event queue this often [s]
  bool print_warnings = true;     // print refused real-time settings to stderr as the run starts
};
inline constexpr int kMaxOverrunLimit = 256;

enum class LoopDriver : std::uint8_t { kWallClock = 0, kBackendClock = 1 };
std::string_view ToString(LoopDriver d);

enum class StopReason : std::uint8_t {
  kNone = 0,
  kControllerFinished,  // the controller ended its motion (terminal and at rest)
  kDurationElapsed,     // max_duration_s passed (benchmarks, time-limited runs)
  kStopRequested,       // RequestStop(): the controller was emergency-stopped
  kRobotStopped,        // the backend reported a stop (reflex, user stop, lost packets)
  kBackendFault,        // the backend returned kFault
  kBackendException,    // the backend threw inside the loop
  kOverrunBurst,        // too many missed deadlines in the window
};
std::string_view ToString(StopReason r);

struct LoopStats {
  LoopDriver driver = LoopDriver::kWallClock;
  double period_s = 1e-3;              // [s]
  std::uint64_t ticks = 0;             // per-tick functions run
  std::uint64_t missed_deadlines = 0;  // deadlines passed with no tick (wall clock), or periods
                                       // lost between callbacks (backend clock)
  std::uint64_t overrun_ticks = 0;     // ticks that ended after the next deadline
  // Latency: deadline to command written (wall clock) or callback entry to return (backend
  // clock) [us]. Execution: Read + Tick + Write only [us].
  double latency_p50_us = 0.0;
  double latency_p99_us = 0.0;
  double latency_max_us = 0.0;
  double latency_mean_us = 0.0;
  double exec_p50_us = 0.0;
  double exec_p99_us = 0.0;
  double exec_max_us = 0.0;
  double wall_time_s = 0.0;  // from the first deadline to the end [s]
  bool sched_fifo = false;   // the control thread ran under SCHED_FIFO
  int fifo_priority = 0;
  bool memory_locked = false;  // mlockall succeeded
  int cpu = -1;                // pinned CPU, -1 none
  std::vector<std::string> warnings;
  StopReason stop_reason = StopReason::kNone;
  std::string stop_message;
  ControllerState final_state = ControllerState::kIdle;
  std::uint64_t events_emitted = 0;    // events the controller produced
  std::uint64_t events_delivered = 0;  // events that reached the non-real-time side
  std::uint64_t events_dropped = 0;    // queue full (never expected) or tick buffer overflow
  int overrun_limit = 0;
  double overrun_window_s = 0.0;
};

// JSON form of the stats (what latency.json holds).
std::string LatencyJson(const LoopStats& stats);
// Writes LatencyJson to `path`. @throws std::runtime_error when the file cannot be written.
void WriteLatencyJson(const LoopStats& stats, const std::string& path);
// One readable paragraph for terminals and test output.
std::string Summary(const LoopStats& stats);

// Called on the control thread around every tick (the scenario runner's lockstep hooks).
// Implementations must not block, allocate or do I/O.
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  // After the tick and its events, before its command is written (not called when nothing is).
  virtual void BeforeWrite(const ArmState& /*state*/, const ArmCommand& /*command*/) noexcept {}
  // After the command was written.
  virtual void AfterTick(const ArmState& /*state*/, const ArmCommand& /*command*/) noexcept {}
};

// What a self-clocked backend calls once per control period.
class PeriodCallback {
 public:
  virtual ~PeriodCallback() = default;
  // `periods`: control periods since the previous call (1 normally; more when packets were lost).
  // Returns false when the motion is over: the backend ends its control loop.
  virtual bool OnPeriod(int periods) noexcept = 0;
};

// A backend that owns the control clock (libfranka's Robot::control). Inside RunControl, each
// period it latches a fresh state (what Read returns), calls `callback`, and sends the command
// Write latched.
class ClockedBackend : public ArmBackend {
 public:
  // Blocks until the callback returns false or the robot stops; never throws. kOk when the motion
  // finished normally, kStopped when the robot stopped itself (Read then reports the mode),
  // kFault otherwise (LastError says why).
  virtual BackendStatus RunControl(PeriodCallback* callback) noexcept = 0;
};

class RealtimeLoop final : private PeriodCallback {
 public:
  static constexpr std::size_t kEventQueueCapacity = 8192;
  using EventQueue = SpscQueue<Event, kEventQueueCapacity>;

  // @pre every pointer outlives the loop; the backend is configured and started; the controller
  // was Reset with the backend's state. `requests` is the dialogue's queue (it produces, the
  // control thread consumes). @throws std::invalid_argument for bad options.
  RealtimeLoop(ArmBackend* backend, DressingController* controller, PoseSource* pose,
               RequestQueue* requests, LoopOptions options = {});
  ~RealtimeLoop() override;
  RealtimeLoop(const RealtimeLoop&) = delete;
  RealtimeLoop& operator=(const RealtimeLoop&) = delete;

  // @pre not running. Called on the control thread after every tick.
  void set_observer(TickObserver* observer) { observer_ = observer; }

  // Runs one session and returns when the control thread has stopped and the backend is stopped
  // (Stop is called here, off the control thread). `on_event` gets every event in order and
  // `on_idle` runs about every drain_period_s, both on the calling thread. An exception from
  // either stops the control thread safely and is rethrown. The driver is the backend clock for a
  // ClockedBackend, the wall clock otherwise.
  LoopStats Run(const std::function<void(const Event&)>& on_event = {},
                const std::function<void()>& on_idle = {});

  // Any thread: ends the run with an emergency stop of the controller.
  void RequestStop() { stop_requested_.store(true, std::memory_order_release); }
  [[nodiscard]] bool running() const { return running_.load(std::memory_order_acquire); }

 private:
  bool OnPeriod(int periods) noexcept override;
  void ControlThreadMain() noexcept;
  void WallClockDriver() noexcept;
  void BackendClockDriver(ClockedBackend* clocked) noexcept;
  // The per-tick function of both drivers: Read, Tick, forward events, Write. False: stop.
  bool StepOnce() noexcept;
  // Counts `misses` missed deadlines at `now_ns`; true when they make a burst.
  bool RecordMisses(std::int64_t misses, std::int64_t now_ns) noexcept;
  // Brings the controller to a terminal state with the loop's own emergency-stop request; writes
  // the command only when the backend is still trusted.
  void SafeStop(StopReason reason, bool write_command) noexcept;
  void Finish(StopReason reason) noexcept;
  void ForwardEvents() noexcept;
  void SetMessage(const char* text) noexcept;
  void ApplyRealtimeSettings() noexcept;
  void Drain(const std::function<void(const Event&)>& on_event);
  [[nodiscard]] std::vector<std::string> Warnings() const;

  ArmBackend* backend_;
  DressingController* controller_;
  PoseSource* pose_;
  RequestQueue* requests_;
  LoopOptions options_;
  TickObserver* observer_ = nullptr;

  // Shared between the threads.
  std::unique_ptr<EventQueue> events_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> running_{false};
  std::atomic<bool> control_done_{false};
  std::atomic<bool> settings_applied_{false};  // the control thread has tried SCHED_FIFO

  // Control thread only (read by Run after the thread is joined).
  RequestQueue safety_requests_;  // the loop's own emergency stop; producer and consumer: RT
  ArmState state_{};
  PersonPose pose_sample_{};
  bool have_state_ = false;
  bool done_ = false;
  StopReason stop_reason_ = StopReason::kNone;
  std::array<char, 256> message_{};
  std::unique_ptr<LatencyHistogram> latency_;
  std::unique_ptr<LatencyHistogram> exec_;
  std::array<std::int64_t, kMaxOverrunLimit> miss_times_ns_{};  // ring of recent miss times
  std::size_t miss_head_ = 0;
  std::uint64_t ticks_ = 0;
  std::uint64_t missed_ = 0;
  std::uint64_t overrun_ticks_ = 0;
  std::uint64_t emitted_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t tick_buffer_dropped_seen_ = 0;
  std::int64_t start_ns_ = 0;
  std::int64_t end_ns_ = 0;
  std::int64_t period_ns_ = 1000000;
  int sched_errno_ = 0;
  int affinity_errno_ = 0;
  bool sched_fifo_ = false;
  // Non-real-time side.
  std::uint64_t delivered_ = 0;
  bool memory_locked_ = false;
  int mlock_errno_ = 0;
};

}  // namespace rad::hw
