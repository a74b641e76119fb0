// LossyBackend on its own: the lost-packet rule, the success rate, reflexes and determinism.
#include "rad/hw/lossy_backend.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "hw_rig.h"

namespace rad::hw::testing {
namespace {

// Ticks the backend with a zero command; returns the Write status of the last tick.
BackendStatus Tick(LossyBackend& b, int n, ArmCommand c = {}) {
  BackendStatus st = BackendStatus::kOk;
  for (int i = 0; i < n; ++i) {
    ArmState s;
    b.Read(&s);
    st = b.Write(c);
  }
  return st;
}

TEST(LossyBackend, StopsAfterTwentyLostInARowNotBefore) {
  FakeArm arm(ControllerConfig{}.motion.q_home);
  FaultPlan plan;
  plan.bursts.push_back({0.010, 19});
  plan.bursts.push_back({0.100, 20});
  LossyBackend b(&arm, plan);
  EXPECT_EQ(Tick(b, 60), BackendStatus::kOk);
  EXPECT_EQ(b.lost_total(), 19u);
  EXPECT_EQ(b.mode(), RobotMode::kMove);
  ArmState s;
  b.Read(&s);
  EXPECT_NEAR(s.control_command_success_rate, 0.81, 1e-12);  // 19 of the last 100 lost
  b.Write({});
  // 100 ms: the second burst. The 20th lost period stops the robot.
  BackendStatus st = BackendStatus::kOk;
  int ticks = 0;
  while (st == BackendStatus::kOk && ticks < 200) {
    b.Read(&s);
    st = b.Write({});
    ++ticks;
  }
  EXPECT_EQ(st, BackendStatus::kStopped);
  EXPECT_EQ(b.mode(), RobotMode::kCommunicationLost);
  EXPECT_EQ(b.longest_loss_run(), 20);
  EXPECT_EQ(b.Read(&s), BackendStatus::kStopped);
  EXPECT_EQ(s.robot_mode, RobotMode::kCommunicationLost);
  EXPECT_NE(b.LastError().find("communication_constraints_violation"), std::string::npos);
  // Error recovery (Start) brings it back.
  b.Start();
  EXPECT_EQ(b.mode(), RobotMode::kMove);
}

TEST(LossyBackend, LostPacketsRepeatTheLastDeliveredCommandButPassTheGripper) {
  FakeArm arm(ControllerConfig{}.motion.q_home);
  FaultPlan plan;
  plan.bursts.push_back({0.002, 3});
  LossyBackend b(&arm, plan);
  ArmCommand push;
  push.tau_J_d[0] = 1.0;
  Tick(b, 2, push);  // delivered: joint 1 accelerates
  ArmCommand grasp;
  grasp.gripper = GripperAction::kGrasp;
  Tick(b, 1, grasp);  // lost: the torque stays, the grasp still reaches the gripper
  EXPECT_FALSE(arm.gripper_open());
  const double q_during_loss = arm.q()[0];
  Tick(b, 2, ArmCommand{});  // still lost: torque 1 N m held
  EXPECT_GT(arm.q()[0], q_during_loss);
  EXPECT_EQ(b.lost_total(), 3u);
}

TEST(LossyBackend, RandomLossIsSeeded) {
  auto run = [](std::uint64_t seed) {
    FakeArm arm(ControllerConfig{}.motion.q_home);
    FaultPlan plan;
    plan.loss_probability = 0.2;
    plan.seed = seed;
    LossyBackend b(&arm, plan);
    Tick(b, 500);
    return b.lost_total();
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  EXPECT_GT(run(7), 50u);
  EXPECT_LT(run(7), 150u);
}

TEST(LossyBackend, ForceReflexAboveItsThreshold) {
  FakeArm arm(ControllerConfig{}.motion.q_home);
  arm.SetForce([](double t, const Eigen::Vector3d&) {
    return Eigen::Vector3d(0, 0, t < 0.05 ? 30.0 : 61.0);
  });
  FaultPlan plan;
  plan.reflex_force_n = 60.0;
  LossyBackend b(&arm, plan);
  EXPECT_EQ(Tick(b, 40), BackendStatus::kOk);  // 30 N: below the reflex
  EXPECT_EQ(b.mode(), RobotMode::kMove);
  Tick(b, 20);
  EXPECT_EQ(b.mode(), RobotMode::kReflex);
  ArmState s;
  EXPECT_EQ(b.Read(&s), BackendStatus::kStopped);
  EXPECT_EQ(s.robot_mode, RobotMode::kReflex);
}

TEST(LossyBackend, RejectsBadPlans) {
  FakeArm arm(ControllerConfig{}.motion.q_home);
  FaultPlan plan;
  plan.loss_probability = 1.5;
  EXPECT_THROW(LossyBackend(&arm, plan), std::invalid_argument);
  plan = {};
  plan.max_consecutive_lost = 0;
  EXPECT_THROW(LossyBackend(&arm, plan), std::invalid_argument);
  EXPECT_THROW(LossyBackend(nullptr, FaultPlan{}), std::invalid_argument);
}

}  // namespace
}  // namespace rad::hw::testing
