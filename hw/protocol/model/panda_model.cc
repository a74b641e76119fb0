// The model library a Panda hands to libfranka (franka::Robot::loadModel): the exported C
// functions libfranka 0.9 looks up, computed from the project's Panda URDF (panda_model_params.h,
// generated at build time). Frames J1..J7 are the links after their joints, J8 the flange, J9 the
// end effector (flange * F_T_EE); matrices are column-major; Jacobians are 6x7, rows [v; w].
// Dynamics by recursive Newton-Euler over the seven links plus the load at the flange (libfranka
// passes the end effector and the load together as the "load": m_total, F_x_Ctotal, I_total).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "panda_model_params.h"

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Vec7 = Eigen::Matrix<double, 7, 1>;

Eigen::Quaterniond Quat(const double q[4]) { return {q[0], q[1], q[2], q[3]}; }

// Frames 0..6: link 1..7 after its joint; 7: the flange.
struct Chain {
  Isometry3d frame[8];
  Vector3d axis[7];  // base frame
};

Chain Forward(const double* q) {
  Chain c;
  Isometry3d t = Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    const rad::model::Joint& j = rad::model::kJoints[i];
    Isometry3d origin = Isometry3d::Identity();
    origin.translate(Vector3d(j.xyz[0], j.xyz[1], j.xyz[2]));
    origin.rotate(Quat(j.quat));
    const Vector3d axis(j.axis[0], j.axis[1], j.axis[2]);
    t = t * origin;
    c.axis[i] = t.linear() * axis;
    t = t * Eigen::AngleAxisd(q[i], axis);
    c.frame[i] = t;
  }
  Isometry3d flange = Isometry3d::Identity();
  flange.translate(
      Vector3d(rad::model::kFlangeXyz[0], rad::model::kFlangeXyz[1], rad::model::kFlangeXyz[2]));
  c.frame[7] = c.frame[6] * flange;
  return c;
}

Isometry3d FromColumnMajor(const double m[16]) {
  Isometry3d t;
  t.matrix() = Eigen::Map<const Eigen::Matrix4d>(m);
  return t;
}

void Store(const Isometry3d& t, double out[16]) {
  Eigen::Map<Eigen::Matrix4d> m(out);
  m = t.matrix();
}

// Zero Jacobian of the origin of `frame` (moved by joints 0..last), into out[42].
void ZeroJacobian(const Chain& c, const Isometry3d& frame, int last, double out[42]) {
  Eigen::Map<Eigen::Matrix<double, 6, 7>> j(out);
  j.setZero();
  for (int k = 0; k <= last; ++k) {
    j.block<3, 1>(0, k) = c.axis[k].cross(frame.translation() - c.frame[k].translation());
    j.block<3, 1>(3, k) = c.axis[k];
  }
}

// The same, expressed in `frame` itself.
void BodyJacobian(const Chain& c, const Isometry3d& frame, int last, double out[42]) {
  ZeroJacobian(c, frame, last, out);
  Eigen::Map<Eigen::Matrix<double, 6, 7>> j(out);
  const Matrix3d rt = frame.linear().transpose();
  j.topRows<3>() = rt * j.topRows<3>();
  j.bottomRows<3>() = rt * j.bottomRows<3>();
}

struct Body {
  double mass = 0.0;
  Vector3d com = Vector3d::Zero();      // in its link's frame [m]
  Matrix3d inertia = Matrix3d::Zero();  // about the com, in its link's frame [kg m^2]
};

Body LinkBody(int i) {
  const rad::model::Inertial& in = rad::model::kJoints[i].link;
  Body b;
  b.mass = in.mass;
  b.com = Vector3d(in.com[0], in.com[1], in.com[2]);
  Matrix3d local;
  local << in.inertia[0], in.inertia[1], in.inertia[2], in.inertia[1], in.inertia[3], in.inertia[4],
      in.inertia[2], in.inertia[4], in.inertia[5];
  const Matrix3d r = Quat(in.quat).toRotationMatrix();
  b.inertia = r * local * r.transpose();
  return b;
}

// The load at the flange (end effector and payload), expressed in link 7's frame.
Body LoadBody(double m_load, const double f_x_cload[3], const double i_load[9]) {
  Body b;
  b.mass = m_load;
  b.com =
      Vector3d(rad::model::kFlangeXyz[0], rad::model::kFlangeXyz[1], rad::model::kFlangeXyz[2]) +
      Vector3d(f_x_cload[0], f_x_cload[1], f_x_cload[2]);
  if (i_load != nullptr) b.inertia = Eigen::Map<const Matrix3d>(i_load);
  return b;
}

