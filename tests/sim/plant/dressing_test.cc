// Closed-loop checks of the sleeve and the snags with a test-side impedance driver pulling the
// sleeve from the hand to the shoulder (the real dressing controller is tested elsewhere).
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dressing_util.h"

namespace rad::sim::testing {
namespace {

class Dressing : public MujocoTest {};

struct DriveResult {
  double peak_n = 0.0;  // largest |O_F_ext_hat_K| force
  double final_progress = 0.0;
  double last_n = 0.0;
};

// Drives along the path for `seconds`; `each` runs after every tick.
template <typename Each>
DriveResult Drive(SimBackend* sim, PathDriver* drv, double seconds, Each each) {
  DriveResult r;
  ArmState s;
  for (int k = 0; k < static_cast<int>(seconds / 1e-3); ++k) {
    sim->Read(&s);
    EXPECT_EQ(sim->Write(drv->Command(s)), BackendStatus::kOk) << sim->LastError();
    sim->Read(&s);
    r.last_n = ForceNorm(s.O_F_ext_hat_K);
    r.peak_n = std::max(r.peak_n, r.last_n);
    each(s);
  }
  r.final_progress = sim->PathProgress();
  return r;
}
DriveResult Drive(SimBackend* sim, PathDriver* drv, double seconds) {
  return Drive(sim, drv, seconds, [](const ArmState&) {});
}

TEST_F(Dressing, NoSnagStaysInTheNormalBandAllTheWayToTheShoulder) {
  SimBackend sim(DefaultConfig());
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  double early_peak = 0.0;
  const DriveResult r = Drive(&sim, &drv, 10.0, [&](const ArmState& s) {
    if (s.time_s < 1.0) early_peak = std::max(early_peak, ForceNorm(s.O_F_ext_hat_K));
  });
  std::printf("no snag: peak %.2f N, start-up %.2f N, progress %.3f\n", r.peak_n, early_peak,
              r.final_progress);
  EXPECT_LT(r.peak_n, 15.0);
  EXPECT_GT(r.final_progress, 0.97);
  // The sleeve is felt: its weight and drag, not a zero reading.
  EXPECT_GT(r.peak_n, 1.0);
}

// One seed of the tube in the unit suite (the long suite runs 20).
TEST_F(Dressing, TubeGoesOnToTheShoulderInTheNormalBand) {
  const TubeDressing r = DressWithTube(1);
  std::printf("tube: peak %.2f N, progress %.3f, armhole %.3f m, cuff %.3f m of %.3f m\n", r.peak_n,
              r.final_progress, r.armhole_arc_m, r.cuff_arc_m, r.path_m);
  EXPECT_LT(r.peak_n, 15.0);
  EXPECT_GT(r.peak_n, 1.0);
  EXPECT_GT(r.final_progress, 0.97);
  EXPECT_GT(r.armhole_arc_m, r.path_m - 0.08);
  EXPECT_GT(r.cuff_arc_m, -0.02);  // the fingers are out of the cuff
  EXPECT_EQ(r.warnings, 0);
}

// The trial's hand-over before the robot pulls: the sleeve settles on the hand [s].
constexpr double kHandOverS = 3.0;

// While the robot waits (greeting, hand-over, alignment: seconds in a trial) the gathered tube
// stays on the hand: the hand still passes through every ring, none has slid off the fingertips.
// Without the dry friction in its joints the rings slip off within a second and the sleeve hangs
// from the gripper.
TEST_F(Dressing, TubeStaysGatheredOnTheHandWhileTheRobotWaits) {
  SimConfig c = DefaultConfig();
  c.sleeve.model = "tube";
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  const Eigen::Vector3d start = drv.Reference(0.0);
  drv.Restart(0.0, start, start);
  ArmState s;
  for (int k = 0; k < 8000; ++k) {  // 8 s
    sim.Read(&s);
    ASSERT_EQ(sim.Write(drv.Command(s)), BackendStatus::kOk) << sim.LastError();
  }
  const Keypoints k = sim.TrueKeypoints();
  const SleeveLayout layout = LayoutSleeve(c.sleeve);
  const Eigen::Vector3d axis = (k.hand - k.wrist).normalized();  // toward the fingertips
  const double fingertips_m = c.person.hand_length_m / 2;        // beyond the hand keypoint
  for (int i = 0; i < layout.rings; ++i) {
    const Eigen::Vector3d p = sim.RingPosition(i) - k.wrist;
    const double along = p.dot(axis) - (k.hand - k.wrist).norm();  // past the hand keypoint [m]
    const double off_axis = (p - p.dot(axis) * axis).norm();
    std::printf(
        "ring %d: %.3f m past the hand keypoint, %.3f m off the hand's axis (radius %.3f)\n", i,
        along, off_axis, layout.radius_m[i]);
    EXPECT_LT(along, fingertips_m - 0.01) << "ring " << i << " is off the fingertips";
    EXPECT_LT(off_axis, layout.radius_m[i]) << "ring " << i << " does not go round the hand";
  }
}

// Angle at the elbow between the upper arm and the forearm: 180 straight [deg].
double ElbowAngleDeg(const Keypoints& k) {
  const Eigen::Vector3d up = (k.shoulder - k.elbow).normalized();
  const Eigen::Vector3d fore = (k.wrist - k.elbow).normalized();
  return std::acos(std::clamp(up.dot(fore), -1.0, 1.0)) * 180.0 / M_PI;
}

// Freeing fabric at the elbow, a person with a flexed elbow straightens it half way toward the
// neutral posture's 10 degrees (45 -> 27.5 degrees of flexion) and holds it; a neutral arm has
// nothing to straighten.
TEST_F(Dressing, StraighteningTheElbowTowardNeutral) {
  SimConfig c = DefaultConfig();
  c.person.posture = "elbow_flexion";
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, 0.0);
  Drive(&sim, &drv, 1.0);
  const double before = ElbowAngleDeg(sim.TrueKeypoints());
  EXPECT_NEAR(180.0 - before, 45.0, 4.0);
  sim.MovePersonTowardNeutral(BodyRegion::kElbow, 0.5, 1.0);
  Drive(&sim, &drv, 3.0);
  const double after = ElbowAngleDeg(sim.TrueKeypoints());
  EXPECT_NEAR(180.0 - after, 27.5, 4.0);
  EXPECT_NEAR(sim.PersonMoves()[3], -17.5 * M_PI / 180.0, 1e-9);
  // A second move goes half of what is left, not the whole way again.
  sim.MovePersonTowardNeutral(BodyRegion::kElbow, 0.5, 0.5);
  EXPECT_NEAR(sim.PersonMoves()[3], -26.25 * M_PI / 180.0, 1e-9);

