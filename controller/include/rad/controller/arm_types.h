// Plain value types exchanged between the controller and any arm backend, shaped after
// libfranka's franka::RobotState and franka::Torques so that the hw backend copies fields 1:1.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace rad {

inline constexpr int kNumJoints = 7;

using JointVector = std::array<double, kNumJoints>;
using Wrench = std::array<double, 6>;
// Column-major 4x4 homogeneous transform, as in libfranka.
using Transform = std::array<double, 16>;
// Column-major 6x7 matrix, as libfranka's Model::zeroJacobian returns.
using Jacobian = std::array<double, std::size_t{6} * kNumJoints>;

// What the robot is doing, independent of the controller (libfranka's RobotMode, reduced).
enum class RobotMode : std::uint8_t {
  kIdle = 0,               // brakes released, not under external control
  kMove = 1,               // under control of this program
  kReflex = 2,             // the robot's own collision reflex fired: motion stopped, needs recovery
  kUserStopped = 3,        // the emergency (user) stop is pressed
  kCommunicationLost = 4,  // too many lost packets: the robot stopped itself
};

// One sample of the arm's state. Units are in each field's comment.
struct ArmState {
  double time_s = 0.0;  // time since the backend started [s]; the controller's only clock
  JointVector q{};      // measured joint positions [rad]
  JointVector dq{};     // measured joint velocities [rad/s]
  JointVector tau_J{};  // measured link-side joint torques [N m]
  JointVector tau_ext_hat_filtered{};  // estimated external joint torques, filtered [N m]
  Transform O_T_EE{};                  // end-effector pose in the base frame, column-major [m]
  Wrench O_F_ext_hat_K{};              // estimated external wrench on the EE, base frame [N, N m]
  JointVector coriolis{};              // Coriolis and centrifugal torques C(q, dq) dq [N m]
  double gripper_width_m = 0.0;        // distance between the fingers [m]
  bool gripper_grasped = false;        // the gripper holds an object (the garment)
  RobotMode robot_mode = RobotMode::kMove;
  double control_command_success_rate = 1.0;  // share of commands received in the last 100 [0, 1]
};

enum class GripperAction : std::uint8_t {
  kNone = 0,   // leave the gripper as it is
  kGrasp = 1,  // close on the garment
  kOpen = 2,   // open fully, releasing the garment
};

// One command to the arm. In torque control the robot compensates gravity itself, so `tau_J_d`
// never contains gravity; a simulated backend adds it.
struct ArmCommand {
  JointVector tau_J_d{};                         // desired joint torques without gravity [N m]
  GripperAction gripper = GripperAction::kNone;  // edge-triggered: acted on once per change
  bool motion_finished = false;  // the controller is done (libfranka's MotionFinished)
};

}  // namespace rad
