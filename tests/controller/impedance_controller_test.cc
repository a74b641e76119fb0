#include "rad/controller/impedance_controller.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "counting_new.h"
#include "rad/controller/kinematics.h"

namespace rad {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;
constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.001;  // 1 kHz tick [s]

const PandaKinematics& Panda() {
  static const PandaKinematics kKinematics =
      PandaKinematics::FromUrdfFile(std::string(RAD_MODELS_DIR) + "/panda.urdf");
  return kKinematics;
}

// The Panda's ready pose [rad].
Vector7d Ready() {
  Vector7d q;
  q << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
  return q;
}

// A configuration away from singularities: the ready pose plus a seeded perturbation.
Vector7d NearReady(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> wobble(-0.3, 0.3);
  Vector7d q = Ready();
  for (int i = 0; i < 7; ++i) q[i] += wobble(rng);
  return q;
}

Vector7d RandomVector(unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector7d v;
  for (int i = 0; i < 7; ++i) v[i] = u(rng);
  return v;
}

// The arm at `q` with its tip pose and Jacobian.
struct Arm {
  Vector7d q;
  Eigen::Isometry3d tip;
  Matrix67d jacobian;
};
Arm ArmAt(const Vector7d& q) {
  Arm arm{q, Eigen::Isometry3d::Identity(), Matrix67d::Zero()};
  Panda().ForwardAndJacobian(q, &arm.tip, &arm.jacobian);
  return arm;
}

// A target displaced from `tip` by `dp` [m] and turned by `angle` [rad] about `axis`.
CartesianTarget Displaced(const Eigen::Isometry3d& tip, const Eigen::Vector3d& dp, double angle,
                          const Eigen::Vector3d& axis) {
  CartesianTarget target;
  target.position = tip.translation() + dp;
  target.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()) * tip.linear());
  return target;
}

ImpedanceConfig NoNullspace() {
  ImpedanceConfig config;
  config.nullspace_stiffness_nm_per_rad = 0.0;
  config.nullspace_damping_nms_per_rad = 0.0;
  return config;
}

// Unweighted nullspace projector built with a different decomposition from the controller's.
Matrix7d ReferenceProjector(const Matrix67d& jacobian) {
  const Eigen::MatrixXd jt = jacobian.transpose();
  const Eigen::MatrixXd pinv_jt = jt.completeOrthogonalDecomposition().pseudoInverse();  // 6x7
  return Matrix7d::Identity() - jt * pinv_jt;
}

TEST(ImpedanceLawTest, StiffnessTermMatchesHandComputation) {
  const ImpedanceConfig config = NoNullspace();
  const CartesianImpedanceController controller(config);
  const Arm arm = ArmAt(NearReady(1));
  const Eigen::Vector3d dp(0.02, -0.01, 0.03);
  const CartesianTarget target = Displaced(arm.tip, dp, 0.2, Eigen::Vector3d(1, 2, -1));

  const Vector7d zero = Vector7d::Zero();
  const Vector7d law = controller.Law(0.0, arm.q, zero, arm.tip, arm.jacobian, zero, target, zero);

  Vector6d wrench;
  wrench.head<3>() = 600.0 * dp;
  wrench.tail<3>() = 30.0 * 0.2 * Eigen::Vector3d(1, 2, -1).normalized();
  const Vector7d expected = arm.jacobian.transpose() * wrench;
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(law[i], expected[i], 1e-12) << i;
}

TEST(ImpedanceLawTest, DampingTermIsCriticalPerAxis) {
  ImpedanceConfig config = NoNullspace();
  config.damping_ratio = 0.7;
  const CartesianImpedanceController controller(config);
  const Arm arm = ArmAt(NearReady(2));
  CartesianTarget at_tip;
  at_tip.position = arm.tip.translation();
  at_tip.orientation = Eigen::Quaterniond(arm.tip.linear());
  const Vector7d dq = RandomVector(3, 0.5);
  const Vector7d zero = Vector7d::Zero();

  const Vector7d law = controller.Law(0.0, arm.q, dq, arm.tip, arm.jacobian, zero, at_tip, zero);

  Vector6d damping;
  damping << Eigen::Vector3d::Constant(2 * 0.7 * std::sqrt(600.0)),
      Eigen::Vector3d::Constant(2 * 0.7 * std::sqrt(30.0));
  const Vector7d expected = -arm.jacobian.transpose() * damping.asDiagonal() * arm.jacobian * dq;
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(law[i], expected[i], 1e-12) << i;
}

