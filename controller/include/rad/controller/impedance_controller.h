// Cartesian impedance control of the Panda's end effector.
//
//   tau = J^T (K e - D J dq) + (I - J^T J^{+T}) (K_ns (q_ns - q) - D_ns dq) + C(q, dq) dq
//
// with e = [p_ref - p; orientation error as axis-angle of R_ref R^T] and D = 2 zeta sqrt(K)
// (unit-mass critical damping per axis). J^{+T} is the exact pseudo-inverse while every singular
// value of J is at least 0.02; smaller ones are damped smoothly, so the nullspace torque stays
// bounded at a singularity. The result is clamped to the Panda's torque limits and
// to its torque-rate limit (1000 N m/s). Gravity is not included: the robot compensates it.
// Stiffness changes (trajectory <-> compliance) are blended linearly over `blend_time_s`, so a
// switch never makes the torque jump.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rad/controller/arm_types.h"
#include "rad/controller/kinematics.h"

namespace rad {

struct StiffnessSet {
  double translational_n_per_m = 600.0;  // K for x, y, z [N/m]
  double rotational_nm_per_rad = 30.0;   // K for rotations [N m/rad]
};

struct ImpedanceConfig {
  StiffnessSet trajectory{600.0, 30.0};  // stiff enough to track the path under sleeve drag
  StiffnessSet compliance{5.0, 10.0};    // near-zero translation: a person can move the garment
  double damping_ratio = 1.0;            // zeta, dimensionless
  double nullspace_stiffness_nm_per_rad = 10.0;                     // K_ns [N m/rad]
  double nullspace_damping_nms_per_rad = 2.0 * 3.1622776601683795;  // D_ns [N m s/rad]
  double blend_time_s = 0.2;                                 // stiffness blend on a mode switch [s]
  double torque_rate_limit_nm_per_s = 1000.0;                // Panda's limit on d(tau)/dt [N m/s]
  JointVector torque_limits_nm{87, 87, 87, 87, 12, 12, 12};  // Panda's |tau| limits [N m]
};

enum class ImpedanceMode : std::uint8_t { kTrajectory = 0, kCompliance = 1 };

// The reference the controller pulls the end effector toward.
struct CartesianTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m], base frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

class CartesianImpedanceController {
 public:
  explicit CartesianImpedanceController(const ImpedanceConfig& config = {});

  // Forgets the torque history (rate limit starts from `last_tau`) and jumps to `mode`'s stiffness.
  void Reset(ImpedanceMode mode, const JointVector& last_tau = {});
  // Starts a blend toward `mode`'s stiffness at time `time_s` [s]; no-op if already there.
  void SetMode(ImpedanceMode mode, double time_s);
  [[nodiscard]] ImpedanceMode mode() const { return mode_; }
  // Blended translational stiffness at `time_s` [N/m] (for logs and tests).
  [[nodiscard]] double TranslationalStiffness(double time_s) const;

  // One control step. `tip` and `jacobian` come from PandaKinematics at `q`; `q_nullspace` is
  // the posture the redundant joint is pulled toward [rad]; `coriolis` [N m].
  // Allocation-free. Returns the commanded torques without gravity [N m].
  JointVector Compute(double time_s, const Vector7d& q, const Vector7d& dq,
                      const Eigen::Isometry3d& tip, const Matrix67d& jacobian,
                      const Vector7d& coriolis, const CartesianTarget& target,
                      const Vector7d& q_nullspace);

  // The unlimited law (no clamps, no rate limit) at the stiffness blended for `time_s`,
  // exposed for analytic tests.
  [[nodiscard]] Vector7d Law(double time_s, const Vector7d& q, const Vector7d& dq,
                             const Eigen::Isometry3d& tip, const Matrix67d& jacobian,
                             const Vector7d& coriolis, const CartesianTarget& target,
                             const Vector7d& q_nullspace) const;

  [[nodiscard]] const ImpedanceConfig& config() const { return config_; }

 private:
  ImpedanceConfig config_;
  ImpedanceMode mode_ = ImpedanceMode::kTrajectory;
  StiffnessSet blend_from_{};
  double blend_start_s_ = -1e9;
  Vector7d last_tau_ = Vector7d::Zero();
  double last_time_s_ = -1.0;
};

}  // namespace rad
