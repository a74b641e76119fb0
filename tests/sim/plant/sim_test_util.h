// Shared pieces of the sim tests: a fixture that turns any MuJoCo warning into a failure, the
// Panda's modified-DH kinematics written out independently of the models, and a small Cartesian
// impedance driver that moves the TCP along the dressing path through the ArmBackend seam.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "rad/controller/arm_types.h"
#include "rad/sim/scene_builder.h"
#include "rad/sim/sim_backend.h"
#include "rad/sim/sim_config.h"

namespace rad::sim::testing {

inline std::string& WarningText() {
  static std::string text;
  return text;
}

// Fails the test on any MuJoCo warning, through the global hook and the data's counters.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    WarningText().clear();
    mju_user_warning = [](const char* msg) { WarningText() += msg; };
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    EXPECT_TRUE(WarningText().empty()) << "MuJoCo warned: " << WarningText();
  }
};

inline SimConfig DefaultConfig() {
  return LoadSimConfig(std::string(RAD_MODELS_DIR) + "/scene/sim.yaml", RAD_MODELS_DIR);
}

// Modified DH (Craig): T_i = RotX(alpha) TransX(a) RotZ(theta) TransZ(d), the manufacturer's table.
inline Eigen::Isometry3d DhTcp(const std::array<double, 7>& q, int upto = 8) {
  const double a[8] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0};
  const double dd[8] = {0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107};
  const double al[8] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2, 0};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 8 && i < upto; ++i) {
    t = t * Eigen::AngleAxisd(al[i], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(a[i], 0, 0) *
        Eigen::AngleAxisd(i < 7 ? q[i] : 0.0, Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(0, 0, dd[i]);
  }
  if (upto >= 8) {
    t = t * Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(0, 0, 0.1034);
  }
  return t;
}

// Geometric Jacobian of the TCP origin from the DH frames, rows [v; w].
inline Eigen::Matrix<double, 6, 7> DhJacobian(const std::array<double, 7>& q) {
  const Eigen::Vector3d p = DhTcp(q).translation();
  Eigen::Matrix<double, 6, 7> j;
  for (int i = 0; i < 7; ++i) {
    const Eigen::Isometry3d t = DhTcp(q, i + 1);  // frame of joint i (its z is the axis)
    const Eigen::Vector3d z = t.linear().col(2);
    j.block<3, 1>(0, i) = z.cross(p - t.translation());
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

// Cartesian impedance with nullspace posture hold; only reads ArmState. The reference runs
// along a polyline of waypoints at constant speed, then holds at the last one.
class PathDriver {
 public:
  PathDriver(std::vector<Eigen::Vector3d> waypoints, const Eigen::Matrix3d& orientation,
             double speed_m_per_s, const JointVector& q_rest)
      : points_(std::move(waypoints)), r_(orientation), speed_(speed_m_per_s), q_rest_(q_rest) {}

  double stiffness_n_per_m = 600.0;
  double rotational_stiffness = 30.0;

  Eigen::Vector3d Reference(double t) const {
    double s = std::max(0.0, speed_ * (t - t0_));
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const double len = (points_[i] - points_[i - 1]).norm();
      if (s <= len && len > 0) return points_[i - 1] + (points_[i] - points_[i - 1]) * (s / len);
      s -= len;
    }
    return points_.back();
  }
  // A new straight leg from `from` to `to`, starting at time `t`.
  void Restart(double t, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    t0_ = t;
    points_ = {from, to};
  }

  ArmCommand Command(const ArmState& s) const {
    const Eigen::Map<const Eigen::Matrix4d> t(s.O_T_EE.data());
    const Eigen::Vector3d p = t.block<3, 1>(0, 3);
    const Eigen::Matrix3d r = t.block<3, 3>(0, 0);
    const Eigen::Matrix<double, 6, 7> j = DhJacobian(s.q);
    Eigen::Matrix<double, 7, 1> dq, q, qr, cor;
    for (int i = 0; i < 7; ++i) {
      dq[i] = s.dq[i];
      q[i] = s.q[i];
      qr[i] = q_rest_[i];
      cor[i] = s.coriolis[i];
    }
    const Eigen::Matrix<double, 6, 1> v = j * dq;
    Eigen::Matrix<double, 6, 1> w;
    const double kt = stiffness_n_per_m, kr = rotational_stiffness;
    w.head<3>() = kt * (Reference(s.time_s) - p) - 2.0 * std::sqrt(kt) * v.head<3>();
    const Eigen::Vector3d eo =
        0.5 * (r.col(0).cross(r_.col(0)) + r.col(1).cross(r_.col(1)) + r.col(2).cross(r_.col(2)));
    w.tail<3>() = kr * eo - 2.0 * std::sqrt(kr) * v.tail<3>();
    const Eigen::Matrix<double, 6, 6> jjt =
        j * j.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 7, 6> jt_pinv = (jjt.ldlt().solve(j)).transpose();  // pinv(J)
    const Eigen::Matrix<double, 7, 7> ns =
        Eigen::Matrix<double, 7, 7>::Identity() - j.transpose() * jt_pinv.transpose();
    Eigen::Matrix<double, 7, 1> tau = j.transpose() * w + ns * (10.0 * (qr - q) - 2.0 * dq) + cor;
    ArmCommand c;
    const double lim[7] = {87, 87, 87, 87, 12, 12, 12};
    for (int i = 0; i < 7; ++i) c.tau_J_d[i] = std::clamp(tau[i], -lim[i], lim[i]);
    return c;
  }

 private:
  std::vector<Eigen::Vector3d> points_;
  Eigen::Matrix3d r_;
  double speed_;
  JointVector q_rest_;
  double t0_ = 0.0;
};

inline double ForceNorm(const Wrench& w) {
  return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

// The dressing path of a configured backend: hand, wrist, elbow, shoulder plus the cuff offset.
inline PathDriver MakeDressingDriver(const SimBackend& sim, double speed) {
  const Keypoints& k = sim.StartKeypoints();
  const auto& o = sim.config().cuff_offset_m;
  const Eigen::Vector3d off(o[0], o[1], o[2]);
  ArmState s;
  JointVector q{};
  for (int i = 0; i < 7; ++i) q[i] = sim.placement().robot_q[i];
  return PathDriver({k.hand + off, k.wrist + off, k.elbow + off, k.shoulder + off},
                    GripperDownOrientation((k.shoulder - k.hand).normalized()), speed, q);
}

}  // namespace rad::sim::testing
