#include "rad/hw/realtime_loop.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rad::hw {
namespace {

constexpr std::int64_t kNsPerS = 1000000000;

std::int64_t NowNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

void SleepUntilNs(std::int64_t deadline_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(deadline_ns % kNsPerS);
  // Absolute deadlines do not drift; a signal only makes us sleep again to the same instant.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Touches the stack the control thread will use, so its pages fault in now, not at 1 kHz.
void PrefaultStack() noexcept {
  constexpr std::size_t kBytes = 256 * 1024;
  unsigned char buffer[kBytes];
  for (std::size_t i = 0; i < kBytes; i += 4096) buffer[i] = 0;
  asm volatile("" : : "r"(buffer) : "memory");  // the writes must happen
}

std::string ErrnoText(int code) { return std::string(std::strerror(code)); }

}  // namespace

std::string_view ToString(LoopDriver d) {
  return d == LoopDriver::kWallClock ? "wall_clock" : "backend_clock";
}

std::string_view ToString(StopReason r) {
  switch (r) {
    case StopReason::kNone:
      return "none";
    case StopReason::kControllerFinished:
      return "controller_finished";
    case StopReason::kDurationElapsed:
      return "duration_elapsed";
    case StopReason::kStopRequested:
      return "stop_requested";
    case StopReason::kRobotStopped:
      return "robot_stopped";
    case StopReason::kBackendFault:
      return "backend_fault";
    case StopReason::kBackendException:
      return "backend_exception";
    case StopReason::kOverrunBurst:
      return "overrun_burst";
  }
  return "unknown";
}

RealtimeLoop::RealtimeLoop(ArmBackend* backend, DressingController* controller, PoseSource* pose,
                           RequestQueue* requests, LoopOptions options)
    : backend_(backend),
      controller_(controller),
      pose_(pose),
      requests_(requests),
      options_(options),
      events_(std::make_unique<EventQueue>()),
      latency_(std::make_unique<LatencyHistogram>()),
      exec_(std::make_unique<LatencyHistogram>()) {
  if (backend_ == nullptr || controller_ == nullptr || pose_ == nullptr) {
    throw std::invalid_argument("RealtimeLoop: backend, controller and pose source are required");
  }
  if (!(options_.period_s >= 1e-4 && options_.period_s <= 0.1)) {
    throw std::invalid_argument("RealtimeLoop: period_s must lie in [0.0001, 0.1] s");
  }
  if (options_.overrun_limit < 1 || options_.overrun_limit > kMaxOverrunLimit) {
    throw std::invalid_argument("RealtimeLoop: overrun_limit must lie in [1, " +
                                std::to_string(kMaxOverrunLimit) + "]");
  }
  if (!(options_.overrun_window_s > 0.0)) {
    throw std::invalid_argument("RealtimeLoop: overrun_window_s must be positive");
  }
  if (options_.fifo_priority < 1 || options_.fifo_priority > 99) {
    throw std::invalid_argument("RealtimeLoop: fifo_priority must lie in [1, 99]");
  }
  if (!(options_.drain_period_s > 0.0) || !(options_.max_duration_s >= 0.0)) {
    throw std::invalid_argument("RealtimeLoop: drain_period_s > 0 and max_duration_s >= 0");
  }
  period_ns_ = static_cast<std::int64_t>(std::llround(options_.period_s * 1e9));
}

RealtimeLoop::~RealtimeLoop() = default;

void RealtimeLoop::SetMessage(const char* text) noexcept {
  std::strncpy(message_.data(), text == nullptr ? "" : text, message_.size() - 1);
  message_.back() = '\0';
}

void RealtimeLoop::ForwardEvents() noexcept {
  const EventBuffer& buffer = controller_->events();
  for (const Event& e : buffer) {
    ++emitted_;
    if (!events_->Push(e)) ++dropped_;  // never waits: a full queue loses the event, counted
  }
  if (buffer.dropped() > tick_buffer_dropped_seen_) {
    const std::uint64_t lost = buffer.dropped() - tick_buffer_dropped_seen_;
    emitted_ += lost;
    dropped_ += lost;
    tick_buffer_dropped_seen_ = buffer.dropped();
  }
  controller_->ClearEvents();
}

void RealtimeLoop::Finish(StopReason reason) noexcept {
  if (stop_reason_ == StopReason::kNone) stop_reason_ = reason;
  done_ = true;
}

void RealtimeLoop::SafeStop(StopReason reason, bool write_command) noexcept {
  Finish(reason);
  if (IsTerminal(controller_->state())) return;
  // One more tick, one period on, with the loop's own emergency stop: the controller records the
  // stop in its events and commands zero torque with the motion finished.
  ArmState s = state_;
  s.time_s += options_.period_s;
  safety_requests_.Push(Request::kEmergencyStop);
  const ArmCommand command = controller_->Tick(s, pose_sample_, &safety_requests_);
  ForwardEvents();
  if (write_command) {
    try {
      backend_->Write(command);
    } catch (...) {  // the backend is already being given up on
    }
  }
}

bool RealtimeLoop::RecordMisses(std::int64_t misses, std::int64_t now_ns) noexcept {
  missed_ += static_cast<std::uint64_t>(misses);
  const auto limit = static_cast<std::size_t>(options_.overrun_limit);
  const std::int64_t n = std::min<std::int64_t>(misses, static_cast<std::int64_t>(limit));
  for (std::int64_t k = 0; k < n; ++k) {
    miss_times_ns_[miss_head_ % limit] = now_ns;
    ++miss_head_;
  }
  if (miss_head_ < limit) return false;
  // The ring holds the last `limit` misses; the slot after the newest is the oldest of them.
  const std::int64_t oldest = miss_times_ns_[miss_head_ % limit];
  const auto window_ns = static_cast<std::int64_t>(options_.overrun_window_s * 1e9);
  return now_ns - oldest <= window_ns;
}

bool RealtimeLoop::StepOnce() noexcept {
  ++ticks_;
  BackendStatus read_status = BackendStatus::kOk;
  try {
    read_status = backend_->Read(&state_);
    if (read_status != BackendStatus::kFault) {
      have_state_ = true;
      pose_sample_ = pose_->Latest(state_.time_s);
    }
  } catch (const std::exception& e) {
    SetMessage(e.what());
    SafeStop(StopReason::kBackendException, false);
    return false;
  } catch (...) {
    SetMessage("unknown exception from the backend's Read");
    SafeStop(StopReason::kBackendException, false);
    return false;
  }
  if (read_status == BackendStatus::kFault) {
    SafeStop(StopReason::kBackendFault, false);
    return false;
  }

  const ArmCommand command = controller_->Tick(state_, pose_sample_, requests_);
  ForwardEvents();
  if (read_status == BackendStatus::kStopped) {
    // The robot stopped itself; the controller has seen robot_mode. Nothing more is sent.
    SafeStop(StopReason::kRobotStopped, false);
    return false;
  }

  if (observer_ != nullptr) observer_->BeforeWrite(state_, command);
  BackendStatus write_status = BackendStatus::kOk;
  try {
    write_status = backend_->Write(command);
  } catch (const std::exception& e) {
    SetMessage(e.what());
    SafeStop(StopReason::kBackendException, false);
    return false;
  } catch (...) {
    SetMessage("unknown exception from the backend's Write");
    SafeStop(StopReason::kBackendException, false);
    return false;
  }
  if (write_status == BackendStatus::kFault) {
    SafeStop(StopReason::kBackendFault, false);
    return false;
  }
  if (observer_ != nullptr) observer_->AfterTick(state_, command);
  // kStopped from Write: the next Read reports the robot's mode and ends the run there.
  if (command.motion_finished) {
    Finish(StopReason::kControllerFinished);
    return false;
  }
  return true;
}

void RealtimeLoop::WallClockDriver() noexcept {
  const auto max_ns = static_cast<std::int64_t>(options_.max_duration_s * 1e9);
  std::int64_t deadline = NowNs() + period_ns_;
  start_ns_ = deadline;
  while (!done_) {
    if (stop_requested_.load(std::memory_order_acquire)) {
      SafeStop(StopReason::kStopRequested, true);
      break;
    }
    SleepUntilNs(deadline);
    const std::int64_t t0 = NowNs();
    const bool go = StepOnce();
    const std::int64_t t1 = NowNs();
    latency_->Record(t1 - deadline);
    exec_->Record(t1 - t0);
    if (!go) break;
    // Deadlines that passed while this tick ran are missed; the next one is the first ahead.
    const std::int64_t late = (t1 - deadline) / period_ns_;
    if (late > 0) {
      ++overrun_ticks_;
      if (RecordMisses(late, t1)) {
        SafeStop(StopReason::kOverrunBurst, true);
        break;
      }
    }
    deadline += (late + 1) * period_ns_;
    if (max_ns > 0 && t1 - start_ns_ >= max_ns) {
      Finish(StopReason::kDurationElapsed);
      break;
    }
  }
  end_ns_ = NowNs();
}

bool RealtimeLoop::OnPeriod(int periods) noexcept {
  if (done_) return false;
  if (stop_requested_.load(std::memory_order_acquire)) {
    SafeStop(StopReason::kStopRequested, true);
    return false;
  }
  const std::int64_t t0 = NowNs();
  if (start_ns_ == 0) start_ns_ = t0;
  if (periods > 1) {
    ++overrun_ticks_;
    if (RecordMisses(periods - 1, t0)) {
      SafeStop(StopReason::kOverrunBurst, true);
      return false;
    }
  }
  const bool go = StepOnce();
  const std::int64_t t1 = NowNs();
  latency_->Record(t1 - t0);
  exec_->Record(t1 - t0);
  const auto max_ns = static_cast<std::int64_t>(options_.max_duration_s * 1e9);
  if (go && max_ns > 0 && t1 - start_ns_ >= max_ns) {
    Finish(StopReason::kDurationElapsed);
    return false;
  }
  return go;
}

void RealtimeLoop::BackendClockDriver(ClockedBackend* clocked) noexcept {
  const BackendStatus status = clocked->RunControl(this);
  if (!done_) {
    // The robot's own loop ended without our say: show the controller the robot's final state.
    if (status == BackendStatus::kStopped) {
      try {
        if (backend_->Read(&state_) != BackendStatus::kFault) {
          controller_->Tick(state_, pose_sample_, &safety_requests_);
          ForwardEvents();
        }
      } catch (...) {
      }
      SafeStop(StopReason::kRobotStopped, false);
    } else if (status == BackendStatus::kFault) {
      SafeStop(StopReason::kBackendFault, false);
    } else {
      SafeStop(StopReason::kRobotStopped, false);
    }
  }
  end_ns_ = NowNs();
}

void RealtimeLoop::ApplyRealtimeSettings() noexcept {
  if (!options_.request_realtime) return;
  sched_param param{};
  param.sched_priority = options_.fifo_priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  sched_fifo_ = rc == 0;
  sched_errno_ = rc;
  if (options_.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options_.cpu, &set);
    affinity_errno_ = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
  }
}

