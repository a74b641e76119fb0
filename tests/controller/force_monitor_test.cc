#include "rad/controller/force_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace rad