TEST(ImpedanceLawTest, CoriolisIsAddedAsGiven) {
  const CartesianImpedanceController controller;
  const Arm arm = ArmAt(NearReady(4));
  const CartesianTarget target = Displaced(arm.tip, {0.01, 0, 0}, 0.1, Eigen::Vector3d::UnitZ());
  const Vector7d dq = RandomVector(5, 0.3), q_ns = NearReady(6), coriolis = RandomVector(7, 2.0);
  const Vector7d with =
      controller.Law(0.0, arm.q, dq, arm.tip, arm.jacobian, coriolis, target, q_ns);
  const Vector7d without =
      controller.Law(0.0, arm.q, dq, arm.tip, arm.jacobian, Vector7d::Zero(), target, q_ns);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(with[i] - without[i], coriolis[i], 1e-12) << i;
}

// The nullspace part of the law at `arm`: the law with K_ns [N m/rad] and D_ns [N m s/rad]
// minus the law without them.
Vector7d NullspaceTerm(double k_ns, double d_ns, const Arm& arm, const Vector7d& dq,
                       const CartesianTarget& target, const Vector7d& q_ns) {
  ImpedanceConfig config;
  config.nullspace_stiffness_nm_per_rad = k_ns;
  config.nullspace_damping_nms_per_rad = d_ns;
  const Vector7d zero = Vector7d::Zero();
  return CartesianImpedanceController(config).Law(0.0, arm.q, dq, arm.tip, arm.jacobian, zero,
                                                  target, q_ns) -
         CartesianImpedanceController(NoNullspace())
             .Law(0.0, arm.q, dq, arm.tip, arm.jacobian, zero, target, q_ns);
}

TEST(ImpedanceLawTest, NullspaceTermIsProjectedPostureAndExertsNoTaskForce) {
  for (unsigned seed = 10; seed < 30; ++seed) {
    const Arm arm = ArmAt(NearReady(seed));
    const CartesianTarget target = Displaced(arm.tip, {0.01, 0.02, 0}, 0.1, {0, 1, 0});
    const Vector7d dq = RandomVector(seed + 100, 0.5), q_ns = NearReady(seed + 200);
    const Vector7d nullspace = NullspaceTerm(10.0, 3.0, arm, dq, target, q_ns);

    const Vector7d posture = 10.0 * (q_ns - arm.q) - 3.0 * dq;
    const Vector7d expected = ReferenceProjector(arm.jacobian) * posture;
    ASSERT_LT((nullspace - expected).cwiseAbs().maxCoeff(), 1e-10) << "seed " << seed;
    // Force at the end effector that this torque balances: F = J^{+T} tau.
    const Eigen::MatrixXd pinv_jt =
        Eigen::MatrixXd(arm.jacobian.transpose()).completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::VectorXd force = pinv_jt * nullspace;
    ASSERT_LT(force.cwiseAbs().maxCoeff(), 1e-9) << "seed " << seed;
    ASSERT_GT(nullspace.norm(), 1e-3) << "the posture term should not vanish here";
  }
}

// The damped nullspace torque of the controller's documentation, built from an SVD of J: each
// singular value sigma below 0.02 gets damping 0.02^2 (1 - (sigma / 0.02)^2) added to sigma^2.
Vector7d ReferenceDampedNullspace(const Matrix67d& jacobian, const Vector7d& posture) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(jacobian), Eigen::ComputeFullU);
  const Eigen::VectorXd& sigma = svd.singularValues();  // 6 values
  Eigen::VectorXd inverse(6);
  for (int i = 0; i < 6; ++i) {
    const double r = sigma[i] / 0.02;
    const double damping_sq = r < 1.0 ? 0.02 * 0.02 * (1.0 - r * r) : 0.0;
    inverse[i] = 1.0 / (sigma[i] * sigma[i] + damping_sq);
  }
  const Eigen::MatrixXd& u = svd.matrixU();
  const Eigen::VectorXd task = u * inverse.asDiagonal() * u.transpose() * (jacobian * posture);
  return posture - jacobian.transpose() * task;
}