void RealtimeLoop::ControlThreadMain() noexcept {
  ApplyRealtimeSettings();
  settings_applied_.store(true, std::memory_order_release);
  PrefaultStack();
  if (auto* clocked = dynamic_cast<ClockedBackend*>(backend_)) {
    BackendClockDriver(clocked);
  } else {
    WallClockDriver();
  }
  control_done_.store(true, std::memory_order_release);
}

void RealtimeLoop::Drain(const std::function<void(const Event&)>& on_event) {
  Event e;
  while (events_->Pop(&e)) {
    ++delivered_;
    if (on_event) on_event(e);
  }
}

std::vector<std::string> RealtimeLoop::Warnings() const {
  std::vector<std::string> w;
  if (options_.request_realtime && !sched_fifo_) {
    w.push_back("SCHED_FIFO refused (" + ErrnoText(sched_errno_) +
                "): the control thread runs at normal priority, timing is best effort; "
                "grant CAP_SYS_NICE or an rtprio limit (/etc/security/limits.conf)");
  }
  if (options_.request_realtime && !memory_locked_) {
    w.push_back("mlockall refused (" + ErrnoText(mlock_errno_) +
                "): pages may fault inside the loop; raise the memlock limit (ulimit -l)");
  }
  if (options_.cpu >= 0 && affinity_errno_ != 0) {
    w.push_back("CPU pinning to " + std::to_string(options_.cpu) + " refused (" +
                ErrnoText(affinity_errno_) + ")");
  }
  if (!options_.request_realtime) {
    w.push_back("real-time scheduling not requested: timing is best effort");
  }
  return w;
}

