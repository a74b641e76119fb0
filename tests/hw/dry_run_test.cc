// The dry run: IK, reachable and unreachable poses, bad thresholds, and the pose file.
#include "rad/hw/dry_run.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "hw_rig.h"
#include "rad/common/config_error.h"

namespace rad::hw::testing {
namespace {

const DryRunCheck* Find(const DryRunReport& r, const std::string& name) {
  for (const DryRunCheck& c : r.checks) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

DryRunInput DefaultInput() {
  DryRunInput in;
  in.pose = TestPose(0.0);
  return in;
}

TEST(SolveIk, RecoversAKnownPose) {
  const PandaKinematics& kin = TestKinematics();
  Vector7d q;
  q << 0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.5;
  const Eigen::Isometry3d goal = kin.Forward(q);
  const IkResult r = SolveIk(kin, goal, ToVector(ControllerConfig{}.motion.q_home));
  ASSERT_TRUE(r.converged) << r.position_error_m << " m, " << r.orientation_error_rad << " rad";
  const Eigen::Isometry3d got = kin.Forward(r.q);
  EXPECT_LT((got.translation() - goal.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(got.rotation() * goal.rotation().transpose()).angle(), 1e-2);
}

TEST(SolveIk, FailsOutOfReachAndStaysInsideTheLimits) {
  const PandaKinematics& kin = TestKinematics();
  Eigen::Isometry3d goal = kin.Forward(ToVector(ControllerConfig{}.motion.q_home));
  goal.translation() = Eigen::Vector3d(1.6, 0.0, 0.4);  // beyond the Panda's ~0.855 m reach
  const IkResult r = SolveIk(kin, goal, ToVector(ControllerConfig{}.motion.q_home));
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.position_error_m, 0.5);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_GE(r.q[j], kin.lower_limits()[j]);
    EXPECT_LE(r.q[j], kin.upper_limits()[j]);
  }
}

TEST(DryRun, DefaultsPassForTheReferencePose) {
  const DryRunReport r = DryRun(DefaultInput(), TestKinematics());
  std::cout << FormatReport(r);
  EXPECT_TRUE(r.ok());
  // Home, four waypoints, points in between, and four safe poses.
  EXPECT_GT(r.points.size(), 9u);
  int waypoints = 0;
  for (const PathPoint& p : r.points) {
    EXPECT_TRUE(p.reachable) << p.label;
    waypoints += p.label == "HAND" || p.label == "LWRS" || p.label == "LELB" || p.label == "LSHO";
  }
  EXPECT_EQ(waypoints, 4);
}

TEST(DryRun, UnreachablePoseIsReportedWithThePoint) {
  DryRunInput in = DefaultInput();
  const Eigen::Vector3d shift(0.9, 0.0, 0.0);  // the person sits 0.9 m further away
  in.pose.hand += shift;
  in.pose.wrist += shift;
  in.pose.elbow += shift;
  in.pose.shoulder += shift;
  const DryRunReport r = DryRun(in, TestKinematics());
  EXPECT_FALSE(r.ok());
  const DryRunCheck* c = Find(r, "reachability");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->ok);
  EXPECT_NE(c->detail.find("unreachable"), std::string::npos) << c->detail;
  EXPECT_NE(FormatReport(r).find("NO"), std::string::npos);
  // The thresholds are not to blame.
  EXPECT_TRUE(Find(r, "reflex force above the hazardous threshold")->ok);
}

TEST(DryRun, ReflexForceBelowTheHazardousThresholdFails) {
  DryRunInput in = DefaultInput();
  in.robot.collision.upper_force = {40, 40, 40, 30, 30, 30};  // 35 N + 10 N margin > 40 N
  const DryRunReport r = DryRun(in, TestKinematics());
  EXPECT_FALSE(r.ok());
  const DryRunCheck* c = Find(r, "reflex force above the hazardous threshold");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->ok);
  EXPECT_NE(c->detail.find("40.00 N"), std::string::npos) << c->detail;
  EXPECT_TRUE(Find(r, "reachability")->ok);
}

TEST(DryRun, OtherBadThresholdsFail) {
  {
    DryRunInput in = DefaultInput();
    in.robot.collision.upper_force = {200, 200, 200, 30, 30, 30};
    EXPECT_FALSE(Find(DryRun(in, TestKinematics()), "reflex force below injury limits")->ok);
  }
  {
    DryRunInput in = DefaultInput();
    in.robot.collision.lower_torque_nm[3] = 90.0;  // above its upper threshold of 72 N m
    EXPECT_FALSE(
        Find(DryRun(in, TestKinematics()), "contact thresholds below reflex thresholds")->ok);
  }
  {
    DryRunInput in = DefaultInput();
    in.robot.collision.upper_torque_nm = {5, 5, 5, 5, 5, 5, 5};  // a hazardous force trips these
    in.robot.collision.lower_torque_nm = {5, 5, 5, 5, 5, 5, 5};
    EXPECT_FALSE(Find(DryRun(in, TestKinematics()), "reflex torque above the hazardous load")->ok);
  }
  {
    DryRunInput in = DefaultInput();
    in.controller.force.hazardous_n = 10.0;  // below the potential band's 15 N
    const DryRunReport r = DryRun(in, TestKinematics());
    EXPECT_FALSE(Find(r, "controller configuration")->ok);
    EXPECT_FALSE(Find(r, "force bands")->ok);
    EXPECT_FALSE(Find(r, "reachability")->ok);  // not checked with a broken configuration
  }
}

TEST(DryRun, ImplausibleKeypointsFail) {
  DryRunInput in = DefaultInput();
  in.pose.elbow = in.pose.wrist + Eigen::Vector3d(0.0, 0.01, 0.0);  // a 1 cm forearm
  EXPECT_FALSE(Find(DryRun(in, TestKinematics()), "person keypoints")->ok);
}

TEST(PersonPoseFile, ShippedPoseLoadsAndBadFilesNameTheLine) {
  const PersonPose p = LoadPersonPose(RAD_SOURCE_DIR "/hw/config/seated_pose.yaml");
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.wrist.y(), 0.20, 1e-12);
  const std::string bad = std::string(RAD_BINARY_DIR) + "/hw_test_bad_pose.yaml";
  {
    std::ofstream out(bad);
    out << "hand: [0.5, 0.29, 0.35]\nwrist: [0.5, 0.2]\nelbow: [0.5, -0.06, 0.35]\n"
           "shoulder: [0.5, -0.36, 0.4]\n";
  }
  try {
    LoadPersonPose(bad);
    FAIL() << "a two-element wrist was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
  }
}

TEST(FrankaOptionsFile, ShippedSettingsLoadAndRoundTrip) {
  const FrankaOptions o = LoadFrankaOptions(RAD_SOURCE_DIR "/hw/config/franka.yaml");
  EXPECT_GT(o.collision.upper_force[0], ControllerConfig{}.force.hazardous_n);
  YAML::Node node = ToYaml(o);
  YamlMap map(node, "<round trip>");
  const FrankaOptions back = ParseFrankaOptions(map);
  EXPECT_EQ(back.collision.upper_torque_nm, o.collision.upper_torque_nm);
  EXPECT_EQ(back.gripper.grasp_force_n, o.gripper.grasp_force_n);
  YAML::Node unknown = YAML::Load("collision_behavior: {upper_forces: [1, 2, 3, 4, 5, 6]}");
  YamlMap bad(unknown, "<unknown key>");
  EXPECT_THROW(ParseFrankaOptions(bad), ConfigError);
}

}  // namespace
}  // namespace rad::hw::testing
