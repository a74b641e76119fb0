// PoseFilter: bounded follow speed, jump rejection, freshness and loss timing.
#include "rad/controller/pose_filter.h"

#include <gtest/gtest.h>

#include <limits>

namespace rad {
namespace {

PersonPose PoseAt(double stamp_s, const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  PersonPose p;
  p.stamp_s = stamp_s;
  p.valid = true;
  p.hand = Eigen::Vector3d(0.6, 0.0, 0.3) + shift;
  p.wrist = Eigen::Vector3d(0.5, 0.0, 0.3) + shift;
  p.elbow = Eigen::Vector3d(0.25, 0.0, 0.3) + shift;
  p.shoulder = Eigen::Vector3d(0.0, 0.0, 0.35) + shift;
  return p;
}

MotionConfig Config() {
  MotionConfig c;
  c.pose_follow_speed_mps = 0.3;
  c.pose_jump_reject_m = 0.15;
  c.pose_timeout_s = 0.5;
  return c;
}

TEST(PoseFilter, FirstReadingIsTakenAsIs) {
  PoseFilter f(Config());
  EXPECT_FALSE(f.seen());
  EXPECT_FALSE(f.Fresh(0.0));
  f.Update(PoseAt(0.0), 0.0, 1e-3);
  EXPECT_TRUE(f.seen());
  EXPECT_TRUE(f.Fresh(0.0));
  EXPECT_TRUE(f.keypoints()[1].isApprox(PoseAt(0.0).wrist));
}

TEST(PoseFilter, FollowsAMovingKeypointAtTheBoundedSpeed) {
  PoseFilter f(Config());
  f.Update(PoseAt(0.0), 0.0, 1e-3);
  // 10 cm away (under the jump limit): 0.3 m/s x 10 ms = 3 mm per 10 ms tick.
  const Eigen::Vector3d shift(0.0, 0.10, 0.0);
  f.Update(PoseAt(0.01, shift), 0.01, 0.01);
  EXPECT_NEAR((f.keypoints()[2] - PoseAt(0.0).elbow).norm(), 0.003, 1e-12);
  for (int i = 2; i < 100; ++i) f.Update(PoseAt(0.01 * i, shift), 0.01 * i, 0.01);
  EXPECT_TRUE(f.keypoints()[2].isApprox(PoseAt(0.0, shift).elbow, 1e-12));
}

TEST(PoseFilter, RejectsAJumpAndAStaleOrInvalidReading) {
  PoseFilter f(Config());
  f.Update(PoseAt(0.0), 0.0, 1e-3);
  f.Update(PoseAt(0.1, Eigen::Vector3d(0.0, 0.0, 0.2)), 0.1, 0.1);  // 20 cm: an outlier
  EXPECT_TRUE(f.keypoints()[0].isApprox(PoseAt(0.0).hand));
  PersonPose invalid = PoseAt(0.2, Eigen::Vector3d(0.0, 0.01, 0.0));
  invalid.valid = false;
  f.Update(invalid, 0.2, 0.1);
  PersonPose nan = PoseAt(0.3, Eigen::Vector3d(0.0, 0.01, 0.0));
  nan.elbow.x() = std::numeric_limits<double>::quiet_NaN();
  f.Update(nan, 0.3, 0.1);
  f.Update(PoseAt(-1.0, Eigen::Vector3d(0.0, 0.01, 0.0)), 0.3, 0.0);  // never captured
  EXPECT_TRUE(f.keypoints()[0].isApprox(PoseAt(0.0).hand));
  // The outlier and the unusable readings did not refresh the stamp.
  EXPECT_TRUE(f.Fresh(0.5));
  EXPECT_FALSE(f.Fresh(0.5001));
}

TEST(PoseFilter, LossTimingStartsWhenThePoseGoesStaleAndEndsWithAFreshReading) {
  PoseFilter f(Config());
  f.Update(PoseAt(0.0), 0.0, 1e-3);
  EXPECT_LT(f.lost_since_s(), 0.0);
  f.Update(PoseAt(0.0), 0.4, 0.4);  // same stamp, still fresh
  EXPECT_LT(f.lost_since_s(), 0.0);
  f.Update(PoseAt(0.0), 0.6, 0.2);
  EXPECT_DOUBLE_EQ(f.lost_since_s(), 0.6);
  f.Update(PoseAt(0.0), 2.0, 1.4);
  EXPECT_DOUBLE_EQ(f.lost_since_s(), 0.6);  // the loss began at 0.6 s, not later
  f.Update(PoseAt(2.0), 2.0, 1e-3);
  EXPECT_TRUE(f.Fresh(2.0));
  EXPECT_LT(f.lost_since_s(), 0.0);
  f.Reset();
  EXPECT_FALSE(f.seen());
  EXPECT_LT(f.lost_since_s(), 0.0);
}

}  // namespace
}  // namespace rad
