// FrankaBackend: the real Panda through libfranka (0.9 or later), behind the ArmBackend seam.
//
// libfranka owns the 1 kHz clock (Robot::control calls back once per period), so this is a
// ClockedBackend: RealtimeLoop hands it its per-tick function, and inside each libfranka torque
// callback the backend latches the robot's state (what Read returns), runs that function (Read ->
// DressingController::Tick -> Write), and returns the torques Write latched. The controller code
// is the same as against the simulator.
//
//  - Force input: RobotState::O_F_ext_hat_K (base frame) goes to ArmState::O_F_ext_hat_K.
//  - franka::Model supplies the Coriolis torques each period, and at Start its zeroJacobian and
//    the robot's O_T_EE are compared with the URDF kinematics the controller uses.
//  - Start runs automaticErrorRecovery and sets the collision behaviour from FrankaOptions: the
//    upper (reflex) thresholds lie above the strategy's hazardous force so that the dressing
//    strategy answers a snag before the robot's own reflex does (the dry run checks the margin).
//  - franka::Gripper grasps and opens on its own thread, fed edge-triggered commands through a
//    lock-free queue: the blocking gripper calls never touch the control thread.
//  - Every libfranka exception ends in a status (kStopped for a motion the robot aborted, kFault
//    otherwise) with a message saying what happened and what to check; Configure and Start throw
//    BackendError with that message.
//
// Built only when libfranka is found (RAD_WITH_FRANKA); this header needs no libfranka headers.
#pragma once

#include <memory>
#include <string>

#include "rad/controller/kinematics.h"
#include "rad/hw/franka_config.h"
#include "rad/hw/realtime_loop.h"

namespace rad::hw {

class FrankaBackend final : public ClockedBackend {
 public:
  // @pre `kinematics` (the controller's model) outlives the backend. Nothing connects yet.
  FrankaBackend(FrankaOptions options, const PandaKinematics* kinematics);
  ~FrankaBackend() override;

  // Connects to the robot (and the gripper) and loads the dynamics model. @throws BackendError.
  void Configure() override;
  // Error recovery, collision behaviour, model check, gripper homing, first state.
  // @throws BackendError.
  void Start() override;
  // The state latched in the current period (before RunControl: the one read at Start).
  BackendStatus Read(ArmState* state) override;
  // Latches the command for the current period; gripper edges go to the gripper thread.
  BackendStatus Write(const ArmCommand& command) override;
  // Stops any motion and the gripper thread. The gripper keeps its grip (the garment stays put).
  void Stop() noexcept override;
  BackendStatus RunControl(PeriodCallback* callback) noexcept override;
  [[nodiscard]] std::string LastError() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rad::hw
