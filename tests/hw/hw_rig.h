// Shared pieces of the hw tests: a controller started on the FakeArm, and an event recorder.
#pragma once

#include <memory>
#include <vector>

#include "controller_rig.h"
#include "fake_arm.h"
#include "rad/hw/fixed_pose.h"
#include "rad/hw/realtime_loop.h"

namespace rad::hw::testing {

using rad::testing::FakeArm;
using rad::testing::FastConfig;
using rad::testing::TestKinematics;
using rad::testing::TestPose;

// A controller, its fake arm and the dialogue's request queue; dressing already requested unless
// `request_start` is false.
struct Session {
  explicit Session(const ControllerConfig& config = FastConfig(), bool request_start = true)
      : arm(config.motion.q_home), controller(config, TestKinematics()), pose(TestPose(0.0)) {
    ArmState s;
    arm.Read(&s);
    controller.Reset(s);
    if (request_start) {
      requests.Push(Request::kStartDressing);
      requests.Push(Request::kGarmentReady);
    }
  }
  FakeArm arm;
  DressingController controller;
  FixedPoseSource pose;
  RequestQueue requests;
};

// Quick loops for tests: real-time scheduling when granted, a short drain period, and an
// overrun rule only a stall of a quarter second trips (this machine is shared: one late wake-up
// of 20 ms happens). Tests of the overrun stop set the rule they test.
inline LoopOptions TestLoopOptions(double max_duration_s) {
  LoopOptions o;
  o.max_duration_s = max_duration_s;
  o.drain_period_s = 0.001;
  o.overrun_limit = kMaxOverrunLimit;
  o.overrun_window_s = 0.01;
  return o;
}

// Ends a run once the backend's clock passes `time_s` [s], whatever the wall clock did meanwhile.
class StopAtBackendTime final : public TickObserver {
 public:
  StopAtBackendTime(RealtimeLoop* loop, double time_s) : loop_(loop), time_s_(time_s) {}
  void AfterTick(const ArmState& state, const ArmCommand&) noexcept override {
    if (state.time_s >= time_s_) loop_->RequestStop();
  }

 private:
  RealtimeLoop* loop_;
  double time_s_;
};

inline int CountType(const std::vector<Event>& events, EventType t) {
  int n = 0;
  for (const Event& e : events) n += e.type() == t ? 1 : 0;
  return n;
}

// True when the log ends with the controller entering kEmergencyStopped.
inline bool EndsInEmergencyStop(const std::vector<Event>& events) {
  for (auto it = events.rbegin(); it != events.rend(); ++it) {
    if (const auto* p = it->As<ev::StateChanged>()) {
      return p->state == ControllerState::kEmergencyStopped;
    }
  }
  return false;
}

}  // namespace rad::hw::testing
