// The model library served to libfranka (rad_panda_model), loaded with dlopen as libfranka does:
// its poses and Jacobians agree with the controller's URDF kinematics, and its dynamics hold the
// identities of a rigid chain (a point load's mass and gravity terms are its Jacobian's, the
// Coriolis term is consistent with the change of the mass matrix). The server hands out the same
// bytes (a model-library round trip through the protocol).
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <fstream>
#include <iterator>
#include <vector>

#include "protocol_client.h"
#include "rad/controller/kinematics.h"
#include "rad/hw/robot_server.h"

namespace rad::testing {
namespace {

using PoseFn = void (*)(const double*, const double*, double*);
using JacFn = void (*)(const double*, const double*, double*);
using MassFn = void (*)(const double*, const double*, double, const double*, double*);
using CoriolisFn = void (*)(const double*, const double*, const double*, double, const double*,
                            double*);
using GravityFn = void (*)(const double*, const double*, double, const double*, double*);

struct Library {
  void* handle = dlopen(RAD_PANDA_MODEL_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  ~Library() {
    if (handle != nullptr) dlclose(handle);
  }
  template <typename F>
  F Get(const char* name) const {
    return reinterpret_cast<F>(dlsym(handle, name));
  }
};

// The flange to the TCP of the URDF (the hand's mount, then 0.1034 m): libfranka's F_T_EE.
std::array<double, 16> FlangeToTcp() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, 0.1034));
  std::array<double, 16> out{};
  Eigen::Map<Eigen::Matrix4d>(out.data()) = t.matrix();
  return out;
}

