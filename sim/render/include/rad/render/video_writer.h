// H.264 MP4 clips made by piping raw RGB frames into the ffmpeg program. The file appears under
// its final name only once ffmpeg has exited cleanly.
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <string>

#include "rad/render/image.h"

namespace rad::render {

struct VideoOptions {
  int width = 640;                // pixels, even (yuv420p halves the chroma)
  int height = 480;               // pixels, even
  double fps = 30.0;              // frames per second of the clip
  int crf = 20;                   // x264 constant quality, 0 (lossless) to 51; 20 looks clean
  std::string ffmpeg = "ffmpeg";  // program name (searched on PATH) or path
};

// Full path of `program` found on PATH (or `program` itself when it holds a '/'), or "" when it
// is not there or not executable.
[[nodiscard]] std::string FindProgram(const std::string& program);

class VideoWriter {
 public:
  // Starts ffmpeg writing to a hidden temporary file beside `path`. @throws RenderError when
  // ffmpeg is missing, the options are invalid or the folder is not writable.
  VideoWriter(const std::string& path, const VideoOptions& options);
  // Without a successful Finish(): stops ffmpeg and deletes the temporary file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // @pre image is width x height. @throws RenderError on a size mismatch or when ffmpeg stopped.
  void AddFrame(const Image& image);
  // Closes the stream, waits for ffmpeg and renames the clip to `path`. @throws RenderError with
  // ffmpeg's own message when it failed or when no frame was added.
  void Finish();

  [[nodiscard]] int frames() const { return frames_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  void Abort();

  std::string path_;
  std::string temp_path_;
  VideoOptions options_;
  pid_t pid_ = -1;
  int pipe_fd_ = -1;
  std::FILE* log_ = nullptr;  // ffmpeg's stderr, read back for error messages
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace rad::render
