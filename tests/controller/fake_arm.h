// A scripted ArmBackend for controller tests: rigid joints with diagonal inertia and viscous
// friction (no gravity: the real robot compensates it), the external force of a script fed back
// through J^T, and a gripper that opens and closes instantly. It runs without MuJoCo.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "rad/controller/arm_backend.h"
#include "rad/controller/dressing_controller.h"
#include "rad/controller/kinematics.h"

namespace rad::testing {

inline const PandaKinematics& TestKinematics() {
  static const PandaKinematics kKinematics =
      PandaKinematics::FromUrdfFile(RAD_MODELS_DIR "/panda.urdf");
  return kKinematics;
}

// The force the environment applies to the end effector [N], from time [s] and EE position [m].
using ForceScript = std::function<Eigen::Vector3d(double time_s, const Eigen::Vector3d& ee)>;

class FakeArm final : public ArmBackend {
 public:
  explicit FakeArm(const JointVector& q0) { q_ = ToVector(q0); }
  void Configure() override {}
  void Start() override {}
  BackendStatus Read(ArmState* s) override {
    s->time_s = time_s_;
    s->q = ToArray(q_);
    s->dq = ToArray(dq_);
    Eigen::Isometry3d tip;
    Matrix67d jac;
    TestKinematics().ForwardAndJacobian(q_, &tip, &jac);
    s->O_T_EE = ToTransform(tip);
    const Eigen::Vector3d f = force_ ? force_(time_s_, tip.translation()) : Eigen::Vector3d::Zero();
    last_force_ = f;
    // The sensor reports what a person or a snag applies, with a micro-newton dither standing in
    // for a live sensor's noise (an exact repeat is a frozen stream); override_ injects a value.
    ++reads_;
    for (int i = 0; i < 3; ++i) {
      const double dither_n = 1e-6 * static_cast<double>((reads_ + i) % 3 - 1);
      s->O_F_ext_hat_K[i] = sensor_override_ ? override_value_ : f[i] + dither_n;
    }
    s->coriolis = {};
    s->gripper_width_m = gripper_open_ ? 0.08 : 0.0;
    s->gripper_grasped = !gripper_open_;
    s->robot_mode = mode_;
    return mode_ == RobotMode::kMove ? BackendStatus::kOk : BackendStatus::kStopped;
  }
  BackendStatus Write(const ArmCommand& c) override {
    if (c.gripper == GripperAction::kOpen) gripper_open_ = true;
    if (c.gripper == GripperAction::kGrasp) gripper_open_ = false;
    const double dt = 1e-3;
    if (mode_ == RobotMode::kMove) {
      Eigen::Isometry3d tip;
      Matrix67d jac;
      TestKinematics().ForwardAndJacobian(q_, &tip, &jac);
      const Vector7d tau_ext = jac.topRows<3>().transpose() * last_force_;
      const Vector7d qdd =
          (ToVector(c.tau_J_d) + tau_ext - friction_.cwiseProduct(dq_)).cwiseQuotient(inertia_);
      dq_ += qdd * dt;
      q_ += dq_ * dt;
    } else {
      dq_.setZero();  // brakes
    }
    time_s_ += dt;
    return BackendStatus::kOk;
  }
  void Stop() noexcept override {}

  void SetForce(ForceScript f) { force_ = std::move(f); }
  void InjectSensorValue(bool on, double value) {
    sensor_override_ = on;
    override_value_ = value;
  }
  void SetMode(RobotMode m) { mode_ = m; }
  [[nodiscard]] double time_s() const { return time_s_; }
  [[nodiscard]] bool gripper_open() const { return gripper_open_; }
  [[nodiscard]] const Vector7d& q() const { return q_; }

 private:
  Vector7d q_ = Vector7d::Zero();
  Vector7d dq_ = Vector7d::Zero();
  Vector7d inertia_ = (Vector7d() << 0.6, 0.6, 0.4, 0.4, 0.1, 0.1, 0.05).finished();  // [kg m^2]
  Vector7d friction_ = (Vector7d() << 1.0, 1.0, 0.8, 0.8, 0.3, 0.3, 0.2).finished();  // [N m s/rad]
  double time_s_ = 0.0;
  ForceScript force_;
  Eigen::Vector3d last_force_ = Eigen::Vector3d::Zero();
  bool sensor_override_ = false;
  long reads_ = 0;
  double override_value_ = 0.0;
  bool gripper_open_ = true;
  RobotMode mode_ = RobotMode::kMove;
};

// A fixed seated person, left arm pointing along +y toward the robot's left, in reach.
inline PersonPose TestPose(double time_s) {
  PersonPose p;
  p.stamp_s = time_s;
  p.valid = true;
  p.hand = {0.50, 0.29, 0.35};
  p.wrist = {0.50, 0.20, 0.35};
  p.elbow = {0.50, -0.06, 0.35};
  p.shoulder = {0.50, -0.36, 0.40};
  return p;
}

}  // namespace rad::testing
