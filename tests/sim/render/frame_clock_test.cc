#include "rad/render/frame_clock.h"

#include <gtest/gtest.h>

#include "rad/render/image.h"

namespace rad::render {
namespace {

TEST(FrameClockTest, TakesOneFrameEveryThirtiethOfASecondAtAMillisecondStep) {
  FrameClock clock(30.0);
  int frames = 0;
  double t = 0.0;
  frames += clock.FramesDue(t);
  EXPECT_EQ(frames, 1);  // the initial state is frame 0
  for (int step = 0; step < 2000; ++step) {
    t += 0.001;  // summed steps, as mjData::time is
    frames += clock.FramesDue(t);
  }
  EXPECT_EQ(frames, 61);  // frames at 0, 1/30, ..., 60/30 s
  EXPECT_EQ(clock.frames_taken(), 61);
  EXPECT_NEAR(clock.next_frame_time_s(), 61.0 / 30.0, 1e-12);
}

TEST(FrameClockTest, FrameTimesLandOnTheFirstStepAtOrAfterThem) {
  FrameClock clock(30.0);
  const double dt = 1.0 / 3000.0;  // 100 steps per frame: summed time undershoots 1/30
  double t = 0.0;
  clock.FramesDue(t);
  int first_step = -1;
  for (int step = 1; step <= 200 && first_step < 0; ++step) {
    t += dt;
    if (clock.FramesDue(t) > 0) first_step = step;
  }
  EXPECT_EQ(first_step, 100);
}

TEST(FrameClockTest, LongPhysicsStepsOweSeveralFrames) {
  FrameClock clock(30.0);
  EXPECT_EQ(clock.FramesDue(0.0), 1);
  EXPECT_EQ(clock.FramesDue(0.1), 3);   // 1/30, 2/30, 3/30
  EXPECT_EQ(clock.FramesDue(0.1), 0);   // nothing new at the same time
  EXPECT_EQ(clock.FramesDue(0.05), 0);  // time going back owes nothing
}

TEST(FrameClockTest, StartTimeShiftsTheGrid) {
  FrameClock clock(10.0, 5.0);
  EXPECT_EQ(clock.FramesDue(4.9), 0);
  EXPECT_EQ(clock.FramesDue(5.0), 1);
  EXPECT_EQ(clock.FramesDue(5.05), 0);
  EXPECT_EQ(clock.FramesDue(5.1), 1);
}

TEST(FrameClockTest, RejectsANonPositiveRate) {
  EXPECT_THROW(FrameClock(0.0), RenderError);
  EXPECT_THROW(FrameClock(-30.0), RenderError);
}

}  // namespace
}  // namespace rad::render