  SimConfig n = DefaultConfig();
  SimBackend neutral(n);
  neutral.Configure();
  neutral.Start();
  neutral.MovePersonTowardNeutral(BodyRegion::kElbow, 1.0, 1.0);
  for (double a : neutral.PersonMoves()) EXPECT_EQ(a, 0.0);
}

// The thumb's place in the hand's frame [m].
Eigen::Vector3d ThumbInHand(const SimBackend& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  const int g = mj_name2id(m, mjOBJ_GEOM, "person_hand_thumb");
  const int b = m->geom_bodyid[g];
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * b);
  return r.transpose() * (Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) -
                          Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b));
}

// Freeing fabric on the hand, a thumb that points out is tucked in along the palm, all the way,
// over the move's time; one already along the palm does not move, nor does a move of nothing.
TEST_F(Dressing, TuckingInAThumbThatPointsOut) {
  SimConfig c = DefaultConfig();
  c.person.thumb_along_palm = false;
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, 0.0);
  Drive(&sim, &drv, 0.5);
  const Eigen::Vector3d out = ThumbInHand(sim);
  sim.MovePersonTowardNeutral(BodyRegion::kHand, 0.0, 1.0);
  Drive(&sim, &drv, 0.5);
  EXPECT_EQ(sim.ThumbTuck(), 0.0);
  sim.MovePersonTowardNeutral(BodyRegion::kHand, 0.5, 1.0);
  Drive(&sim, &drv, 0.5);
  EXPECT_NEAR(sim.ThumbTuck(), 0.5, 0.01);
  Drive(&sim, &drv, 1.0);
  EXPECT_EQ(sim.ThumbTuck(), 1.0);
  const Eigen::Vector3d in = ThumbInHand(sim);
  const double half_width = c.person.hand_width_m / 2;
  EXPECT_GT(out.z(), half_width);       // its middle beyond the hand's edge
  EXPECT_LT(in.z(), 0.9 * half_width);  // now over the palm
  EXPECT_LT(in.y(), out.y());           // and under it (the palm faces -y)

  SimBackend along(DefaultConfig());
  along.Configure();
  along.Start();
  along.MovePersonTowardNeutral(BodyRegion::kHand, 1.0, 1.0);
  EXPECT_EQ(along.ThumbTuck(), 0.0);
}

