// The robot side of libfranka's protocol (RobotServer) against the tests' own client, over
// loopback, with a point-mass arm: the version check, malformed and premature messages, a torque
// motion to its end, the reflexes (torque range, lost commands, external force) and recovery.
// Nothing here asserts timing; lost packets only against a budget.
#include "rad/hw/robot_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <thread>

#include "protocol_client.h"
#include "rad/hw/franka_wire.h"

namespace rad::testing {
namespace {

namespace w = wire;

// A packed wire field by value: gtest's macros bind references, which a field off its natural
// alignment must not have.
template <typename T>
T Copy(T value) {
  return value;
}

// Seven unit inertias with damping; an external force can be pressed on the end effector.
class PointArm final : public ArmBackend {
 public:
  void Configure() override {}
  void Start() override { running_ = true; }
  BackendStatus Read(ArmState* s) override {
    s->time_s = t_;
    s->q = q_;
    s->dq = dq_;
    s->O_T_EE = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.3, 0, 0.5, 1};
    s->O_F_ext_hat_K = {0, 0, push_n.load(), 0, 0, 0};
    s->robot_mode = running_ ? RobotMode::kMove : RobotMode::kIdle;
    s->gripper_grasped = grasped_;
    s->gripper_width_m = grasped_ ? 0.02 : 0.08;
    return BackendStatus::kOk;
  }
  BackendStatus Write(const ArmCommand& c) override {
    t_ += 1e-3;
    if (c.gripper == GripperAction::kGrasp) grasped_ = true;  // the cuff is always in reach here
    if (c.gripper == GripperAction::kOpen) grasped_ = false;
    for (int j = 0; j < 7; ++j) {
      dq_[j] = running_ ? dq_[j] + (c.tau_J_d[j] - 2.0 * dq_[j]) * 1e-3 : 0.0;
      q_[j] += dq_[j] * 1e-3;
    }
    return running_ ? BackendStatus::kOk : BackendStatus::kStopped;
  }
  void Stop() noexcept override { running_ = false; }
  std::atomic<double> push_n{0.0};  // [N] along base z
  [[nodiscard]] double q0() const { return q_[0]; }

