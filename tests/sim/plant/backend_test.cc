#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "rad/hw/lossy_backend.h"
#include "sim_test_util.h"

namespace rad::sim::testing {
namespace {

class Backend : public MujocoTest {};

double MaxJointChange(const JointVector& a, const JointVector& b) {
  double m = 0.0;
  for (int i = 0; i < 7; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// Zero torque for `seconds`; returns the largest joint excursion from the start [rad].
double HoldWithZeroTorque(SimBackend* sim, double seconds) {
  ArmState s0, s;
  sim->Read(&s0);
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>(seconds / 1e-3); ++k) {
    EXPECT_EQ(sim->Write(ArmCommand{}), BackendStatus::kOk);
    sim->Read(&s);
    worst = std::max(worst, MaxJointChange(s.q, s0.q));
  }
  return worst;
}

TEST_F(Backend, GravityIsCompensatedLikeTheRealRobot) {
  SimConfig c = DefaultConfig();
  c.gripper.start_grasped = false;  // nothing but the robot's own weight
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  EXPECT_LT(HoldWithZeroTorque(&sim, 2.0), 2e-3);

  c.robot.gravity_compensation = false;
  SimBackend falling(c);
  falling.Configure();
  falling.Start();
  EXPECT_GT(HoldWithZeroTorque(&falling, 0.5), 0.05);
}

TEST_F(Backend, StateIsFilledLikeLibfranka) {
  SimBackend sim(DefaultConfig());
  sim.Configure();
  ArmState s;
  EXPECT_EQ(sim.Read(&s), BackendStatus::kStopped);  // not started: brakes on
  EXPECT_EQ(s.robot_mode, RobotMode::kIdle);
  sim.Start();
  ASSERT_EQ(sim.Write(ArmCommand{}), BackendStatus::kOk);
  ASSERT_EQ(sim.Read(&s), BackendStatus::kOk);
  EXPECT_EQ(s.robot_mode, RobotMode::kMove);
  EXPECT_NEAR(s.time_s, 1e-3, 1e-12);
  const Eigen::Isometry3d fk = DhTcp(s.q);
  const Eigen::Map<const Eigen::Matrix4d> t(s.O_T_EE.data());
  EXPECT_LT((t.block<3, 1>(0, 3) - fk.translation()).norm(), 1e-9);
  EXPECT_LT((t.block<3, 3>(0, 0) - fk.linear()).norm(), 1e-9);
  EXPECT_TRUE(s.gripper_grasped);
  EXPECT_NEAR(s.gripper_width_m, sim.config().gripper.closed_width_m, 2e-3);
  // At rest with zero command the measured torque is the gravity the robot carries.
  for (int j = 0; j < 7; ++j) EXPECT_LT(std::abs(s.coriolis[j]), 1e-2) << j;
  EXPECT_GT(std::abs(s.tau_J[1]), 1.0);
  // The sleeve's weight hangs on the hand: a small downward force, no more.
  EXPECT_LT(ForceNorm(sim.TrueExternalWrench()), 3.0);
  EXPECT_DOUBLE_EQ(sim.ControlPeriod(), 1e-3);
}

TEST_F(Backend, GripperReleasesAndRegraspsTheCuff) {
  SimBackend sim(DefaultConfig());
  sim.Configure();
  sim.Start();
  PathDriver hold = MakeDressingDriver(sim, 0.0);
  ArmState s;
  EXPECT_LT((sim.CuffPosition() - sim.TcpPosition()).norm(), 3e-3);
  ArmCommand open;
  sim.Read(&s);
  open = hold.Command(s);
  open.gripper = GripperAction::kOpen;
  sim.Write(open);
  sim.Read(&s);
  EXPECT_FALSE(s.gripper_grasped);
  ArmCommand grasp = hold.Command(s);
  grasp.gripper = GripperAction::kGrasp;  // the cuff has not moved yet: it is caught again
  sim.Write(grasp);
  sim.Read(&s);
  EXPECT_TRUE(s.gripper_grasped);
  open.gripper = GripperAction::kOpen;
  for (int k = 0; k < 800; ++k) {
    sim.Read(&s);
    ArmCommand cmd = hold.Command(s);
    cmd.gripper = GripperAction::kOpen;
    sim.Write(cmd);
  }
  sim.Read(&s);
  EXPECT_FALSE(s.gripper_grasped);
  EXPECT_NEAR(s.gripper_width_m, sim.config().gripper.open_width_m, 2e-3);
  EXPECT_GT((sim.CuffPosition() - sim.TcpPosition()).norm(), 0.02);  // the sleeve dropped
  ArmCommand late = hold.Command(s);
  late.gripper = GripperAction::kGrasp;
  sim.Write(late);
  sim.Read(&s);
  EXPECT_FALSE(s.gripper_grasped);  // too far from the fingers
}

// Fabric caught on a robot link pulls on the robot like any environment: the pull is an applied
// force, not a constraint force, and must still appear in the external torque estimate.
TEST_F(Backend, RobotAnchoredSnagPullAppearsInTheWrenchEstimate) {
  constexpr double kTurnNm = 2.0;
  SimConfig c = DefaultConfig();
  SnagConfig snag;
  snag.kind = SnagKind::kFabricCaught;
  snag.ring = 1;
  snag.anchor = SnagAnchor::kRobot;
  snag.trigger_time_s = -1.0;
  snag.trigger_progress = -1.0;
  snag.stiffness_n_per_m = 1500.0;
  snag.damping_ns_per_m = 0.0;
  snag.slack_m = 0.0;
  snag.release = SnagRelease::kNever;
  c.snags = {snag};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  sim.TriggerSnag(0);
  ArmCommand turn;
  turn.tau_J_d[5] = kTurnNm;  // joint 6 takes the held cuff away from link 4
  ArmState s;
  for (int k = 0; k < 3000 && sim.Snag(0).tension_n < 8.0; ++k) {
    sim.Read(&s);
    turn.tau_J_d[5] = kTurnNm - 2.0 * s.dq[5];  // slowly: damped [N m]
    ASSERT_EQ(sim.Write(turn), BackendStatus::kOk);
  }
  ASSERT_EQ(sim.Write(ArmCommand{}), BackendStatus::kOk);
  sim.Read(&s);
  const double tension = sim.Snag(0).tension_n;
  ASSERT_GT(tension, 5.0);

  // Expected: the constraint forces (the weld to the cuff) plus J(link 4 at the anchor)^T times
  // the pull toward the ring.
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  const int site = mj_name2id(m, mjOBJ_SITE, "snag0_anchor");
  const int link4 = mj_name2id(m, mjOBJ_BODY, "panda_link4");
  const Eigen::Map<const Eigen::Vector3d> anchor(d->site_xpos + 3 * site);
  const double rc = LayoutSleeve(c.sleeve).EdgeRadius(1);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> ring_r(
      d->xmat + 9 * mj_name2id(m, mjOBJ_BODY, "sleeve1"));
  const Eigen::Vector3d ring_point = sim.RingPosition(1) + ring_r * Eigen::Vector3d(0, 0, rc);
  const Eigen::Vector3d pull = tension * (ring_point - anchor).normalized();
  std::vector<mjtNum> jacp(3 * m->nv);
  mj_jac(m, d, jacp.data(), nullptr, anchor.data(), link4);
  for (int j = 0; j < 4; ++j) {
    const int dof =
        m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, ("panda_joint" + std::to_string(j + 1)).c_str())];
    double expected = d->qfrc_constraint[dof];
    for (int r = 0; r < 3; ++r) expected += jacp[r * m->nv + dof] * pull[r];
    EXPECT_NEAR(sim.TrueExternalTorque()[j], expected, 0.1 * std::abs(expected) + 0.1)
        << "joint " << j + 1;
  }
}

TEST_F(Backend, EmergencyStopBrakesTheArm) {
  SimBackend sim(DefaultConfig());
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, 0.08);
  ArmState s;
  for (int k = 0; k < 1000; ++k) {
    sim.Read(&s);
    ASSERT_EQ(sim.Write(drv.Command(s)), BackendStatus::kOk);
  }
  sim.PressEmergencyStop();
  ArmState at_stop;
  EXPECT_EQ(sim.Read(&at_stop), BackendStatus::kStopped);
  EXPECT_EQ(at_stop.robot_mode, RobotMode::kUserStopped);
  for (int k = 0; k < 1000; ++k) {
    sim.Read(&s);
    ArmCommand push = drv.Command(s);
    push.tau_J_d[0] = 40.0;  // ignored while braked
    EXPECT_EQ(sim.Write(push), BackendStatus::kStopped);
  }
  sim.Read(&s);
  EXPECT_LT(MaxJointChange(s.q, at_stop.q), 0.01);
  EXPECT_THROW(sim.Start(), BackendError);
  sim.ReleaseEmergencyStop();
  sim.Start();
  EXPECT_EQ(sim.Write(drv.Command(s)), BackendStatus::kOk);
}

