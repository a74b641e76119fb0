// Cutting a continuous stream into utterances: where they start and end, clicks dropped, the same
// segments however the stream is chunked, the utterance under way at the end flushed, and the
// stream reader's refusals (a missing source, a WAV header of another format).
#include "rad/speech/endpointer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <thread>

#include "rad/speech/stream.h"
#include "scratch.h"

namespace rad::speech {
namespace {

namespace fs = std::filesystem;

// Quiet noise with bursts of a loud 300 Hz tone at the given [start, end) seconds.
std::vector<std::int16_t> ToneBursts(double length_s,
                                     const std::vector<std::pair<double, double>>& on) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 20.0);
  std::vector<std::int16_t> s(static_cast<std::size_t>(length_s * kSampleRateHz));
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double t = static_cast<double>(k) / kSampleRateHz;
    double v = noise(rng);
    for (const auto& [a, b] : on) {
      if (t >= a && t < b) v += 6000.0 * std::sin(2.0 * std::numbers::pi * 300.0 * t);
    }
    s[k] = static_cast<std::int16_t>(v);
  }
  return s;
}

TEST(Endpointer, FindsEachUtteranceAndDropsClicks) {
  const std::vector<std::int16_t> s = ToneBursts(5.0, {{1.0, 1.6}, {2.3, 2.32}, {3.0, 3.4}});
  Endpointer e;
  std::vector<Segment> got = e.Push(s);
  if (std::optional<Segment> last = e.Flush()) got.push_back(std::move(*last));
  ASSERT_EQ(got.size(), 2U);                     // the 20 ms click at 2.3 s is not an utterance
  EXPECT_NEAR(got[0].start_s, 1.0 - 0.2, 0.05);  // with the pad before it
  EXPECT_NEAR(got[0].end_s, 1.6, 0.05);
  EXPECT_NEAR(got[1].start_s, 3.0 - 0.2, 0.05);
  EXPECT_NEAR(got[1].end_s, 3.4, 0.05);
  EXPECT_NEAR(got[1].audio.duration_s(), 0.2 + 0.4 + 0.2, 0.06);
  EXPECT_NEAR(e.time_s(), 5.0, 0.011);
  // Silence alone says nothing.
  Endpointer quiet;
  EXPECT_TRUE(quiet.Push(ToneBursts(3.0, {})).empty());
  EXPECT_FALSE(quiet.Flush().has_value());
}

TEST(Endpointer, TheSameSegmentsHoweverTheStreamIsChunked) {
  const std::vector<std::int16_t> s = ToneBursts(4.0, {{0.5, 1.2}, {2.0, 3.9}});
  Endpointer whole;
  std::vector<Segment> a = whole.Push(s);
  if (auto last = whole.Flush()) a.push_back(std::move(*last));
  Endpointer pieces;
  std::vector<Segment> b;
  std::size_t at = 0;
  for (std::size_t n = 1; at < s.size(); n = n * 7 % 997 + 1) {
    const std::size_t take = std::min(n, s.size() - at);
    for (Segment& g : pieces.Push(std::span(s).subspan(at, take))) b.push_back(std::move(g));
    at += take;
  }
  if (auto last = pieces.Flush()) b.push_back(std::move(*last));
  ASSERT_EQ(a.size(), 2U);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].start_s, b[k].start_s);
    EXPECT_EQ(a[k].end_s, b[k].end_s);
    EXPECT_EQ(a[k].audio.samples, b[k].audio.samples);
  }
  // The second utterance was still under way at the end: Flush gave it.
  EXPECT_NEAR(a[1].end_s, 3.9, 0.05);
}

std::string WriteBytes(const std::string& name, const std::string& bytes) {
  std::string path = testing::Scratch(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string WavHeader(int rate) {
  std::string h = "RIFF\xff\xff\xff\x7fWAVEfmt ";
  auto u32 = [&h](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) h.push_back(static_cast<char>(v >> (8 * k) & 0xff));
  };
  auto u16 = [&h](std::uint16_t v) {
    h.push_back(static_cast<char>(v & 0xff));
    h.push_back(static_cast<char>(v >> 8));
  };
  u32(16);
  u16(1);
  u16(1);
  u32(static_cast<std::uint32_t>(rate));
  u32(static_cast<std::uint32_t>(rate) * 2);
  u16(2);
  u16(16);
  h += "data";
  u32(0xffffffffU);  // a stream's header: the length is not known
  return h;
}

std::vector<Segment> ReadToTheEnd(StreamListener& l) {
  std::vector<Segment> out;
  for (int k = 0; k < 500 && !l.ended(); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (Segment& s : l.Take()) out.push_back(std::move(s));
  return out;
}

TEST(StreamListener, ReadsRawAndWavStreamsAndRefusesOtherFormats) {
  const std::vector<std::int16_t> s = ToneBursts(3.0, {{1.0, 1.5}});
  const std::string pcm(reinterpret_cast<const char*>(s.data()), s.size() * 2);
  StreamListener raw(WriteBytes("stream.raw", pcm));
  const std::vector<Segment> a = ReadToTheEnd(raw);
  ASSERT_TRUE(raw.ended());
  EXPECT_EQ(raw.error(), "");
  ASSERT_EQ(a.size(), 1U);
  EXPECT_NE(a[0].audio.source.find("stream.raw@0.8"), std::string::npos) << a[0].audio.source;
  StreamListener wav(WriteBytes("stream.wav", WavHeader(16000) + pcm));
  const std::vector<Segment> b = ReadToTheEnd(wav);
  ASSERT_EQ(b.size(), 1U);
  EXPECT_EQ(b[0].audio.samples, a[0].audio.samples);
  StreamListener wrong(WriteBytes("wrong.wav", WavHeader(44100) + pcm));
  EXPECT_TRUE(ReadToTheEnd(wrong).empty());
  EXPECT_NE(wrong.error().find("wrong.wav: 44100 Hz; 16000 Hz needed"), std::string::npos)
      << wrong.error();
  EXPECT_THROW(StreamListener("/nonexistent/stream.raw"), AudioError);
}

}  // namespace
}  // namespace rad::speech