LoopStats RealtimeLoop::Run(const std::function<void(const Event&)>& on_event,
                            const std::function<void()>& on_idle) {
  if (running_.exchange(true)) throw std::logic_error("RealtimeLoop::Run: already running");
  // Fresh per-run state; the allocations all happen here, before the control thread starts.
  latency_->Clear();
  exec_->Clear();
  done_ = false;
  have_state_ = false;
  stop_reason_ = StopReason::kNone;
  message_.fill('\0');
  miss_head_ = 0;
  ticks_ = missed_ = overrun_ticks_ = emitted_ = dropped_ = delivered_ = 0;
  tick_buffer_dropped_seen_ = controller_->events().dropped();
  start_ns_ = end_ns_ = 0;
  sched_errno_ = affinity_errno_ = mlock_errno_ = 0;
  sched_fifo_ = memory_locked_ = false;
  stop_requested_.store(false);
  control_done_.store(false);
  settings_applied_.store(false);
  const bool clocked = dynamic_cast<ClockedBackend*>(backend_) != nullptr;

  if (options_.request_realtime) {
    memory_locked_ = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    if (!memory_locked_) mlock_errno_ = errno;
  }

  std::thread control([this] { ControlThreadMain(); });
  std::exception_ptr error;
  try {
    const auto pause = std::chrono::duration<double>(options_.drain_period_s);
    bool warned = !options_.print_warnings;
    while (!control_done_.load(std::memory_order_acquire)) {
      if (!warned && settings_applied_.load(std::memory_order_acquire)) {
        // The control thread wrote these before the flag and does not touch them again.
        for (const std::string& w : Warnings()) std::cerr << "rad hw: warning: " << w << "\n";
        warned = true;
      }
      Drain(on_event);
      if (on_idle) on_idle();
      std::this_thread::sleep_for(pause);
    }
  } catch (...) {
    error = std::current_exception();
    RequestStop();
  }
  control.join();
  try {
    Drain(error ? std::function<void(const Event&)>{} : on_event);
  } catch (...) {
    if (!error) error = std::current_exception();
  }
  backend_->Stop();
  if (memory_locked_) munlockall();

  LoopStats s;
  s.driver = clocked ? LoopDriver::kBackendClock : LoopDriver::kWallClock;
  s.period_s = options_.period_s;
  s.ticks = ticks_;
  s.missed_deadlines = missed_;
  s.overrun_ticks = overrun_ticks_;
  s.latency_p50_us = latency_->QuantileUs(0.50);
  s.latency_p99_us = latency_->QuantileUs(0.99);
  s.latency_max_us = latency_->MaxUs();
  s.latency_mean_us = latency_->MeanUs();
  s.exec_p50_us = exec_->QuantileUs(0.50);
  s.exec_p99_us = exec_->QuantileUs(0.99);
  s.exec_max_us = exec_->MaxUs();
  s.wall_time_s =
      start_ns_ > 0 && end_ns_ > start_ns_ ? static_cast<double>(end_ns_ - start_ns_) / 1e9 : 0.0;
  s.sched_fifo = sched_fifo_;
  s.fifo_priority = sched_fifo_ ? options_.fifo_priority : 0;
  s.memory_locked = memory_locked_;
  s.cpu = options_.cpu >= 0 && affinity_errno_ == 0 ? options_.cpu : -1;
  s.warnings = Warnings();
  s.stop_reason = stop_reason_;
  std::string message(message_.data());
  switch (stop_reason_) {
    case StopReason::kBackendFault:
      message = backend_->LastError();
      if (message.empty()) message = "the backend reported a fault";
      break;
    case StopReason::kRobotStopped: {
      message = "the robot stopped itself (mode " + std::string(ToString(state_.robot_mode)) + ")";
      const std::string why = backend_->LastError();
      if (!why.empty()) message += ": " + why;
      break;
    }
    case StopReason::kBackendException:
      message = "exception inside the backend: " + message;
      break;
    case StopReason::kOverrunBurst: {
      std::ostringstream out;
      out << options_.overrun_limit << " missed deadlines within " << options_.overrun_window_s
          << " s";
      message = out.str();
      break;
    }
    default:
      break;
  }
  s.stop_message = message;
  s.final_state = controller_->state();
  s.events_emitted = emitted_;
  s.events_delivered = delivered_;
  s.events_dropped = dropped_;
  s.overrun_limit = options_.overrun_limit;
  s.overrun_window_s = options_.overrun_window_s;
  running_.store(false, std::memory_order_release);
  if (error) std::rethrow_exception(error);
  return s;
}

