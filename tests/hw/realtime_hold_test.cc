// The loop holds 1 kHz on this machine's wall clock for 10 s, the controller dressing the
// scripted FakeArm. The machine is shared and noisy (2 virtual cores, builds running beside us),
// so the only timing assertion is the miss budget: at most kMissBudget of the 10,000 ticks may end
// after their next deadline (2.5 %). One such tick can skip several deadlines when the machine
// stalls the thread for a while; those skipped deadlines are reported, not asserted. The figures
// are printed and written to hw_realtime_latency.json in the build folder.
#include <gtest/gtest.h>

#include <iostream>

#include "hw_rig.h"

namespace rad::hw::testing {
namespace {

constexpr std::uint64_t kMissBudget = 250;  // ticks allowed to overrun in 10 s [count]

TEST(RealtimeHold, HoldsOneKilohertzForTenSeconds) {
  Session s(ControllerConfig{});  // default (slow) dressing: still moving after 10 s
  LoopOptions o;
  o.max_duration_s = 10.0;
  // The burst stop is not what is measured here: a noisy neighbour must not end the run early.
  o.overrun_limit = kMaxOverrunLimit;
  o.overrun_window_s = 0.01;
  RealtimeLoop loop(&s.arm, &s.controller, &s.pose, &s.requests, o);
  std::uint64_t received = 0;
  const LoopStats stats = loop.Run([&](const Event&) { ++received; });
  std::cout << "  " << Summary(stats) << "\n";
  for (const std::string& w : stats.warnings) std::cout << "  warning: " << w << "\n";
  WriteLatencyJson(stats, std::string(RAD_BINARY_DIR) + "/hw_realtime_latency.json");
  RecordProperty("latency_p50_us", std::to_string(stats.latency_p50_us));
  RecordProperty("latency_p99_us", std::to_string(stats.latency_p99_us));
  RecordProperty("latency_max_us", std::to_string(stats.latency_max_us));
  RecordProperty("missed_deadlines", std::to_string(stats.missed_deadlines));

  EXPECT_TRUE(stats.stop_reason == StopReason::kDurationElapsed ||
              stats.stop_reason == StopReason::kControllerFinished)
      << ToString(stats.stop_reason) << ": " << stats.stop_message;
  EXPECT_LE(stats.overrun_ticks, kMissBudget);
  EXPECT_EQ(received, stats.events_emitted);
  EXPECT_EQ(stats.events_dropped, 0u);
  EXPECT_GT(stats.ticks, 0u);
}

}  // namespace
}  // namespace rad::hw::testing