 private:
  bool running_ = false;
  bool grasped_ = false;
  double t_ = 0.0;
  JointVector q_{0, -0.78, 0, -2.36, 0, 1.57, 0.78};
  JointVector dq_{};
};

struct Served {
  PointArm arm;
  std::unique_ptr<hw::RobotServer> server;
  // A shared machine may stall the client for more than the robot's 20 periods; only the test of
  // that rule uses it.
  explicit Served(int lost_limit = 1000, const PandaKinematics* kinematics = nullptr) {
    hw::RobotServerOptions o;
    o.command_port = 0;  // free ports
    o.gripper_port = 0;
    o.lost_limit = lost_limit;
    o.kinematics = kinematics;
    server = std::make_unique<hw::RobotServer>(&arm, o);
    server->Start();
  }
};

w::MoveRequest TorqueMove() {
  return {w::MoveControllerMode::kExternalController,
          w::MoveMotionGeneratorMode::kJointVelocity,
          {0, 0, 0},
          {0, 0, 0}};
}

// Answers every state for `ticks` periods with `tau`; returns the number answered.
int Answer(ProtocolClient* c, int ticks, const JointVector& tau) {
  int answered = 0;
  for (int k = 0; k < ticks; ++k) {
    const auto s = c->ReceiveNewestState(200);
    if (!s) break;
    w::RobotCommand cmd{};
    cmd.message_id = s->message_id;
    w::SetCommandTorque(&cmd, tau);
    c->SendCommand(cmd);
    ++answered;
  }
  return answered;
}

// Ends the motion as libfranka does: answers every state with motion_generation_finished until
// the robot shows the motion over (a command that comes late is lost, so one is not enough).
void Finish(ProtocolClient* c, const JointVector& tau) {
  for (int k = 0; k < 1000; ++k) {
    const auto s = c->ReceiveNewestState(200);
    if (!s || s->motion_generator_mode == w::MotionGeneratorMode::kIdle) return;
    w::RobotCommand cmd{};
    cmd.message_id = s->message_id;
    w::SetCommandTorque(&cmd, tau);
    cmd.motion.motion_generation_finished = true;
    c->SendCommand(cmd);
  }
}

// The first state within 500 ms for which `ok` holds (a response can overtake the state sent
// in the same period).
std::optional<w::Aligned<w::RobotState>> StateWhere(
    ProtocolClient* c, const std::function<bool(const w::RobotState&)>& ok) {
  for (int k = 0; k < 500; ++k) {
    auto s = c->ReceiveState(10);
    if (s && ok(*s)) return s;
  }
  return std::nullopt;
}

std::optional<ProtocolClient::Response> MoveResponse(ProtocolClient* c, int timeout_ms = 2000) {
  for (;;) {
    auto r = c->Receive(timeout_ms);
    if (!r || r->header.command == w::Command::kMove) return r;
  }
}

// Connects `c` to the server and starts a torque motion (its kMotionStarted received).
::testing::AssertionResult StartTorqueMotion(const Served& s, ProtocolClient* c) {
  if (!c->Open(s.server->command_port())) return ::testing::AssertionFailure() << "no server";
  if (!c->Connect().has_value()) return ::testing::AssertionFailure() << "no connect response";
  const w::MoveRequest m = TorqueMove();
  c->Send(w::Command::kMove, &m, sizeof(m));
  if (!MoveResponse(c).has_value()) return ::testing::AssertionFailure() << "no move response";
  return ::testing::AssertionSuccess();
}

TEST(RobotServer, RefusesAnotherVersionAndClosesTheConnection) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  const auto r = c.Connect(4);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(Copy(r->status), w::ConnectStatus::kIncompatibleLibraryVersion);
  EXPECT_EQ(Copy(r->version), w::kVersion);
  EXPECT_TRUE(c.Closed());
  // The robot goes on serving: the right version connects.
  ProtocolClient again;
  ASSERT_TRUE(again.Open(s.server->command_port()));
  const auto ok = again.Connect();
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(Copy(ok->status), w::ConnectStatus::kSuccess);
  EXPECT_TRUE(again.ReceiveState(500).has_value());  // the state stream has started
}

TEST(RobotServer, MalformedOrPrematureMessagesCloseTheConnectionOnly) {
  Served s;
  {
    ProtocolClient c;  // a move before connecting
    ASSERT_TRUE(c.Open(s.server->command_port()));
    const w::MoveRequest m = TorqueMove();
    c.Send(w::Command::kMove, &m, sizeof(m));
    EXPECT_TRUE(c.Closed());
  }
  {
    ProtocolClient c;  // a header with a size that does not match its command
    ASSERT_TRUE(c.Open(s.server->command_port()));
    ASSERT_TRUE(c.Connect().has_value());
    const w::Header h{w::Command::kSetLoad, 9, 7};
    c.SendRaw(&h, sizeof(h));
    EXPECT_TRUE(c.Closed());
  }
  {
    ProtocolClient c;  // an unknown command
    ASSERT_TRUE(c.Open(s.server->command_port()));
    ASSERT_TRUE(c.Connect().has_value());
    const w::Header h{static_cast<w::Command>(77), 1, 12};
    c.SendRaw(&h, sizeof(h));
    EXPECT_TRUE(c.Closed());
  }
  EXPECT_EQ(s.server->stats().malformed, 3u);
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  const auto ok = c.Connect();
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(Copy(ok->status), w::ConnectStatus::kSuccess);
}

