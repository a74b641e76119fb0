// WAV files as the recognizer takes them: RIFF/WAVE, PCM, 16-bit, mono, 16 kHz (what the en-us
// acoustic model was trained on). Anything else is refused with a message that names the file
// and what is wrong with it, never guessed at.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rad::speech {

inline constexpr int kSampleRateHz = 16000;

class AudioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Audio {
  std::string source;                 // the file it came from
  std::vector<std::int16_t> samples;  // mono, kSampleRateHz
  [[nodiscard]] double duration_s() const {
    return static_cast<double>(samples.size()) / kSampleRateHz;
  }
};

// @throws AudioError naming `path`: missing, unreadable, empty, not RIFF/WAVE, not PCM, not 16-bit,
// not mono, not 16 kHz, or truncated (the data chunk runs past the end of the file).
Audio ReadWav(const std::string& path);
// The same from bytes already read (`source` names them in errors).
Audio ParseWav(const std::vector<std::uint8_t>& bytes, const std::string& source);

// Where a WAV file's or stream's samples start, and the size its data chunk declares (a stream's
// is often a placeholder: 0 or 0xFFFFFFFF).
struct WavData {
  std::size_t offset = 0;
  std::uint32_t size = 0;
};
// The header of `bytes`. @throws AudioError naming `source` as ParseWav does (not WAV, not 16 kHz
// mono PCM16, no data chunk). With `complete` false (a stream's first bytes), nullopt while the
// bytes end before the data chunk.
std::optional<WavData> ParseWavHeader(const std::vector<std::uint8_t>& bytes,
                                      const std::string& source, bool complete);
// A 16 kHz mono PCM16 file of `samples`. @throws AudioError when it cannot be written.
void WriteWav(const std::string& path, const std::vector<std::int16_t>& samples);

}  // namespace rad::speech
