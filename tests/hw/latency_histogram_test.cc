#include "rad/hw/latency_histogram.h"

#include <gtest/gtest.h>

#include <memory>

namespace rad::hw {
namespace {

TEST(LatencyHistogram, QuantilesAreUpperBinEdges) {
  auto h = std::make_unique<LatencyHistogram>();
  for (int i = 0; i < 100; ++i) h->Record(i * 1000 + 500);  // 0.5 us .. 99.5 us
  EXPECT_EQ(h->count(), 100u);
  EXPECT_DOUBLE_EQ(h->QuantileUs(0.5), 50.0);
  EXPECT_DOUBLE_EQ(h->QuantileUs(0.99), 99.0);
  EXPECT_DOUBLE_EQ(h->MaxUs(), 99.5);
  EXPECT_NEAR(h->MeanUs(), 50.0, 1e-9);
}

TEST(LatencyHistogram, OverflowReportsTheExactMaximum) {
  auto h = std::make_unique<LatencyHistogram>();
  h->Record(10'000);      // 10 us: the bin [10, 11) us
  h->Record(50'000'000);  // 50 ms: beyond the bins
  EXPECT_EQ(h->overflow(), 1u);
  EXPECT_DOUBLE_EQ(h->QuantileUs(1.0), 50'000.0);
  EXPECT_DOUBLE_EQ(h->QuantileUs(0.0), 11.0);
  h->Clear();
  EXPECT_EQ(h->count(), 0u);
  EXPECT_DOUBLE_EQ(h->QuantileUs(0.5), 0.0);
}

}  // namespace
}  // namespace rad::hw