TEST(RobotServer, ATorqueMotionRunsUntilTheClientFinishesIt) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  const w::MoveRequest m = TorqueMove();
  c.Send(w::Command::kMove, &m, sizeof(m));
  const auto started = MoveResponse(&c);
  ASSERT_TRUE(started.has_value());
  EXPECT_EQ(started->status(), static_cast<std::uint8_t>(w::MoveStatus::kMotionStarted));
  const double q0 = s.arm.q0();
  JointVector tau{};
  tau[0] = 1.0;  // [N m]: joint 1 turns
  EXPECT_EQ(Answer(&c, 500, tau), 500);
  const auto during = c.ReceiveNewestState(200);
  ASSERT_TRUE(during.has_value());
  EXPECT_EQ(during->robot_mode, w::RobotMode::kMove);
  EXPECT_EQ(during->controller_mode, w::ControllerMode::kExternalController);
  EXPECT_EQ(during->motion_generator_mode, w::MotionGeneratorMode::kJointVelocity);
  EXPECT_GT(during->q[0], q0);
  EXPECT_DOUBLE_EQ(during->tau_J_d[0], 1.0);
  Finish(&c, tau);
  const auto done = MoveResponse(&c);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->status(), static_cast<std::uint8_t>(w::MoveStatus::kSuccess));
  const auto after =
      StateWhere(&c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kIdle; });
  ASSERT_TRUE(after.has_value());
  EXPECT_EQ(after->motion_generator_mode, w::MotionGeneratorMode::kIdle);
  EXPECT_EQ(s.server->stats().motions, 1u);
}

TEST(RobotServer, TorqueBeyondTheLimitIsAReflexThatRecoveryClears) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(StartTorqueMotion(s, &c));
  const w::MoveRequest m = TorqueMove();
  JointVector tau{};
  tau[5] = 50.0;  // [N m], joint 6 takes at most 12
  Answer(&c, 3, tau);
  const auto aborted = MoveResponse(&c);
  ASSERT_TRUE(aborted.has_value());
  EXPECT_EQ(aborted->status(), static_cast<std::uint8_t>(w::MoveStatus::kReflexAborted));
  const auto state =
      StateWhere(&c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kReflex; });
  ASSERT_TRUE(state.has_value());
  EXPECT_TRUE(state->errors[static_cast<int>(w::Error::kTauJRangeViolation)]);
  // A new motion is refused until recovery.
  c.Send(w::Command::kMove, &m, sizeof(m));
  const auto refused = MoveResponse(&c);
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->status(),
            static_cast<std::uint8_t>(w::MoveStatus::kCommandNotPossibleRejected));
  c.Send(w::Command::kAutomaticErrorRecovery, nullptr, 0);
  const auto recovered = c.Receive();
  ASSERT_TRUE(recovered.has_value());
  EXPECT_EQ(recovered->status(), static_cast<std::uint8_t>(w::RecoveryStatus::kSuccess));
  const auto idle =
      StateWhere(&c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kIdle; });
  ASSERT_TRUE(idle.has_value());
  EXPECT_FALSE(std::any_of(idle->errors.begin(), idle->errors.end(), [](bool e) { return e; }));
  c.Send(w::Command::kMove, &m, sizeof(m));
  const auto restarted = MoveResponse(&c);
  ASSERT_TRUE(restarted.has_value());
  EXPECT_EQ(restarted->status(), static_cast<std::uint8_t>(w::MoveStatus::kMotionStarted));
}

TEST(RobotServer, ATorqueThatJumpsIsADiscontinuityReflex) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(StartTorqueMotion(s, &c));
  JointVector tau{};
  for (int k = 1; k <= 5; ++k) {  // a ramp of 1 N m per period is within the rate
    tau[1] = k;
    EXPECT_EQ(Answer(&c, 1, tau), 1);
  }
  tau[1] += 5.0;  // [N m] in one period
  Answer(&c, 3, tau);
  const auto aborted = MoveResponse(&c);
  ASSERT_TRUE(aborted.has_value());
  EXPECT_EQ(aborted->status(), static_cast<std::uint8_t>(w::MoveStatus::kReflexAborted));
  const auto state =
      StateWhere(&c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kReflex; });
  ASSERT_TRUE(state.has_value());
  EXPECT_TRUE(state->errors[static_cast<int>(w::Error::kControllerTorqueDiscontinuity)]);
  EXPECT_FALSE(state->errors[static_cast<int>(w::Error::kTauJRangeViolation)]);
}

