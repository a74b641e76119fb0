// Utterances out of a continuous 16 kHz stream (a microphone through sox or arecord, or a file):
// an energy detector against a tracked noise floor finds where speech starts and ends, so each
// utterance can be transcribed whole. Deterministic: the same samples give the same segments.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "rad/speech/wav.h"

namespace rad::speech {

struct EndpointerOptions {
  double speech_over_noise_db = 10.0;  // a frame is speech this far above the noise floor [dB]
  double min_level = 100.0;            // ...and above this RMS [16-bit steps; -50 dBFS]
  double start_s = 0.03;               // speech this long starts an utterance [s]
  double end_s = 0.5;                  // non-speech this long ends it [s]
  double pad_s = 0.2;                  // audio kept before the start and after the end [s]
  double min_speech_s = 0.1;           // shorter utterances are dropped (clicks) [s]
  double max_utterance_s = 20.0;       // longer ones are cut here [s]
};

// One utterance and where it lies in the stream.
struct Segment {
  double start_s = 0.0;  // stream time of its first sample [s]
  double end_s = 0.0;    // and of the end of speech (before the trailing pad) [s]
  Audio audio;
};

class Endpointer {
 public:
  explicit Endpointer(const EndpointerOptions& options = {});
  // Feeds samples; returns the utterances that ended within them.
  std::vector<Segment> Push(std::span<const std::int16_t> samples);
  // The end of the stream: the utterance under way, if any.
  std::optional<Segment> Flush();
  [[nodiscard]] double time_s() const;  // stream time fed so far [s]

 private:
  void Frame(std::span<const std::int16_t> frame, std::vector<Segment>* out);
  Segment Close();

  EndpointerOptions o_;
  std::vector<std::int16_t> partial_;  // samples short of a frame
  std::deque<std::int16_t> history_;   // the last pad_s of audio before an utterance
  std::vector<std::int16_t> current_;  // the utterance under way
  long samples_ = 0;                   // fed so far
  long current_start_ = 0;             // stream sample of current_[0]
  double noise_ = -1.0;                // tracked noise RMS (< 0: not yet known)
  int speech_run_ = 0;                 // consecutive speech frames
  int silence_run_ = 0;                // consecutive non-speech frames within an utterance
  int speech_frames_ = 0;              // speech frames in the utterance
  bool in_speech_ = false;
};

}  // namespace rad::speech
