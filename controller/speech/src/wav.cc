#include "rad/speech/wav.h"

#include <cstring>
#include <fstream>
#include <iterator>

namespace rad::speech {

namespace {

std::uint32_t U32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint16_t U16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

}  // namespace

std::optional<WavData> ParseWavHeader(const std::vector<std::uint8_t>& b, const std::string& source,
                                      bool complete) {
  auto fail = [&](const std::string& why) -> AudioError { return AudioError(source + ": " + why); };
  if (b.empty() && complete) throw fail("empty file");
  if (b.size() < 12) {
    if (complete) throw fail("not a WAV file (no RIFF/WAVE header)");
    return std::nullopt;
  }
  if (std::memcmp(b.data(), "RIFF", 4) != 0 || std::memcmp(b.data() + 8, "WAVE", 4) != 0) {
    throw fail("not a WAV file (no RIFF/WAVE header)");
  }
  bool have_format = false;
  std::size_t at = 12;
  while (at + 8 <= b.size()) {
    const std::uint32_t size = U32(b.data() + at + 4);
    const std::size_t body = at + 8;
    if (std::memcmp(b.data() + at, "fmt ", 4) == 0) {
      if (body + 16 > b.size() && !complete) return std::nullopt;
      if (size < 16 || body + 16 > b.size()) throw fail("truncated format chunk");
      const std::uint16_t format = U16(b.data() + body);
      const std::uint16_t channels = U16(b.data() + body + 2);
      const std::uint32_t rate = U32(b.data() + body + 4);
      const std::uint16_t bits = U16(b.data() + body + 14);
      // 0xFFFE (extensible) carries PCM in its sub-format; plain PCM is 1.
      if (format != 1 && format != 0xFFFE) {
        throw fail("not PCM (format " + std::to_string(format) + ")");
      }
      if (bits != 16) throw fail(std::to_string(bits) + "-bit samples; 16-bit needed");
      if (channels != 1) throw fail(std::to_string(channels) + " channels; mono needed");
      if (rate != kSampleRateHz) {
        throw fail(std::to_string(rate) + " Hz; " + std::to_string(kSampleRateHz) +
                   " Hz needed (sox IN.wav -r 16000 -c 1 -b 16 OUT.wav)");
      }
      have_format = true;
    } else if (std::memcmp(b.data() + at, "data", 4) == 0) {
      if (!have_format) throw fail("data before the format chunk");
      return WavData{body, size};
    }
    const std::size_t next = body + size + (size % 2);  // chunks are padded to even sizes
    if (next <= at) break;
    at = next;
  }
  if (!complete) return std::nullopt;
  throw fail(have_format ? "no data chunk" : "no format chunk");
}

Audio ParseWav(const std::vector<std::uint8_t>& b, const std::string& source) {
  const WavData d = *ParseWavHeader(b, source, true);
  if (d.offset + d.size > b.size()) {
    throw AudioError(source + ": truncated: the data chunk holds " + std::to_string(d.size) +
                     " bytes, the file " + std::to_string(b.size() - d.offset));
  }
  if (d.size % 2 != 0)
    throw AudioError(source + ": an odd number of data bytes for 16-bit samples");
  Audio a;
  a.source = source;
  a.samples.resize(d.size / 2);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    a.samples[k] = static_cast<std::int16_t>(U16(b.data() + d.offset + 2 * k));
  }
  return a;
}

Audio ReadWav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AudioError(path + ": cannot open (missing or unreadable)");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return ParseWav(bytes, path);
}

void WriteWav(const std::string& path, const std::vector<std::int16_t>& samples) {
  std::ofstream out(path, std::ios::binary);
  auto u32 = [&](std::uint32_t v) {
    const char c[4] = {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 24)};
    out.write(c, 4);
  };
  auto u16 = [&](std::uint16_t v) {
    const char c[2] = {static_cast<char>(v), static_cast<char>(v >> 8)};
    out.write(c, 2);
  };
  const auto data = static_cast<std::uint32_t>(samples.size() * 2);
  out.write("RIFF", 4);
  u32(36 + data);
  out.write("WAVEfmt ", 8);
  u32(16);
  u16(1);
  u16(1);
  u32(kSampleRateHz);
  u32(kSampleRateHz * 2);
  u16(2);
  u16(16);
  out.write("data", 4);
  u32(data);
  for (const std::int16_t s : samples) u16(static_cast<std::uint16_t>(s));
  if (!out) throw AudioError(path + ": cannot write");
}

}  // namespace rad::speech
