// Hardware-in-the-loop with the MuJoCo plant: the loop holds 1 kHz on the wall clock for 10 s with
// the controller dressing the simulated person, through the real robot's model (LossyBackend with
// the shipped reflex threshold). Same miss budget and reporting as realtime_hold_test.cc: at most
// kMissBudget ticks out of 10,000 may end after their next deadline (2.5 %); nothing else about
// timing is asserted. Figures go to the test output and hw_hil_sim_latency.json.
#include <gtest/gtest.h>

#include <iostream>

#include "rad/controller/dressing_controller.h"
#include "rad/hw/hil.h"
#include "rad/sim/sim_backend.h"
#include "rad/sim/sim_config.h"

namespace rad::hw {
namespace {

constexpr std::uint64_t kMissBudget = 250;  // ticks allowed to overrun in 10 s [count]

TEST(HilSim, HoldsOneKilohertzForTenSecondsWithTheSimulator) {
  sim::SimBackend plant(
      sim::LoadSimConfig(std::string(RAD_MODELS_DIR) + "/scene/sim.yaml", RAD_MODELS_DIR));
  plant.Configure();
  plant.Start();
  const PandaKinematics kin = PandaKinematics::FromUrdfFile(RAD_MODELS_DIR "/panda.urdf");
  DressingController controller(ControllerConfig{}, kin);
  ArmState state;
  ASSERT_EQ(plant.Read(&state), BackendStatus::kOk) << plant.LastError();
  controller.Reset(state);
  RequestQueue requests;
  requests.Push(Request::kStartDressing);
  requests.Push(Request::kGarmentReady);

  HilOptions o = HilOptionsFor(LoadFrankaOptions(RAD_SOURCE_DIR "/hw/config/franka.yaml"));
  o.loop.max_duration_s = 10.0;
  // The burst stop is not what is measured here: a noisy neighbour must not end the run early.
  o.loop.overrun_limit = kMaxOverrunLimit;
  o.loop.overrun_window_s = 0.01;
  std::uint64_t received = 0;
  const LoopStats stats = RunHardwareInTheLoop(&plant, &controller, &plant.pose_source(), &requests,
                                               o, [&](const Event&) { ++received; });
  std::cout << "  " << Summary(stats) << "\n";
  for (const std::string& w : stats.warnings) std::cout << "  warning: " << w << "\n";
  WriteLatencyJson(stats, std::string(RAD_BINARY_DIR) + "/hw_hil_sim_latency.json");
  RecordProperty("latency_p99_us", std::to_string(stats.latency_p99_us));
  RecordProperty("missed_deadlines", std::to_string(stats.missed_deadlines));

  EXPECT_TRUE(stats.stop_reason == StopReason::kDurationElapsed ||
              stats.stop_reason == StopReason::kControllerFinished)
      << ToString(stats.stop_reason) << ": " << stats.stop_message;
  EXPECT_LE(stats.overrun_ticks, kMissBudget);
  EXPECT_EQ(received, stats.events_emitted);
  EXPECT_EQ(stats.events_dropped, 0u);
  EXPECT_NE(controller.state(), ControllerState::kIdle);  // the session got going
}

}  // namespace
}  // namespace rad::hw
