// The dressing scene served as a Panda (rad sim serve's RobotServer over a SimBackend), driven
// by the tests' own client for 10 s of torque control at 1 kHz over loopback: the client holds
// the arm where it starts with a joint PD law (the robot compensates gravity). Asserted: the
// motion runs to its end without a reflex, the arm stays put, and the lost commands stay within
// the budget documented in hw/README.md (5 %: two threads of a shared test machine must both keep
// up; the test runs alone; the robot's own rule, 20 in a row, is tested in robot_server_test).
// The figures are printed, not asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "protocol_client.h"
#include "rad/hw/franka_wire.h"
#include "rad/hw/robot_server.h"
#include "rad/sim/sim_backend.h"
#include "rad/sim/sim_config.h"

namespace rad::testing {
namespace {

TEST(SimServe, TenSecondsOfTorqueControlAgainstTheDressingScene) {
  sim::SimConfig config =
      sim::LoadSimConfig(std::string(RAD_MODELS_DIR) + "/scene/sim.yaml", RAD_MODELS_DIR);
  sim::SimBackend arm(config);
  arm.Configure();
  hw::RobotServerOptions o;
  o.command_port = 0;
  o.gripper_port = 0;
  o.lost_limit = 1000;  // a shared machine may stall this client longer than the robot allows
  hw::RobotServer server(&arm, o);
  server.Start();

  ProtocolClient c;
  ASSERT_TRUE(c.Open(server.command_port()));
  const auto hello = c.Connect();
  ASSERT_TRUE(hello.has_value());
  ASSERT_EQ(hello->status, wire::ConnectStatus::kSuccess);
  const auto first = c.ReceiveNewestState(500);
  ASSERT_TRUE(first.has_value());
  const std::array<double, 7> q0 = first->q;
  const wire::MoveRequest move{wire::MoveControllerMode::kExternalController,
                               wire::MoveMotionGeneratorMode::kJointVelocity,
                               {0, 0, 0},
                               {0, 0, 0}};
  c.Send(wire::Command::kMove, &move, sizeof(move));
  const auto started = c.Receive();
  ASSERT_TRUE(started.has_value());
  ASSERT_EQ(started->status(), static_cast<std::uint8_t>(wire::MoveStatus::kMotionStarted));

  constexpr std::array<double, 7> kP{600, 600, 600, 600, 250, 150, 50};  // [N m/rad]
  constexpr std::array<double, 7> kD{50, 50, 50, 20, 20, 20, 10};        // [N m s/rad]
  int answered = 0;
  double worst_error_rad = 0.0;
  // 10 s of holding, then motion_generation_finished until the robot shows the motion over.
  for (;;) {
    const auto s = c.ReceiveNewestState(200);
    ASSERT_TRUE(s.has_value()) << "the state stream stopped";
    if (s->motion_generator_mode == wire::MotionGeneratorMode::kIdle) break;
    wire::RobotCommand cmd{};
    cmd.message_id = s->message_id;
    std::array<double, 7> tau{};
    for (int j = 0; j < 7; ++j) {
      tau[j] = kP[j] * (q0[j] - s->q[j]) - kD[j] * s->dq[j];
      worst_error_rad = std::max(worst_error_rad, std::abs(q0[j] - s->q[j]));
    }
    wire::SetCommandTorque(&cmd, tau);
    cmd.motion.motion_generation_finished = s->message_id >= first->message_id + 10000;
    c.SendCommand(cmd);
    ++answered;
  }
  const auto done = c.Receive();
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->status(), static_cast<std::uint8_t>(wire::MoveStatus::kSuccess));
  server.Stop();
  const hw::RobotServerStats st = server.stats();
  const double lost_per_10k =
      1e4 * static_cast<double>(st.commands_lost) /
      static_cast<double>(std::max<std::uint64_t>(1, st.commands_lost + st.commands_received));
  std::printf(
      "10 s at 1 kHz: %llu states, %d answered, %llu commands in time, %llu lost "
      "(%.1f per 10,000), round trip median %.0f us, p99 %.0f us, worst joint error %.4f rad\n",
      static_cast<unsigned long long>(st.states_sent), answered,
      static_cast<unsigned long long>(st.commands_received),
      static_cast<unsigned long long>(st.commands_lost), lost_per_10k, st.round_trip_p50_us,
      st.round_trip_p99_us, worst_error_rad);
  EXPECT_GT(st.round_trips, 0u);
  EXPECT_EQ(st.reflexes, 0u);
  EXPECT_LT(worst_error_rad, 0.05);
  EXPECT_LE(lost_per_10k, 500.0);
}

}  // namespace
}  // namespace rad::testing