// A thumb pointing out catches the cuff: the force rises past the potential-snag band (15 N) from
// the contact alone, with no injected snag, after the sleeve has settled on the hand.
TEST_F(Dressing, TubeCuffCatchesOnAThumbPointingOut) {
  const TubeDressing r = DressWithTube(
      1, 10.0, [](PersonConfig* p) { p->thumb_along_palm = false; }, kHandOverS);
  std::printf("thumb out: peak %.2f N, progress %.3f, cuff %.3f m\n", r.peak_n, r.final_progress,
              r.cuff_arc_m);
  EXPECT_GT(r.peak_n, 15.0);
  EXPECT_EQ(r.warnings, 0);
}

class DressingEveryPosture : public MujocoTest,
                             public ::testing::WithParamInterface<const char*> {};

// The posture library's reach with the first version's sleeve (hoops), which slides over any
// posture. The tube catches on a bent elbow or wrist by itself (sim/README.md, "Postures").
TEST_P(DressingEveryPosture, NoSnagStaysInTheNormalBand) {
  SimConfig c = DefaultConfig();
  c.sleeve.model = "hoops";
  c.person.posture = GetParam();
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  const DriveResult r = Drive(&sim, &drv, 11.0);
  std::printf("%s: peak %.2f N, progress %.3f\n", GetParam(), r.peak_n, r.final_progress);
  EXPECT_LT(r.peak_n, 15.0);
  EXPECT_GT(r.final_progress, 0.97);
}

INSTANTIATE_TEST_SUITE_P(Postures, DressingEveryPosture,
                         ::testing::Values("shoulder_adduction_internal_rotation", "elbow_flexion",
                                           "forearm_pronation", "wrist_flexion"));

TEST_F(Dressing, SevereSnagEscalatesWhileTheRobotPushesAndDropsWhenItRetracts) {
  SimConfig c = DefaultConfig();
  c.snags = {CaughtOnForearm(1500.0, 0.02, SnagRelease::kNever)};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  double t_cross = -1.0, after_half_s = 0.0, after_1_s = 0.0;
  const DriveResult push = Drive(&sim, &drv, 8.0, [&](const ArmState& s) {
    const double f = ForceNorm(s.O_F_ext_hat_K);
    if (t_cross < 0 && f > 35.0) t_cross = s.time_s;
    if (t_cross > 0 && std::abs(s.time_s - t_cross - 0.5) < 5e-4) after_half_s = f;
    if (t_cross > 0 && std::abs(s.time_s - t_cross - 1.0) < 5e-4) after_1_s = f;
  });
  std::printf("severe: %.1f N 0.5 s after the 35 N crossing, %.1f N after 1 s\n", after_half_s,
              after_1_s);
  std::printf("severe: peak %.2f N (crossed 35 N at %.2f s), tension %.1f N\n", push.peak_n,
              t_cross, sim.Snag(0).peak_tension_n);
  EXPECT_TRUE(sim.Snag(0).active);
  ASSERT_GT(t_cross, 0.0);
  EXPECT_GT(push.peak_n, 40.0);  // with no strategy it keeps climbing past the baseline's 40 N
  // Retract 0.15 m toward the hand.
  ArmState s;
  sim.Read(&s);
  const Eigen::Vector3d here = sim.TcpPosition();  // from where the TCP is, not the reference
  drv.Restart(
      s.time_s, here,
      here - 0.15 * (sim.StartKeypoints().shoulder - sim.StartKeypoints().hand).normalized());
  const DriveResult back = Drive(&sim, &drv, 3.0);
  std::printf("severe after retraction: %.2f N\n", back.last_n);
  EXPECT_LT(back.last_n, 10.0);
  EXPECT_FALSE(sim.Snag(0).released);  // a complex snag never lets go by itself
}

TEST_F(Dressing, LightSnagPeaksInThePotentialBand) {
  SimConfig c = DefaultConfig();
  c.snags = {CaughtOnForearm(45.0, 0.0, SnagRelease::kNever)};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  const DriveResult r = Drive(&sim, &drv, 10.0);
  std::printf("light: peak %.2f N, tension %.1f N\n", r.peak_n, sim.Snag(0).peak_tension_n);
  EXPECT_GT(r.peak_n, 15.0);
  EXPECT_LT(r.peak_n, 35.0);
}

