// The robot's side of the network protocol libfranka 0.9 speaks to a Panda (research interface
// version 5): the TCP command messages on port 1337 and the 1 kHz UDP exchange of robot state
// and command. The byte layouts are the protocol's (packed, little-endian, as on the wire); the
// names follow libfranka's fields so a reader can match them to franka::RobotState.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace rad::hw::wire {

inline constexpr std::uint16_t kVersion = 5;         // research interface version
inline constexpr std::uint16_t kCommandPort = 1337;  // TCP command service
inline constexpr int kErrorCount = 41;               // entries of RobotState::errors

#pragma pack(push, 1)

enum class Command : std::uint32_t {
  kConnect,
  kMove,
  kStopMove,
  kGetCartesianLimit,
  kSetCollisionBehavior,
  kSetJointImpedance,
  kSetCartesianImpedance,
  kSetGuidingMode,
  kSetEEToK,
  kSetNEToEE,
  kSetLoad,
  kSetFilters,
  kAutomaticErrorRecovery,
  kLoadModelLibrary,
};
inline constexpr std::uint32_t kCommandCount = 14;

// Every TCP message starts with this; `size` counts the header too [bytes].
struct Header {
  Command command;
  std::uint32_t command_id;  // chosen by the client, echoed in the response
  std::uint32_t size;
};

struct ConnectRequest {
  std::uint16_t version;
  std::uint16_t udp_port;  // where the client receives the robot state
};
enum class ConnectStatus : std::uint8_t { kSuccess, kIncompatibleLibraryVersion };
struct ConnectResponse {
  ConnectStatus status;
  std::uint16_t version;
};

enum class MoveControllerMode : std::uint32_t {
  kJointImpedance,
  kCartesianImpedance,
  kExternalController
};
enum class MoveMotionGeneratorMode : std::uint32_t {
  kJointPosition,
  kJointVelocity,
  kCartesianPosition,
  kCartesianVelocity
};
enum class MoveStatus : std::uint8_t {
  kSuccess,
  kMotionStarted,
  kPreempted,
  kCommandNotPossibleRejected,
  kStartAtSingularPoseRejected,
  kInvalidArgumentRejected,
  kReflexAborted,
  kEmergencyAborted,
  kInputErrorAborted,
  kAborted
};
struct Deviation {
  double translation;  // [m]
  double rotation;     // [rad]
  double elbow;        // [rad]
};
struct MoveRequest {
  MoveControllerMode controller_mode;
  MoveMotionGeneratorMode motion_generator_mode;
  Deviation maximum_path_deviation;
  Deviation maximum_goal_pose_deviation;
};

enum class StopMoveStatus : std::uint8_t {
  kSuccess,
  kCommandNotPossibleRejected,
  kEmergencyAborted,
  kReflexAborted,
  kAborted
};
// The setters' statuses (collision behaviour, impedances, frames, load, filters, guiding).
enum class SetterStatus : std::uint8_t {
  kSuccess,
  kCommandNotPossibleRejected,
  kInvalidArgumentRejected
};
enum class RecoveryStatus : std::uint8_t {
  kSuccess,
  kCommandNotPossibleRejected,
  kManualErrorRecoveryRequiredRejected,
  kReflexAborted,
  kEmergencyAborted,
  kAborted
};
enum class ModelLibraryStatus : std::uint8_t { kSuccess, kError };

