// When to take video frames while physics runs at its own step: frame k is due at sim time
// start + k / fps, counted in whole frames so that no drift builds up over long runs.
#pragma once

#include <cstdint>

namespace rad::render {

class FrameClock {
 public:
  // @pre fps > 0. @throws RenderError otherwise.
  explicit FrameClock(double fps = 30.0, double start_time_s = 0.0);

  // How many frames fell due up to `sim_time_s` since the last call (0 most steps, 1 at a frame
  // time, more when the physics step is longer than a frame). Marks them taken: write the current
  // image that many times to keep the clip in step with sim time.
  int FramesDue(double sim_time_s);

  [[nodiscard]] double fps() const { return fps_; }
  [[nodiscard]] int64_t frames_taken() const { return taken_; }
  // Sim time of the next frame (s).
  [[nodiscard]] double next_frame_time_s() const;

 private:
  double fps_;
  double start_time_s_;
  int64_t taken_ = 0;
};

}  // namespace rad::render
