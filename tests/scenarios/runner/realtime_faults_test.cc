// `rad run --realtime` injects a trial's faults like the batch replay: the control thread reads
// the simulator through the same fault decorator, so the NaN force reading and the stop button of
// data/realtime_faults.yaml show up in the trials' events at their times, and each run ends on
// what the fault caused, not on its time limit. It runs in real time: about two seconds.
#include <gtest/gtest.h>

#include "rad_cli.h"

namespace rad::test {
namespace {

// The time of the first event of `type` in the trial's events.jsonl, -1 when there is none [s].
double FirstEvent(const fs::path& dir, const std::string& type) {
  for (const auto& e : ReadJsonl(dir / "events.jsonl")) {
    if (e["type"] == type) return e["time_s"];
  }
  return -1.0;
}

TEST(RealtimeFaults, FaultsReachTheControllerOnTheRealTimeThread) {
  const fs::path out = Scratch("realtime_faults");
  // The overrun stop is not what is tested: a busy machine must not end the run early.
  const auto r = RunRad("run --realtime --overrun-limit 256 --out '" + out.string() + "' " +
                        DataFile("realtime_faults.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const fs::path nan = out / "realtime_faults" / "force_nan";
  const double fault_s = FirstEvent(nan, "sensor_fault");
  EXPECT_GE(fault_s, 0.2) << r.output;
  EXPECT_LT(fault_s, 0.7) << r.output;
  EXPECT_EQ(ReadJson(nan / "summary.json")["abort_reason"], "sensor_fault");
  EXPECT_EQ(ReadJson(nan / "latency.json")["stop_reason"], "controller_finished");

  const fs::path estop = out / "realtime_faults" / "estop";
  // Pressed at the first reading at or after 0.5 s; the controller sees it on the next one.
  const double estop_s = FirstEvent(estop, "emergency_stop");
  EXPECT_GE(estop_s, 0.5) << r.output;
  EXPECT_LT(estop_s, 0.51) << r.output;
  EXPECT_LT(FirstEvent(estop, "sensor_fault"), 0.0);
  const auto latency = ReadJson(estop / "latency.json");
  EXPECT_EQ(latency["stop_reason"], "robot_stopped") << latency.dump(2);
  EXPECT_EQ(latency["final_state"], "emergency_stopped") << latency.dump(2);
}

}  // namespace
}  // namespace rad::test
