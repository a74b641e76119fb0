// Snag and endurance helpers shared by the dressing tests and the long test.
#pragma once

#include "sim_test_util.h"

namespace rad::sim::testing {

constexpr double kSpeed = 0.08;  // m/s, within the study's 0.05-0.1 m/s

inline SnagConfig CaughtOnForearm(double stiffness, double slack, SnagRelease release) {
  SnagConfig s;
  s.name = "caught";
  s.kind = SnagKind::kFabricCaught;
  s.ring = 1;  // next to the held opening: little chain slack before it pulls
  s.trigger_progress = 0.25;
  s.anchor = SnagAnchor::kForearm;
  s.stiffness_n_per_m = stiffness;
  s.damping_ns_per_m = 10.0;
  s.slack_m = slack;
  s.release = release;
  return s;
}

// Back and forth along the arm with person motions and a snag that comes and goes.
inline void Endurance(double seconds) {
  SimConfig c = DefaultConfig();
  c.snags = {CaughtOnForearm(1200.0, 0.02, SnagRelease::kRetraction)};
  c.motions = {PersonMotionConfig{"shoulder_abduction", 2.0, 20.0, -0.15},
               PersonMotionConfig{"elbow_flexion", 9.0, 0.25, 0.3}};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  const Eigen::Vector3d hand = drv.Reference(0.0);
  const Eigen::Vector3d shoulder = drv.Reference(1e3);
  bool outward = true;
  double leg_start = 0.0;
  ArmState s;
  for (int k = 0; k < static_cast<int>(seconds / 1e-3); ++k) {
    sim.Read(&s);
    if (s.time_s - leg_start > 10.0) {  // turn around every 10 s
      outward = !outward;
      leg_start = s.time_s;
      const Eigen::Vector3d here = drv.Reference(s.time_s);
      drv.Restart(s.time_s, here, outward ? shoulder : hand);
    }
    ASSERT_EQ(sim.Write(drv.Command(s)), BackendStatus::kOk) << sim.LastError();
    sim.Read(&s);
    for (int j = 0; j < 7; ++j) ASSERT_TRUE(std::isfinite(s.q[j]) && std::isfinite(s.dq[j]));
    for (double f : s.O_F_ext_hat_K) ASSERT_TRUE(std::isfinite(f));
  }
  EXPECT_EQ(sim.WarningCount(), 0);
  for (int i = 0; i < sim.model()->nq; ++i) ASSERT_TRUE(std::isfinite(sim.data()->qpos[i]));
}

}  // namespace rad::sim::testing
