// LossyBackend: wraps any stepped ArmBackend (the simulator, a test fake) with the real robot's
// failure behaviour, so hardware-in-the-loop runs meet what the Panda does to a client:
//  - lost control packets: a lost command does not reach the arm, which keeps acting on the last
//    one it received; after max_consecutive_lost in a row the robot stops itself, as libfranka's
//    communication_constraints_violation does (robot_mode kCommunicationLost, kStopped);
//  - reflex stops: the robot's own collision reflex above a force threshold (what
//    setCollisionBehavior's upper thresholds do) or at a scripted time (robot_mode kReflex);
//  - test faults: a stalled Read, an exception thrown from Read, a kFault from Write.
// control_command_success_rate is reported over the last 100 periods, as the robot does.
// Read and Write stay allocation-free except when an injected exception is thrown.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rad/controller/arm_backend.h"

namespace rad::hw {

struct LossBurst {
  double start_s = 0.0;  // backend time of the first lost period [s]
  int periods = 0;       // consecutive periods lost [count]
};

struct FaultPlan {
  double loss_probability = 0.0;  // each period independently lost with this chance [0, 1]
  std::uint64_t seed = 1;         // for loss_probability; same seed, same losses
  std::vector<LossBurst> bursts;  // scripted runs of lost periods
  int max_consecutive_lost = 20;  // the robot stops once this many are lost in a row [count]
  double reflex_force_n = 0.0;    // reflex above this end-effector force; 0 disables [N]
  double reflex_at_s = -1.0;      // scripted reflex at this backend time; < 0 never [s]
  double stall_from_s = -1.0;     // Read blocks stall_per_read_s from this time on; < 0 never
  double stall_per_read_s = 0.0;  // [s]
  double throw_at_s = -1.0;       // Read throws std::runtime_error from this time; < 0 never
  double fault_at_s = -1.0;       // Write returns kFault from this time; < 0 never
};

class LossyBackend final : public ArmBackend {
 public:
  // @pre `inner` outlives this object and is a stepped backend (Write advances it one period).
  // @throws std::invalid_argument for an out-of-range plan.
  LossyBackend(ArmBackend* inner, FaultPlan plan);

  void Configure() override { inner_->Configure(); }
  // Starts the inner backend; clears a reflex or lost-communication stop (error recovery).
  void Start() override;
  BackendStatus Read(ArmState* state) override;
  BackendStatus Write(const ArmCommand& command) override;
  void Stop() noexcept override { inner_->Stop(); }
  [[nodiscard]] double ControlPeriod() const override { return inner_->ControlPeriod(); }
  [[nodiscard]] std::string LastError() const override;

  [[nodiscard]] RobotMode mode() const { return mode_; }
  [[nodiscard]] std::uint64_t lost_total() const { return lost_total_; }
  [[nodiscard]] int longest_loss_run() const { return longest_run_; }
  [[nodiscard]] std::uint64_t periods() const { return periods_; }

 private:
  bool DecideLost(double time_s);
  void EnterStop(RobotMode mode) noexcept;

  ArmBackend* inner_;
  FaultPlan plan_;
  std::uint64_t rng_state_;
  RobotMode mode_ = RobotMode::kMove;
  ArmCommand last_delivered_{};  // what the arm keeps acting on when a packet is lost
  double time_s_ = 0.0;          // backend time of the last Read [s]
  int consecutive_lost_ = 0;
  int longest_run_ = 0;
  std::uint64_t lost_total_ = 0;
  std::uint64_t periods_ = 0;
  std::array<bool, 100> delivered_ring_{};  // last 100 periods: command delivered
  int delivered_in_ring_ = 0;
  bool write_faulted_ = false;
};

}  // namespace rad::hw