struct GetCartesianLimitRequest {
  std::int32_t id;
};
struct GetCartesianLimitResponse {
  SetterStatus status;
  std::array<double, 3> object_world_size;
  std::array<double, 16> object_frame;
  bool object_activation;
};
struct SetCollisionBehaviorRequest {
  std::array<double, 7> lower_torque_thresholds_acceleration;  // [N m]
  std::array<double, 7> upper_torque_thresholds_acceleration;
  std::array<double, 7> lower_torque_thresholds_nominal;
  std::array<double, 7> upper_torque_thresholds_nominal;
  std::array<double, 6> lower_force_thresholds_acceleration;  // [N, N m]
  std::array<double, 6> upper_force_thresholds_acceleration;
  std::array<double, 6> lower_force_thresholds_nominal;
  std::array<double, 6> upper_force_thresholds_nominal;
};
struct SetJointImpedanceRequest {
  std::array<double, 7> K_theta;  // [N m/rad]
};
struct SetCartesianImpedanceRequest {
  std::array<double, 6> K_x;  // [N/m, N m/rad]
};
struct SetGuidingModeRequest {
  std::array<bool, 6> guiding_mode;
  bool nullspace;
};
struct SetEEToKRequest {
  std::array<double, 16> EE_T_K;  // column-major
};
struct SetNEToEERequest {
  std::array<double, 16> NE_T_EE;
};
struct SetLoadRequest {
  double m_load;                    // [kg]
  std::array<double, 3> F_x_Cload;  // [m]
  std::array<double, 9> I_load;     // [kg m^2]
};
struct SetFiltersRequest {
  double joint_position_filter_frequency;  // [Hz]
  double joint_velocity_filter_frequency;
  double cartesian_position_filter_frequency;
  double cartesian_velocity_filter_frequency;
  double controller_filter_frequency;
};
enum class Architecture : std::uint8_t { kX64, kX86, kARM, kARM64 };
enum class System : std::uint8_t { kLinux, kWindows };
struct LoadModelLibraryRequest {
  Architecture architecture;
  System system;
};
// A response that is only a status byte (Move, StopMove, the setters, recovery, model library).
struct StatusResponse {
  std::uint8_t status;
};

// UDP, robot to client, once per millisecond.
enum class MotionGeneratorMode : std::uint8_t {
  kIdle,
  kJointPosition,
  kJointVelocity,
  kCartesianPosition,
  kCartesianVelocity
};
enum class ControllerMode : std::uint8_t {
  kJointImpedance,
  kCartesianImpedance,
  kExternalController,
  kOther
};
enum class RobotMode : std::uint8_t {
  kOther,
  kIdle,
  kMove,
  kGuiding,
  kReflex,
  kUserStopped,
  kAutomaticErrorRecovery
};
struct RobotState {
  std::uint64_t message_id;  // the robot's millisecond count
  std::array<double, 16> O_T_EE;
  std::array<double, 16> O_T_EE_d;
  std::array<double, 16> F_T_EE;
  std::array<double, 16> EE_T_K;
  std::array<double, 16> F_T_NE;
  std::array<double, 16> NE_T_EE;
  double m_ee;
  std::array<double, 9> I_ee;
  std::array<double, 3> F_x_Cee;
  double m_load;
  std::array<double, 9> I_load;
  std::array<double, 3> F_x_Cload;
  std::array<double, 2> elbow;
  std::array<double, 2> elbow_d;
  std::array<double, 7> tau_J;
  std::array<double, 7> tau_J_d;
  std::array<double, 7> dtau_J;
  std::array<double, 7> q;
  std::array<double, 7> q_d;
  std::array<double, 7> dq;
  std::array<double, 7> dq_d;
  std::array<double, 7> ddq_d;
  std::array<double, 7> joint_contact;
  std::array<double, 6> cartesian_contact;
  std::array<double, 7> joint_collision;
  std::array<double, 6> cartesian_collision;
  std::array<double, 7> tau_ext_hat_filtered;
  std::array<double, 6> O_F_ext_hat_K;
  std::array<double, 6> K_F_ext_hat_K;
  std::array<double, 6> O_dP_EE_d;
  std::array<double, 3> O_ddP_O;
  std::array<double, 2> elbow_c;
  std::array<double, 2> delbow_c;
  std::array<double, 2> ddelbow_c;
  std::array<double, 16> O_T_EE_c;
  std::array<double, 6> O_dP_EE_c;
  std::array<double, 6> O_ddP_EE_c;
  std::array<double, 7> theta;
  std::array<double, 7> dtheta;
  MotionGeneratorMode motion_generator_mode;
  ControllerMode controller_mode;
  std::array<bool, kErrorCount> errors;
  std::array<bool, kErrorCount> reflex_reason;
  RobotMode robot_mode;
  double control_command_success_rate;
};

// UDP, client to robot: the answer to the state with the same message_id.
struct MotionGeneratorCommand {
  std::array<double, 7> q_c;
  std::array<double, 7> dq_c;
  std::array<double, 16> O_T_EE_c;
  std::array<double, 6> O_dP_EE_c;
  std::array<double, 2> elbow_c;
  bool valid_elbow;
  bool motion_generation_finished;
};
struct ControllerCommand {
  std::array<double, 7> tau_J_d;  // [N m], without gravity
};
struct RobotCommand {
  std::uint64_t message_id;
  MotionGeneratorCommand motion;
  ControllerCommand control;
};