TEST(RobotServer, CommandsThatStopComingAreACommunicationReflex) {
  Served s(20);
  ProtocolClient c;
  ASSERT_TRUE(StartTorqueMotion(s, &c));
  Answer(&c, 5, {});
  // Silence: 20 periods later the robot stops itself.
  const auto aborted = MoveResponse(&c);
  ASSERT_TRUE(aborted.has_value());
  EXPECT_EQ(aborted->status(), static_cast<std::uint8_t>(w::MoveStatus::kReflexAborted));
  const auto state =
      StateWhere(&c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kReflex; });
  ASSERT_TRUE(state.has_value());
  EXPECT_TRUE(state->errors[static_cast<int>(w::Error::kCommunicationConstraintsViolation)]);
  EXPECT_LT(Copy(state->control_command_success_rate), 1.0);
  EXPECT_GE(s.server->stats().commands_lost, 20u);
}

TEST(RobotServer, AnExternalForceAboveTheCollisionThresholdIsACartesianReflex) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  w::SetCollisionBehaviorRequest cb{};
  for (auto* a :
       {&cb.lower_torque_thresholds_acceleration, &cb.upper_torque_thresholds_acceleration,
        &cb.lower_torque_thresholds_nominal, &cb.upper_torque_thresholds_nominal}) {
    a->fill(40.0);
  }
  for (auto* a : {&cb.lower_force_thresholds_acceleration, &cb.upper_force_thresholds_acceleration,
                  &cb.lower_force_thresholds_nominal, &cb.upper_force_thresholds_nominal}) {
    a->fill(30.0);
  }
  c.Send(w::Command::kSetCollisionBehavior, &cb, sizeof(cb));
  const auto set = c.Receive();
  ASSERT_TRUE(set.has_value());
  EXPECT_EQ(set->status(), static_cast<std::uint8_t>(w::SetterStatus::kSuccess));
  const w::MoveRequest m = TorqueMove();
  c.Send(w::Command::kMove, &m, sizeof(m));
  ASSERT_TRUE(MoveResponse(&c).has_value());
  Answer(&c, 20, {});
  s.arm.push_n = 25.0;  // below the 30 N threshold: nothing
  EXPECT_EQ(Answer(&c, 50, {}), 50);
  s.arm.push_n = 35.0;
  Answer(&c, 5, {});
  const auto aborted = MoveResponse(&c);
  ASSERT_TRUE(aborted.has_value());
  EXPECT_EQ(aborted->status(), static_cast<std::uint8_t>(w::MoveStatus::kReflexAborted));
  const auto state =
      StateWhere(&c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kReflex; });
  ASSERT_TRUE(state.has_value());
  EXPECT_TRUE(state->errors[static_cast<int>(w::Error::kCartesianReflex)]);
  EXPECT_DOUBLE_EQ(state->O_F_ext_hat_K[2], 35.0);
}

TEST(RobotServer, SettersAreRefusedWithNonFiniteValues) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  w::SetLoadRequest load{};
  load.m_load = std::nan("");
  c.Send(w::Command::kSetLoad, &load, sizeof(load));
  const auto r = c.Receive();
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->status(), static_cast<std::uint8_t>(w::SetterStatus::kInvalidArgumentRejected));
  load.m_load = 0.15;  // the sleeve [kg]
  c.Send(w::Command::kSetLoad, &load, sizeof(load));
  const auto ok = c.Receive();
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(ok->status(), static_cast<std::uint8_t>(w::SetterStatus::kSuccess));
  const auto state = StateWhere(&c, [](const w::RobotState& st) { return st.m_load > 0.0; });
  ASSERT_TRUE(state.has_value());
  EXPECT_DOUBLE_EQ(state->m_load, 0.15);
}

