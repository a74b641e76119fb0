// FaultInjectingBackend on its own: each fault corrupts the reading only while active, the pose
// faults go through its PoseSource, and the emergency stop presses the inner backend's button or,
// without one, stops the backend and reports the user stop from the next reading on.
#include "rad/hw/fault_backend.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hw_rig.h"

namespace rad::hw::testing {
namespace {

using Kind = InjectedFault::Kind;

// Reads and writes a zero command until the backend time passes `t_s`; returns the last reading.
ArmState RunTo(FaultInjectingBackend& b, double t_s, BackendStatus* status = nullptr) {
  ArmState s;
  for (int i = 0; i < 10000; ++i) {
    const BackendStatus st = b.Read(&s);
    if (status != nullptr) *status = st;
    if (s.time_s + 1e-9 >= t_s) break;
    b.Write({});
  }
  return s;
}

struct Rig {
  Rig() : arm(ControllerConfig{}.motion.q_home), pose(TestPose(0.0)) {
    arm.SetForce([](double t, const Eigen::Vector3d&) { return Eigen::Vector3d(1.0, 2.0, t); });
  }
  FakeArm arm;
  FixedPoseSource pose;
};

TEST(FaultInjectingBackend, ForceFaultsHoldOnlyWhileActive) {
  Rig r;
  FaultInjectingBackend b(&r.arm, &r.pose,
                          {{Kind::kForceNan, 0.010, 0.005, 0.0},
                           {Kind::kForceDropout, 0.020, 0.005, 0.0},
                           {Kind::kForceBiasStep, 0.030, 0.005, 7.0},
                           {Kind::kForceInf, 0.040, 0.005, 0.0}});
  EXPECT_TRUE(std::isfinite(RunTo(b, 0.005).O_F_ext_hat_K[0]));
  EXPECT_TRUE(std::isnan(RunTo(b, 0.012).O_F_ext_hat_K[2]));
  EXPECT_TRUE(std::isfinite(RunTo(b, 0.016).O_F_ext_hat_K[2]));
  EXPECT_EQ(RunTo(b, 0.022).O_F_ext_hat_K[1], 0.0);
  const ArmState clean = RunTo(b, 0.029);
  const ArmState biased = RunTo(b, 0.031);
  EXPECT_NEAR(biased.O_F_ext_hat_K[2] - clean.O_F_ext_hat_K[2], 7.0, 0.1);
  EXPECT_NEAR(biased.O_F_ext_hat_K[0], clean.O_F_ext_hat_K[0], 1e-9);  // only along z
  EXPECT_TRUE(std::isinf(RunTo(b, 0.041).O_F_ext_hat_K[0]));
  EXPECT_TRUE(std::isfinite(RunTo(b, 0.050).O_F_ext_hat_K[0]));
}

TEST(FaultInjectingBackend, StuckReadingFreezesAtItsFirstValue) {
  Rig r;
  FaultInjectingBackend b(&r.arm, &r.pose, {{Kind::kForceStuck, 0.010, 0.0, 0.0}});
  const Wrench first = RunTo(b, 0.010).O_F_ext_hat_K;
  const Wrench later = RunTo(b, 0.050).O_F_ext_hat_K;
  EXPECT_EQ(first, later);
}

TEST(FaultInjectingBackend, PoseFaultsGoThroughItsPoseSource) {
  Rig r;
  FaultInjectingBackend b(&r.arm, &r.pose,
                          {{Kind::kPoseLoss, 1.0, 1.0, 0.0}, {Kind::kPoseJump, 3.0, 1.0, 0.05}});
  const PersonPose clean = b.pose_source().Latest(0.5);
  EXPECT_TRUE(clean.valid);
  EXPECT_FALSE(b.pose_source().Latest(1.5).valid);
  const PersonPose jumped = b.pose_source().Latest(3.5);
  EXPECT_TRUE(jumped.valid);
  EXPECT_NEAR(jumped.elbow.y() - clean.elbow.y(), 0.05, 1e-12);
  EXPECT_NEAR(jumped.elbow.x(), clean.elbow.x(), 1e-12);
  EXPECT_NEAR(b.pose_source().Latest(4.5).hand.y(), clean.hand.y(), 1e-12);
}

TEST(FaultInjectingBackend, EmergencyStopPressesTheInnerButtonOnce) {
  Rig r;
  int presses = 0;
  FaultInjectingBackend b(&r.arm, &r.pose, {{Kind::kEmergencyStop, 0.020, 1.0, 0.0}},
                          [&] { ++presses; });
  RunTo(b, 0.019);
  EXPECT_EQ(presses, 0);
  RunTo(b, 0.050);
  EXPECT_EQ(presses, 1);
  EXPECT_TRUE(b.emergency_stop_pressed());
}

TEST(FaultInjectingBackend, WithoutAButtonTheStopIsReportedFromTheNextReading) {
  Rig r;
  FaultInjectingBackend b(&r.arm, &r.pose, {{Kind::kEmergencyStop, 0.020, 1.0, 0.0}});
  BackendStatus st = BackendStatus::kOk;
  ArmState s = RunTo(b, 0.020, &st);
  EXPECT_EQ(st, BackendStatus::kOk);  // this reading was taken before the press
  EXPECT_EQ(s.robot_mode, RobotMode::kMove);
  EXPECT_EQ(b.Write({}), BackendStatus::kStopped);
  EXPECT_EQ(b.Read(&s), BackendStatus::kStopped);
  EXPECT_EQ(s.robot_mode, RobotMode::kUserStopped);
}

}  // namespace
}  // namespace rad::hw::testing