// Joint torques for (q, dq, ddq) with the base accelerating at `base_acc` (-gravity).
Vec7 NewtonEuler(const double* q, const Vec7& dq, const Vec7& ddq, const Vector3d& base_acc,
                 const Body& load) {
  const Chain c = Forward(q);
  Vector3d w = Vector3d::Zero();
  Vector3d dw = Vector3d::Zero();
  Vector3d a = base_acc;  // acceleration of the current frame's origin
  Vector3d p_prev = Vector3d::Zero();
  Vector3d force[7];
  Vector3d moment[7];  // about the frame origin
  for (int i = 0; i < 7; ++i) {
    const Vector3d p = c.frame[i].translation();
    const Vector3d r = p - p_prev;
    a = a + dw.cross(r) + w.cross(w.cross(r));
    const Vector3d z = c.axis[i];
    dw = dw + z * ddq[i] + w.cross(z * dq[i]);
    w = w + z * dq[i];
    force[i].setZero();
    moment[i].setZero();
    auto add = [&](const Body& b) {
      if (b.mass <= 0.0) return;
      const Matrix3d rot = c.frame[i].linear();
      const Vector3d rc = rot * b.com;
      const Matrix3d inertia = rot * b.inertia * rot.transpose();
      const Vector3d ac = a + dw.cross(rc) + w.cross(w.cross(rc));
      const Vector3d f = b.mass * ac;
      force[i] += f;
      moment[i] += inertia * dw + w.cross(inertia * w) + rc.cross(f);
    };
    add(LinkBody(i));
    if (i == 6) add(load);
    p_prev = p;
  }
  Vec7 tau;
  Vector3d f_next = Vector3d::Zero();
  Vector3d n_next = Vector3d::Zero();
  for (int i = 6; i >= 0; --i) {
    const Vector3d p = c.frame[i].translation();
    const Vector3d r_next = i < 6 ? Vector3d(c.frame[i + 1].translation() - p) : Vector3d::Zero();
    const Vector3d f = force[i] + f_next;
    const Vector3d n = moment[i] + n_next + r_next.cross(f_next);
    tau[i] = c.axis[i].dot(n);
    f_next = f;
    n_next = n;
  }
  return tau;
}

}  // namespace

// The names and signatures are libfranka's (its libfcimodels.h): the loader looks them up.
// NOLINTBEGIN(readability-identifier-naming)
#define RAD_EXPORT extern "C" __attribute__((visibility("default")))

// Poses.
#define RAD_POSE(N, I) \
  RAD_EXPORT void O_T_J##N(const double q[7], double out[16]) { Store(Forward(q).frame[I], out); }
RAD_POSE(1, 0)
RAD_POSE(2, 1)
RAD_POSE(3, 2)
RAD_POSE(4, 3)
RAD_POSE(5, 4)
RAD_POSE(6, 5)
RAD_POSE(7, 6)
RAD_POSE(8, 7)
RAD_EXPORT void O_T_J9(const double q[7], const double F_T_EE[16], double out[16]) {
  Store(Forward(q).frame[7] * FromColumnMajor(F_T_EE), out);
}

// Jacobians in the base frame and in the frame itself. Joint 1's do not depend on q.
RAD_EXPORT void O_J_J1(double out[42]) {
  constexpr double kZero[7] = {0, 0, 0, 0, 0, 0, 0};
  const Chain c = Forward(kZero);
  ZeroJacobian(c, c.frame[0], 0, out);
}
RAD_EXPORT void Ji_J_J1(double out[42]) {
  constexpr double kZero[7] = {0, 0, 0, 0, 0, 0, 0};
  const Chain c = Forward(kZero);
  BodyJacobian(c, c.frame[0], 0, out);
}
#define RAD_JACOBIANS(N, I)                                      \
  RAD_EXPORT void O_J_J##N(const double q[7], double out[42]) {  \
    const Chain c = Forward(q);                                  \
    ZeroJacobian(c, c.frame[I], (I) < 7 ? (I) : 6, out);         \
  }                                                              \
  RAD_EXPORT void Ji_J_J##N(const double q[7], double out[42]) { \
    const Chain c = Forward(q);                                  \
    BodyJacobian(c, c.frame[I], (I) < 7 ? (I) : 6, out);         \
  }
RAD_JACOBIANS(2, 1)
RAD_JACOBIANS(3, 2)
RAD_JACOBIANS(4, 3)
RAD_JACOBIANS(5, 4)
RAD_JACOBIANS(6, 5)
RAD_JACOBIANS(7, 6)
RAD_JACOBIANS(8, 7)
RAD_EXPORT void O_J_J9(const double q[7], const double F_T_EE[16], double out[42]) {
  const Chain c = Forward(q);
  ZeroJacobian(c, c.frame[7] * FromColumnMajor(F_T_EE), 6, out);
}
RAD_EXPORT void Ji_J_J9(const double q[7], const double F_T_EE[16], double out[42]) {
  const Chain c = Forward(q);
  BodyJacobian(c, c.frame[7] * FromColumnMajor(F_T_EE), 6, out);
}

// Dynamics: M(q), C(q, dq) dq and g(q), with the load at the flange.
RAD_EXPORT void M_NE(const double q[7], const double I_load[9], double m_load,
                     const double F_x_Cload[3], double out[49]) {
  const Body load = LoadBody(m_load, F_x_Cload, I_load);
  Eigen::Map<Eigen::Matrix<double, 7, 7>> m(out);
  for (int k = 0; k < 7; ++k) {
    m.col(k) = NewtonEuler(q, Vec7::Zero(), Vec7::Unit(k), Vector3d::Zero(), load);
  }
  m = 0.5 * (m + m.transpose()).eval();  // exactly symmetric
}
RAD_EXPORT void c_NE(const double q[7], const double dq[7], const double I_load[9], double m_load,
                     const double F_x_Cload[3], double out[7]) {
  Eigen::Map<Vec7> c(out);
  c = NewtonEuler(q, Eigen::Map<const Vec7>(dq), Vec7::Zero(), Vector3d::Zero(),
                  LoadBody(m_load, F_x_Cload, I_load));
}
RAD_EXPORT void g_NE(const double q[7], const double g_earth[3], double m_load,
                     const double F_x_Cload[3], double out[7]) {
  const Vector3d g(g_earth[0], g_earth[1], g_earth[2]);
  Eigen::Map<Vec7> tau(out);
  tau = NewtonEuler(q, Vec7::Zero(), Vec7::Zero(), -g, LoadBody(m_load, F_x_Cload, nullptr));
}
// NOLINTEND(readability-identifier-naming)