std::string LatencyJson(const LoopStats& s) {
  nlohmann::ordered_json j;
  j["driver"] = std::string(ToString(s.driver));
  j["period_s"] = s.period_s;
  j["ticks"] = s.ticks;
  j["missed_deadlines"] = s.missed_deadlines;
  j["overrun_ticks"] = s.overrun_ticks;
  j["latency_us"] = {{"p50", s.latency_p50_us},
                     {"p99", s.latency_p99_us},
                     {"max", s.latency_max_us},
                     {"mean", s.latency_mean_us}};
  j["exec_us"] = {{"p50", s.exec_p50_us}, {"p99", s.exec_p99_us}, {"max", s.exec_max_us}};
  j["wall_time_s"] = s.wall_time_s;
  j["sched_fifo"] = s.sched_fifo;
  j["fifo_priority"] = s.fifo_priority;
  j["memory_locked"] = s.memory_locked;
  j["cpu"] = s.cpu;
  j["warnings"] = s.warnings;
  j["stop_reason"] = std::string(ToString(s.stop_reason));
  j["stop_message"] = s.stop_message;
  j["final_state"] = std::string(ToString(s.final_state));
  j["events"] = {{"emitted", s.events_emitted},
                 {"delivered", s.events_delivered},
                 {"dropped", s.events_dropped}};
  j["overrun_rule"] = {{"limit", s.overrun_limit}, {"window_s", s.overrun_window_s}};
  return j.dump(2) + "\n";
}

void WriteLatencyJson(const LoopStats& stats, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + ErrnoText(errno));
  out << LatencyJson(stats);
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string Summary(const LoopStats& s) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << ToString(s.driver) << " driver, " << s.ticks << " ticks in " << s.wall_time_s
      << " s; latency p50 " << s.latency_p50_us << " us, p99 " << s.latency_p99_us << " us, max "
      << s.latency_max_us << " us; exec p50 " << s.exec_p50_us << " us, p99 " << s.exec_p99_us
      << " us; missed deadlines " << s.missed_deadlines << " (" << s.overrun_ticks
      << " overrun ticks); SCHED_FIFO " << (s.sched_fifo ? "yes" : "no") << ", mlockall "
      << (s.memory_locked ? "yes" : "no") << "; stop: " << ToString(s.stop_reason);
  if (!s.stop_message.empty()) out << " (" << s.stop_message << ")";
  out << "; final state " << ToString(s.final_state) << "; events " << s.events_delivered << "/"
      << s.events_emitted << " delivered";
  return out.str();
}

}  // namespace rad::hw
