// RealtimeLoop against the scripted FakeArm, through the fault-injecting LossyBackend: both
// drivers, every safe stop, and the event log reaching the non-real-time side intact.
#include "rad/hw/realtime_loop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "hw_rig.h"
#include "rad/hw/lossy_backend.h"

namespace rad::hw::testing {
namespace {

struct Recorded {
  LoopStats stats;
  std::vector<Event> events;
};

Recorded RunLoop(Session& s, ArmBackend* backend, const LoopOptions& options,
                 const std::function<void(RealtimeLoop&)>& on_idle = {}) {
  RealtimeLoop loop(backend, &s.controller, &s.pose, &s.requests, options);
  Recorded r;
  r.stats = loop.Run([&](const Event& e) { r.events.push_back(e); },
                     [&] {
                       if (on_idle) on_idle(loop);
                     });
  std::cout << "  " << Summary(r.stats) << "\n";
  return r;
}

// Every event the controller produced reached the non-real-time side, in time order.
void ExpectLogIntact(const Recorded& r) {
  EXPECT_EQ(r.stats.events_dropped, 0u);
  EXPECT_EQ(r.stats.events_emitted, r.stats.events_delivered);
  EXPECT_EQ(r.events.size(), r.stats.events_delivered);
  for (std::size_t i = 1; i < r.events.size(); ++i) {
    EXPECT_LE(r.events[i - 1].time_s, r.events[i].time_s) << "event " << i;
  }
}

TEST(RealtimeLoop, RejectsBadOptions) {
  Session s;
  LoopOptions o;
  o.overrun_limit = 0;
  EXPECT_THROW(RealtimeLoop(&s.arm, &s.controller, &s.pose, &s.requests, o), std::invalid_argument);
  o = {};
  o.period_s = 0.0;
  EXPECT_THROW(RealtimeLoop(&s.arm, &s.controller, &s.pose, &s.requests, o), std::invalid_argument);
  EXPECT_THROW(RealtimeLoop(nullptr, &s.controller, &s.pose, &s.requests), std::invalid_argument);
}

TEST(RealtimeLoop, RunsTheControllerOnTheWallClockAndDeliversEveryEvent) {
  Session s;
  const Recorded r = RunLoop(s, &s.arm, TestLoopOptions(0.5));
  EXPECT_EQ(r.stats.driver, LoopDriver::kWallClock);
  EXPECT_EQ(r.stats.stop_reason, StopReason::kDurationElapsed);
  EXPECT_GT(r.stats.ticks, 0u);
  EXPECT_NEAR(s.arm.time_s(), static_cast<double>(r.stats.ticks) * 1e-3, 1e-6);
  // The queued requests went through: the controller grasped and started moving.
  EXPECT_GE(CountType(r.events, EventType::kRequestReceived), 2);
  EXPECT_GE(CountType(r.events, EventType::kStateChanged), 2);
  ExpectLogIntact(r);
  EXPECT_GT(r.stats.latency_max_us, 0.0);
  EXPECT_LE(r.stats.latency_p50_us, r.stats.latency_p99_us);
  EXPECT_LE(r.stats.latency_p99_us, std::max(r.stats.latency_max_us, 1.0) + 1.0);
}

TEST(RealtimeLoop, StopRequestEmergencyStopsTheController) {
  Session s;
  auto start = std::chrono::steady_clock::now();
  const Recorded r = RunLoop(s, &s.arm, TestLoopOptions(5.0), [&](RealtimeLoop& loop) {
    if (std::chrono::steady_clock::now() - start > std::chrono::milliseconds(200)) {
      loop.RequestStop();
    }
  });
  EXPECT_EQ(r.stats.stop_reason, StopReason::kStopRequested);
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  EXPECT_EQ(CountType(r.events, EventType::kEmergencyStop), 1);
  EXPECT_TRUE(EndsInEmergencyStop(r.events));
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, TwentyLostPacketsInARowStopTheRobot) {
  Session s;
  FaultPlan plan;
  plan.bursts.push_back({0.2, 25});
  LossyBackend lossy(&s.arm, plan);
  const Recorded r = RunLoop(s, &lossy, TestLoopOptions(5.0));
  EXPECT_EQ(r.stats.stop_reason, StopReason::kRobotStopped);
  EXPECT_NE(r.stats.stop_message.find("communication_constraints_violation"), std::string::npos)
      << r.stats.stop_message;
  EXPECT_EQ(lossy.mode(), RobotMode::kCommunicationLost);
  EXPECT_EQ(lossy.longest_loss_run(), 20);
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  ASSERT_EQ(CountType(r.events, EventType::kRobotStopped), 1);
  for (const Event& e : r.events) {
    if (const auto* p = e.As<ev::RobotStopped>()) {
      EXPECT_EQ(p->mode, RobotMode::kCommunicationLost);
      EXPECT_NEAR(e.time_s, 0.2 + 0.020, 0.003);  // the 20th lost period
    }
  }
  EXPECT_TRUE(EndsInEmergencyStop(r.events));
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, NineteenLostPacketsInARowAreRiddenOut) {
  Session s;
  FaultPlan plan;
  plan.bursts.push_back({0.1, 19});
  plan.bursts.push_back({0.3, 19});
  LossyBackend lossy(&s.arm, plan);
  RealtimeLoop loop(&lossy, &s.controller, &s.pose, &s.requests, TestLoopOptions(30.0));
  StopAtBackendTime stop(&loop, 0.4);  // past both bursts, however slow the machine is
  loop.set_observer(&stop);
  Recorded r;
  r.stats = loop.Run([&](const Event& e) { r.events.push_back(e); });
  std::cout << "  " << Summary(r.stats) << "\n";
  EXPECT_EQ(r.stats.stop_reason, StopReason::kStopRequested) << r.stats.stop_message;
  EXPECT_EQ(lossy.mode(), RobotMode::kMove);
  EXPECT_EQ(lossy.lost_total(), 38u);
  EXPECT_EQ(lossy.longest_loss_run(), 19);
  EXPECT_EQ(CountType(r.events, EventType::kRobotStopped), 0);
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, ReflexStopEndsTheRunWithTheControllerStopped) {
  Session s;
  FaultPlan plan;
  plan.reflex_at_s = 0.15;
  LossyBackend lossy(&s.arm, plan);
  const Recorded r = RunLoop(s, &lossy, TestLoopOptions(5.0));
  EXPECT_EQ(r.stats.stop_reason, StopReason::kRobotStopped);
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  ASSERT_EQ(CountType(r.events, EventType::kRobotStopped), 1);
  for (const Event& e : r.events) {
    if (const auto* p = e.As<ev::RobotStopped>()) {
      EXPECT_EQ(p->mode, RobotMode::kReflex);
    }
  }
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, StalledBackendTripsTheOverrunBurstStop) {
  Session s;
  FaultPlan plan;
  plan.stall_from_s = 0.0;
  plan.stall_per_read_s = 0.004;  // every tick runs 4 periods long: 4 missed deadlines each
  LossyBackend lossy(&s.arm, plan);
  LoopOptions o = TestLoopOptions(5.0);
  o.overrun_limit = 10;  // the default rule: 10 missed deadlines within 100 ms
  o.overrun_window_s = 0.1;
  const Recorded r = RunLoop(s, &lossy, o);
  EXPECT_EQ(r.stats.stop_reason, StopReason::kOverrunBurst);
  EXPECT_GE(r.stats.missed_deadlines, 10u);
  EXPECT_GE(r.stats.exec_max_us, 3500.0);  // the stall was inside the backend call
  EXPECT_LE(r.stats.ticks, 5u);            // three stalled ticks make the burst
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  EXPECT_EQ(CountType(r.events, EventType::kEmergencyStop), 1);
  EXPECT_TRUE(EndsInEmergencyStop(r.events));
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, ExceptionInsideTheBackendBecomesASafeStop) {
  Session s;
  FaultPlan plan;
  plan.throw_at_s = 0.12;
  LossyBackend lossy(&s.arm, plan);
  const Recorded r = RunLoop(s, &lossy, TestLoopOptions(5.0));
  EXPECT_EQ(r.stats.stop_reason, StopReason::kBackendException);
  EXPECT_NE(r.stats.stop_message.find("injected exception"), std::string::npos)
      << r.stats.stop_message;
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  EXPECT_TRUE(EndsInEmergencyStop(r.events));
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, BackendFaultBecomesASafeStopWithItsMessage) {
  Session s;
  FaultPlan plan;
  plan.fault_at_s = 0.1;
  LossyBackend lossy(&s.arm, plan);
  const Recorded r = RunLoop(s, &lossy, TestLoopOptions(5.0));
  EXPECT_EQ(r.stats.stop_reason, StopReason::kBackendFault);
  EXPECT_NE(r.stats.stop_message.find("injected fault"), std::string::npos) << r.stats.stop_message;
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  EXPECT_TRUE(EndsInEmergencyStop(r.events));
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, ExceptionFromTheEventHandlerStopsTheControlThreadAndIsRethrown) {
  Session s;
  RealtimeLoop loop(&s.arm, &s.controller, &s.pose, &s.requests, TestLoopOptions(5.0));
  EXPECT_THROW(loop.Run([](const Event&) { throw std::runtime_error("log disk full"); }),
               std::runtime_error);
  EXPECT_FALSE(loop.running());
  EXPECT_EQ(s.controller.state(), ControllerState::kEmergencyStopped);
}

// A backend that owns the clock, as libfranka's Robot::control does: it latches a state, calls
// the loop, and applies the latched command, each "period" without sleeping.
class ClockedFakeArm final : public ClockedBackend {
 public:
  explicit ClockedFakeArm(const JointVector& q0) : arm_(q0) {}
  void Configure() override {}
  void Start() override { arm_.Read(&latched_); }
  BackendStatus Read(ArmState* s) override {
    *s = latched_;
    return latched_.robot_mode == RobotMode::kMove ? BackendStatus::kOk : BackendStatus::kStopped;
  }
  BackendStatus Write(const ArmCommand& c) override {
    command_ = c;
    return BackendStatus::kOk;
  }
  void Stop() noexcept override { ++stops_; }
  BackendStatus RunControl(PeriodCallback* callback) noexcept override {
    for (int period = 0;; ++period) {
      if (reflex_at_ >= 0 && period == reflex_at_) {
        latched_.robot_mode = RobotMode::kReflex;  // the robot aborted the motion on its own
        return BackendStatus::kStopped;
      }
      if (fault_at_ >= 0 && period == fault_at_) return BackendStatus::kFault;
      arm_.Read(&latched_);
      const int periods = period == lose_at_ ? lose_periods_ : 1;
      ++calls_;
      if (!callback->OnPeriod(periods)) return BackendStatus::kOk;
      arm_.Write(command_);
      if (command_.motion_finished) return BackendStatus::kOk;
      std::this_thread::sleep_for(std::chrono::microseconds(200));  // the robot's pace, shortened
    }
  }
  [[nodiscard]] std::string LastError() const override { return "robot link went down"; }

