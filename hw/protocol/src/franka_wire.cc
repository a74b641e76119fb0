#include "rad/hw/franka_wire.h"

#include <array>
#include <cstddef>
#include <cstring>
#include <string>

namespace rad::hw::wire {

std::array<double, 7> CommandTorque(const RobotCommand& command) {
  std::array<double, 7> tau{};
  std::memcpy(tau.data(),
              reinterpret_cast<const unsigned char*>(&command) + offsetof(RobotCommand, control),
              sizeof(tau));
  return tau;
}

void SetCommandTorque(RobotCommand* command, const std::array<double, 7>& tau_J_d) {
  std::memcpy(reinterpret_cast<unsigned char*>(command) + offsetof(RobotCommand, control),
              tau_J_d.data(), sizeof(tau_J_d));
}

std::size_t RequestPayloadSize(Command command) {
  switch (command) {
    case Command::kConnect:
      return sizeof(ConnectRequest);
    case Command::kMove:
      return sizeof(MoveRequest);
    case Command::kStopMove:
    case Command::kAutomaticErrorRecovery:
      return 0;
    case Command::kGetCartesianLimit:
      return sizeof(GetCartesianLimitRequest);
    case Command::kSetCollisionBehavior:
      return sizeof(SetCollisionBehaviorRequest);
    case Command::kSetJointImpedance:
      return sizeof(SetJointImpedanceRequest);
    case Command::kSetCartesianImpedance:
      return sizeof(SetCartesianImpedanceRequest);
    case Command::kSetGuidingMode:
      return sizeof(SetGuidingModeRequest);
    case Command::kSetEEToK:
      return sizeof(SetEEToKRequest);
    case Command::kSetNEToEE:
      return sizeof(SetNEToEERequest);
    case Command::kSetLoad:
      return sizeof(SetLoadRequest);
    case Command::kSetFilters:
      return sizeof(SetFiltersRequest);
    case Command::kLoadModelLibrary:
      return sizeof(LoadModelLibraryRequest);
  }
  return 0;
}

std::string_view CommandName(std::uint32_t command) {
  static constexpr std::array<std::string_view, kCommandCount> kNames{"connect",
                                                                      "move",
                                                                      "stop_move",
                                                                      "get_cartesian_limit",
                                                                      "set_collision_behavior",
                                                                      "set_joint_impedance",
                                                                      "set_cartesian_impedance",
                                                                      "set_guiding_mode",
                                                                      "set_ee_to_k",
                                                                      "set_ne_to_ee",
                                                                      "set_load",
                                                                      "set_filters",
                                                                      "automatic_error_recovery",
                                                                      "load_model_library"};
  return command < kCommandCount ? kNames[command] : std::string_view("unknown");
}

std::string CheckRequestHeader(const Header& header) {
  const auto raw = static_cast<std::uint32_t>(header.command);
  if (raw >= kCommandCount) return "unknown command " + std::to_string(raw);
  const std::size_t expected = sizeof(Header) + RequestPayloadSize(header.command);
  if (header.size != expected) {
    return std::string(CommandName(raw)) + " request of " + std::to_string(header.size) +
           " bytes, the protocol's is " + std::to_string(expected);
  }
  return {};
}

namespace gripper {

std::size_t RequestPayloadSize(Command command) {
  switch (command) {
    case Command::kConnect:
      return sizeof(ConnectRequest);
    case Command::kGrasp:
      return sizeof(GraspRequest);
    case Command::kMove:
      return sizeof(MoveRequest);
    case Command::kHoming:
    case Command::kStop:
      return 0;
  }
  return 0;
}

std::string CheckRequestHeader(const Header& header) {
  const auto raw = static_cast<std::uint16_t>(header.command);
  if (raw >= kCommandCount) return "unknown gripper command " + std::to_string(raw);
  const std::size_t expected = sizeof(Header) + RequestPayloadSize(header.command);
  if (header.size != expected) {
    return "gripper request of " + std::to_string(header.size) + " bytes, the protocol's is " +
           std::to_string(expected);
  }
  return {};
}

}  // namespace gripper

}  // namespace rad::hw::wire