// From the ready pose straight into the stretched-out arm (q = 0, several singular values at
// zero): far, inside the band and exactly singular. The fast and slow paths of the controller
// must agree with the reference all the way, so the switch between them is invisible.
TEST(ImpedanceLawTest, NullspaceTermIsDampedSmoothlyIntoASingularity) {
  const Vector7d q_ns = NearReady(7);
  const Vector7d zero = Vector7d::Zero();
  int damped = 0, exact = 0;
  Vector7d previous = Vector7d::Zero();
  for (int n = 0; n <= 400; ++n) {
    const double t = n / 400.0;
    const Arm arm = ArmAt((1.0 - t) * Ready());
    const CartesianTarget target = Displaced(arm.tip, {0, 0, 0}, 0.0, {0, 0, 1});
    const Vector7d nullspace = NullspaceTerm(10.0, 0.0, arm, zero, target, q_ns);
    const Vector7d expected = ReferenceDampedNullspace(arm.jacobian, 10.0 * (q_ns - arm.q));
    ASSERT_TRUE(nullspace.allFinite()) << "t " << t;
    ASSERT_LT((nullspace - expected).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + expected.norm()))
        << "t " << t;
    const double sigma_min =
        Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(arm.jacobian)).singularValues()[5];
    (sigma_min < 0.02 ? damped : exact) += 1;
    // Bounded even at the singularity: the posture torque is 10 N m/rad times at most ~5 rad.
    ASSERT_LT(nullspace.norm(), 200.0) << "t " << t;
    if (n > 0) {
      ASSERT_LT((nullspace - previous).norm(), 5.0) << "a jump at t " << t;
    }
    previous = nullspace;
  }
  EXPECT_GT(damped, 0) << "the sweep should reach the damping band";
  EXPECT_GT(exact, 0);
}

// With J = [I 0], the first six torques are the task wrench itself.
class OrientationErrorTest : public ::testing::Test {
 protected:
  Eigen::Vector3d RotationalWrench(const Eigen::Quaterniond& current,
                                   const Eigen::Quaterniond& reference) const {
    Matrix67d jacobian = Matrix67d::Zero();
    jacobian.leftCols<6>().setIdentity();
    Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
    tip.linear() = current.toRotationMatrix();
    CartesianTarget target;
    target.position = tip.translation();
    target.orientation = reference;
    const Vector7d zero = Vector7d::Zero();
    const Vector7d law = controller_.Law(0.0, zero, zero, tip, jacobian, zero, target, zero);
    return law.segment<3>(3) / 30.0;  // divide out K_rot [N m/rad]
  }
  CartesianImpedanceController controller_{NoNullspace()};
};

TEST_F(OrientationErrorTest, IsTheRotationVectorTheShortestWayRound) {
  const Eigen::Quaterniond current(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -1, 0.5).normalized();
  for (double angle : {1e-9, 0.3, 2.0, kPi - 0.01}) {
    const Eigen::Quaterniond reference(Eigen::AngleAxisd(angle, axis) * current);
    const Eigen::Vector3d e = RotationalWrench(current, reference);
    EXPECT_LT((e - angle * axis).norm(), 1e-12 + 1e-12 * angle) << angle;
    // Same rotation, other sign of the quaternion.
    Eigen::Quaterniond flipped = reference;
    flipped.coeffs() = -flipped.coeffs();
    EXPECT_LT((RotationalWrench(current, flipped) - e).norm(), 1e-12) << angle;
  }
  // Past pi the short way is the other way round.
  const Eigen::Quaterniond beyond(Eigen::AngleAxisd(kPi + 0.2, axis) * current);
  EXPECT_LT((RotationalWrench(current, beyond) + (kPi - 0.2) * axis).norm(), 1e-12);
}

