// The dressing controller against the scripted fake arm: each strategy, each conversation of the
// study, the abort sequence, the emergency stop and the error paths.
#include "rad/controller/dressing_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controller_rig.h"

namespace rad::testing {
namespace {

// Caught at the wrist: the fabric tightens along the forearm and passes 35 N before the elbow.
SpringSnag ForearmSnag() {
  SpringSnag s;
  s.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
  return s;
}

double MaxForce(const Rig& rig) {
  double m = 0.0;
  for (const Event& e : rig.events()) m = std::max(m, e.force_n);
  return m;
}

TEST(DressingController, DressesToTheShoulderAndGoesHome) {
  Rig rig(FastConfig());
  rig.Begin();
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
  std::vector<int> reached;
  for (const Event& e : rig.events()) {
    if (const auto* p = e.As<ev::WaypointReached>()) reached.push_back(p->waypoint);
  }
  EXPECT_EQ(reached, (std::vector<int>{kHandAlign, kWrist, kElbow, kShoulder}));
  EXPECT_EQ(rig.Count(EventType::kHomeReached), 1);
  EXPECT_EQ(rig.Count(EventType::kSnagStarted), 0);
  EXPECT_TRUE(rig.arm().gripper_open());
  const Eigen::Vector3d home =
      TestKinematics().Forward(ToVector(FastConfig().motion.q_home)).translation();
  EXPECT_LT((rig.controller().telemetry().ee_position - home).norm(), 0.01);
}

// Repeated passes: up to the shoulder, back down the same waypoints to the hand (not another
// alignment), up again; the garment is let go only after the last pass.
TEST(DressingController, RepeatedPassesGoBackDownAndUpAgain) {
  ControllerConfig c = FastConfig();
  c.motion.passes = 3;
  Rig rig(c);
  rig.Begin();
  ASSERT_TRUE(rig.RunToEnd(180.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
  std::vector<int> reached;
  int aligning = 0;
  for (const Event& e : rig.events()) {
    if (const auto* p = e.As<ev::WaypointReached>()) reached.push_back(p->waypoint);
    if (const auto* p = e.As<ev::StateChanged>())
      aligning += p->state == ControllerState::kAligning;
  }
  const std::vector<int> up{kWrist, kElbow, kShoulder};
  const std::vector<int> down{kElbow, kWrist, kHandAlign};
  std::vector<int> expected{kHandAlign};
  for (int pass = 0; pass < 3; ++pass) {
    if (pass > 0) expected.insert(expected.end(), down.begin(), down.end());
    expected.insert(expected.end(), up.begin(), up.end());
  }
  EXPECT_EQ(reached, expected);
  EXPECT_EQ(aligning, 1);
  EXPECT_EQ(rig.Count(EventType::kHomeReached), 1);
  EXPECT_EQ(rig.Count(EventType::kGripper), 2);  // closed once, opened once at the very end
}

TEST(DressingController, HazardousForcePausesWithinOneTick) {
  Rig rig(FastConfig());
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  bool crossed = false;
  ControllerState state_at_crossing = ControllerState::kIdle;
  double ref_speed_at_crossing = -1.0;
  Eigen::Vector3d ref_at_crossing = Eigen::Vector3d::Zero();
  double max_ref_drift = 0.0;
  rig.set_on_tick([&](Rig& r) {
    const auto& t = r.controller().telemetry();
    if (!crossed) {
      for (auto it = r.events().rbegin(); it != r.events().rend() && it->time_s == t.time_s; ++it) {
        const auto* band = it->As<ev::BandCrossed>();
        if (band != nullptr && band->band == ForceBand::kHazardous) {
          crossed = true;
          state_at_crossing = t.state;
          ref_speed_at_crossing = t.reference_speed_mps;
          ref_at_crossing = t.reference_position;
        }
      }
    } else if (t.state == ControllerState::kSnagHold) {
      max_ref_drift = std::max(max_ref_drift, (t.reference_position - ref_at_crossing).norm());
    }
  });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 30.0));
  ASSERT_TRUE(crossed);
  EXPECT_EQ(state_at_crossing, ControllerState::kSnagHold);  // the very tick of the crossing
  EXPECT_EQ(ref_speed_at_crossing, 0.0);
  EXPECT_EQ(max_ref_drift, 0.0);
  EXPECT_LT(MaxForce(rig), 40.0);
  const Event* esc = rig.First(EventType::kSnagEscalated);
  const Event* prompt = rig.FirstPrompt(PromptKind::kSnagAssistOrAbort);
  ASSERT_NE(esc, nullptr);
  ASSERT_NE(prompt, nullptr);
  EXPECT_NEAR(prompt->time_s - esc->time_s, FastConfig().snag.hold_before_compliance_s, 2e-3);
  EXPECT_NE(rig.First(EventType::kComplianceOn), nullptr);
}

TEST(DressingController, HumanAssistConversationResumesAndCompletes) {
  Rig rig(FastConfig());
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 30.0));
  EXPECT_EQ(rig.controller().telemetry().mode, ImpedanceMode::kCompliance);
  rig.Send(Request::kSnagAssist);
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagAssisting, 0.01));
  rig.RunUntil([] { return false; }, 1.5);  // the person works on the fabric, compliant arm
  EXPECT_EQ(rig.controller().state(), ControllerState::kSnagAssisting);
  snag.released = true;
  rig.Send(Request::kSnagFixed);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  const Event* resolved = rig.Last(EventType::kSnagResolved);
  ASSERT_NE(resolved, nullptr);
  EXPECT_TRUE(resolved->As<ev::SnagResolved>()->escalated);
  const Event* esc = rig.First(EventType::kSnagEscalated);
  EXPECT_NEAR(resolved->As<ev::SnagResolved>()->duration_s, resolved->time_s - esc->time_s, 1e-9);
  EXPECT_NE(rig.First(EventType::kResumed), nullptr);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
}

