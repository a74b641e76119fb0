#include "rad/controller/impedance_controller.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rad {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The first tick after Reset has no previous time stamp: assume one 1 kHz period [s].
constexpr double kFirstTickDtS = 0.001;
// Singular values of J below this are damped in the nullspace projector [m or 1]...
constexpr double kDampingBand = 0.02;
// ...with this damping at a full singularity, fading to zero at the band's edge [m or 1].
constexpr double kMaxDamping = 0.02;

const StiffnessSet& StiffnessOf(const ImpedanceConfig& config, ImpedanceMode mode) {
  return mode == ImpedanceMode::kCompliance ? config.compliance : config.trajectory;
}

// Linear blend from `from` toward `to`, started at `start_s`, lasting `duration_s` [s].
StiffnessSet Blend(const StiffnessSet& from, const StiffnessSet& to, double start_s,
                   double duration_s, double time_s) {
  if (!(duration_s > 0.0) || time_s >= start_s + duration_s) return to;
  const double s = std::clamp((time_s - start_s) / duration_s, 0.0, 1.0);
  return {from.translational_n_per_m + s * (to.translational_n_per_m - from.translational_n_per_m),
          from.rotational_nm_per_rad + s * (to.rotational_nm_per_rad - from.rotational_nm_per_rad)};
}

// Rotation taking `current` to `reference`, as a rotation vector in the base frame [rad]: the
// shortest way round, so its norm never exceeds pi and the restoring torque stays bounded.
Eigen::Vector3d OrientationError(const Eigen::Quaterniond& reference,
                                 const Eigen::Quaterniond& current) {
  Eigen::Quaterniond delta = reference.normalized() * current.normalized().conjugate();
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();
  const double sin_half = delta.vec().norm();
  if (sin_half < 1e-12) return 2.0 * delta.vec();  // log map's first-order limit
  const double angle = 2.0 * std::atan2(sin_half, delta.w());
  return delta.vec() * (angle / sin_half);
}

// (J J^T)^+ with the singular values of J below the band damped smoothly: exact Moore-Penrose
// above it, so the nullspace torque then produces no task-space force. The slow path (a 6x6
// eigen-decomposition), taken only near a singularity.
Matrix6d DampedInverseNearSingularity(const Matrix6d& jjt) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(jjt);
  Vector6d inverse;
  for (int i = 0; i < 6; ++i) {
    const double sigma_sq = std::max(eigen.eigenvalues()[i], 0.0);
    const double sigma = std::sqrt(sigma_sq);
    double damping_sq = 0.0;
    if (sigma < kDampingBand) {
      const double r = sigma / kDampingBand;
      damping_sq = kMaxDamping * kMaxDamping * (1.0 - r * r);
    }
    const double denominator = sigma_sq + damping_sq;
    inverse[i] = denominator > 0.0 ? 1.0 / denominator : 0.0;
  }
  const Matrix6d& u = eigen.eigenvectors();
  return u * inverse.asDiagonal() * u.transpose();
}

// (I - J^T (J^+)^T) posture, without forming the 7x7 projector. A Cholesky inverse of J J^T
// gives the exact answer whenever its Frobenius norm proves every singular value of J clears
// the damping band (sigma_min^2 >= 1 / ||(J J^T)^-1||_F); only otherwise is the eigen path
// needed. Same result as always taking that path, at a fraction of the cost per tick.
Vector7d ProjectOntoNullspace(const Matrix67d& jacobian, const Vector7d& posture) {
  const Matrix6d jjt = jacobian * jacobian.transpose();
  const Vector6d task = jacobian * posture;
  const Eigen::LLT<Matrix6d> cholesky(jjt);
  if (cholesky.info() == Eigen::Success) {
    const Matrix6d inverse = cholesky.solve(Matrix6d::Identity());
    // Written so that a NaN norm fails the test and falls through to the slow path.
    if (inverse.norm() * kDampingBand * kDampingBand <= 1.0) {
      return posture - jacobian.transpose() * (inverse * task);
    }
  }
  return posture - jacobian.transpose() * (DampedInverseNearSingularity(jjt) * task);
}

void CheckConfig(const ImpedanceConfig& c) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("ImpedanceConfig: " + what);
  };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  for (const StiffnessSet* s : {&c.trajectory, &c.compliance}) {
    need(non_negative(s->translational_n_per_m) && non_negative(s->rotational_nm_per_rad),
         "stiffness must be finite and >= 0 [N/m, N m/rad]");
  }
  need(non_negative(c.damping_ratio), "damping_ratio must be finite and >= 0");
  need(non_negative(c.nullspace_stiffness_nm_per_rad) &&
           non_negative(c.nullspace_damping_nms_per_rad),
       "nullspace stiffness and damping must be finite and >= 0");
  need(non_negative(c.blend_time_s), "blend_time_s must be finite and >= 0 [s]");
  need(std::isfinite(c.torque_rate_limit_nm_per_s) && c.torque_rate_limit_nm_per_s > 0.0,
       "torque_rate_limit_nm_per_s must be finite and > 0 [N m/s]");
  for (double limit : c.torque_limits_nm) {
    need(std::isfinite(limit) && limit > 0.0, "torque_limits_nm must be finite and > 0 [N m]");
  }
}

}  // namespace