  FakeArm arm_;
  ArmState latched_{};
  ArmCommand command_{};
  int reflex_at_ = -1;
  int fault_at_ = -1;
  int lose_at_ = -1;
  int lose_periods_ = 1;
  int calls_ = 0;
  int stops_ = 0;
};

TEST(RealtimeLoop, BackendClockDriverRunsTheSameTick) {
  Session s;
  ClockedFakeArm arm(s.controller.config().motion.q_home);
  arm.Start();
  LoopOptions o = TestLoopOptions(0.0);
  const auto start = std::chrono::steady_clock::now();
  RealtimeLoop loop(&arm, &s.controller, &s.pose, &s.requests, o);
  std::vector<Event> events;
  const LoopStats stats =
      loop.Run([&](const Event& e) { events.push_back(e); },
               [&] {
                 // 50 robot periods, counted rather than timed: a starved machine (sanitizers,
                 // a busy neighbour) runs fewer in a given time. 10 s is only a safety net.
                 if (arm.calls_ >= 50 ||
                     std::chrono::steady_clock::now() - start > std::chrono::seconds(10)) {
                   loop.RequestStop();
                 }
               });
  std::cout << "  " << Summary(stats) << "\n";
  EXPECT_EQ(stats.driver, LoopDriver::kBackendClock);
  EXPECT_EQ(stats.stop_reason, StopReason::kStopRequested);
  // Every call ran the tick but the last, which saw the stop request first.
  EXPECT_EQ(static_cast<int>(stats.ticks) + 1, arm.calls_);
  EXPECT_GE(arm.calls_, 50);
  EXPECT_EQ(stats.missed_deadlines, 0u);
  EXPECT_EQ(arm.stops_, 1);
  EXPECT_TRUE(arm.command_.motion_finished);  // the emergency stop's command was latched
  EXPECT_EQ(s.controller.state(), ControllerState::kEmergencyStopped);
  EXPECT_GE(CountType(events, EventType::kRequestReceived), 2);
  EXPECT_EQ(stats.events_emitted, stats.events_delivered);
}

TEST(RealtimeLoop, BackendClockReflexReachesTheController) {
  Session s;
  ClockedFakeArm arm(s.controller.config().motion.q_home);
  arm.Start();
  arm.reflex_at_ = 300;
  const Recorded r = RunLoop(s, &arm, TestLoopOptions(0.0));
  EXPECT_EQ(r.stats.stop_reason, StopReason::kRobotStopped);
  EXPECT_NE(r.stats.stop_message.find("reflex"), std::string::npos) << r.stats.stop_message;
  EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
  EXPECT_EQ(CountType(r.events, EventType::kRobotStopped), 1);
  ExpectLogIntact(r);
}

TEST(RealtimeLoop, BackendClockFaultAndLostPeriods) {
  {
    Session s;
    ClockedFakeArm arm(s.controller.config().motion.q_home);
    arm.Start();
    arm.fault_at_ = 50;
    const Recorded r = RunLoop(s, &arm, TestLoopOptions(0.0));
    EXPECT_EQ(r.stats.stop_reason, StopReason::kBackendFault);
    EXPECT_EQ(r.stats.stop_message, "robot link went down");
    EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
    ExpectLogIntact(r);
  }
  {
    Session s;
    ClockedFakeArm arm(s.controller.config().motion.q_home);
    arm.Start();
    arm.lose_at_ = 40;
    arm.lose_periods_ = 12;  // 11 periods lost between two callbacks: above the limit of 10
    LoopOptions o = TestLoopOptions(0.0);
    o.overrun_limit = 10;
    o.overrun_window_s = 0.1;
    const Recorded r = RunLoop(s, &arm, o);
    EXPECT_EQ(r.stats.stop_reason, StopReason::kOverrunBurst);
    EXPECT_EQ(r.stats.missed_deadlines, 11u);
    EXPECT_EQ(r.stats.final_state, ControllerState::kEmergencyStopped);
    ExpectLogIntact(r);
  }
}

class CountingObserver final : public TickObserver {
 public:
  void AfterTick(const ArmState& state, const ArmCommand&) noexcept override {
    ++ticks;
    last_time_s = state.time_s;
  }
  std::atomic<int> ticks{0};
  double last_time_s = -1.0;
};

TEST(RealtimeLoop, ObserverSeesEveryCompletedTick) {
  Session s;
  CountingObserver observer;
  RealtimeLoop loop(&s.arm, &s.controller, &s.pose, &s.requests, TestLoopOptions(0.2));
  loop.set_observer(&observer);
  const LoopStats stats = loop.Run();
  EXPECT_EQ(static_cast<std::uint64_t>(observer.ticks.load()), stats.ticks);
  EXPECT_GE(observer.last_time_s, 0.0);
}

TEST(RealtimeLoop, WithoutRealtimeSchedulingItRunsAndSaysSo) {
  Session s;
  LoopOptions o = TestLoopOptions(0.1);
  o.request_realtime = false;
  o.print_warnings = false;
  RealtimeLoop loop(&s.arm, &s.controller, &s.pose, &s.requests, o);
  const LoopStats stats = loop.Run();
  EXPECT_FALSE(stats.sched_fifo);
  EXPECT_FALSE(stats.memory_locked);
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].find("best effort"), std::string::npos);
  EXPECT_EQ(stats.stop_reason, StopReason::kDurationElapsed);
  EXPECT_GT(stats.ticks, 0u);
}

TEST(RealtimeLoop, LatencyJsonHoldsTheFigures) {
  Session s;
  RealtimeLoop loop(&s.arm, &s.controller, &s.pose, &s.requests, TestLoopOptions(0.1));
  const LoopStats stats = loop.Run();
  const std::string path = std::string(RAD_BINARY_DIR) + "/hw_test_latency.json";
  WriteLatencyJson(stats, path);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["ticks"].get<std::uint64_t>(), stats.ticks);
  EXPECT_EQ(j["driver"], "wall_clock");
  EXPECT_EQ(j["stop_reason"], "duration_elapsed");
  EXPECT_DOUBLE_EQ(j["latency_us"]["p99"].get<double>(), stats.latency_p99_us);
  EXPECT_TRUE(j["warnings"].is_array());
  EXPECT_THROW(WriteLatencyJson(stats, "/nonexistent-dir/latency.json"), std::runtime_error);
}

}  // namespace
}  // namespace rad::hw::testing
