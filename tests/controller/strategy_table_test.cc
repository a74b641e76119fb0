// The strategies as a transition table: every request in every waiting or moving state, and a
// property test over random force traces and random requests.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "controller_rig.h"

namespace rad::testing {
namespace {

using S = ControllerState;
using R = Request;

// Brings a fresh rig into `target`; false if the script cannot.
bool DriveTo(Rig& rig, SpringSnag& snag, S target) {
  switch (target) {
    case S::kIdle:
      return true;
    case S::kAwaitGarment:
      rig.Send(R::kStartDressing);
      rig.Tick();
      return rig.controller().state() == target;
    default:
      break;
  }
  rig.Begin();
  switch (target) {
    case S::kDressing:
      return rig.RunUntil(
          [&] {
            return rig.controller().state() == S::kDressing &&
                   rig.controller().telemetry().last_waypoint == kHandAlign;
          },
          30.0);
    case S::kWaypointPause:
      return rig.RunUntilState(S::kWaypointPause, 30.0);
    case S::kUserPaused:
      if (!DriveTo(rig, snag, S::kDressing)) return false;
      rig.Send(R::kPause);
      rig.Tick();
      return rig.controller().state() == target;
    case S::kPainPrompt:
    case S::kSpeedCheck:
      if (!DriveTo(rig, snag, S::kDressing)) return false;
      rig.Send(R::kReportPain);
      if (target == S::kSpeedCheck) rig.Send(R::kMoreGentle);
      rig.Tick();
      return rig.controller().state() == target;
    case S::kSnagPrompt:
    case S::kSnagAssisting:
    case S::kSnagFollowUp: {
      rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
      if (!rig.RunUntilState(S::kSnagPrompt, 30.0)) return false;
      snag.released = true;  // so that a resume meets no force
      if (target == S::kSnagAssisting) rig.Send(R::kSnagAssist);
      if (target == S::kSnagFollowUp) rig.Send(R::kCannotResolve);
      rig.Tick();
      return rig.controller().state() == target;
    }
    default:
      return false;
  }
}

// Expected state one tick after each request; a state absent from a row means "unchanged".
const std::map<S, std::map<R, S>>& Table() {
  static const std::map<S, std::map<R, S>> kTable = {
      {S::kIdle,
       {{R::kStartDressing, S::kAwaitGarment},
        {R::kGarmentReady, S::kGrasping},
        {R::kAbort, S::kAborted}}},
      {S::kAwaitGarment, {{R::kGarmentReady, S::kGrasping}, {R::kAbort, S::kAborted}}},
      {S::kDressing,
       {{R::kAbort, S::kAbortOpening},
        {R::kPause, S::kUserPaused},
        {R::kReportPain, S::kPainPrompt},
        {R::kMoreGentle, S::kSpeedCheck}}},
      {S::kWaypointPause,
       {{R::kAbort, S::kAbortOpening},
        {R::kPause, S::kUserPaused},
        {R::kReportPain, S::kPainPrompt},
        {R::kMoreGentle, S::kSpeedCheck}}},
      {S::kUserPaused,
       {{R::kResume, S::kDressing},
        {R::kAbort, S::kAbortOpening},
        {R::kReportPain, S::kPainPrompt}}},
      {S::kPainPrompt,
       {{R::kMoreGentle, S::kSpeedCheck},
        {R::kSpeedOk, S::kDressing},
        {R::kResume, S::kDressing},
        {R::kAbort, S::kAbortOpening}}},
      {S::kSpeedCheck,
       {{R::kMoreGentle, S::kSpeedCheck},
        {R::kSpeedOk, S::kDressing},
        {R::kResume, S::kDressing},
        {R::kReportPain, S::kPainPrompt},
        {R::kAbort, S::kAbortOpening}}},
      {S::kSnagPrompt,
       {{R::kSnagAssist, S::kSnagAssisting},
        {R::kSnagFixed, S::kDressing},
        {R::kCannotResolve, S::kSnagFollowUp},
        {R::kTryAutonomous, S::kRecoveryCompliance},
        {R::kAbort, S::kAbortOpening}}},
      {S::kSnagAssisting,
       {{R::kSnagFixed, S::kDressing},
        {R::kCannotResolve, S::kSnagFollowUp},
        {R::kTryAutonomous, S::kRecoveryCompliance},
        {R::kAbort, S::kAbortOpening}}},
      {S::kSnagFollowUp,
       {{R::kSnagAssist, S::kSnagAssisting},
        {R::kSnagFixed, S::kDressing},
        {R::kTryAutonomous, S::kRecoveryCompliance},
        {R::kAbort, S::kAbortOpening}}},
  };
  return kTable;
}

TEST(StrategyTable, EveryRequestInEveryWaitingOrMovingState) {
  for (const auto& [from, row] : Table()) {
    for (int ri = 0; ri < kNumRequests; ++ri) {
      const R r = static_cast<R>(ri);
      Rig rig(FastConfig());
      SpringSnag snag;
      snag.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
      ASSERT_TRUE(DriveTo(rig, snag, from)) << ToString(from);
      rig.Send(r);
      rig.Tick();
      S expected = from;
      if (r == R::kEmergencyStop) {
        expected = S::kEmergencyStopped;
      } else if (auto it = row.find(r); it != row.end()) {
        expected = it->second;
      }
      EXPECT_EQ(rig.controller().state(), expected)
          << "from " << ToString(from) << " on " << ToString(r) << " got "
          << ToString(rig.controller().state());
      const Event* received = rig.Last(EventType::kRequestReceived);
      ASSERT_NE(received, nullptr);
      EXPECT_EQ(received->As<ev::RequestReceived>()->request, r);
      // Acted on: the state changed, or a further speed reduction re-asked the speed check.
      const bool acted = expected != from || (from == S::kSpeedCheck && r == R::kMoreGentle);
      EXPECT_EQ(received->As<ev::RequestReceived>()->acted, acted)
          << ToString(from) << " " << ToString(r);
    }
  }
}

// Random snags, random requests, random modes: the path never advances into a hazardous force
// (every mode but the baseline), and every run ends in a terminal state, at rest.
TEST(StrategyProperty, ThousandRandomTracesNeverAdvanceWhileHazardousAndAlwaysEnd) {
  const SnagStrategy modes[] = {SnagStrategy::kHuman, SnagStrategy::kAutonomous,
                                SnagStrategy::kHybrid};
  int completed = 0;
  int aborted = 0;
  int stopped = 0;
  for (int seed = 0; seed < 1000; ++seed) {
    std::mt19937 rng(seed);
    ControllerConfig cfg = FastConfig(modes[seed % 3]);
    cfg.motion.dressing_speed_mps = 0.25;
    cfg.motion.transit_speed_mps = 0.4;
    cfg.motion.max_accel_mps2 = 1.0;
    cfg.motion.waypoint_pause_s = 0.05;
    cfg.motion.pause_timeout_s = 2.0;
    cfg.snag.hold_before_compliance_s = 0.05;
    cfg.snag.recovery_compliance_s = 0.1;
    cfg.snag.reply_timeout_s = 1.5;
    cfg.snag.recovery_timeout_s = 3.0;
    cfg.gripper.grasp_time_s = 0.02;
    cfg.gripper.open_time_s = 0.02;
    Rig rig(cfg);
    // Up to three force bumps of random height, start and length.
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Bump {
      double t0, len, peak;
    };
    std::vector<Bump> bumps;
    const int n_bumps = static_cast<int>(u(rng) * 4);
    bumps.reserve(n_bumps);
    for (int i = 0; i < n_bumps; ++i)
      bumps.push_back({u(rng) * 6.0, 0.2 + u(rng) * 4.0, u(rng) * 60.0});
    rig.arm().SetForce([bumps](double t, const Eigen::Vector3d&) {
      double f = 0.0;
      for (const Bump& b : bumps) {
        if (t > b.t0 && t < b.t0 + b.len) f += b.peak * std::sin(M_PI * (t - b.t0) / b.len);
      }
      return Eigen::Vector3d(0.0, -f, 0.0);
    });
    // Random requests at random times.
    std::vector<std::pair<double, R>> requests;
    const int n_requests = static_cast<int>(u(rng) * 8);
    for (int i = 0; i < n_requests; ++i) {
      R r = static_cast<R>(static_cast<int>(u(rng) * (kNumRequests - 1)));  // no e-stop here
      requests.emplace_back(u(rng) * 8.0, r);
    }
    if (u(rng) < 0.05) requests.emplace_back(u(rng) * 8.0, R::kEmergencyStop);
    std::size_t violations = 0;
    rig.set_on_tick([&](Rig& r) {
      const auto& t = r.controller().telemetry();
      const bool advancing =
          t.state == S::kAligning || t.state == S::kDressing || t.state == S::kReapproaching;
      if (advancing && t.band == ForceBand::kHazardous) {
        if (violations == 0) {
          ADD_FAILURE() << "seed " << seed << " t=" << t.time_s << " " << ToString(t.state);
        }
        ++violations;
      }
      for (const auto& [when, req] : requests) {
        if (when > t.time_s - 5e-4 && when <= t.time_s + 5e-4) r.Send(req);
      }
    });
    rig.Begin();
    const bool ended = rig.RunToEnd(60.0);
    ASSERT_TRUE(ended) << "seed " << seed << " stuck in " << ToString(rig.controller().state());
    ASSERT_EQ(violations, 0u) << "seed " << seed;
    ASSERT_TRUE(IsTerminal(rig.controller().state()));
    completed += rig.controller().state() == S::kCompleted;
    aborted += rig.controller().state() == S::kAborted;
    stopped += rig.controller().state() == S::kEmergencyStopped;
  }
  // The traces must exercise every ending, or the property says little.
  EXPECT_GT(completed, 50);
  EXPECT_GT(aborted, 50);
  EXPECT_GT(stopped, 5);
}

// Across the scenario tests every controller state is reachable; this one checks the rest.
TEST(StrategyTable, EveryStateIsReachable) {
  std::set<S> seen;
  auto run = [&](ControllerConfig cfg, bool snag_on, std::vector<std::pair<S, R>> replies) {
    Rig rig(cfg);
    SpringSnag snag;
    snag.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
    if (snag_on)
      rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
    rig.set_on_tick([&](Rig& r) {
      for (auto& [when, what] : replies) {
        if (r.controller().state() == when) {
          r.Send(what);
          when = S::kIdle;  // once
        }
      }
    });
    rig.Begin();
    rig.RunToEnd(120.0);
    seen.insert(rig.visited().begin(), rig.visited().end());
  };
  run(FastConfig(), false, {{S::kDressing, R::kPause}, {S::kUserPaused, R::kResume}});
  run(FastConfig(), true,
      {{S::kSnagPrompt, R::kSnagAssist},
       {S::kSnagAssisting, R::kCannotResolve},
       {S::kSnagFollowUp, R::kAbort}});
  run(FastConfig(SnagStrategy::kAutonomous), true, {});
  run(FastConfig(), false,
      {{S::kDressing, R::kReportPain},
       {S::kPainPrompt, R::kMoreGentle},
       {S::kSpeedCheck, R::kEmergencyStop}});
  for (int i = 0; i < kNumControllerStates; ++i) {
    EXPECT_EQ(seen.count(static_cast<S>(i)), 1u) << ToString(static_cast<S>(i));
  }
}

}  // namespace
}  // namespace rad::testing
