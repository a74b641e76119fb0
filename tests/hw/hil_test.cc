// Hardware-in-the-loop: the loop paced by the wall clock through the real robot's model.
#include "rad/hw/hil.h"

#include <gtest/gtest.h>

#include <iostream>

#include "hw_rig.h"
#include "rad/common/config_error.h"

namespace rad::hw::testing {
namespace {

TEST(Hil, ReflexAtTheRobotsUpperForceThreshold) {
  Session s;
  // A push that ramps past 60 N (the shipped upper force threshold) 0.3 s in.
  s.arm.SetForce([](double t, const Eigen::Vector3d&) {
    return Eigen::Vector3d(0.0, 0.0, t < 0.3 ? 0.0 : 200.0 * (t - 0.3));
  });
  HilOptions o = HilOptionsFor(LoadFrankaOptions(RAD_SOURCE_DIR "/hw/config/franka.yaml"));
  EXPECT_DOUBLE_EQ(o.faults.reflex_force_n, 60.0);
  o.loop = TestLoopOptions(5.0);
  std::vector<Event> events;
  const LoopStats stats = RunHardwareInTheLoop(&s.arm, &s.controller, &s.pose, &s.requests, o,
                                               [&](const Event& e) { events.push_back(e); });
  std::cout << "  " << Summary(stats) << "\n";
  EXPECT_EQ(stats.stop_reason, StopReason::kRobotStopped);
  EXPECT_EQ(stats.final_state, ControllerState::kEmergencyStopped);
  // The strategy saw the force cross its bands before the reflex fired.
  EXPECT_GE(CountType(events, EventType::kBandCrossed), 2);
  ASSERT_EQ(CountType(events, EventType::kRobotStopped), 1);
  EXPECT_EQ(stats.events_delivered, stats.events_emitted);
}

TEST(Hil, ScatteredPacketLossIsRiddenOut) {
  Session s;
  HilOptions o;
  o.loop = TestLoopOptions(0.5);
  o.faults.loss_probability = 0.05;
  o.faults.seed = 3;
  const LoopStats stats = RunHardwareInTheLoop(&s.arm, &s.controller, &s.pose, &s.requests, o);
  EXPECT_EQ(stats.stop_reason, StopReason::kDurationElapsed) << stats.stop_message;
  EXPECT_NE(s.controller.state(), ControllerState::kEmergencyStopped);
}

TEST(Hil, OptionsParseStrictly) {
  YAML::Node n = YAML::Load(
      "overrun_limit: 20\nloss_probability: 0.01\nloss_bursts: [{start_s: 1.0, periods: 25}]\n");
  YamlMap m(n, "<hil>");
  const HilOptions o = ParseHilOptions(m);
  EXPECT_EQ(o.loop.overrun_limit, 20);
  EXPECT_DOUBLE_EQ(o.faults.loss_probability, 0.01);
  ASSERT_EQ(o.faults.bursts.size(), 1u);
  EXPECT_EQ(o.faults.bursts[0].periods, 25);
  YAML::Node bad = YAML::Load("overrun_limits: 20\n");
  YamlMap mb(bad, "<hil>");
  EXPECT_THROW(ParseHilOptions(mb), ConfigError);
}

}  // namespace
}  // namespace rad::hw::testing