// The simulator has no reflex of its own: the robot's model in front of it (the one every loop
// of the runner adds when force_sensor.reflex_enabled is set) stops it above the threshold.
TEST_F(Backend, RobotModelsReflexStopsTheSimulatorAboveTheCollisionThreshold) {
  SimConfig c = DefaultConfig();
  SnagConfig tug;
  tug.kind = SnagKind::kDirectForce;
  tug.ring = 1;
  tug.trigger_time_s = 0.2;
  tug.trigger_progress = -1;
  tug.profile_s_n = {{0.0, 0.0}, {0.3, 25.0}, {1.0, 25.0}};
  tug.direction = {0, 0, -1};
  c.snags = {tug};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  hw::FaultPlan plan;
  plan.reflex_force_n = 10.0;
  hw::LossyBackend robot(&sim, plan);
  PathDriver hold = MakeDressingDriver(sim, 0.0);
  ArmState s;
  BackendStatus status = BackendStatus::kOk;
  int k = 0;
  for (; k < 1500 && status == BackendStatus::kOk; ++k) {
    status = robot.Read(&s);
    if (status == BackendStatus::kOk) status = robot.Write(hold.Command(s));
  }
  EXPECT_EQ(status, BackendStatus::kStopped);
  EXPECT_EQ(robot.Read(&s), BackendStatus::kStopped);
  EXPECT_EQ(s.robot_mode, RobotMode::kReflex);
  EXPECT_GT(ForceNorm(s.O_F_ext_hat_K), 10.0);
  EXPECT_LT(k, 700);  // fired on the way up to 25 N, before 0.2 s + 0.3 s of ramp
  // Alone, the simulator keeps pushing through the same tug.
  SimBackend alone(c);
  alone.Configure();
  alone.Start();
  PathDriver hold_alone = MakeDressingDriver(alone, 0.0);
  for (k = 0; k < 700; ++k) {
    alone.Read(&s);
    ASSERT_EQ(alone.Write(hold_alone.Command(s)), BackendStatus::kOk);
  }
  EXPECT_EQ(s.robot_mode, RobotMode::kMove);
}

