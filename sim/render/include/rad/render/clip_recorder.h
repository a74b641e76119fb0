// Records a clip while a simulation runs: call Capture() after every physics step and it renders
// only when a video frame is due (every 1/fps of sim time).
#pragma once

#include <string>

#include "rad/render/frame_clock.h"
#include "rad/render/offscreen_renderer.h"
#include "rad/render/video_writer.h"

namespace rad::render {

struct ClipOptions {
  RenderOptions render;
  CameraPreset camera;
  double fps = 30.0;
  int crf = 20;
  std::string ffmpeg = "ffmpeg";
};

class ClipRecorder {
 public:
  // @throws RenderError as OffscreenRenderer and VideoWriter do.
  ClipRecorder(const mjModel& model, const std::string& path, const ClipOptions& options,
               double start_time_s = 0.0);

  // Renders `data` when one or more frames are due at data.time; returns the frames written.
  int Capture(const mjData& data, const HudInfo* hud = nullptr);
  // Finalises the MP4. @throws RenderError.
  void Finish();

  [[nodiscard]] int frames() const { return video_.frames(); }
  [[nodiscard]] OffscreenRenderer& renderer() { return renderer_; }

 private:
  ClipOptions options_;
  OffscreenRenderer renderer_;
  VideoWriter video_;
  FrameClock clock_;
};

}  // namespace rad::render