// Two snags caught on the forearm: the one that cannot slip free holds the fabric even while the
// light one is tighter; the light one slips free by itself at its breakaway tension.
TEST_F(Dressing, LightSnagBreaksAwayAndTheOtherHoldsTheFabric) {
  SimConfig c = DefaultConfig();
  SnagConfig light = CaughtOnForearm(1500.0, 0.0, SnagRelease::kNever);
  light.breakaway_n = 12.0;
  SnagConfig held = CaughtOnForearm(45.0, 0.0, SnagRelease::kNever);
  c.snags = {light, held};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  EXPECT_EQ(sim.HoldingSnag(), -1);
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  bool held_won = false;  // both taut, the light one tighter: the other one holds
  Drive(&sim, &drv, 10.0, [&](const ArmState&) {
    const SnagStatus& a = sim.Snag(0);
    const SnagStatus& b = sim.Snag(1);
    if (a.active && a.tension_n > b.tension_n && b.tension_n > 0.0) {
      EXPECT_EQ(sim.HoldingSnag(), 1);
      held_won = true;
    }
  });
  EXPECT_TRUE(sim.Snag(0).released);
  EXPECT_GE(sim.Snag(0).peak_tension_n, 12.0);
  EXPECT_LT(sim.Snag(0).peak_tension_n, 40.0);  // let go at about its breakaway, not later
  EXPECT_FALSE(sim.Snag(1).released);
  EXPECT_TRUE(held_won);
  if (sim.Snag(1).tension_n > 0.0) {
    EXPECT_EQ(sim.HoldingSnag(), 1);
  }
}

// A snag placed after the one before it: nothing until that one lets go, then it catches once
// the held ring has gone 3 cm further along the path; a limb snag takes the segment under the
// path there (the forearm before the elbow).
TEST_F(Dressing, ASnagPlacedAfterThePreviousCatchesOnlyOnceThatLetGo) {
  SimConfig c = DefaultConfig();
  SnagConfig first = CaughtOnForearm(1500.0, 0.0, SnagRelease::kNever);
  first.breakaway_n = 12.0;
  SnagConfig next = CaughtOnForearm(1500.0, 0.0, SnagRelease::kNever);
  next.trigger_progress = -1.0;
  next.trigger_after_previous_m = 0.03;
  next.anchor = SnagAnchor::kLimb;
  c.snags = {first, next};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  double released_at_m = -1.0;
  double caught_at_m = -1.0;
  Drive(&sim, &drv, 10.0, [&](const ArmState&) {
    if (released_at_m < 0.0 && sim.Snag(0).released) released_at_m = sim.ForwardTravel();
    if (caught_at_m < 0.0 && sim.Snag(1).active) caught_at_m = sim.ForwardTravel();
    if (!sim.Snag(0).released) {
      EXPECT_FALSE(sim.Snag(1).active);
    }
  });
  ASSERT_GT(released_at_m, 0.0);
  ASSERT_GT(caught_at_m, 0.0);
  EXPECT_NEAR(sim.Snag(0).release_travel_m, released_at_m, 1e-9);
  EXPECT_NEAR(caught_at_m - released_at_m, 0.03, 0.002);  // within a tick's travel and more
  // Caught on the forearm: the snag's reaction is felt there.
  EXPECT_GT(sim.Snag(1).peak_tension_n, 0.0);
  EXPECT_EQ(sim.model()->site_bodyid[mj_name2id(sim.model(), mjOBJ_SITE, "snag1_anchor")],
            mj_name2id(sim.model(), mjOBJ_BODY, "person_forearm"));
}

// Forward travel only grows: going back along the path adds nothing.
TEST_F(Dressing, ForwardTravelCountsOnlyProgress) {
  SimBackend sim(DefaultConfig());
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  Drive(&sim, &drv, 2.0);
  const double out = sim.ForwardTravel();
  EXPECT_GT(out, 0.1);
  const Eigen::Vector3d here = sim.TcpPosition();
  drv.Restart(
      sim.time_s(), here,
      here - 0.08 * (sim.StartKeypoints().shoulder - sim.StartKeypoints().hand).normalized());
  Drive(&sim, &drv, 1.5);
  EXPECT_LT(sim.ForwardTravel() - out, 0.01);  // settling jitter at most
}

