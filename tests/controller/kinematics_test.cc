#include "rad/controller/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "rad/common/config_error.h"

namespace rad {
namespace {

const std::string kUrdfPath = std::string(RAD_MODELS_DIR) + "/panda.urdf";

// The manufacturer's modified DH table (a_{i-1}, d_i, alpha_{i-1}), typed in from the data sheet.
struct DhRow {
  double a, d, alpha;
};
constexpr DhRow kDh[8] = {{0, 0.333, 0},
                          {0, 0, -std::numbers::pi / 2},
                          {0, 0.316, std::numbers::pi / 2},
                          {0.0825, 0, std::numbers::pi / 2},
                          {-0.0825, 0.384, -std::numbers::pi / 2},
                          {0, 0, std::numbers::pi / 2},
                          {0.088, 0, std::numbers::pi / 2},
                          {0, 0.107, 0}};
constexpr double kLower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
constexpr double kUpper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};

// Craig's link transform, written out element by element (no Eigen geometry involved).
Eigen::Matrix4d CraigTransform(const DhRow& row, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  Eigen::Matrix4d t;
  t << ct, -st, 0, row.a,                  //
      st * ca, ct * ca, -sa, -sa * row.d,  //
      st * sa, ct * sa, ca, ca * row.d,    //
      0, 0, 0, 1;
  return t;
}

// Flange pose after `joints` DH rows (8 = flange).
Eigen::Matrix4d DhForward(const Vector7d& q, int rows) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < rows; ++i) t = t * CraigTransform(kDh[i], i < 7 ? q[i] : 0.0);
  return t;
}

