#include "rad/speech/endpointer.h"

#include <algorithm>
#include <cmath>

namespace rad::speech {

namespace {

constexpr std::size_t kFrame = kSampleRateHz / 100;  // 10 ms

int Frames(double s) { return std::max(1, static_cast<int>(std::lround(s * 100.0))); }

}  // namespace

Endpointer::Endpointer(const EndpointerOptions& options) : o_(options) {}

double Endpointer::time_s() const { return static_cast<double>(samples_) / kSampleRateHz; }

std::vector<Segment> Endpointer::Push(std::span<const std::int16_t> samples) {
  std::vector<Segment> out;
  std::size_t k = 0;
  if (!partial_.empty()) {
    const std::size_t need = std::min(samples.size(), kFrame - partial_.size());
    partial_.insert(partial_.end(), samples.begin(), samples.begin() + need);
    k = need;
    if (partial_.size() == kFrame) {
      Frame(partial_, &out);
      partial_.clear();
    }
  }
  for (; k + kFrame <= samples.size(); k += kFrame) Frame(samples.subspan(k, kFrame), &out);
  partial_.insert(partial_.end(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
  return out;
}

void Endpointer::Frame(std::span<const std::int16_t> frame, std::vector<Segment>* out) {
  double sum = 0.0;
  for (const std::int16_t v : frame) sum += static_cast<double>(v) * v;
  const double rms = std::sqrt(sum / static_cast<double>(frame.size()));
  // The floor follows quiet frames quickly and loud ones slowly (speech does not raise it much).
  if (noise_ < 0.0) {
    noise_ = rms;
  } else {
    noise_ = rms < noise_ ? 0.8 * noise_ + 0.2 * rms : 0.998 * noise_ + 0.002 * rms;
  }
  const double threshold = std::max(
      o_.min_level, std::max(noise_, 1.0) * std::pow(10.0, o_.speech_over_noise_db / 20.0));
  const bool speech = rms > threshold;
  samples_ += static_cast<long>(frame.size());
  if (!in_speech_) {
    history_.insert(history_.end(), frame.begin(), frame.end());
    const std::size_t keep = static_cast<std::size_t>(Frames(o_.pad_s + o_.start_s)) * kFrame;
    while (history_.size() > keep) history_.pop_front();
    speech_run_ = speech ? speech_run_ + 1 : 0;
    if (speech_run_ >= Frames(o_.start_s)) {
      in_speech_ = true;
      current_.assign(history_.begin(), history_.end());
      current_start_ = samples_ - static_cast<long>(current_.size());
      history_.clear();
      speech_frames_ = speech_run_;
      silence_run_ = 0;
    }
    return;
  }
  current_.insert(current_.end(), frame.begin(), frame.end());
  if (speech) {
    ++speech_frames_;
    silence_run_ = 0;
  } else {
    ++silence_run_;
  }
  const bool ended = silence_run_ >= Frames(o_.end_s);
  const bool too_long = static_cast<double>(current_.size()) / kSampleRateHz >= o_.max_utterance_s;
  if (ended || too_long) {
    Segment s = Close();
    if (!s.audio.samples.empty()) out->push_back(std::move(s));
  }
}

Segment Endpointer::Close() {
  Segment s;
  // Trailing non-speech beyond the pad is dropped.
  const long frame = static_cast<long>(kFrame);
  const long trailing = static_cast<long>(silence_run_) * frame;
  const long pad = static_cast<long>(Frames(o_.pad_s)) * frame;
  const long drop = std::max(0L, trailing - pad);
  const long length = static_cast<long>(current_.size()) - drop;
  s.start_s = static_cast<double>(current_start_) / kSampleRateHz;
  s.end_s = static_cast<double>(current_start_ + static_cast<long>(current_.size()) - trailing) /
            kSampleRateHz;
  if (speech_frames_ >= Frames(o_.min_speech_s) && length > 0) {
    s.audio.samples.assign(current_.begin(), current_.begin() + length);
  }
  current_.clear();
  in_speech_ = false;
  speech_run_ = 0;
  silence_run_ = 0;
  speech_frames_ = 0;
  return s;
}

std::optional<Segment> Endpointer::Flush() {
  if (!in_speech_) return std::nullopt;
  Segment s = Close();
  if (s.audio.samples.empty()) return std::nullopt;
  return s;
}

}  // namespace rad::speech
