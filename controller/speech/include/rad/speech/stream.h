// A continuous audio stream read on a thread of its own and cut into utterances (Endpointer):
// 16 kHz mono 16-bit PCM, raw or behind a WAV header, from stdin ("-"), a file or a FIFO. A
// microphone gets there through sox or arecord, e.g.
//   sox -d -t raw -r 16000 -c 1 -b 16 -e signed-integer - | rad asr listen -
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rad/speech/endpointer.h"

namespace rad::speech {

class StreamListener {
 public:
  // Opens `source` and starts reading. @throws AudioError naming it when it cannot be opened.
  explicit StreamListener(const std::string& source, const EndpointerOptions& options = {});
  ~StreamListener();  // stops reading (within 0.1 s) and closes the source
  StreamListener(const StreamListener&) = delete;
  StreamListener& operator=(const StreamListener&) = delete;

  // The utterances that ended since the last call, in order; each Segment's audio.source is
  // "SOURCE@START s".
  std::vector<Segment> Take();
  // The stream ended (end of file, or an error) and its last utterance is queued.
  [[nodiscard]] bool ended() const { return ended_.load(); }
  // Why it ended early: a header that is not 16 kHz mono PCM16, a read error; empty otherwise.
  [[nodiscard]] std::string error() const;

 private:
  void Run();

  std::string source_;
  int fd_ = -1;
  bool owns_fd_ = false;
  Endpointer endpointer_;
  mutable std::mutex mutex_;
  std::vector<Segment> ready_;
  std::string error_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> ended_{false};
  std::thread thread_;
};

}  // namespace rad::speech
