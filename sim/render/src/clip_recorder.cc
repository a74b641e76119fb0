#include "rad/render/clip_recorder.h"

namespace rad::render {
namespace {

VideoOptions ToVideo(const ClipOptions& options) {
  VideoOptions video;
  video.width = options.render.width;
  video.height = options.render.height;
  video.fps = options.fps;
  video.crf = options.crf;
  video.ffmpeg = options.ffmpeg;
  return video;
}

}  // namespace

ClipRecorder::ClipRecorder(const mjModel& model, const std::string& path,
                           const ClipOptions& options, double start_time_s)
    : options_(options),
      renderer_(model, options.render),
      video_(path, ToVideo(options)),
      clock_(options.fps, start_time_s) {}

int ClipRecorder::Capture(const mjData& data, const HudInfo* hud) {
  const int due = clock_.FramesDue(data.time);
  if (due == 0) return 0;
  const Image& image = renderer_.Render(data, options_.camera, hud);
  for (int i = 0; i < due; ++i) video_.AddFrame(image);
  return due;
}

void ClipRecorder::Finish() { video_.Finish(); }

}  // namespace rad::render
