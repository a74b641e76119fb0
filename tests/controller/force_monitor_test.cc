#include "rad/controller/force_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace rad {
namespace {

Wrench Fz(double f) { return {0.0, 0.0, f, 0.0, 0.0, 0.0}; }

TEST(ForceMonitor, MagnitudeUsesTheForcePartOnly) {
  ForceMonitor m;
  const auto s = m.Update({3.0, 4.0, 12.0, 100.0, 100.0, 100.0}, 1e-3);
  EXPECT_DOUBLE_EQ(s.force_n, 13.0);
  EXPECT_EQ(s.band, ForceBand::kNormal);
}

TEST(ForceMonitor, BandsWithHysteresis) {
  ForceMonitor m;                                                // 15 N, 35 N, 0.5 N hysteresis
  EXPECT_EQ(m.Update(Fz(15.0), 1e-3).band, ForceBand::kNormal);  // "<= 15" is normal
  auto s = m.Update(Fz(15.01), 1e-3);
  EXPECT_EQ(s.band, ForceBand::kPotential);
  EXPECT_TRUE(s.changed);
  EXPECT_EQ(m.Update(Fz(14.6), 1e-3).band, ForceBand::kPotential);  // inside the hysteresis
  EXPECT_EQ(m.Update(Fz(35.0), 1e-3).band, ForceBand::kPotential);
  EXPECT_EQ(m.Update(Fz(35.03), 1e-3).band, ForceBand::kHazardous);
  EXPECT_EQ(m.Update(Fz(34.6), 1e-3).band, ForceBand::kHazardous);
  EXPECT_EQ(m.Update(Fz(34.4), 1e-3).band, ForceBand::kPotential);
  EXPECT_EQ(m.Update(Fz(14.4), 1e-3).band, ForceBand::kNormal);
  // Straight from normal to hazardous in one sample.
  s = m.Update(Fz(50.0), 1e-3);
  EXPECT_EQ(s.previous, ForceBand::kNormal);
  EXPECT_EQ(s.band, ForceBand::kHazardous);
  EXPECT_EQ(m.Update(Fz(1.0), 1e-3).band, ForceBand::kNormal);
}

TEST(ForceMonitor, ChatterNearAThresholdGivesOneCrossing) {
  ForceMonitor m;
  int changes = 0;
  for (int i = 0; i < 1000; ++i) {
    const double f = 15.0 + 0.4 * std::sin(i * 0.7);  // noise of +-0.4 N around 15 N
    changes += m.Update(Fz(f), 1e-3).changed ? 1 : 0;
  }
  EXPECT_EQ(changes, 1);
}

TEST(ForceMonitor, LowPassIsFirstOrder) {
  ForceMonitorConfig c;
  c.lowpass_cutoff_hz = 10.0;
  ForceMonitor m(c);
  m.Update(Fz(0.0), 1e-3);
  const double dt = 1e-3;
  const double alpha = dt / (dt + 1.0 / (2.0 * std::numbers::pi * 10.0));
  double expected = 0.0;
  for (int i = 0; i < 50; ++i) {
    expected += alpha * (20.0 - expected);
    EXPECT_NEAR(m.Update(Fz(20.0), dt).force_n, expected, 1e-12);
  }
}

TEST(ForceMonitor, InvalidReadingsHoldTheLastValueThenFault) {
  ForceMonitorConfig c;
  c.max_invalid_samples = 3;
  ForceMonitor m(c);
  m.Update(Fz(20.0), 1e-3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 3; ++i) {
    const auto s = m.Update(Fz(nan), 1e-3);
    EXPECT_FALSE(s.valid);
    EXPECT_DOUBLE_EQ(s.force_n, 20.0);
    EXPECT_EQ(s.band, ForceBand::kPotential);
    EXPECT_FALSE(m.faulted());
  }
  m.Update({std::numeric_limits<double>::infinity(), 0, 0, 0, 0, 0}, 1e-3);
  EXPECT_TRUE(m.faulted());
  m.Update(Fz(1.0), 1e-3);
  EXPECT_FALSE(m.faulted());
}

TEST(ForceMonitor, ABitIdenticalRunOfReadingsIsAFrozenSensor) {
  ForceMonitorConfig c;
  c.max_frozen_samples = 5;
  ForceMonitor m(c);
  m.Update(Fz(3.0), 1e-3);
  for (int i = 0; i < 5; ++i) {
    m.Update(Fz(3.0), 1e-3);
    EXPECT_FALSE(m.faulted()) << i;
  }
  m.Update(Fz(3.0), 1e-3);  // the sixth repeat
  EXPECT_TRUE(m.frozen());
  EXPECT_TRUE(m.faulted());
  EXPECT_FALSE(m.invalid());
  m.Update(Fz(3.0 + 1e-9), 1e-3);  // any change at all is a live reading again
  EXPECT_FALSE(m.faulted());
  // A zeroed stream is a frozen one too.
  for (int i = 0; i < 7; ++i) m.Update(Fz(0.0), 1e-3);
  EXPECT_TRUE(m.frozen());
  m.Reset();
  EXPECT_FALSE(m.faulted());
}

TEST(ForceMonitor, NoisyReadingsNeverLookFrozenAndZeroDisablesTheCheck) {
  ForceMonitor live;                       // the default: 200 repeats
  std::uint64_t x = 88172645463325252ull;  // xorshift: a noise of +-0.5 mN around 10 N
  for (int i = 0; i < 100000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    live.Update(Fz(10.0 + 1e-3 * (static_cast<double>(x % 1000) / 1000.0 - 0.5)), 1e-3);
    ASSERT_FALSE(live.faulted()) << i;
  }
  ForceMonitorConfig off;
  off.max_frozen_samples = 0;
  ForceMonitor m(off);
  for (int i = 0; i < 100000; ++i) m.Update(Fz(10.0), 1e-3);
  EXPECT_FALSE(m.faulted());
}

}  // namespace
}  // namespace rad