// The gripper's service: its own version check, then homing and a grasp answered when done, and
// the hand's state on UDP.
TEST(RobotServer, TheGripperServiceHomesGraspsAndReportsItsState) {
  namespace g = w::gripper;
  Served s;
  const int tcp = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(s.server->gripper_port());
  ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  ASSERT_EQ(::connect(tcp, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  const int udp = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in u{};
  u.sin_family = AF_INET;
  ::inet_pton(AF_INET, "127.0.0.1", &u.sin_addr);
  ASSERT_EQ(::bind(udp, reinterpret_cast<sockaddr*>(&u), sizeof(u)), 0);
  socklen_t len = sizeof(u);
  ::getsockname(udp, reinterpret_cast<sockaddr*>(&u), &len);
  auto request = [&](g::Command cmd, std::uint32_t id, const void* body, std::size_t size) {
    std::vector<std::uint8_t> m(sizeof(g::Header) + size);
    const g::Header h{cmd, id, static_cast<std::uint32_t>(m.size())};
    std::memcpy(m.data(), &h, sizeof(h));
    if (size > 0) std::memcpy(m.data() + sizeof(h), body, size);
    ::send(tcp, m.data(), m.size(), MSG_NOSIGNAL);
  };
  // Reads one response: its header, then `size` payload bytes into `body`.
  auto response = [&](g::Header* h, void* body, std::size_t size) {
    pollfd p{tcp, POLLIN, 0};
    if (::poll(&p, 1, 3000) <= 0) return false;
    std::vector<std::uint8_t> m(sizeof(g::Header) + size);
    std::size_t got = 0;
    while (got < m.size()) {
      if (::poll(&p, 1, 3000) <= 0) return false;
      const ssize_t n = ::recv(tcp, m.data() + got, m.size() - got, 0);
      if (n <= 0) return false;
      got += static_cast<std::size_t>(n);
    }
    std::memcpy(h, m.data(), sizeof(*h));
    std::memcpy(body, m.data() + sizeof(*h), size);
    return true;
  };
  const g::ConnectRequest hello{g::kVersion, ntohs(u.sin_port)};
  request(g::Command::kConnect, 1, &hello, sizeof(hello));
  g::Header h{};
  g::ConnectResponse connected{};
  ASSERT_TRUE(response(&h, &connected, sizeof(connected)));
  EXPECT_EQ(Copy(connected.status), 0);
  EXPECT_EQ(Copy(connected.version), g::kVersion);
  request(g::Command::kHoming, 2, nullptr, 0);
  g::StatusResponse homed{};
  ASSERT_TRUE(response(&h, &homed, sizeof(homed)));
  EXPECT_EQ(Copy(h.command_id), 2u);
  EXPECT_EQ(Copy(homed.status), g::Status::kSuccess);
  const g::GraspRequest grasp{0.02, 0.01, 0.01, 0.1, 20.0};
  request(g::Command::kGrasp, 3, &grasp, sizeof(grasp));
  g::StatusResponse grasped{};
  ASSERT_TRUE(response(&h, &grasped, sizeof(grasped)));
  EXPECT_EQ(Copy(h.command), g::Command::kGrasp);
  EXPECT_EQ(Copy(grasped.status), g::Status::kSuccess);
  g::GripperState state{};
  pollfd p{udp, POLLIN, 0};
  bool seen = false;
  for (int k = 0; k < 1000 && !seen; ++k) {  // older states, queued during the motions, first
    if (::poll(&p, 1, 100) > 0 &&
        ::recv(udp, &state, sizeof(state), 0) == static_cast<ssize_t>(sizeof(state))) {
      seen = state.is_grasped;
    }
  }
  EXPECT_TRUE(seen);
  EXPECT_DOUBLE_EQ(Copy(state.max_width), 0.08);
  // Another version is refused and the connection closed. The hand serves one client at a time:
  // until it has seen the first one go, a new connection is closed at once, so try a few times.
  ::close(tcp);
  const g::ConnectRequest old{2, ntohs(u.sin_port)};
  std::vector<std::uint8_t> m(sizeof(g::Header) + sizeof(old));
  const g::Header oh{g::Command::kConnect, 1, static_cast<std::uint32_t>(m.size())};
  std::memcpy(m.data(), &oh, sizeof(oh));
  std::memcpy(m.data() + sizeof(oh), &old, sizeof(old));
  std::array<std::uint8_t, sizeof(g::Header) + sizeof(g::ConnectResponse)> refused{};
  bool answered = false;
  for (int attempt = 0; attempt < 40 && !answered; ++attempt) {
    const int other = ::socket(AF_INET, SOCK_STREAM, 0);
    if (::connect(other, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0) {
      ::send(other, m.data(), m.size(), MSG_NOSIGNAL);
      pollfd po{other, POLLIN, 0};
      answered =
          ::poll(&po, 1, 500) > 0 && ::recv(other, refused.data(), refused.size(), MSG_WAITALL) ==
                                         static_cast<ssize_t>(refused.size());
    }
    ::close(other);
    if (!answered) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(answered);
  g::ConnectResponse r{};
  std::memcpy(&r, refused.data() + sizeof(g::Header), sizeof(r));
  EXPECT_EQ(Copy(r.status), 1);
  ::close(udp);
}

// Starts a motion of `generator` under `controller` on a connected client; its Move status.
std::uint8_t StartMotion(ProtocolClient* c, w::MoveControllerMode controller,
                         w::MoveMotionGeneratorMode generator) {
  const w::MoveRequest m{controller, generator, {0, 0, 0}, {0, 0, 0}};
  c->Send(w::Command::kMove, &m, sizeof(m));
  const auto r = MoveResponse(c);
  return r ? r->status() : 0xff;
}

// Answers the next state with the joint generator's `q_c` or `dq_c`.
bool AnswerMotion(ProtocolClient* c, const JointVector& q_c, const JointVector& dq_c) {
  const auto s = c->ReceiveNewestState(200);
  if (!s) return false;
  w::RobotCommand cmd{};
  cmd.message_id = s->message_id;
  cmd.motion.q_c = q_c;
  cmd.motion.dq_c = dq_c;
  c->SendCommand(cmd);
  return true;
}

// The error the robot shows once its motion was aborted by a reflex.
::testing::AssertionResult AbortedWith(ProtocolClient* c, w::Error e) {
  const auto aborted = MoveResponse(c);
  if (!aborted || aborted->status() != static_cast<std::uint8_t>(w::MoveStatus::kReflexAborted)) {
    return ::testing::AssertionFailure() << "the motion was not aborted by a reflex";
  }
  const auto state =
      StateWhere(c, [](const w::RobotState& r) { return r.robot_mode == w::RobotMode::kReflex; });
  if (!state) return ::testing::AssertionFailure() << "no reflex state";
  if (!state->errors[static_cast<int>(e)]) {
    return ::testing::AssertionFailure() << "error " << static_cast<int>(e) << " not set";
  }
  return ::testing::AssertionSuccess();
}

void Recover(ProtocolClient* c) {
  c->Send(w::Command::kAutomaticErrorRecovery, nullptr, 0);
  for (auto r = c->Receive(); r && r->header.command != w::Command::kAutomaticErrorRecovery;
       r = c->Receive()) {
  }
}

TEST(RobotServer, AJointPositionGeneratorIsCheckedAgainstThePandasLimits) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  ASSERT_EQ(StartMotion(&c, w::MoveControllerMode::kJointImpedance,
                        w::MoveMotionGeneratorMode::kJointPosition),
            static_cast<std::uint8_t>(w::MoveStatus::kMotionStarted));
  const auto first = c.ReceiveNewestState(200);
  ASSERT_TRUE(first.has_value());
  const JointVector q0 = first->q_d;
  // Where the robot is, then a step a rate-limited client never sends: 0.01 rad in one period
  // is 10 rad/s (joint 1 allows 2.175).
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(AnswerMotion(&c, q0, {}));
  JointVector jumped = q0;
  jumped[0] += 0.01;
  for (int k = 0; k < 3; ++k) AnswerMotion(&c, jumped, {});
  EXPECT_TRUE(AbortedWith(&c, w::Error::kJointMotionGeneratorVelocityLimitsViolation));
  Recover(&c);
  // A first command away from the robot's position.
  ASSERT_EQ(StartMotion(&c, w::MoveControllerMode::kJointImpedance,
                        w::MoveMotionGeneratorMode::kJointPosition),
            static_cast<std::uint8_t>(w::MoveStatus::kMotionStarted));
  const auto again = c.ReceiveNewestState(200);
  ASSERT_TRUE(again.has_value());
  JointVector away = again->q_d;
  away[3] += 0.01;
  for (int k = 0; k < 3; ++k) AnswerMotion(&c, away, {});
  EXPECT_TRUE(AbortedWith(&c, w::Error::kJointPositionMotionGeneratorStartPoseInvalid));
}

TEST(RobotServer, AJointVelocityGeneratorMayRampButNotJump) {
  Served s;
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  ASSERT_EQ(StartMotion(&c, w::MoveControllerMode::kJointImpedance,
                        w::MoveMotionGeneratorMode::kJointVelocity),
            static_cast<std::uint8_t>(w::MoveStatus::kMotionStarted));
  // 1 rad/s^2 on joint 2 for 100 periods, inside every limit, from the motion the robot reports
  // (dq_d), as libfranka's rate limiter works: a period whose command was lost, which the robot
  // carries on, then makes no step.
  JointVector dq{};
  for (int k = 0; k < 100; ++k) {
    const auto st = c.ReceiveNewestState(200);
    ASSERT_TRUE(st.has_value());
    const JointVector reported = st->dq_d;
    dq[1] = reported[1] + 1e-3;
    w::RobotCommand cmd{};
    cmd.message_id = st->message_id;
    cmd.motion.dq_c = dq;
    c.SendCommand(cmd);
  }
  EXPECT_EQ(s.server->stats().reflexes, 0u);
  // 0.1 rad/s more in one period: 100 rad/s^2 (joint 2 allows 7.5).
  dq[1] += 0.1;
  for (int k = 0; k < 3; ++k) AnswerMotion(&c, {}, dq);
  EXPECT_TRUE(AbortedWith(&c, w::Error::kJointMotionGeneratorVelocityDiscontinuity));
}

TEST(RobotServer, CartesianGeneratorsNeedTheArmsModelAndKeepToItsLimits) {
  {
    Served without;
    ProtocolClient c;
    ASSERT_TRUE(c.Open(without.server->command_port()));
    ASSERT_TRUE(c.Connect().has_value());
    EXPECT_EQ(StartMotion(&c, w::MoveControllerMode::kCartesianImpedance,
                          w::MoveMotionGeneratorMode::kCartesianPosition),
              static_cast<std::uint8_t>(w::MoveStatus::kInvalidArgumentRejected));
  }
  const PandaKinematics kin = PandaKinematics::FromUrdfFile(RAD_MODELS_DIR "/panda.urdf");
  Served s(1000, &kin);
  ProtocolClient c;
  ASSERT_TRUE(c.Open(s.server->command_port()));
  ASSERT_TRUE(c.Connect().has_value());
  ASSERT_EQ(StartMotion(&c, w::MoveControllerMode::kCartesianImpedance,
                        w::MoveMotionGeneratorMode::kCartesianPosition),
            static_cast<std::uint8_t>(w::MoveStatus::kMotionStarted));
  const auto first = c.ReceiveNewestState(200);
  ASSERT_TRUE(first.has_value());
  std::array<double, 16> pose = first->O_T_EE_c;  // libfranka's examples start from it
  EXPECT_EQ(pose, Copy(first->O_T_EE));
  auto answer = [&](const std::array<double, 16>& p) {
    const auto st = c.ReceiveNewestState(200);
    if (!st) return false;
    w::RobotCommand cmd{};
    cmd.message_id = st->message_id;
    cmd.motion.O_T_EE_c = p;
    c.SendCommand(cmd);
    return true;
  };
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(answer(pose));
  EXPECT_EQ(s.server->stats().reflexes, 0u);
  pose[12] += 0.01;  // 1 cm in one period: 10 m/s (the Panda allows 2)
  for (int k = 0; k < 3; ++k) answer(pose);
  EXPECT_TRUE(AbortedWith(&c, w::Error::kCartesianMotionGeneratorVelocityLimitsViolation));
}

}  // namespace
}  // namespace rad::testing