// Throws std::invalid_argument on a negative, zero (rate, torque limits) or non-finite figure.
CartesianImpedanceController::CartesianImpedanceController(const ImpedanceConfig& config)
    : config_(config) {
  CheckConfig(config_);
  Reset(ImpedanceMode::kTrajectory);
}

void CartesianImpedanceController::Reset(ImpedanceMode mode, const JointVector& last_tau) {
  mode_ = mode;
  blend_from_ = StiffnessOf(config_, mode);
  blend_start_s_ = -std::numeric_limits<double>::infinity();
  last_tau_ = ToVector(last_tau);
  if (!last_tau_.allFinite()) last_tau_.setZero();  // a corrupt history must not poison the output
  last_time_s_ = std::numeric_limits<double>::quiet_NaN();  // no tick yet
}

void CartesianImpedanceController::SetMode(ImpedanceMode mode, double time_s) {
  if (mode == mode_) return;
  // Start from wherever a running blend has got to, so a switch back mid-blend is continuous too.
  blend_from_ =
      Blend(blend_from_, StiffnessOf(config_, mode_), blend_start_s_, config_.blend_time_s, time_s);
  blend_start_s_ = time_s;
  mode_ = mode;
}

double CartesianImpedanceController::TranslationalStiffness(double time_s) const {
  return Blend(blend_from_, StiffnessOf(config_, mode_), blend_start_s_, config_.blend_time_s,
               time_s)
      .translational_n_per_m;
}

Vector7d CartesianImpedanceController::Law(double time_s, const Vector7d& q, const Vector7d& dq,
                                           const Eigen::Isometry3d& tip, const Matrix67d& jacobian,
                                           const Vector7d& coriolis, const CartesianTarget& target,
                                           const Vector7d& q_nullspace) const {
  const StiffnessSet k =
      Blend(blend_from_, StiffnessOf(config_, mode_), blend_start_s_, config_.blend_time_s, time_s);
  const double d_translation = 2.0 * config_.damping_ratio * std::sqrt(k.translational_n_per_m);
  const double d_rotation = 2.0 * config_.damping_ratio * std::sqrt(k.rotational_nm_per_rad);

  Vector6d error;
  error.head<3>() = target.position - tip.translation();
  error.tail<3>() = OrientationError(target.orientation, Eigen::Quaterniond(tip.linear()));
  const Vector6d velocity = jacobian * dq;  // [m/s; rad/s]

  Vector6d wrench;  // [N; N m]
  wrench.head<3>() = k.translational_n_per_m * error.head<3>() - d_translation * velocity.head<3>();
  wrench.tail<3>() = k.rotational_nm_per_rad * error.tail<3>() - d_rotation * velocity.tail<3>();

  const Vector7d posture = config_.nullspace_stiffness_nm_per_rad * (q_nullspace - q) -
                           config_.nullspace_damping_nms_per_rad * dq;
  return jacobian.transpose() * wrench + ProjectOntoNullspace(jacobian, posture) + coriolis;
}

JointVector CartesianImpedanceController::Compute(double time_s, const Vector7d& q,
                                                  const Vector7d& dq, const Eigen::Isometry3d& tip,
                                                  const Matrix67d& jacobian,
                                                  const Vector7d& coriolis,
                                                  const CartesianTarget& target,
                                                  const Vector7d& q_nullspace) {
  const Vector7d limit = ToVector(config_.torque_limits_nm);
  Vector7d desired = Law(time_s, q, dq, tip, jacobian, coriolis, target, q_nullspace);
  // A non-finite input must not reach the motors: fall back to zero torque (the robot still
  // holds gravity), approached at the rate limit like any other target.
  if (!desired.allFinite()) desired.setZero();
  desired = desired.cwiseMax(-limit).cwiseMin(limit);

  const double dt = std::isnan(last_time_s_) ? kFirstTickDtS : std::max(0.0, time_s - last_time_s_);
  const double max_step = config_.torque_rate_limit_nm_per_s * dt;  // [N m]
  Vector7d tau = last_tau_ + (desired - last_tau_).cwiseMax(-max_step).cwiseMin(max_step);
  tau = tau.cwiseMax(-limit).cwiseMin(limit);

  last_tau_ = tau;
  last_time_s_ = time_s;
  return ToArray(tau);
}

}  // namespace rad