TEST_F(OrientationErrorTest, IsBoundedByPi) {
  for (int n = 0; n < 500; ++n) {
    const Eigen::Quaterniond a = Eigen::Quaterniond::UnitRandom();
    const Eigen::Quaterniond b = Eigen::Quaterniond::UnitRandom();
    const Eigen::Vector3d e = RotationalWrench(a, b);
    ASSERT_LE(e.norm(), kPi + 1e-12);
    // The shortest angle between the two orientations.
    const double shortest = 2.0 * std::acos(std::min(1.0, std::abs((b * a.conjugate()).w())));
    ASSERT_NEAR(e.norm(), shortest, 1e-9);
  }
}

// Drives Compute over `ticks` ticks from `start_s`, returning the largest per-tick change [N m].
struct TickStats {
  double max_step = 0.0;
  Vector7d last = Vector7d::Zero();
};
TickStats RunTicks(CartesianImpedanceController& controller, const Arm& arm,
                   const CartesianTarget& target, double start_s, int ticks, double dt,
                   Vector7d previous) {
  TickStats stats;
  const Vector7d zero = Vector7d::Zero();
  for (int n = 0; n < ticks; ++n) {
    const Vector7d tau = ToVector(controller.Compute(start_s + n * dt, arm.q, zero, arm.tip,
                                                     arm.jacobian, zero, target, arm.q));
    stats.max_step = std::max(stats.max_step, (tau - previous).cwiseAbs().maxCoeff());
    previous = tau;
  }
  stats.last = previous;
  return stats;
}

