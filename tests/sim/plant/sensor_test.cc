#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rad/sim/pose_sensor.h"
#include "rad/sim/wrench_sensor.h"

namespace rad::sim {
namespace {

struct Stats {
  double mean = 0.0;
  double std = 0.0;
};
Stats Measure(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= v.size();
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / (v.size() - 1));
  return s;
}

TEST(WrenchSensorModel, UnfilteredOutputHasTheBiasAndNoiseConfigured) {
  ForceSensorConfig c;
  c.bias_n = {1.0, -2.0, 0.5};
  c.noise_std_n = 0.4;
  c.noise_std_nm = 0.05;
  c.cutoff_hz = 0.0;  // off
  WrenchSensorModel s(c, 3);
  s.Reset({}, 3);
  const int n = 20000;
  std::vector<std::vector<double>> axes(6);
  for (int k = 0; k < n; ++k) {
    const auto& y = s.Update({}, 1e-3);
    for (int i = 0; i < 6; ++i) axes[i].push_back(y[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const Stats st = Measure(axes[i]);
    EXPECT_NEAR(st.mean, c.bias_n[i], 4 * 0.4 / std::sqrt(n)) << i;
    EXPECT_NEAR(st.std, 0.4, 0.02) << i;
  }
  EXPECT_NEAR(Measure(axes[4]).std, 0.05, 0.003);
}

TEST(WrenchSensorModel, LowPassHasItsTimeConstantAndShrinksNoise) {
  ForceSensorConfig c;
  c.bias_n = {0, 0, 0};
  c.bias_nm = {0, 0, 0};
  c.noise_std_n = 0.0;
  c.noise_std_nm = 0.0;
  c.cutoff_hz = 10.0;
  WrenchSensorModel s(c, 1);
  s.Reset({}, 1);
  const double tau = 1.0 / (2 * M_PI * c.cutoff_hz);  // 15.9 ms
  int ticks = 0;
  while (s.output()[0] < 10.0 * (1 - std::exp(-1.0))) {
    s.Update({10.0, 0, 0, 0, 0, 0}, 1e-3);
    ++ticks;
  }
  EXPECT_NEAR(ticks * 1e-3, tau, 1.5e-3);

  c.noise_std_n = 1.0;
  WrenchSensorModel noisy(c, 9);
  noisy.Reset({}, 9);
  std::vector<double> v;
  v.reserve(40000);
  for (int k = 0; k < 40000; ++k) v.push_back(noisy.Update({}, 1e-3)[1]);
  const double alpha = 1e-3 / (1e-3 + tau);
  EXPECT_NEAR(Measure(v).std, std::sqrt(alpha / (2 - alpha)), 0.02);
}

TEST(WrenchSensorModel, SameSeedSameNoiseOtherSeedOtherNoise) {
  ForceSensorConfig c;
  WrenchSensorModel a(c, 5), b(c, 5), other(c, 6);
  a.Reset({}, 5);
  b.Reset({}, 5);
  other.Reset({}, 6);
  bool differs = false;
  for (int k = 0; k < 100; ++k) {
    const auto ya = a.Update({}, 1e-3);
    const auto yb = b.Update({}, 1e-3);
    const auto yo = other.Update({}, 1e-3);
    ASSERT_EQ(ya, yb);
    differs |= ya != yo;
  }
  EXPECT_TRUE(differs);
}

Keypoints At(double t) {
  Keypoints k;
  k.hand = {t, 0, 0};
  k.wrist = {t, 1, 0};
  k.elbow = {t, 2, 0};
  k.shoulder = {t, 3, 0};
  return k;
}

TEST(SimPoseSource, DeliversFramesAtItsRateAfterItsLatency) {
  PoseSensorConfig c;
  c.rate_hz = 30;
  c.latency_s = 0.1;
  c.noise_std_m = 0.0;
  c.dropout_probability = 0.0;
  SimPoseSource cam(c, 1);
  cam.Reset(1);
  int checked = 0;
  for (int k = 0; k <= 10000; ++k) {
    const double t = k * 1e-3;
    cam.Capture(t, At(t));
    const PersonPose p = cam.Latest(t);
    if (t < c.latency_s - 1e-9) {
      EXPECT_FALSE(p.valid);
      EXPECT_LT(p.stamp_s, 0.0);
      continue;
    }
    ASSERT_TRUE(p.valid) << t;
    EXPECT_LE(p.stamp_s, t - c.latency_s + 1e-9);
    EXPECT_GT(p.stamp_s, t - c.latency_s - 1.0 / c.rate_hz - 1e-3);
    EXPECT_NEAR(p.wrist.x(), p.stamp_s, 1e-12);  // the position at capture time
    EXPECT_DOUBLE_EQ(p.shoulder.y(), 3.0);
    ++checked;
  }
  EXPECT_GT(checked, 9000);
  EXPECT_NEAR(cam.frames_captured(), 301, 2);
}

TEST(SimPoseSource, NoiseAndDropoutsHaveTheConfiguredSize) {
  PoseSensorConfig c;
  c.rate_hz = 100;
  c.latency_s = 0.0;
  c.noise_std_m = 0.01;
  c.dropout_probability = 0.2;
  SimPoseSource cam(c, 4);
  cam.Reset(4);
  std::vector<double> err;
  int frames = 0, lost = 0;
  double last_stamp = -1;
  for (int k = 0; k < 100000; ++k) {
    const double t = k * 1e-3;
    cam.Capture(t, At(0.0));
    const PersonPose p = cam.Latest(t);
    if (p.stamp_s != last_stamp) {
      last_stamp = p.stamp_s;
      ++frames;
      if (!p.valid) {
        ++lost;
      } else {
        err.push_back(p.elbow.y() - 2.0);
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(lost) / frames, 0.2, 0.02);
  EXPECT_NEAR(Measure(err).std, 0.01, 0.0007);
  EXPECT_NEAR(Measure(err).mean, 0.0, 0.001);
}

}  // namespace
}  // namespace rad::sim