Vector7d RandomConfiguration(std::mt19937& rng) {
  Vector7d q;
  for (int i = 0; i < 7; ++i)
    q[i] = std::uniform_real_distribution<double>(kLower[i], kUpper[i])(rng);
  return q;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

class KinematicsTest : public ::testing::Test {
 protected:
  PandaKinematics tcp_ = PandaKinematics::FromUrdfFile(kUrdfPath);
  PandaKinematics flange_ = PandaKinematics::FromUrdfFile(kUrdfPath, "panda_link0", "panda_link8");
};

TEST_F(KinematicsTest, FlangeAtZeroConfiguration) {
  const Eigen::Isometry3d flange = flange_.Forward(Vector7d::Zero());
  EXPECT_NEAR(flange.translation().x(), 0.088, 1e-9);
  EXPECT_NEAR(flange.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(flange.translation().z(), 0.926, 1e-9);
  // The alphas add up to pi about x: the flange points straight down.
  const Eigen::Matrix3d down = Eigen::Vector3d(1, -1, -1).asDiagonal();
  EXPECT_TRUE(flange.linear().isApprox(down, 1e-12)) << flange.linear();
}

TEST_F(KinematicsTest, TcpIsFlangeTurnedAndShifted) {
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.rotate(Eigen::AngleAxisd(-std::numbers::pi / 4, Eigen::Vector3d::UnitZ()));
  offset.translate(Eigen::Vector3d(0, 0, 0.1034));

  const Eigen::Isometry3d tcp0 = tcp_.Forward(Vector7d::Zero());
  EXPECT_NEAR(tcp0.translation().x(), 0.088, 1e-9);
  EXPECT_NEAR(tcp0.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(tcp0.translation().z(), 0.926 - 0.1034, 1e-9);

  std::mt19937 rng(7);
  for (int n = 0; n < 20; ++n) {
    const Vector7d q = RandomConfiguration(rng);
    const Eigen::Matrix4d expected = (flange_.Forward(q) * offset).matrix();
    EXPECT_TRUE(tcp_.Forward(q).matrix().isApprox(expected, 1e-12));
  }
}

TEST_F(KinematicsTest, ForwardMatchesIndependentDhAtRandomConfigurations) {
  std::mt19937 rng(2019);
  for (int n = 0; n < 200; ++n) {
    const Vector7d q = RandomConfiguration(rng);
    const Eigen::Matrix4d expected = DhForward(q, 8);
    const Eigen::Matrix4d got = flange_.Forward(q).matrix();
    ASSERT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9) << "q = " << q.transpose();
    // Every intermediate frame, too: the frame after joint i is DH row i's frame.
    for (int joint = 0; joint < 7; ++joint) {
      const Eigen::Matrix4d partial = DhForward(q, joint + 1);
      ASSERT_LT((flange_.ForwardTo(q, joint).matrix() - partial).cwiseAbs().maxCoeff(), 1e-9)
          << "joint " << joint << ", q = " << q.transpose();
    }
    ASSERT_TRUE(flange_.ForwardTo(q, 7).matrix().isApprox(got, 1e-15));
  }
}

TEST_F(KinematicsTest, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(42);
  constexpr double kStep = 1e-6;  // [rad]
  for (int n = 0; n < 50; ++n) {
    const Vector7d q = RandomConfiguration(rng);
    const Matrix67d jacobian = tcp_.Jacobian(q);
    Matrix67d numeric;
    for (int j = 0; j < 7; ++j) {
      Vector7d plus = q, minus = q;
      plus[j] += kStep;
      minus[j] -= kStep;
      const Eigen::Isometry3d tp = tcp_.Forward(plus), tm = tcp_.Forward(minus);
      numeric.col(j).head<3>() = (tp.translation() - tm.translation()) / (2 * kStep);
      // Angular velocity in the base frame: log of the relative rotation, over the step.
      numeric.col(j).tail<3>() =
          RotationVector(tp.linear() * tm.linear().transpose()) / (2 * kStep);
    }
    ASSERT_LT((jacobian - numeric).cwiseAbs().maxCoeff(), 1e-6) << "q = " << q.transpose();
  }
}

TEST_F(KinematicsTest, ForwardAndJacobianAgreeWithSeparateCalls) {
  std::mt19937 rng(3);
  const Vector7d q = RandomConfiguration(rng);
  Eigen::Isometry3d tip;
  Matrix67d jacobian;
  tcp_.ForwardAndJacobian(q, &tip, &jacobian);
  EXPECT_EQ(tip.matrix(), tcp_.Forward(q).matrix());
  EXPECT_EQ(jacobian, tcp_.Jacobian(q));
}

TEST_F(KinematicsTest, LimitsAreThePandaDataSheetFigures) {
  const double velocity[7] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  const double effort[7] = {87, 87, 87, 87, 12, 12, 12};
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(tcp_.lower_limits()[i], kLower[i]) << i;
    EXPECT_DOUBLE_EQ(tcp_.upper_limits()[i], kUpper[i]) << i;
    EXPECT_DOUBLE_EQ(tcp_.velocity_limits()[i], velocity[i]) << i;
    EXPECT_DOUBLE_EQ(tcp_.effort_limits()[i], effort[i]) << i;
  }
}

// Fixed joints before the first revolute joint are folded into its origin, in order.
TEST_F(KinematicsTest, FixedJointsAboveTheBaseAreFolded) {
  std::string urdf = ReadFile(kUrdfPath);
  const std::string mount =
      R"(<link name="world"/><link name="plate"/>)"
      R"(<joint name="table" type="fixed"><parent link="world"/><child link="plate"/>)"
      R"(<origin xyz="0.5 0 0.7" rpy="0 0 1.2"/></joint>)"
      R"(<joint name="mount" type="fixed"><parent link="plate"/><child link="panda_link0"/>)"
      R"(<origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 0.1"/></joint>)";
  urdf.insert(urdf.rfind("</robot>"), mount);
  const PandaKinematics mounted = PandaKinematics::FromUrdfString(urdf, "mounted", "world");

  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translate(Eigen::Vector3d(0.5, 0, 0.7));
  table.rotate(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
  plate.translate(Eigen::Vector3d(0.1, -0.2, 0.3));
  plate.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
               Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  std::mt19937 rng(5);
  const Vector7d q = RandomConfiguration(rng);
  EXPECT_TRUE(
      mounted.Forward(q).matrix().isApprox((table * plate * tcp_.Forward(q)).matrix(), 1e-12));
}

// Axes other than +z are honoured: flipping joint 1's axis mirrors its angle.
TEST_F(KinematicsTest, JointAxisIsReadFromTheFile) {
  std::string urdf = ReadFile(kUrdfPath);
  const std::size_t joint1 = urdf.find(R"(<joint name="panda_joint1")");
  const std::size_t axis = urdf.find(R"(<axis xyz="0 0 1"/>)", joint1);
  ASSERT_NE(axis, std::string::npos);
  urdf.replace(axis, std::string(R"(<axis xyz="0 0 1"/>)").size(), R"(<axis xyz="0 0 -2"/>)");
  const PandaKinematics flipped = PandaKinematics::FromUrdfString(urdf, "flipped");
  std::mt19937 rng(11);
  Vector7d q = RandomConfiguration(rng);
  Vector7d mirrored = q;
  mirrored[0] = -q[0];
  EXPECT_TRUE(flipped.Forward(q).matrix().isApprox(tcp_.Forward(mirrored).matrix(), 1e-12));
}

// Expects a ConfigError from `load` whose message names `source` and contains `detail`.
template <typename Load>
ConfigError ExpectConfigError(Load load, const std::string& source, const std::string& detail) {
  try {
    load();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), source);
    EXPECT_NE(std::string(e.what()).find(source), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(detail), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << source;
  return ConfigError(source, 0, 0, "");
}

TEST(KinematicsErrorTest, MissingFile) {
  const std::string path = std::string(RAD_MODELS_DIR) + "/no_such_robot.urdf";
  ExpectConfigError([&] { (void)PandaKinematics::FromUrdfFile(path); }, path, "cannot open");
}

TEST(KinematicsErrorTest, MalformedXmlFile) {
  const std::string path = ::testing::TempDir() + "/rad_malformed_panda.urdf";
  {
    std::ofstream out(path);
    out << "<robot name=\"panda\"><link name=\"panda_link0\">\n<joint";
  }
  ExpectConfigError([&] { (void)PandaKinematics::FromUrdfFile(path); }, path, "not a valid URDF");
  std::filesystem::remove(path);
}

TEST(KinematicsErrorTest, NotARobot) {
  ExpectConfigError([] { (void)PandaKinematics::FromUrdfString("<html/>", "page.urdf"); },
                    "page.urdf", "not a valid URDF");
}

TEST(KinematicsErrorTest, MissingTipLink) {
  ExpectConfigError(
      [] { (void)PandaKinematics::FromUrdfFile(kUrdfPath, "panda_link0", "panda_gripper"); },
      kUrdfPath, "tip link 'panda_gripper'");
}

TEST(KinematicsErrorTest, MissingBaseLink) {
  ExpectConfigError([] { (void)PandaKinematics::FromUrdfFile(kUrdfPath, "table"); }, kUrdfPath,
                    "base link 'table'");
}

TEST(KinematicsErrorTest, TipNotBelowBase) {
  ExpectConfigError(
      [] { (void)PandaKinematics::FromUrdfFile(kUrdfPath, "panda_link5", "panda_link2"); },
      kUrdfPath, "does not hang below");
}

TEST(KinematicsErrorTest, TooFewJoints) {
  ExpectConfigError(
      [] { (void)PandaKinematics::FromUrdfFile(kUrdfPath, "panda_link0", "panda_link6"); },
      kUrdfPath, "has 6 revolute joints");
}

// 1-based line of the first line of `text` that contains `needle`, 0 if none.
int LineContaining(const std::string& text, const std::string& needle) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find(needle) != std::string::npos) return number;
  }
  return 0;
}

