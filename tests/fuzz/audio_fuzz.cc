// Audio on arbitrary bytes: as a WAV file (ParseWav), as a stream's first bytes (ParseWavHeader,
// incomplete), and as samples cut into utterances in uneven pieces (Endpointer). Nothing may crash
// or throw anything but AudioError; the endpointer's segments lie within what it was fed.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzz_target.h"
#include "rad/speech/endpointer.h"
#include "rad/speech/wav.h"

namespace rad::fuzz {

RAD_FUZZ_TARGET(FuzzAudio) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    (void)speech::ParseWav(bytes, "fuzz.wav");
  } catch (const speech::AudioError&) {
  }
  for (std::size_t prefix : {std::size_t{0}, std::size_t{11}, std::size_t{44}, size}) {
    const std::vector<std::uint8_t> head(
        bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(std::min(prefix, bytes.size())));
    try {
      (void)speech::ParseWavHeader(head, "fuzz stream", false);
    } catch (const speech::AudioError&) {
    }
  }
  std::vector<std::int16_t> samples(size / 2);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k] = static_cast<std::int16_t>(data[2 * k] | data[2 * k + 1] << 8U);
  }
  speech::EndpointerOptions o;
  o.start_s = 0.01;  // short inputs still open and close utterances
  o.end_s = 0.02;
  o.min_speech_s = 0.01;
  o.min_level = 1.0;
  speech::Endpointer e(o);
  const std::size_t step = size > 0 ? 1 + data[0] % 97 : 1;
  double last_end = 0.0;
  for (std::size_t at = 0; at < samples.size(); at += step) {
    const std::size_t n = std::min(step, samples.size() - at);
    for (const speech::Segment& s : e.Push(std::span(samples).subspan(at, n))) {
      if (s.start_s < 0.0 || s.end_s < s.start_s || s.end_s > e.time_s() + 1e-9 ||
          s.start_s + 1e-9 < last_end - 0.5) {
        __builtin_trap();  // a segment outside the stream
      }
      last_end = s.end_s;
    }
  }
  (void)e.Flush();
  return 0;
}

}  // namespace rad::fuzz
