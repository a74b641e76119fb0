// Forward kinematics and the geometric Jacobian of the Panda, from a URDF chain (urdfdom) into
// fixed-size Eigen types. Loading allocates; evaluation does not.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "rad/controller/arm_types.h"

namespace rad {

using Vector7d = Eigen::Matrix<double, kNumJoints, 1>;
using Matrix67d = Eigen::Matrix<double, 6, kNumJoints>;

class PandaKinematics {
 public:
  // Loads the serial chain from `base_link` to `tip_link` of the URDF file at `path`.
  // The chain must hold exactly 7 revolute joints (fixed joints are folded in).
  // @throws ConfigError naming the file (and line where urdfdom reports one).
  static PandaKinematics FromUrdfFile(const std::string& path,
                                      const std::string& base_link = "panda_link0",
                                      const std::string& tip_link = "panda_hand_tcp");
  // Same, from URDF text; `source_name` is used in error messages.
  static PandaKinematics FromUrdfString(const std::string& urdf, const std::string& source_name,
                                        const std::string& base_link = "panda_link0",
                                        const std::string& tip_link = "panda_hand_tcp");

  // Pose of the tip frame in the base frame.
  [[nodiscard]] Eigen::Isometry3d Forward(const Vector7d& q) const;
  // Pose of the frame after joint `joint` (0..6), or of the tip for joint == 7.
  [[nodiscard]] Eigen::Isometry3d ForwardTo(const Vector7d& q, int joint) const;
  // Geometric Jacobian of the tip frame origin, base frame, rows [v; w] (libfranka's zeroJacobian).
  [[nodiscard]] Matrix67d Jacobian(const Vector7d& q) const;
  // Both in one pass, for the control tick.
  void ForwardAndJacobian(const Vector7d& q, Eigen::Isometry3d* tip, Matrix67d* jacobian) const;

  [[nodiscard]] const Vector7d& lower_limits() const { return lower_; }        // [rad]
  [[nodiscard]] const Vector7d& upper_limits() const { return upper_; }        // [rad]
  [[nodiscard]] const Vector7d& velocity_limits() const { return velocity_; }  // [rad/s]
  [[nodiscard]] const Vector7d& effort_limits() const { return effort_; }      // [N m]

 private:
  PandaKinematics() = default;
  // Fixed transform before each joint (folding preceding fixed joints), joint axes in their
  // own frame, and the fixed transform from the last joint to the tip.
  std::array<Eigen::Isometry3d, kNumJoints> joint_origin_{};
  std::array<Eigen::Vector3d, kNumJoints> joint_axis_{};
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();
  Vector7d lower_ = Vector7d::Zero();
  Vector7d upper_ = Vector7d::Zero();
  Vector7d velocity_ = Vector7d::Zero();
  Vector7d effort_ = Vector7d::Zero();
};

// Converts between Eigen and libfranka-style column-major arrays.
inline Eigen::Isometry3d ToIsometry(const Transform& t) {
  Eigen::Isometry3d out;
  out.matrix() = Eigen::Map<const Eigen::Matrix4d>(t.data());
  return out;
}
inline Transform ToTransform(const Eigen::Isometry3d& t) {
  Transform out{};
  Eigen::Map<Eigen::Matrix4d>(out.data()) = t.matrix();
  return out;
}
inline Vector7d ToVector(const JointVector& v) { return Eigen::Map<const Vector7d>(v.data()); }
inline JointVector ToArray(const Vector7d& v) {
  JointVector out{};
  Eigen::Map<Vector7d>(out.data()) = v;
  return out;
}

}  // namespace rad
