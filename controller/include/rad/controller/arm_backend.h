// The one seam between the controller and any robot: the MuJoCo plant, the libfranka arm, or a
// scripted fake in tests. Shaped after ros2_control's SystemInterface, without its handle
// registries: plain value types in and out.
#pragma once

#include <stdexcept>
#include <string>

#include "rad/controller/arm_types.h"

namespace rad {

// Thrown by Configure and Start (never inside the control loop) with an actionable message.
class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Result of a call inside the control loop: the loop never sees exceptions from a backend.
enum class BackendStatus : std::uint8_t {
  kOk = 0,
  kStopped = 1,  // the robot stopped itself (user stop, reflex, lost packets): read the mode
  kFault = 2,    // the backend failed; `LastError` says why; the loop must stop safely
};

class ArmBackend {
 public:
  ArmBackend() = default;
  ArmBackend(const ArmBackend&) = delete;  // owns hardware or a simulation
  ArmBackend& operator=(const ArmBackend&) = delete;
  virtual ~ArmBackend() = default;

  // Connects, loads models, checks limits. @throws BackendError.
  virtual void Configure() = 0;
  // Makes the arm ready to take torque commands (error recovery, brakes). @throws BackendError.
  virtual void Start() = 0;
  // Fills `state` with the newest sample. Allocation-free.
  virtual BackendStatus Read(ArmState* state) = 0;
  // Sends one command; for a simulated backend this advances physics by one control period.
  virtual BackendStatus Write(const ArmCommand& command) = 0;
  // Brings the arm to rest and releases it. Safe to call more than once, never throws.
  virtual void Stop() noexcept = 0;
  // The control period the backend expects between Write calls [s] (1 ms for the Panda).
  [[nodiscard]] virtual double ControlPeriod() const { return 1e-3; }
  // Why the last call returned kFault; empty otherwise.
  [[nodiscard]] virtual std::string LastError() const { return {}; }
};

}  // namespace rad