TEST(ImpedanceLimitTest, TargetStepChangesTorqueAtMostOneNewtonMetrePerMillisecond) {
  CartesianImpedanceController controller;
  const Arm arm = ArmAt(NearReady(40));
  const CartesianTarget step = Displaced(arm.tip, {0.03, -0.03, 0.03}, 0.2, {1, 0, 0});
  const TickStats stats = RunTicks(controller, arm, step, 0.0, 300, kDt, Vector7d::Zero());
  EXPECT_LE(stats.max_step, 1.0 + 1e-12);
  EXPECT_GT(stats.max_step, 1.0 - 1e-9) << "the step should be large enough to hit the limit";
  // Once caught up, the output is the law itself.
  const Vector7d zero = Vector7d::Zero();
  const Vector7d law = controller.Law(0.3, arm.q, zero, arm.tip, arm.jacobian, zero, step, arm.q);
  const Vector7d limits = ToVector(controller.config().torque_limits_nm);
  ASSERT_TRUE((law.cwiseAbs().array() < limits.array()).all()) << "pick a step inside the limits";
  EXPECT_LT((stats.last - law).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ImpedanceLimitTest, RateLimitFollowsTheTimeStamps) {
  CartesianImpedanceController controller;
  const Arm arm = ArmAt(NearReady(41));
  const CartesianTarget step = Displaced(arm.tip, {0.2, 0.2, -0.2}, 0.0, {1, 0, 0});
  const TickStats slow = RunTicks(controller, arm, step, 0.0, 5, 0.004, Vector7d::Zero());
  // First tick assumes 1 ms, later ones see 4 ms between stamps.
  EXPECT_NEAR(slow.max_step, 4.0, 1e-9);
}

TEST(ImpedanceLimitTest, FirstTickAfterResetStartsFromLastTorque) {
  CartesianImpedanceController controller;
  const Arm arm = ArmAt(NearReady(42));
  CartesianTarget at_tip;
  at_tip.position = arm.tip.translation();
  at_tip.orientation = Eigen::Quaterniond(arm.tip.linear());
  const JointVector last{10, -10, 5, -5, 3, -3, 1};
  controller.Reset(ImpedanceMode::kTrajectory, last);
  const Vector7d zero = Vector7d::Zero();
  const Vector7d tau =
      ToVector(controller.Compute(5.0, arm.q, zero, arm.tip, arm.jacobian, zero, at_tip, arm.q));
  const Vector7d law = controller.Law(5.0, arm.q, zero, arm.tip, arm.jacobian, zero, at_tip, arm.q);
  for (int i = 0; i < 7; ++i) {
    EXPECT_LE(std::abs(tau[i] - last[i]), 1.0 + 1e-12) << i;
    // Moving toward the law (which is ~0 with the target at the tip).
    EXPECT_LT(std::abs(tau[i] - law[i]), std::abs(last[i] - law[i])) << i;
  }
}

TEST(ImpedanceLimitTest, TorquesAreClampedToThePandaLimits) {
  CartesianImpedanceController controller;
  const Arm arm = ArmAt(NearReady(43));
  const CartesianTarget far = Displaced(arm.tip, {3.0, -3.0, 3.0}, 2.5, {0, 1, 1});
  const TickStats stats = RunTicks(controller, arm, far, 0.0, 200, kDt, Vector7d::Zero());
  const double limit[7] = {87, 87, 87, 87, 12, 12, 12};
  const Vector7d zero = Vector7d::Zero();
  const Vector7d law = controller.Law(0.2, arm.q, zero, arm.tip, arm.jacobian, zero, far, arm.q);
  int saturated = 0;
  for (int i = 0; i < 7; ++i) {
    EXPECT_LE(std::abs(stats.last[i]), limit[i]) << i;
    if (std::abs(law[i]) > limit[i]) {
      ++saturated;
      EXPECT_DOUBLE_EQ(stats.last[i], std::copysign(limit[i], law[i])) << i;
    }
  }
  EXPECT_GE(saturated, 2) << "the target should push several joints past their limits";
}

TEST(ImpedanceLimitTest, NonFiniteInputDecaysToZeroTorque) {
  CartesianImpedanceController controller;
  const Arm arm = ArmAt(NearReady(44));
  controller.Reset(ImpedanceMode::kTrajectory, {5, 5, 5, 5, 5, 5, 5});
  CartesianTarget broken;
  broken.position = Eigen::Vector3d(std::nan(""), 0, 0);
  const Vector7d zero = Vector7d::Zero();
  Vector7d tau;
  for (int n = 0; n < 10; ++n) {
    tau = ToVector(
        controller.Compute(n * kDt, arm.q, zero, arm.tip, arm.jacobian, zero, broken, arm.q));
    ASSERT_TRUE(tau.allFinite());
  }
  EXPECT_TRUE(tau.isZero(1e-12)) << tau.transpose();
}

TEST(ImpedanceModeTest, SwitchBlendsStiffnessWithoutATorqueJump) {
  ImpedanceConfig config;
  config.blend_time_s = 0.2;
  CartesianImpedanceController controller(config);
  const Arm arm = ArmAt(NearReady(50));
  const Eigen::Vector3d dp(0.03, 0.02, -0.04);
  const double angle = 0.25;
  const CartesianTarget target = Displaced(arm.tip, dp, angle, {0, 0, 1});
  const Vector7d zero = Vector7d::Zero();
  auto law = [&](double t) {
    return controller.Law(t, arm.q, zero, arm.tip, arm.jacobian, zero, target, arm.q);
  };

  constexpr double kSwitchS = 1.0;
  EXPECT_DOUBLE_EQ(controller.TranslationalStiffness(kSwitchS), 600.0);
  const Vector7d before = law(kSwitchS);
  controller.SetMode(ImpedanceMode::kCompliance, kSwitchS);
  EXPECT_EQ(controller.mode(), ImpedanceMode::kCompliance);
  EXPECT_LT((law(kSwitchS) - before).cwiseAbs().maxCoeff(), 1e-12) << "jump at the switch";

  // Stiffness falls linearly, so the law changes per tick by at most J^T dK e dt / T.
  const double jt_norm = arm.jacobian.transpose().operatorNorm();  // induced 2-norm
  const double bound =
      jt_norm * ((600.0 - 5.0) * dp.norm() + (30.0 - 10.0) * angle) * kDt / config.blend_time_s;
  Vector7d previous = law(kSwitchS);
  double largest = 0.0;
  for (double t = kSwitchS + kDt; t < kSwitchS + 0.3; t += kDt) {
    const Vector7d now = law(t);
    largest = std::max(largest, (now - previous).norm());
    previous = now;
  }
  EXPECT_LE(largest, bound * (1 + 1e-9));
  EXPECT_GT(largest, 0.1 * bound) << "the stiffness should actually change";
  EXPECT_NEAR(controller.TranslationalStiffness(kSwitchS + 0.1), (600.0 + 5.0) / 2, 1e-9);
  EXPECT_DOUBLE_EQ(controller.TranslationalStiffness(kSwitchS + config.blend_time_s), 5.0);
  EXPECT_DOUBLE_EQ(controller.TranslationalStiffness(kSwitchS + 10.0), 5.0);
}

TEST(ImpedanceModeTest, SwitchBackMidBlendIsContinuous) {
  CartesianImpedanceController controller;
  controller.SetMode(ImpedanceMode::kCompliance, 2.0);
  const double mid = controller.TranslationalStiffness(2.05);
  controller.SetMode(ImpedanceMode::kTrajectory, 2.05);
  EXPECT_NEAR(controller.TranslationalStiffness(2.05), mid, 1e-12);
  EXPECT_DOUBLE_EQ(controller.TranslationalStiffness(2.05 + 0.2), 600.0);
  // Asking for the current mode changes nothing.
  controller.SetMode(ImpedanceMode::kTrajectory, 2.1);
  EXPECT_NEAR(controller.TranslationalStiffness(2.15), mid + (600.0 - mid) * 0.5, 1e-9);
}

TEST(ImpedanceModeTest, ResetJumpsToTheModeStiffness) {
  CartesianImpedanceController controller;
  controller.Reset(ImpedanceMode::kCompliance);
  EXPECT_DOUBLE_EQ(controller.TranslationalStiffness(0.0), 5.0);
  controller.Reset(ImpedanceMode::kTrajectory);
  EXPECT_DOUBLE_EQ(controller.TranslationalStiffness(0.0), 600.0);
}

TEST(ImpedanceConfigTest, RejectsNonsense) {
  ImpedanceConfig negative;
  negative.compliance.translational_n_per_m = -1.0;
  EXPECT_THROW(CartesianImpedanceController{negative}, std::invalid_argument);
  ImpedanceConfig no_rate;
  no_rate.torque_rate_limit_nm_per_s = 0.0;
  EXPECT_THROW(CartesianImpedanceController{no_rate}, std::invalid_argument);
  ImpedanceConfig nan_limit;
  nan_limit.torque_limits_nm[3] = std::nan("");
  EXPECT_THROW(CartesianImpedanceController{nan_limit}, std::invalid_argument);
}

TEST(ImpedanceRealTimeTest, KinematicsAndComputeDoNotAllocate) {
  CartesianImpedanceController controller;
  const PandaKinematics& panda = Panda();
  const Vector7d q0 = NearReady(60), zero = Vector7d::Zero();
  const Arm arm = ArmAt(q0);
  const CartesianTarget target = Displaced(arm.tip, {0.02, 0, 0}, 0.1, {1, 0, 0});
  Eigen::Isometry3d tip;
  Matrix67d jacobian;
  double sink = 0.0;

  const long start = testing::AllocationCount();
  for (int n = 0; n < 10000; ++n) {
    const Vector7d q = q0 + Vector7d::Constant(1e-5 * n);
    panda.ForwardAndJacobian(q, &tip, &jacobian);
    sink += panda.Forward(q).translation().x() + panda.ForwardTo(q, 3).translation().y();
    if (n == 5000) controller.SetMode(ImpedanceMode::kCompliance, n * kDt);
    const JointVector tau = controller.Compute(n * kDt, q, zero, tip, jacobian, zero, target, q0);
    sink += tau[0];
  }
  EXPECT_EQ(testing::AllocationCount() - start, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace rad
