#include "rad/render/frame_clock.h"

#include <cmath>
#include <string>

#include "rad/render/image.h"

namespace rad::render {
namespace {
// A frame counts as due this many frames early: absorbs rounding in summed physics steps.
constexpr double kDueToleranceFrames = 1e-6;
}  // namespace

FrameClock::FrameClock(double fps, double start_time_s) : fps_(fps), start_time_s_(start_time_s) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw RenderError("frame rate must be a positive number of frames per second, got " +
                      std::to_string(fps));
  }
}

int FrameClock::FramesDue(double sim_time_s) {
  if (!std::isfinite(sim_time_s)) return 0;
  const double frames = (sim_time_s - start_time_s_) * fps_ + kDueToleranceFrames;
  if (frames < 0.0) return 0;
  // Frames 0..floor(frames) are due by now.
  const auto due = static_cast<int64_t>(std::floor(frames)) + 1;
  if (due <= taken_) return 0;
  const int64_t count = due - taken_;
  taken_ = due;
  return static_cast<int>(count);
}

double FrameClock::next_frame_time_s() const {
  return start_time_s_ + static_cast<double>(taken_) / fps_;
}

}  // namespace rad::render