const std::array<Vector7d, 3> kPoses = {
    (Vector7d() << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished(),
    (Vector7d() << 0.47, -0.89, -1.46, -2.54, -1.07, 2.07, -1.87).finished(),
    (Vector7d() << -1.2, 0.4, 0.9, -1.1, 1.3, 0.6, 2.1).finished()};

TEST(ModelLibrary, ExportsWhatLibfrankaLooksUp) {
  Library lib;
  ASSERT_NE(lib.handle, nullptr) << dlerror();
  for (const char* name :
       {"Ji_J_J1", "Ji_J_J2", "Ji_J_J3", "Ji_J_J4", "Ji_J_J5", "Ji_J_J6", "Ji_J_J7", "Ji_J_J8",
        "Ji_J_J9", "M_NE",    "O_J_J1",  "O_J_J2",  "O_J_J3",  "O_J_J4",  "O_J_J5",  "O_J_J6",
        "O_J_J7",  "O_J_J8",  "O_J_J9",  "O_T_J1",  "O_T_J2",  "O_T_J3",  "O_T_J4",  "O_T_J5",
        "O_T_J6",  "O_T_J7",  "O_T_J8",  "O_T_J9",  "c_NE",    "g_NE"}) {
    EXPECT_NE(dlsym(lib.handle, name), nullptr) << name;
  }
}

TEST(ModelLibrary, PosesAndJacobiansAgreeWithTheUrdfKinematics) {
  Library lib;
  ASSERT_NE(lib.handle, nullptr) << dlerror();
  const auto pose = lib.Get<PoseFn>("O_T_J9");
  const auto jac = lib.Get<JacFn>("O_J_J9");
  const PandaKinematics kin = PandaKinematics::FromUrdfFile(RAD_MODELS_DIR "/panda.urdf");
  const std::array<double, 16> f_t_ee = FlangeToTcp();
  for (const Vector7d& q : kPoses) {
    std::array<double, 16> t{};
    pose(q.data(), f_t_ee.data(), t.data());
    EXPECT_LT((Eigen::Map<const Eigen::Matrix4d>(t.data()) - kin.Forward(q).matrix()).norm(), 1e-9);
    std::array<double, 42> j{};
    jac(q.data(), f_t_ee.data(), j.data());
    EXPECT_LT((Eigen::Map<const Matrix67d>(j.data()) - kin.Jacobian(q)).norm(), 1e-9);
  }
}

TEST(ModelLibrary, DynamicsHoldTheIdentitiesOfARigidChain) {
  Library lib;
  ASSERT_NE(lib.handle, nullptr) << dlerror();
  const auto mass = lib.Get<MassFn>("M_NE");
  const auto coriolis = lib.Get<CoriolisFn>("c_NE");
  const auto gravity = lib.Get<GravityFn>("g_NE");
  const auto jac = lib.Get<JacFn>("O_J_J9");
  const std::array<double, 9> no_inertia{};
  const std::array<double, 3> at{0.02, -0.01, 0.08};  // load's centre from the flange [m]
  const std::array<double, 3> g_earth{0, 0, -9.81};
  using M7 = Eigen::Matrix<double, 7, 7>;
  for (const Vector7d& q : kPoses) {
    M7 m0;
    M7 m1;
    mass(q.data(), no_inertia.data(), 0.0, at.data(), m0.data());
    mass(q.data(), no_inertia.data(), 1.0, at.data(), m1.data());
    EXPECT_LT((m0 - m0.transpose()).norm(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<M7>(m0).eigenvalues().minCoeff(), 0.0);
    // A 1 kg point load adds Jv^T Jv to M and Jv^T (m g) to the holding torque.
    std::array<double, 16> to_load{};
    Eigen::Map<Eigen::Matrix4d>(to_load.data()).setIdentity();
    for (int k = 0; k < 3; ++k) to_load[12 + k] = at[k];
    Matrix67d j;
    jac(q.data(), to_load.data(), j.data());
    const Eigen::Matrix<double, 3, 7> jv = j.topRows<3>();
    EXPECT_LT((m1 - m0 - jv.transpose() * jv).norm(), 1e-9);
    Vector7d g0;
    Vector7d g1;
    gravity(q.data(), g_earth.data(), 0.0, at.data(), g0.data());
    gravity(q.data(), g_earth.data(), 1.0, at.data(), g1.data());
    EXPECT_LT((g1 - g0 - jv.transpose() * Eigen::Vector3d(0, 0, 9.81)).norm(), 1e-9);
    // dq . c = 1/2 dq^T dM/dt dq (M-dot minus 2C is skew), dM/dt by central differences.
    const Vector7d dq = (Vector7d() << 0.3, -0.2, 0.5, 0.1, -0.4, 0.6, 0.2).finished();
    Vector7d c;
    coriolis(q.data(), dq.data(), no_inertia.data(), 0.0, at.data(), c.data());
    constexpr double kH = 1e-6;  // [s]
    M7 ahead;
    M7 behind;
    const Vector7d qa = q + kH * dq;
    const Vector7d qb = q - kH * dq;
    mass(qa.data(), no_inertia.data(), 0.0, at.data(), ahead.data());
    mass(qb.data(), no_inertia.data(), 0.0, at.data(), behind.data());
    const M7 m_dot = (ahead - behind) / (2 * kH);
    EXPECT_NEAR(dq.dot(c), 0.5 * dq.dot(m_dot * dq), 1e-6);
  }
}

TEST(ModelLibrary, TheServerHandsOutTheLibrary) {
  struct Still final : ArmBackend {
    void Configure() override {}
    void Start() override {}
    BackendStatus Read(ArmState* s) override {
      *s = ArmState{};
      return BackendStatus::kOk;
    }
    BackendStatus Write(const ArmCommand&) override { return BackendStatus::kOk; }
    void Stop() noexcept override {}
  } arm;
  hw::RobotServerOptions o;
  o.command_port = 0;
  o.gripper_port = 0;
  hw::RobotServer server(&arm, o);
  server.Start();
  ProtocolClient c;
  ASSERT_TRUE(c.Open(server.command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  const wire::LoadModelLibraryRequest req{wire::Architecture::kX64, wire::System::kLinux};
  c.Send(wire::Command::kLoadModelLibrary, &req, sizeof(req));
  const auto r = c.Receive();
  ASSERT_TRUE(r.has_value());
  ASSERT_FALSE(r->payload.empty());
  EXPECT_EQ(r->status(), static_cast<std::uint8_t>(wire::ModelLibraryStatus::kSuccess));
  std::ifstream in(RAD_PANDA_MODEL_LIBRARY, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  const std::vector<std::uint8_t> served(r->payload.begin() + 1, r->payload.end());
  EXPECT_EQ(served, file);
}

}  // namespace
}  // namespace rad::testing
