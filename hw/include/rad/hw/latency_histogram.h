// A fixed-bin latency histogram for the real-time thread: 1 us bins up to a ceiling, one overflow
// bin, and the exact maximum. Recording is a bounded array increment; it never allocates.
#pragma once

#include <array>
#include <cstdint>

namespace rad::hw {

class LatencyHistogram {
 public:
  static constexpr int kBins = 20000;  // 1 us bins: 0 .. 20 ms; slower samples land in overflow

  void Clear() {
    bins_.fill(0);
    overflow_ = 0;
    count_ = 0;
    max_ns_ = 0;
    sum_ns_ = 0;
  }
  // Adds one sample [ns]; negative samples (clock quirks) count as zero.
  void Record(std::int64_t ns) {
    if (ns < 0) ns = 0;
    const std::int64_t bin = ns / 1000;
    if (bin < kBins) {
      ++bins_[static_cast<std::size_t>(bin)];
    } else {
      ++overflow_;
    }
    ++count_;
    sum_ns_ += ns;
    if (ns > max_ns_) max_ns_ = ns;
  }
  // The upper edge of the bin holding quantile `q` in [0, 1] [us]; 0 with no samples. A quantile
  // in the overflow bin reports the exact maximum.
  [[nodiscard]] double QuantileUs(double q) const {
    if (count_ == 0) return 0.0;
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += bins_[static_cast<std::size_t>(i)];
      if (seen >= rank) return static_cast<double>(i + 1);
    }
    return MaxUs();
  }
  [[nodiscard]] double MaxUs() const { return static_cast<double>(max_ns_) / 1000.0; }
  [[nodiscard]] double MeanUs() const {
    return count_ == 0 ? 0.0 : static_cast<double>(sum_ns_) / 1000.0 / static_cast<double>(count_);
  }
  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] std::uint64_t overflow() const { return overflow_; }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t overflow_ = 0;
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
  std::int64_t sum_ns_ = 0;
};

}  // namespace rad::hw
