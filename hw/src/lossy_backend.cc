#include "rad/hw/lossy_backend.h"

#include <cmath>
#include <ctime>
#include <stdexcept>
#include <utility>

namespace rad::hw {
namespace {

// splitmix64: a tiny, seedable generator; enough for loss decisions.
std::uint64_t NextRandom(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void SleepFor(double seconds) {
  if (seconds <= 0.0) return;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(seconds);
  ts.tv_nsec = static_cast<long>((seconds - static_cast<double>(ts.tv_sec)) * 1e9);
  while (nanosleep(&ts, &ts) != 0) {
  }
}

}  // namespace

LossyBackend::LossyBackend(ArmBackend* inner, FaultPlan plan)
    : inner_(inner), plan_(std::move(plan)), rng_state_(plan_.seed) {
  if (inner_ == nullptr) throw std::invalid_argument("LossyBackend: no inner backend");
  if (!(plan_.loss_probability >= 0.0 && plan_.loss_probability <= 1.0)) {
    throw std::invalid_argument("LossyBackend: loss_probability must lie in [0, 1]");
  }
  if (plan_.max_consecutive_lost < 1) {
    throw std::invalid_argument("LossyBackend: max_consecutive_lost must be at least 1");
  }
  if (plan_.reflex_force_n < 0.0 || plan_.stall_per_read_s < 0.0) {
    throw std::invalid_argument("LossyBackend: reflex_force_n and stall_per_read_s must be >= 0");
  }
  for (const LossBurst& b : plan_.bursts) {
    if (b.periods < 0) throw std::invalid_argument("LossyBackend: a burst has negative length");
  }
  delivered_ring_.fill(true);
  delivered_in_ring_ = static_cast<int>(delivered_ring_.size());
}

void LossyBackend::Start() {
  inner_->Start();
  mode_ = RobotMode::kMove;
  consecutive_lost_ = 0;
  write_faulted_ = false;
}

std::string LossyBackend::LastError() const {
  if (write_faulted_)
    return "injected fault: Write failed at t = " + std::to_string(time_s_) + " s";
  if (mode_ == RobotMode::kCommunicationLost) {
    return "communication_constraints_violation: " + std::to_string(plan_.max_consecutive_lost) +
           " consecutive control packets lost";
  }
  if (mode_ == RobotMode::kReflex) return "the robot's collision reflex stopped it";
  return inner_->LastError();
}

void LossyBackend::EnterStop(RobotMode mode) noexcept {
  if (mode_ != RobotMode::kMove) return;
  mode_ = mode;
  inner_->Stop();  // the real arm brakes on its own
}

BackendStatus LossyBackend::Read(ArmState* state) {
  const BackendStatus status = inner_->Read(state);
  time_s_ = state->time_s;
  if (plan_.throw_at_s >= 0.0 && time_s_ >= plan_.throw_at_s) {
    throw std::runtime_error("injected exception in Read at t = " + std::to_string(time_s_) + " s");
  }
  if (plan_.stall_from_s >= 0.0 && time_s_ >= plan_.stall_from_s) SleepFor(plan_.stall_per_read_s);
  if (status == BackendStatus::kFault) return status;
  if (mode_ == RobotMode::kMove) {
    const double f = std::sqrt(state->O_F_ext_hat_K[0] * state->O_F_ext_hat_K[0] +
                               state->O_F_ext_hat_K[1] * state->O_F_ext_hat_K[1] +
                               state->O_F_ext_hat_K[2] * state->O_F_ext_hat_K[2]);
    if ((plan_.reflex_force_n > 0.0 && f > plan_.reflex_force_n) ||
        (plan_.reflex_at_s >= 0.0 && time_s_ >= plan_.reflex_at_s)) {
      EnterStop(RobotMode::kReflex);
    }
  }
  state->control_command_success_rate =
      static_cast<double>(delivered_in_ring_) / static_cast<double>(delivered_ring_.size());
  if (mode_ != RobotMode::kMove) {
    state->robot_mode = mode_;
    state->dq = {};  // braked
    return BackendStatus::kStopped;
  }
  return status;
}

bool LossyBackend::DecideLost(double time_s) {
  const double period = inner_->ControlPeriod();
  for (const LossBurst& b : plan_.bursts) {
    // Half a period of tolerance: backend time is a sum of periods and carries rounding.
    if (time_s >= b.start_s - 0.5 * period && time_s < b.start_s + (b.periods - 0.5) * period) {
      return true;
    }
  }
  if (plan_.loss_probability > 0.0) {
    const double u = static_cast<double>(NextRandom(&rng_state_) >> 11) * 0x1.0p-53;
    return u < plan_.loss_probability;
  }
  return false;
}

BackendStatus LossyBackend::Write(const ArmCommand& command) {
  if (plan_.fault_at_s >= 0.0 && time_s_ >= plan_.fault_at_s) {
    write_faulted_ = true;
    return BackendStatus::kFault;
  }
  if (mode_ != RobotMode::kMove) return BackendStatus::kStopped;
  const bool lost = DecideLost(time_s_);
  const std::size_t slot = periods_ % delivered_ring_.size();
  delivered_in_ring_ += (lost ? 0 : 1) - (delivered_ring_[slot] ? 1 : 0);
  delivered_ring_[slot] = !lost;
  ++periods_;
  if (lost) {
    ++lost_total_;
    ++consecutive_lost_;
    if (consecutive_lost_ > longest_run_) longest_run_ = consecutive_lost_;
    if (consecutive_lost_ >= plan_.max_consecutive_lost) {
      EnterStop(RobotMode::kCommunicationLost);
      return BackendStatus::kStopped;
    }
    // The arm keeps acting on the last command it received; the gripper has its own connection.
    ArmCommand held = last_delivered_;
    held.gripper = command.gripper;
    return inner_->Write(held);
  }
  consecutive_lost_ = 0;
  last_delivered_ = command;
  return inner_->Write(command);
}

}  // namespace rad::hw