TEST_F(Dressing, SimpleSnagLetsGoAfterRetraction) {
  SimConfig c = DefaultConfig();
  SnagConfig snag = CaughtOnForearm(1500.0, 0.02, SnagRelease::kRetraction);
  snag.retract_distance_m = 0.05;
  c.snags = {snag};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  double t_cross = -1.0;
  Drive(&sim, &drv, 8.0, [&](const ArmState& s) {
    if (t_cross < 0 && ForceNorm(s.O_F_ext_hat_K) > 35.0) {
      t_cross = s.time_s;
      const Eigen::Vector3d here = sim.TcpPosition();
      drv.Restart(
          s.time_s, here,
          here - 0.1 * (sim.StartKeypoints().shoulder - sim.StartKeypoints().hand).normalized());
    }
  });
  ASSERT_GT(t_cross, 0.0);
  EXPECT_TRUE(sim.Snag(0).released);
  EXPECT_GT(sim.Snag(0).release_time_s, t_cross);
}

TEST_F(Dressing, PersonHelpFreesTheSnagAfterTheFixingTime) {
  SimConfig c = DefaultConfig();
  SnagConfig snag = CaughtOnForearm(1500.0, 0.02, SnagRelease::kPersonHelp);
  snag.fixing_time_s = 2.0;
  c.snags = {snag};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  Drive(&sim, &drv, 5.0);
  ASSERT_TRUE(sim.Snag(0).active);
  const double tension = sim.Snag(0).tension_n;
  EXPECT_GT(tension, 10.0);
  sim.SetPersonHelping(true);
  Drive(&sim, &drv, 1.9);
  EXPECT_TRUE(sim.Snag(0).active);
  Drive(&sim, &drv, 0.2);
  EXPECT_TRUE(sim.Snag(0).released);
  EXPECT_EQ(sim.Snag(0).tension_n, 0.0);
}

TEST_F(Dressing, DirectForceFollowsItsProfile) {
  SimConfig c = DefaultConfig();
  SnagConfig tug;
  tug.kind = SnagKind::kDirectForce;
  tug.ring = 2;
  tug.trigger_time_s = 1.0;
  tug.trigger_progress = -1;
  tug.profile_s_n = {{0.0, 0.0}, {0.5, 20.0}, {1.0, 20.0}, {1.5, 0.0}};
  c.snags = {tug};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, 0.0);
  double at_plateau = 0.0;
  Drive(&sim, &drv, 3.0, [&](const ArmState& s) {
    if (std::abs(s.time_s - 2.0) < 5e-4) at_plateau = ForceNorm(s.O_F_ext_hat_K);
  });
  EXPECT_NEAR(sim.Snag(0).peak_tension_n, 20.0, 0.05);
  EXPECT_NEAR(at_plateau, 20.0, 3.0);  // the tug reaches the hand through the sleeve
  EXPECT_TRUE(sim.Snag(0).released);
}

// Same configuration and seed: byte-identical states tick by tick; another seed differs.
std::vector<ArmState> Record(std::uint64_t seed, double seconds) {
  SimConfig c = DefaultConfig();
  c.seed = seed;
  c.snags = {CaughtOnForearm(800.0, 0.02, SnagRelease::kRetraction)};
  c.motions = {PersonMotionConfig{"elbow_flexion", 1.0, 0.3, 0.2}};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  std::vector<ArmState> out;
  Drive(&sim, &drv, seconds, [&](const ArmState& s) { out.push_back(s); });
  return out;
}

// Bit for bit, so that -0.0 against 0.0 or two different NaNs count as a difference.
template <std::size_t N>
bool SameBits(const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

bool SameBytes(const ArmState& a, const ArmState& b) {
  return SameBits(a.q, b.q) && SameBits(a.dq, b.dq) && SameBits(a.tau_J, b.tau_J) &&
         SameBits(a.O_F_ext_hat_K, b.O_F_ext_hat_K) && SameBits(a.O_T_EE, b.O_T_EE);
}

TEST_F(Dressing, SameSeedGivesByteIdenticalRuns) {
  const std::vector<ArmState> a = Record(11, 4.0);
  const std::vector<ArmState> b = Record(11, 4.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(SameBytes(a[i], b[i])) << "tick " << i;
  const std::vector<ArmState> other = Record(12, 0.5);
  bool differs = false;
  for (std::size_t i = 0; i < other.size(); ++i) differs |= !SameBytes(a[i], other[i]);
  EXPECT_TRUE(differs);
}

TEST_F(Dressing, TwentySecondsWithoutNanOrWarning) { Endurance(20.0); }

}  // namespace
}  // namespace rad::sim::testing
