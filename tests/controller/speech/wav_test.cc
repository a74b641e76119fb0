// WAV files as the recognizer takes them: 16 kHz mono 16-bit PCM read back as written, and every
// other file refused with a message that names it and says what is wrong.
#include "rad/speech/wav.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scratch.h"

namespace rad::speech {
namespace {

namespace fs = std::filesystem;

using testing::Scratch;

// A WAV header with the given format fields, then `data_bytes` of zeros (the data chunk claims
// `claimed` bytes).
std::vector<std::uint8_t> Wav(std::uint16_t format, std::uint16_t channels, std::uint32_t rate,
                              std::uint16_t bits, std::uint32_t claimed, std::size_t data_bytes) {
  std::vector<std::uint8_t> b;
  auto put = [&](const char* s) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<std::uint8_t>(s[k]));
  };
  auto u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  };
  auto u16 = [&](std::uint16_t v) {
    b.push_back(static_cast<std::uint8_t>(v));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
  };
  put("RIFF");
  u32(36 + claimed);
  put("WAVE");
  put("fmt ");
  u32(16);
  u16(format);
  u16(channels);
  u32(rate);
  u32(rate * channels * bits / 8);
  u16(static_cast<std::uint16_t>(channels * bits / 8));
  u16(bits);
  put("data");
  u32(claimed);
  b.resize(b.size() + data_bytes, 0);
  return b;
}

std::string Refusal(const std::vector<std::uint8_t>& bytes) {
  try {
    ParseWav(bytes, "x.wav");
  } catch (const AudioError& e) {
    return e.what();
  }
  return "";
}

TEST(Wav, ReadsBackWhatItWrites) {
  const std::vector<std::int16_t> samples{0, 1, -1, 32767, -32768, 1234};
  const std::string path = Scratch("round_trip.wav");
  WriteWav(path, samples);
  const Audio a = ReadWav(path);
  EXPECT_EQ(a.samples, samples);
  EXPECT_EQ(a.source, path);
  EXPECT_DOUBLE_EQ(a.duration_s(), 6.0 / kSampleRateHz);
}

TEST(Wav, RefusesEveryOtherFileNamingIt) {
  EXPECT_EQ(Refusal(Wav(1, 1, 16000, 16, 4, 4)), "");
  EXPECT_NE(Refusal({}).find("x.wav: empty file"), std::string::npos);
  const std::string text = "hello, this is not audio";
  EXPECT_NE(Refusal({text.begin(), text.end()}).find("not a WAV file"), std::string::npos);
  EXPECT_NE(Refusal(Wav(3, 1, 16000, 32, 4, 4)).find("not PCM"), std::string::npos);
  EXPECT_NE(Refusal(Wav(1, 2, 16000, 16, 4, 4)).find("2 channels"), std::string::npos);
  EXPECT_NE(Refusal(Wav(1, 1, 16000, 8, 4, 4)).find("8-bit"), std::string::npos);
  EXPECT_NE(Refusal(Wav(1, 1, 44100, 16, 4, 4)).find("44100 Hz; 16000 Hz needed"),
            std::string::npos);
  EXPECT_NE(Refusal(Wav(1, 1, 16000, 16, 32000, 100)).find("truncated"), std::string::npos);
  std::vector<std::uint8_t> no_data = Wav(1, 1, 16000, 16, 0, 0);
  no_data.resize(no_data.size() - 8);  // drop the data chunk's header
  EXPECT_NE(Refusal(no_data).find("no data chunk"), std::string::npos);
  try {
    ReadWav(Scratch("no_such_file.wav"));
    ADD_FAILURE() << "a missing file was read";
  } catch (const AudioError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_file.wav: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace rad::speech