TEST(DressingController, CannotResolveThenAutonomousRetractFreesTheSnag) {
  Rig rig(FastConfig());
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  Eigen::Vector3d start_retract = Eigen::Vector3d::Zero();
  rig.set_on_tick([&](Rig& r) {
    const auto& t = r.controller().telemetry();
    if (t.state == ControllerState::kRetracting && start_retract.isZero())
      start_retract = t.ee_position;
    // A simple snag: it slips off once the sleeve is pulled back 3 cm.
    if (t.state == ControllerState::kRetracting && (t.ee_position - start_retract).norm() > 0.03) {
      snag.released = true;
    }
  });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 30.0));
  rig.Send(Request::kCannotResolve);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kSnagFollowUp);
  EXPECT_NE(rig.FirstPrompt(PromptKind::kSnagFollowUp), nullptr);
  rig.Send(Request::kTryAutonomous);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kRecoveryCompliance);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
  EXPECT_EQ(rig.Count(EventType::kRecoveryAttempt), 1);
  const Event* resolved = rig.Last(EventType::kSnagResolved);
  ASSERT_NE(resolved, nullptr);
  EXPECT_TRUE(resolved->As<ev::SnagResolved>()->escalated);
}

TEST(DressingController, AutonomousSnagThatNeverClearsAborts40sAfterEscalation) {
  ControllerConfig cfg = FastConfig("autonomous");
  Rig rig(cfg);
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  rig.Begin();
  ASSERT_TRUE(rig.RunToEnd(120.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
  const Event* esc = rig.First(EventType::kSnagEscalated);
  const Event* timeout = rig.First(EventType::kRecoveryTimeout);
  ASSERT_NE(esc, nullptr);
  ASSERT_NE(timeout, nullptr);
  EXPECT_NEAR(timeout->time_s - esc->time_s, 40.0, 2e-3);
  const Event* abort = rig.First(EventType::kAbortStarted);
  ASSERT_NE(abort, nullptr);
  EXPECT_EQ(abort->As<ev::AbortStarted>()->reason, AbortReason::kRecoveryTimeout);
  EXPECT_GT(rig.Count(EventType::kRecoveryAttempt), 1);
  EXPECT_EQ(rig.Count(EventType::kSnagResolved), 0);
  // Abort order: gripper open, safe pose, home.
  const Event* safe = rig.First(EventType::kSafePoseReached);
  const Event* home = rig.First(EventType::kHomeReached);
  ASSERT_NE(safe, nullptr);
  ASSERT_NE(home, nullptr);
  EXPECT_LT(abort->time_s, safe->time_s);
  EXPECT_LT(safe->time_s, home->time_s);
  EXPECT_TRUE(rig.arm().gripper_open());
}

TEST(DressingController, HybridTriesAutonomouslyThenAsksThePerson) {
  ControllerConfig cfg = FastConfig("hybrid");
  Rig rig(cfg);
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 60.0));
  EXPECT_EQ(rig.Count(EventType::kRecoveryAttempt), cfg.snag.hybrid_max_attempts);
  rig.Send(Request::kAbort);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
  EXPECT_EQ(rig.First(EventType::kAbortStarted)->As<ev::AbortStarted>()->reason,
            AbortReason::kUserRequest);
}

