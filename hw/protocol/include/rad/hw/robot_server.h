// RobotServer: any ArmBackend (the simulated dressing world) behind the Panda's own network
// protocol, so that a libfranka program (rad's `rad hw --robot`, libfranka's examples) can
// connect to it as to a robot. Research interface version 5 (franka_wire.h):
//  - TCP command service: connect with the version check (a client of another version gets
//    kIncompatibleLibraryVersion and the connection closes), move and stop-move, the setters
//    (collision behaviour, joint and Cartesian impedance, EE/NE/K frames, load, filters, guiding),
//    automatic error recovery; a malformed or unknown message closes the connection, nothing
//    else happens;
//  - 1 kHz UDP exchange: every millisecond the robot state goes to the client's UDP port and
//    the command answering it must come back before the next one; a late or missing command is
//    lost (the last one is held), `lost_limit` lost in a row during a motion is the robot's
//    communication_constraints_violation reflex;
//  - reflexes: an external joint torque or end-effector wrench above the collision behaviour's
//    upper nominal thresholds (joint_reflex, cartesian_reflex), a commanded torque beyond the
//    joints' limits (tau_J_range_violation), a torque that jumps (controller_torque_discontinuity),
//    a motion generator's command beyond the Panda's position, velocity, acceleration or jerk
//    limits or not starting where the robot is (the joint_ and cartesian_motion_generator_
//    errors that libfranka's rate limiter keeps a client from); the arm brakes, the motion's
//    Move response is kReflexAborted, and automatic error recovery clears it.
// Motions: torque control (external controller, any motion generator, whose commands are then
// checked and read for motion_generation_finished), the joint impedance controller with the
// joint position or velocity generator, and with `kinematics` the Cartesian pose or velocity
// generator under either impedance controller (a Cartesian impedance law toward the generator's
// pose, setCartesianImpedance's stiffness): libfranka's motion examples. The model library
// (libfranka's loadModel) is rad_panda_model, computed from the project's URDF. One client at a
// time; loopback unless told otherwise. The
// gripper's service (version 3, on its own port): connect, homing, grasp, move, stop and its UDP
// state every 10 ms; a grasp succeeds when the simulated gripper holds the garment's cuff.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "rad/controller/arm_backend.h"
#include "rad/controller/kinematics.h"
#include "rad/hw/franka_wire.h"

namespace rad::hw {

struct RobotServerOptions {
  std::string bind_address = "127.0.0.1";  // IPv4 address to listen on
  std::uint16_t command_port = 1337;       // TCP; 0 picks a free one (tests)
  std::uint16_t gripper_port = 1338;       // the gripper's TCP service; 0 picks a free one
  // The model library served to franka::Robot::loadModel (rad_panda_model); empty: none.
  std::string model_library = RAD_PANDA_MODEL_LIBRARY;
  // The arm's model, for Cartesian motion generators (their pose followed by a Cartesian
  // impedance law through its Jacobian); null: they are refused. Must outlive the server.
  const PandaKinematics* kinematics = nullptr;
  int lost_limit = 20;                          // commands lost in a row before the reflex [count]
  double period_s = 1e-3;                       // the robot's control period [s]
  std::function<void(const std::string&)> log;  // one line per connection and reflex; may be empty
};

struct RobotServerStats {
  std::uint64_t states_sent = 0;        // UDP robot states sent
  std::uint64_t commands_received = 0;  // commands that answered the state in time
  std::uint64_t commands_lost = 0;      // states of a motion not answered in time
  std::uint64_t malformed = 0;          // datagrams or TCP messages refused
  std::uint64_t reflexes = 0;
  std::uint64_t motions = 0;  // Move requests started
  double peak_force_n = 0.0;  // largest |O_F_ext_hat_K| force during a motion [N]
  // State out to the command answering it back in (kernel arrival time), over the commands that
  // came in time, 1 us bins [us].
  std::uint64_t round_trips = 0;
  double round_trip_p50_us = 0.0;
  double round_trip_p99_us = 0.0;
};

class RobotServer {
 public:
  // `arm` must be configured (Configure called) and outlive the server; the server owns its
  // Start and Stop from here on.
  RobotServer(ArmBackend* arm, RobotServerOptions options);
  ~RobotServer();
  RobotServer(const RobotServer&) = delete;
  RobotServer& operator=(const RobotServer&) = delete;

  // Binds and starts serving. @throws std::runtime_error naming the address when it cannot bind.
  void Start();
  // Closes the connection and stops the threads; the arm ends braked. Never throws.
  void Stop() noexcept;
  [[nodiscard]] std::uint16_t command_port() const { return port_; }
  [[nodiscard]] std::uint16_t gripper_port() const { return gripper_port_; }
  [[nodiscard]] RobotServerStats stats() const;

  // One request as the command service handles it, `payload` holding the header's size minus
  // the header (CheckRequestHeader passed): the response bytes to send, and whether the
  // connection ends (`close`). The command thread calls it; so can a fuzz target on a server
  // that was never started.
  std::vector<std::uint8_t> HandleRequest(const wire::Header& header, const std::uint8_t* payload,
                                          bool* close);

 private:
  struct State;
  void CommandThread();
  void ServeGripper(bool accept, bool readable);
  void LoopThread();
  ArmBackend* arm_;
  RobotServerOptions options_;
  std::unique_ptr<State> s_;
  std::uint16_t port_ = 0;
  std::uint16_t gripper_port_ = 0;
  std::vector<std::uint8_t> HandleGripperRequest(const wire::gripper::Header& header,
                                                 const std::uint8_t* payload, bool* close);
  std::atomic<bool> stop_{false};
  std::thread command_thread_;
  std::thread loop_thread_;
};

}  // namespace rad::hw
