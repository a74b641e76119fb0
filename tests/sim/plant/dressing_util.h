// Snag and endurance helpers shared by the dressing tests and the long test.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>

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

// Arc length [m] from the hand keypoint along hand -> wrist -> elbow -> shoulder of the point of
// that polyline nearest to p; negative beyond the hand keypoint, toward the fingertips.
inline double ArcAlongArm(const Keypoints& k, const Eigen::Vector3d& p) {
  const Eigen::Vector3d pts[4] = {k.hand, k.wrist, k.elbow, k.shoulder};
  double best_d = 1e9;
  double best_arc = 0.0;
  double arc = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d seg = pts[i + 1] - pts[i];
    const double len = seg.norm();
    const double t = std::clamp((p - pts[i]).dot(seg) / (len * len), i == 0 ? -1.0 : 0.0, 1.0);
    const double d = (pts[i] + t * seg - p).norm();
    if (d < best_d) {
      best_d = d;
      best_arc = arc + t * len;
    }
    arc += len;
  }
  return best_arc;
}

struct TubeDressing {
  double peak_n = 0.0;          // largest |O_F_ext_hat_K|
  double final_progress = 0.0;  // TCP along the path
  double armhole_arc_m = 0.0;   // ring 0 along the arm at the end
  double cuff_arc_m = 0.0;      // the last ring along the arm at the end
  double path_m = 0.0;          // hand keypoint to shoulder keypoint along the arm
  int warnings = 0;
};

// The tapered tube pulled from the hand to the shoulder at kSpeed, neutral posture, no snag.
// `hand`: changes to the person (a fist, the thumb out), applied after the defaults. `settle_s`:
// the robot holds still first while the sleeve settles on the hand, as in a trial's hand-over.
inline TubeDressing DressWithTube(std::uint64_t seed, double seconds = 10.0,
                                  const std::function<void(PersonConfig*)>& hand = {},
                                  double settle_s = 0.0) {
  SimConfig c = DefaultConfig();
  c.sleeve.model = "tube";
  c.person.thumb_along_palm = true;  // an abducted thumb catches the cuff (a snag of its own)
  if (hand) hand(&c.person);
  c.seed = seed;
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  TubeDressing r;
  ArmState s;
  const Eigen::Vector3d start = drv.Reference(0.0);
  const Eigen::Vector3d shoulder = drv.Reference(1e3);
  if (settle_s > 0.0) drv.Restart(0.0, start, start);
  bool settling = settle_s > 0.0;
  for (int k = 0; k < static_cast<int>((settle_s + seconds) / 1e-3); ++k) {
    sim.Read(&s);
    if (settling && k >= static_cast<int>(settle_s / 1e-3)) {
      drv.Restart(s.time_s, start, shoulder);
      settling = false;
    }
    EXPECT_EQ(sim.Write(drv.Command(s)), BackendStatus::kOk) << sim.LastError();
    sim.Read(&s);
    r.peak_n = std::max(r.peak_n, ForceNorm(s.O_F_ext_hat_K));
  }
  const Keypoints k = sim.TrueKeypoints();
  r.final_progress = sim.PathProgress();
  r.armhole_arc_m = ArcAlongArm(k, sim.RingPosition(0));
  r.cuff_arc_m = ArcAlongArm(k, sim.RingPosition(c.sleeve.tube.segments - 1));
  r.path_m = (k.wrist - k.hand).norm() + (k.elbow - k.wrist).norm() + (k.shoulder - k.elbow).norm();
  r.warnings = sim.WarningCount();
  return r;
}

}  // namespace rad::sim::testing