#pragma pack(pop)

// The gripper's service (Franka Hand): its own TCP port and UDP state stream, version 3.
namespace gripper {
#pragma pack(push, 1)
inline constexpr std::uint16_t kVersion = 3;
inline constexpr std::uint16_t kCommandPort = 1338;
enum class Command : std::uint16_t { kConnect, kHoming, kGrasp, kMove, kStop };
inline constexpr std::uint16_t kCommandCount = 5;
struct Header {
  Command command;
  std::uint32_t command_id;
  std::uint32_t size;  // the whole message [bytes]
};
enum class Status : std::uint16_t { kSuccess, kFail, kUnsuccessful, kAborted };
struct ConnectRequest {
  std::uint16_t version;
  std::uint16_t udp_port;
};
struct ConnectResponse {
  std::uint16_t status;  // 0 success, 1 incompatible library version
  std::uint16_t version;
};
struct GraspRequest {
  double width;          // [m]
  double epsilon_inner;  // [m]
  double epsilon_outer;  // [m]
  double speed;          // [m/s]
  double force;          // [N]
};
struct MoveRequest {
  double width;  // [m]
  double speed;  // [m/s]
};
struct StatusResponse {
  Status status;
};
struct GripperState {
  std::uint32_t message_id;
  double width;      // [m]
  double max_width;  // [m]
  bool is_grasped;
  std::uint16_t temperature;  // [deg C]
};
#pragma pack(pop)
static_assert(sizeof(Header) == 10);
static_assert(sizeof(GraspRequest) == 40);
static_assert(sizeof(GripperState) == 23);
// The payload of a request of `command` [bytes]; why a header cannot start one ("" when it can).
std::size_t RequestPayloadSize(Command command);
std::string CheckRequestHeader(const Header& header);
}  // namespace gripper

// Sizes fixed by the protocol (checked against libfranka 0.9.2's headers) [bytes].
static_assert(sizeof(Header) == 12);
static_assert(sizeof(ConnectRequest) == 4);
static_assert(sizeof(ConnectResponse) == 3);
static_assert(sizeof(MoveRequest) == 56);
static_assert(sizeof(RobotState) == 2373);
static_assert(sizeof(RobotCommand) == 370);

// The wire structs are packed (alignment 1), so their double arrays may sit off an 8-byte
// boundary, where calling std::array's members is undefined. Held in an Aligned<T>, every double
// array of the robot's requests and of RobotState is on one; RobotCommand's torques are not
// (they follow two bools): read and write them with CommandTorque and SetCommandTorque.
template <typename T>
struct alignas(8) Aligned : T {};
std::array<double, 7> CommandTorque(const RobotCommand& command);
void SetCommandTorque(RobotCommand* command, const std::array<double, 7>& tau_J_d);

// Where the robot reports what went wrong (RobotState::errors), the entries rad sets.
enum class Error : int {
  kJointReflex = 6,
  kCartesianReflex = 7,
  kJointPositionMotionGeneratorStartPoseInvalid = 11,
  kJointMotionGeneratorPositionLimitsViolation = 12,
  kJointMotionGeneratorVelocityLimitsViolation = 13,
  kJointMotionGeneratorVelocityDiscontinuity = 14,
  kJointMotionGeneratorAccelerationDiscontinuity = 15,
  kCartesianPositionMotionGeneratorStartPoseInvalid = 16,
  kCartesianMotionGeneratorVelocityLimitsViolation = 18,
  kCartesianMotionGeneratorVelocityDiscontinuity = 19,
  kCartesianMotionGeneratorAccelerationDiscontinuity = 20,
  kCommunicationConstraintsViolation = 25,
  kControllerTorqueDiscontinuity = 32,
  kTauJRangeViolation = 34,
};

// The payload a request of `command` carries after its header [bytes]; 0 for none.
std::size_t RequestPayloadSize(Command command);
// "connect", "move", ... for logs; "unknown" outside the enumeration.
std::string_view CommandName(std::uint32_t command);
// Why a header cannot start a valid request (unknown command, a size that does not match the
// command's payload), or "" when it can.
std::string CheckRequestHeader(const Header& header);

}  // namespace rad::hw::wire
