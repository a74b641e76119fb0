#include "rad/render/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "temp_file.h"

extern char** environ;

namespace rad::render {
namespace {

constexpr size_t kMaxLogChars = 2000;  // of ffmpeg's messages quoted in an error

std::string ReadLog(std::FILE* log) {
  if (log == nullptr) return "";
  std::fflush(log);
  std::rewind(log);
  std::string text;
  char buffer[512];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, log)) > 0) text.append(buffer, n);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.size() > kMaxLogChars) text = "..." + text.substr(text.size() - kMaxLogChars);
  return text;
}

// Writes all of `data` to the pipe; false when ffmpeg has closed its end. SIGPIPE is held back for
// the write so a dead encoder gives an error here instead of ending the whole program.
bool WriteAll(int fd, const uint8_t* data, size_t size) {
  sigset_t pipe_only;
  sigset_t previous;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_only, &previous);
  bool ok = true;
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    done += static_cast<size_t>(n);
  }
  if (!ok && errno == EPIPE) {
    // Consume the SIGPIPE this thread raised so it does not fire once unblocked.
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &zero) > 0) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

std::string FormatFps(double fps) {
  std::ostringstream out;
  out.precision(10);
  out << fps;
  return out.str();
}

}  // namespace

std::string FindProgram(const std::string& program) {
  auto executable = [](const std::string& file) {
    struct stat info {};
    return ::stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
           (info.st_mode & 0111) != 0 && ::access(file.c_str(), X_OK) == 0;
  };
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos) return executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    std::string candidate = dir;
    candidate.append("/").append(program);
    if (executable(candidate)) return candidate;
    start = end + 1;
  }
  return "";
}

VideoWriter::VideoWriter(const std::string& path, const VideoOptions& options)
    : path_(path), options_(options) {
  if (options.width < 16 || options.height < 16 || options.width % 2 != 0 ||
      options.height % 2 != 0) {
    throw RenderError("video size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) +
                      " is not supported: width and height must be even and at least 16 pixels "
                      "(H.264 in yuv420p halves the colour resolution)");
  }
  if (!(options.fps > 0.0) || options.fps > 1000.0) {
    throw RenderError("video frame rate must lie in (0, 1000] frames per second");
  }
  if (options.crf < 0 || options.crf > 51) throw RenderError("video crf must lie in [0, 51]");
  const std::string ffmpeg = FindProgram(options.ffmpeg);
  if (ffmpeg.empty()) {
    throw RenderError("cannot make the video '" + path + "': the program '" + options.ffmpeg +
                      "' was not found on PATH. Install it (apt-get install ffmpeg) or run "
                      "./scripts/setup.sh");
  }

  int temp_fd = -1;
  temp_path_ = CreateTempBeside(path, &temp_fd);
  ::close(temp_fd);
  log_ = std::tmpfile();
  int fds[2] = {-1, -1};
  if (log_ == nullptr || ::pipe2(fds, O_CLOEXEC) != 0) {
    const int error = errno;
    Abort();
    throw RenderError(std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  pipe_fd_ = fds[1];

  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  const std::string fps = FormatFps(options.fps);
  std::vector<std::string> args = {ffmpeg,
                                   "-hide_banner",
                                   "-nostats",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-r",
                                   fps,
                                   "-i",
                                   "pipe:0",
                                   "-an",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   "veryfast",
                                   "-crf",
                                   std::to_string(options.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-r",
                                   fps,
                                   "-movflags",
                                   "+faststart",
                                   "-f",
                                   "mp4",
                                   temp_path_};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fileno(log_), STDERR_FILENO);
  const int spawned = posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    pid_ = -1;
    Abort();
    throw RenderError("cannot start '" + ffmpeg + "': " + std::strerror(spawned));
  }
}

VideoWriter::~VideoWriter() {
  if (!finished_) Abort();
  if (log_ != nullptr) std::fclose(log_);
}

void VideoWriter::Abort() {
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (!temp_path_.empty()) {
    std::remove(temp_path_.c_str());
    temp_path_.clear();
  }
}

void VideoWriter::AddFrame(const Image& image) {
  if (finished_ || pipe_fd_ < 0) throw RenderError("video '" + path_ + "' is already closed");
  if (image.width != options_.width || image.height != options_.height ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw RenderError("frame of " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " does not match the video's " +
                      std::to_string(options_.width) + "x" + std::to_string(options_.height));
  }
  if (!WriteAll(pipe_fd_, image.rgb.data(), image.rgb.size())) {
    const std::string log = ReadLog(log_);
    Abort();
    throw RenderError("ffmpeg stopped while writing '" + path_ + "'" +
                      (log.empty() ? std::string() : ": " + log));
  }
  ++frames_;
}

void VideoWriter::Finish() {
  if (finished_) return;
  if (pipe_fd_ < 0) throw RenderError("video '" + path_ + "' was abandoned after an error");
  if (frames_ == 0) {
    Abort();
    throw RenderError("video '" + path_ + "' has no frames: nothing was written");
  }
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  pid_t waited = -1;
  while ((waited = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string log = ReadLog(log_);
    Abort();
    const std::string how = waited < 0 ? std::string("could not be waited for")
                            : WIFEXITED(status)
                                ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                : std::string("was killed by a signal");
    throw RenderError("ffmpeg " + how + " while writing '" + path_ + "'" +
                      (log.empty() ? std::string() : ": " + log));
  }
  const std::string temp = temp_path_;
  temp_path_.clear();
  CommitTemp(temp, path_);
  finished_ = true;
}

}  // namespace rad::render
