#include "rad/speech/stream.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rad::speech {

StreamListener::StreamListener(const std::string& source, const EndpointerOptions& options)
    : source_(source), endpointer_(options) {
  if (source == "-") {
    fd_ = 0;
  } else {
    fd_ = ::open(source.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw AudioError(source + ": cannot open (" + std::strerror(errno) + ")");
    owns_fd_ = true;
  }
  thread_ = std::thread([this] { Run(); });
}

StreamListener::~StreamListener() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (owns_fd_) ::close(fd_);
}

std::vector<Segment> StreamListener::Take() {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Segment> out;
  out.swap(ready_);
  return out;
}

std::string StreamListener::error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void StreamListener::Run() {
  std::vector<unsigned char> bytes;
  bool header_checked = false;
  bool odd = false;  // a byte of a sample carried to the next read
  unsigned char carry = 0;
  std::vector<std::int16_t> samples;
  auto fail = [&](const std::string& why) {
    const std::lock_guard<std::mutex> lock(mutex_);
    error_ = source_ + ": " + why;
  };
  auto deliver = [&](std::vector<Segment> segments) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (Segment& s : segments) {
      const std::string at = std::to_string(s.start_s);
      s.audio.source = source_ + "@" + at.substr(0, at.find('.') + 3) + "s";
      ready_.push_back(std::move(s));
    }
  };
  unsigned char buffer[6400];  // 0.2 s
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, 100);
    if (r < 0 && errno != EINTR) {
      fail(std::string("cannot read (") + std::strerror(errno) + ")");
      break;
    }
    if (r <= 0) continue;
    const ssize_t n = ::read(fd_, buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      fail(std::string("cannot read (") + std::strerror(errno) + ")");
      break;
    }
    if (n == 0) break;  // end of the stream
    const unsigned char* data = buffer;
    std::size_t size = static_cast<std::size_t>(n);
    if (!header_checked) {
      // A WAV header, if there is one, comes first: its format must be the model's.
      bytes.insert(bytes.end(), data, data + size);
      if (bytes.size() < 4) continue;
      std::size_t skip = 0;
      if (std::memcmp(bytes.data(), "RIFF", 4) == 0) {
        std::optional<WavData> header;
        try {
          header = ParseWavHeader(bytes, source_, bytes.size() >= 4096);
        } catch (const AudioError& e) {
          const std::lock_guard<std::mutex> lock(mutex_);
          error_ = e.what();
          break;
        }
        if (!header) continue;  // the header may come in more than one read
        skip = header->offset;
      }
      header_checked = true;
      data = bytes.data() + skip;
      size = bytes.size() - skip;
    }
    samples.clear();
    std::size_t k = 0;
    if (odd && size > 0) {
      samples.push_back(static_cast<std::int16_t>(carry | data[0] << 8U));
      k = 1;
      odd = false;
    }
    for (; k + 1 < size; k += 2) {
      samples.push_back(static_cast<std::int16_t>(data[k] | data[k + 1] << 8U));
    }
    if (k < size) {
      carry = data[k];
      odd = true;
    }
    deliver(endpointer_.Push(samples));
  }
  std::vector<Segment> last;
  if (std::optional<Segment> s = endpointer_.Flush()) last.push_back(std::move(*s));
  deliver(std::move(last));
  ended_ = true;
}

}  // namespace rad::speech