TEST(DressingController, PainSlowsStepByStepAndAbortsBelowTheMinimumSpeed) {
  Rig rig(FastConfig());
  rig.Begin();
  ASSERT_TRUE(rig.RunUntil(
      [&] {
        return rig.controller().telemetry().last_waypoint == kWrist &&
               rig.controller().state() == ControllerState::kDressing;
      },
      30.0));
  rig.Send(Request::kReportPain);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kPainPrompt);
  rig.Send(Request::kMoreGentle);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kSpeedCheck);
  EXPECT_DOUBLE_EQ(rig.controller().telemetry().speed_factor, 0.75);
  rig.Send(Request::kMoreGentle);
  rig.Tick();
  EXPECT_DOUBLE_EQ(rig.controller().telemetry().speed_factor, 0.5);
  rig.Send(Request::kMoreGentle);  // below the 0.5 minimum
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kAbortOpening);
  EXPECT_EQ(rig.Last(EventType::kAbortStarted)->As<ev::AbortStarted>()->reason,
            AbortReason::kMinimumSpeed);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
  int speed_checks = 0;
  int pain_prompts = 0;
  for (const Event& e : rig.events()) {
    const auto* p = e.As<ev::PromptRequested>();
    if (p == nullptr) continue;
    speed_checks += p->prompt == PromptKind::kSpeedCheck;
    pain_prompts += p->prompt == PromptKind::kPainGentlerOrAbort;
  }
  EXPECT_EQ(speed_checks, 2);
  EXPECT_EQ(pain_prompts, 1);
}

TEST(DressingController, GentlerThenSpeedOkCompletesAtTheLowerSpeedWithoutVelocityJumps) {
  ControllerConfig cfg = FastConfig();
  Rig rig(cfg);
  double max_dv = 0.0;
  double last_v = 0.0;
  ControllerState last_state = ControllerState::kIdle;
  rig.set_on_tick([&](Rig& r) {
    const auto& t = r.controller().telemetry();
    if (t.state == ControllerState::kDressing && last_state == ControllerState::kDressing) {
      max_dv = std::max(max_dv, std::abs(t.reference_speed_mps - last_v));
    }
    last_v = t.reference_speed_mps;
    last_state = t.state;
  });
  rig.Begin();
  ASSERT_TRUE(
      rig.RunUntil([&] { return rig.controller().telemetry().last_waypoint == kWrist; }, 30));
  rig.Send(Request::kReportPain);
  rig.Tick();
  rig.Send(Request::kMoreGentle);
  rig.Tick();
  rig.Send(Request::kSpeedOk);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kWaypointPause);  // where it was
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
  EXPECT_DOUBLE_EQ(rig.controller().telemetry().speed_factor, 0.75);
  EXPECT_LE(max_dv, 2.0 * cfg.motion.max_accel_mps2 * 1e-3 + 1e-12);
}

TEST(DressingController, PauseHoldsStillAndResumeGoesOn) {
  Rig rig(FastConfig());
  rig.Begin();
  ASSERT_TRUE(rig.RunUntil(
      [&] {
        return rig.controller().telemetry().last_waypoint == kWrist &&
               rig.controller().state() == ControllerState::kDressing;
      },
      30.0));
  rig.RunUntil([] { return false; }, 0.5);
  rig.Send(Request::kPause);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kUserPaused);
  EXPECT_EQ(rig.controller().telemetry().reference_speed_mps, 0.0);
  const Eigen::Vector3d ref = rig.controller().telemetry().reference_position;
  rig.RunUntil([] { return false; }, 2.0);
  EXPECT_EQ(rig.controller().telemetry().reference_position, ref);
  EXPECT_LT(rig.controller().telemetry().ee_speed_mps, 0.01);
  rig.Send(Request::kResume);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
}

TEST(DressingController, EmergencyStopHaltsImmediatelyForGood) {
  Rig rig(FastConfig());
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kDressing, 30.0));
  rig.Send(Request::kEmergencyStop);
  const ArmCommand c = rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kEmergencyStopped);
  EXPECT_TRUE(c.motion_finished);
  for (double tau : c.tau_J_d) EXPECT_EQ(tau, 0.0);
  rig.Send(Request::kResume);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kEmergencyStopped);
}

TEST(DressingController, RobotSideUserStopIsAnEmergencyStop) {
  Rig rig(FastConfig());
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kDressing, 30.0));
  rig.arm().SetMode(RobotMode::kUserStopped);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kEmergencyStopped);
  EXPECT_EQ(rig.Count(EventType::kEmergencyStop), 1);
}

TEST(DressingController, BaselineKeepsPullingUntilTheEmergencyStop) {
  ControllerConfig cfg = FastConfig("none");
  cfg.pain.enabled = false;
  Rig rig(cfg);
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntil([&] { return rig.controller().telemetry().force_n > 45.0; }, 30.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  EXPECT_EQ(rig.visited().count(ControllerState::kSnagHold), 0u);
  rig.Send(Request::kReportPain);  // nobody listens in the baseline
  rig.Send(Request::kPause);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  rig.Send(Request::kEmergencyStop);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kEmergencyStopped);
}