TEST_F(Backend, BadCallsFaultInsteadOfThrowing) {
  SimBackend sim(DefaultConfig());
  ArmState s;
  EXPECT_EQ(sim.Read(&s), BackendStatus::kFault);
  EXPECT_EQ(sim.Write(ArmCommand{}), BackendStatus::kFault);
  EXPECT_THROW(sim.Start(), BackendError);
  sim.Configure();
  sim.Start();
  ArmCommand bad;
  bad.tau_J_d[3] = std::nan("");
  EXPECT_EQ(sim.Write(bad), BackendStatus::kFault);
  EXPECT_NE(sim.LastError().find("joint 4"), std::string::npos);
  sim.Stop();
  sim.Stop();  // safe twice
}

TEST_F(Backend, ConfigureReportsAnUnreachableLayout) {
  SimConfig c = DefaultConfig();
  c.person.shoulder_in_base_m = {1.6, 0.0, 0.2};
  SimBackend sim(c);
  EXPECT_THROW(sim.Configure(), BackendError);
}

}  // namespace
}  // namespace rad::sim::testing

namespace rad::sim::testing {
namespace {

TEST_F(Backend, PersonMotionIsSeenOnlyThroughThePoseStream) {
  SimConfig c = DefaultConfig();
  c.pose_sensor.noise_std_m = 0.0;
  c.pose_sensor.dropout_probability = 0.0;
  c.motions = {PersonMotionConfig{"elbow_flexion", 0.5, 0.2, 0.4}};  // a sudden flexion
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver hold = MakeDressingDriver(sim, 0.0);
  const Eigen::Vector3d wrist0 = sim.TrueKeypoints().wrist;
  ArmState s;
  double seen_at = -1.0, moved_at = -1.0;
  for (int k = 0; k < 1500; ++k) {
    sim.Read(&s);
    sim.Write(hold.Command(s));
    const double t = sim.time_s();
    if (moved_at < 0 && (sim.TrueKeypoints().wrist - wrist0).norm() > 0.02) moved_at = t;
    const PersonPose p = sim.pose_source().Latest(t);
    if (seen_at < 0 && p.valid && (p.wrist - wrist0).norm() > 0.02) seen_at = t;
  }
  ASSERT_GT(moved_at, 0.5) << "wrist moved " << (sim.TrueKeypoints().wrist - wrist0).norm();
  ASSERT_GT(seen_at, 0.0);
  // The camera reports it a latency (plus up to one frame) later.
  EXPECT_GE(seen_at - moved_at, c.pose_sensor.latency_s - 1e-3);
  EXPECT_LE(seen_at - moved_at, c.pose_sensor.latency_s + 1.0 / c.pose_sensor.rate_hz + 2e-3);
  // A free flexion of 0.4 rad would swing the wrist by forearm * 0.4 = 0.10 m; the sleeve held
  // by the robot around the hand resists part of it.
  const double moved = (sim.TrueKeypoints().wrist - wrist0).norm();
  EXPECT_GT(moved, 0.04);
  EXPECT_LT(moved, c.person.forearm_length_m * 0.4 + 0.01);
}

}  // namespace
// A misalignment toward the thumb: every keypoint the camera reports is off by the set distance
// along the hand's thumb side (+z of the person's hand at the start), on top of the noise.
TEST_F(Backend, PoseErrorTowardTheThumb) {
  SimConfig c = DefaultConfig();
  c.pose_sensor.noise_std_m = 0.0;
  c.pose_sensor.dropout_probability = 0.0;
  c.pose_sensor.bias_toward_thumb_m = 0.04;
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver hold = MakeDressingDriver(sim, 0.0);
  ArmState s;
  for (int k = 0; k < 300; ++k) {
    sim.Read(&s);
    sim.Write(hold.Command(s));
  }
  const PersonPose p = sim.pose_source().Latest(sim.time_s());
  ASSERT_TRUE(p.valid);
  const mjModel* m = sim.model();
  const int hand = mj_name2id(m, mjOBJ_BODY, "person_hand");
  const double* r = sim.data()->xmat + 9 * hand;
  const Eigen::Vector3d thumb(r[2], r[5], r[8]);
  const Eigen::Vector3d error = p.hand - sim.TrueKeypoints().hand;
  EXPECT_NEAR(error.norm(), 0.04, 0.004);
  EXPECT_GT(error.normalized().dot(thumb), 0.95);
}

}  // namespace rad::sim::testing