TEST(KinematicsErrorTest, RevoluteJointWithoutLimitsPointsAtItsLine) {
  std::string urdf = ReadFile(kUrdfPath);
  const std::size_t joint2 = urdf.find(R"(<joint name="panda_joint2")");
  const std::size_t limit = urdf.find("<limit", joint2);
  urdf.erase(limit, urdf.find("/>", limit) + 2 - limit);
  const ConfigError e =
      ExpectConfigError([&] { (void)PandaKinematics::FromUrdfString(urdf, "nolimit.urdf"); },
                        "nolimit.urdf", "panda_joint2");
  EXPECT_EQ(e.line(), LineContaining(urdf, R"(<joint name="panda_joint2")"));
  EXPECT_GT(e.line(), 0);
}

TEST(KinematicsErrorTest, PrismaticJointInChainPointsAtItsLine) {
  const ConfigError e = ExpectConfigError(
      [] { (void)PandaKinematics::FromUrdfFile(kUrdfPath, "panda_link0", "panda_leftfinger"); },
      kUrdfPath, "'panda_finger_joint1'");
  const int expected = LineContaining(ReadFile(kUrdfPath), R"(<joint name="panda_finger_joint1")");
  ASSERT_GT(expected, 0);
  EXPECT_EQ(e.line(), expected);
}

}  // namespace
}  // namespace rad
