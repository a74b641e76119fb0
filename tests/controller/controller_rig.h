// Runs a DressingController against the FakeArm and records every event and telemetry sample.
#pragma once

#include <functional>
#include <set>
#include <vector>

#include "fake_arm.h"

namespace rad::testing {

// Fast settings for closed-loop tests: the same logic, shorter waits.
inline ControllerConfig FastConfig(const std::string& strategy = "human") {
  ControllerConfig c;
  c.snag.strategy = strategy;
  c.motion.waypoint_pause_s = 0.2;
  c.motion.dressing_speed_mps = 0.10;
  c.motion.transit_speed_mps = 0.20;
  c.gripper.grasp_time_s = 0.1;
  c.gripper.open_time_s = 0.1;
  return c;
}

class Rig {
 public:
  explicit Rig(const ControllerConfig& config)
      : arm_(config.motion.q_home), controller_(config, TestKinematics()) {
    ArmState s;
    arm_.Read(&s);
    controller_.Reset(s);
    visited_.insert(controller_.state());
  }

  // One control period; returns the command sent.
  ArmCommand Tick() {
    ArmState s;
    arm_.Read(&s);
    last_state_ = s;
    const PersonPose pose = pose_ ? pose_(s.time_s) : TestPose(s.time_s);
    const ArmCommand c = controller_.Tick(s, pose, &queue_);
    for (const Event& e : controller_.events()) {
      events_.push_back(e);
      if (on_event_) on_event_(e);
    }
    controller_.ClearEvents();
    visited_.insert(controller_.state());
    arm_.Write(c);
    last_command_ = c;
    if (on_tick_) on_tick_(*this);
    return c;
  }
  // Ticks until `done` holds or `max_s` of simulated time pass; returns whether `done` held.
  bool RunUntil(const std::function<bool()>& done, double max_s) {
    const double end = arm_.time_s() + max_s;
    while (arm_.time_s() < end) {
      Tick();
      if (done()) return true;
    }
    return false;
  }
  bool RunUntilState(ControllerState s, double max_s) {
    return RunUntil([&] { return controller_.state() == s; }, max_s);
  }
  bool RunToEnd(double max_s) {
    return RunUntil([&] { return last_command_.motion_finished; }, max_s);
  }
  void Send(Request r) { queue_.Push(r); }
  // Starts dressing and hands over the garment.
  void Begin() {
    Send(Request::kStartDressing);
    Tick();
    Send(Request::kGarmentReady);
    Tick();
  }

  [[nodiscard]] int Count(EventType t) const {
    int n = 0;
    for (const Event& e : events_) n += e.type == t ? 1 : 0;
    return n;
  }
  [[nodiscard]] const Event* First(EventType t, int a = -1) const {
    for (const Event& e : events_) {
      if (e.type == t && (a < 0 || e.a == a)) return &e;
    }
    return nullptr;
  }
  [[nodiscard]] const Event* Last(EventType t) const {
    for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
      if (it->type == t) return &*it;
    }
    return nullptr;
  }

  FakeArm& arm() { return arm_; }
  DressingController& controller() { return controller_; }
  const std::vector<Event>& events() const { return events_; }
  const std::set<ControllerState>& visited() const { return visited_; }
  const ArmState& last_state() const { return last_state_; }
  const ArmCommand& last_command() const { return last_command_; }
  void set_pose(std::function<PersonPose(double)> p) { pose_ = std::move(p); }
  void set_on_event(std::function<void(const Event&)> f) { on_event_ = std::move(f); }
  void set_on_tick(std::function<void(Rig&)> f) { on_tick_ = std::move(f); }

 private:
  FakeArm arm_;
  DressingController controller_;
  RequestQueue queue_;
  std::vector<Event> events_;
  std::set<ControllerState> visited_;
  ArmState last_state_;
  ArmCommand last_command_;
  std::function<PersonPose(double)> pose_;
  std::function<void(const Event&)> on_event_;
  std::function<void(Rig&)> on_tick_;
};

// A snag: fabric caught once the end effector first comes within `arm_radius` [m] of `arm_at`,
// then tied to that point by a spring of `k` [N/m] with `slack` [m], pulling the end effector
// back once stretched. `released` turns it off.
struct SpringSnag {
  Eigen::Vector3d arm_at;
  double k = 400.0;
  double slack = 0.04;
  double arm_radius = 0.02;
  bool released = false;
  bool armed = false;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  Eigen::Vector3d Force(const Eigen::Vector3d& ee) {
    if (!armed && (ee - arm_at).norm() < arm_radius) {
      armed = true;
      anchor = ee;
    }
    if (released || !armed) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d d = ee - anchor;
    const double stretch = d.norm() - slack;
    if (stretch <= 0.0) return Eigen::Vector3d::Zero();
    return -k * stretch * d.normalized();
  }
};

}  // namespace rad::testing