TEST(DressingController, SilentPersonAfterASnagPromptLeadsToASafeAbort) {
  ControllerConfig cfg = FastConfig();
  cfg.snag.reply_timeout_s = 5.0;
  Rig rig(cfg);
  SpringSnag snag = ForearmSnag();
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 30.0));
  const double prompt_time = rig.arm().time_s();
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
  const Event* abort = rig.First(EventType::kAbortStarted);
  EXPECT_EQ(abort->As<ev::AbortStarted>()->reason, AbortReason::kNoReply);
  EXPECT_NEAR(abort->time_s - prompt_time, 5.0, 0.01);
}

TEST(DressingController, InvalidForceReadingsAreHeldThenFaultAndAbort) {
  ControllerConfig cfg = FastConfig();
  Rig rig(cfg);
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kDressing, 30.0));
  // A few NaN samples are tolerated.
  rig.arm().InjectSensorValue(true, std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < cfg.force.max_invalid_samples; ++i) rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  EXPECT_TRUE(std::isfinite(rig.controller().telemetry().force_n));
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kAbortOpening);
  EXPECT_EQ(rig.First(EventType::kAbortStarted)->As<ev::AbortStarted>()->reason,
            AbortReason::kSensorFault);
  rig.arm().InjectSensorValue(true, std::numeric_limits<double>::infinity());
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
}

TEST(DressingController, AFrozenForceReadingIsASensorFaultAndAborts) {
  ControllerConfig cfg = FastConfig();
  Rig rig(cfg);
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kDressing, 30.0));
  // The stream freezes at a plausible 4 N: the first frozen reading is still a change.
  rig.arm().InjectSensorValue(true, 4.0);
  for (int i = 0; i <= cfg.force.max_frozen_samples; ++i) rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  EXPECT_EQ(rig.Count(EventType::kSensorFault), 0);
  rig.Tick();
  EXPECT_EQ(rig.controller().state(), ControllerState::kAbortOpening);
  ASSERT_NE(rig.First(EventType::kSensorFault), nullptr);
  EXPECT_EQ(rig.First(EventType::kSensorFault)->As<ev::SensorFault>()->kind,
            SensorFaultKind::kForceFrozen);
  EXPECT_EQ(rig.First(EventType::kAbortStarted)->As<ev::AbortStarted>()->reason,
            AbortReason::kSensorFault);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
}

TEST(DressingController, LostPoseHoldsTheMotionAndAbortsWhenLostTooLong) {
  ControllerConfig cfg = FastConfig();
  cfg.motion.pose_abort_s = 3.0;
  Rig rig(cfg);
  bool lost = false;
  rig.set_pose([&](double t) {
    PersonPose p = TestPose(t);
    if (lost) p.valid = false;
    return p;
  });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kDressing, 30.0));
  lost = true;
  rig.RunUntil([] { return false; }, 1.5);
  EXPECT_EQ(rig.controller().state(), ControllerState::kDressing);
  EXPECT_EQ(rig.controller().telemetry().reference_speed_mps, 0.0);  // braked smoothly, holding
  EXPECT_EQ(rig.Count(EventType::kSensorFault), 1);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.First(EventType::kAbortStarted)->As<ev::AbortStarted>()->reason,
            AbortReason::kPoseLost);
}

TEST(DressingController, WaypointsFollowThePersonWhenTheyMove) {
  Rig rig(FastConfig());
  double shift = 0.0;
  rig.set_pose([&](double t) {
    PersonPose p = TestPose(t);
    for (Eigen::Vector3d* k : {&p.hand, &p.wrist, &p.elbow, &p.shoulder}) k->z() += shift;
    return p;
  });
  rig.Begin();
  ASSERT_TRUE(
      rig.RunUntil([&] { return rig.controller().telemetry().last_waypoint == kWrist; }, 30));
  shift = 0.05;  // the person raises the arm 5 cm
  ASSERT_TRUE(
      rig.RunUntil([&] { return rig.controller().telemetry().last_waypoint == kElbow; }, 30));
  const Eigen::Vector3d expected = TestPose(0).elbow + Eigen::Vector3d(0, 0, 0.075 + 0.05);
  EXPECT_LT((rig.controller().WaypointPosition(kElbow) - expected).norm(), 1e-9);
  EXPECT_LT((rig.controller().telemetry().reference_position - expected).norm(), 1e-9);
}

}  // namespace
}  // namespace rad::testing
