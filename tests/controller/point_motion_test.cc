#include "rad/controller/point_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rad {
namespace {

TEST(PointMotion, ArrivesAtRestWithBoundedAcceleration) {
  PointMotion m(0.3);
  m.Reset({0, 0, 0});
  const Eigen::Vector3d target(0.3, 0.1, -0.05);
  double last_v = 0.0;
  double max_dv = 0.0;
  bool arrived = false;
  int ticks = 0;
  while (!arrived && ticks < 100000) {
    arrived = m.Step(target, 0.1, 1e-3);
    if (!arrived) max_dv = std::max(max_dv, std::abs(m.speed() - last_v));
    last_v = m.speed();
    EXPECT_LE(m.speed(), 0.1 + 1e-12);
    ++ticks;
  }
  ASSERT_TRUE(arrived);
  EXPECT_EQ(m.position(), target);
  EXPECT_EQ(m.speed(), 0.0);
  EXPECT_LE(max_dv, 2 * 0.3 * 1e-3 + 1e-12);
  EXPECT_LE(last_v, 4 * 0.3 * 1e-3);  // the arrival tick drops at most 4 a dt to rest
  // Trapezoid: d / v + v / a for d = 0.3202 m, v = 0.1 m/s, a = 0.3 m/s^2.
  EXPECT_NEAR(ticks * 1e-3, target.norm() / 0.1 + 0.1 / 0.3, 0.02);
}

TEST(PointMotion, SpeedFactorChangesNeverMakeTheVelocityJump) {
  PointMotion m(0.3);
  m.Reset({0, 0, 0});
  const Eigen::Vector3d target(1.0, 0, 0);
  double last_v = 0.0;
  for (int i = 0; i < 6000; ++i) {
    const double factor = (i / 500) % 2 == 0 ? 1.0 : 0.25;  // step changes every 0.5 s
    m.Step(target, 0.08 * factor, 1e-3);
    EXPECT_LE(std::abs(m.speed() - last_v), 2 * 0.3 * 1e-3 + 1e-12) << i;
    last_v = m.speed();
  }
}

TEST(PointMotion, FollowsAMovingTarget) {
  PointMotion m(0.5);
  m.Reset({0, 0, 0});
  Eigen::Vector3d target(0.2, 0, 0);
  for (int i = 0; i < 3000; ++i) {
    target.y() = 0.05 * std::min(1.0, i / 1000.0);
    m.Step(target, 0.2, 1e-3);
  }
  EXPECT_LT((m.position() - target).norm(), 1e-9);
}

TEST(PointMotion, ZeroSpeedCapBrakesToAStop) {
  PointMotion m(0.3);
  m.Reset({0, 0, 0});
  for (int i = 0; i < 1000; ++i) m.Step({1, 0, 0}, 0.1, 1e-3);
  ASSERT_NEAR(m.speed(), 0.1, 1e-9);
  int ticks = 0;
  while (m.speed() > 0.0 && ticks < 1000) {
    m.Step({1, 0, 0}, 0.0, 1e-3);
    ++ticks;
  }
  EXPECT_EQ(m.speed(), 0.0);
  EXPECT_NEAR(ticks * 1e-3, 0.1 / (2 * 0.3), 2e-3);  // brakes at up to twice the ramp rate
}

}  // namespace
}  // namespace rad
