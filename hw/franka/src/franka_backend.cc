#include "rad/hw/franka_backend.h"

#include <franka/exception.h>
#include <franka/gripper.h>
#include <franka/model.h>
#include <franka/robot.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
#include <thread>

namespace rad::hw {
namespace {

RobotMode ToMode(franka::RobotMode m) {
  switch (m) {
    case franka::RobotMode::kMove:
      return RobotMode::kMove;
    case franka::RobotMode::kReflex:
      return RobotMode::kReflex;
    case franka::RobotMode::kUserStopped:
      return RobotMode::kUserStopped;
    default:
      return RobotMode::kIdle;  // idle, guiding, recovering, other: not under our control
  }
}

// libfranka's message without its closing full stop, so that ours can follow it.
std::string What(const std::exception& e) {
  std::string s = e.what();
  while (!s.empty() && (s.back() == '.' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

struct FrankaBackend::Impl {
  FrankaOptions options;
  const PandaKinematics* kinematics = nullptr;
  std::unique_ptr<franka::Robot> robot;
  std::unique_ptr<franka::Model> model;
  std::unique_ptr<franka::Gripper> gripper;

  // Control thread only (and the caller before/after RunControl).
  ArmState latched{};
  ArmCommand command{};
  double time_s = 0.0;  // sum of libfranka's periods since Start [s]
  bool started = false;

  // Gripper thread: edge-triggered actions in, width and grasp flag out.
  SpscQueue<GripperAction, 16> gripper_actions;
  std::thread gripper_thread;
  std::atomic<bool> gripper_run{false};
  std::atomic<double> gripper_width_m{0.0};
  std::atomic<bool> gripper_grasped{false};
  std::atomic<bool> gripper_failed{false};

  mutable std::mutex error_mutex;  // never taken on the control thread
  std::string last_error;

  void SetError(const std::string& e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    last_error = e;
  }

  // Copies the fields the controller reads; allocation-free (the Coriolis call included).
  void Convert(const franka::RobotState& rs, ArmState* s) const {
    s->q = rs.q;
    s->dq = rs.dq;
    s->tau_J = rs.tau_J;
    s->tau_ext_hat_filtered = rs.tau_ext_hat_filtered;
    s->O_T_EE = rs.O_T_EE;
    s->O_F_ext_hat_K = rs.O_F_ext_hat_K;  // the force input of the snag strategies
    s->coriolis = model->coriolis(rs);
    s->control_command_success_rate = rs.control_command_success_rate;
    s->robot_mode = ToMode(rs.robot_mode);
    s->gripper_width_m = gripper_width_m.load(std::memory_order_relaxed);
    s->gripper_grasped = gripper_grasped.load(std::memory_order_relaxed);
  }

  // The controller's URDF must describe the arm and hand the robot reports.
  void CheckModel(const franka::RobotState& rs) const {
    if (kinematics == nullptr) return;
    const Vector7d q = ToVector(rs.q);
    const Eigen::Vector3d urdf = kinematics->Forward(q).translation();
    const Eigen::Vector3d reported(rs.O_T_EE[12], rs.O_T_EE[13], rs.O_T_EE[14]);
    const double d = (urdf - reported).norm();
    if (d > options.model_check_tolerance_m) {
      throw BackendError("FrankaBackend: the URDF tool centre point is " + std::to_string(d) +
                         " m from the robot's end effector (O_T_EE). Set the hand as end "
                         "effector in Desk, or fix models/panda.urdf; tolerance " +
                         std::to_string(options.model_check_tolerance_m) + " m");
    }
    const std::array<double, 42> j =
        model->zeroJacobian(franka::Frame::kEndEffector, rs);  // column-major 6x7
    const Matrix67d mine = kinematics->Jacobian(q);
    double worst = 0.0;
    for (int c = 0; c < 7; ++c) {
      for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(j[c * 6 + r] - mine(r, c)));
    }
    if (worst > options.model_check_tolerance_m) {
      throw BackendError(
          "FrankaBackend: franka::Model's zeroJacobian and the URDF Jacobian differ "
          "by " +
          std::to_string(worst) +
          " m/rad; the controller's kinematics do "
          "not match this robot");
    }
  }

  void GripperLoop() {
    const GripperOptions& g = options.gripper;
    while (gripper_run.load()) {
      GripperAction a = GripperAction::kNone;
      while (gripper_actions.Pop(&a)) {
        try {
          if (a == GripperAction::kGrasp) {
            // Soft fabric: a grasp outside the tolerance returns false without an error.
            if (!gripper->grasp(g.grasp_width_m, g.grasp_speed_mps, g.grasp_force_n,
                                g.epsilon_inner_m, g.epsilon_outer_m)) {
              std::cerr << "rad hw: warning: the gripper closed outside its grasp tolerance "
                           "(is the garment between the fingers?)\n";
            }
          } else if (a == GripperAction::kOpen) {
            gripper->move(g.open_width_m, g.open_speed_mps);
          }
        } catch (const franka::Exception& e) {
          SetError(std::string("franka::Gripper failed: ") + What(e) +
                   ". Check the hand's connection and that nothing blocks the fingers");
          gripper_failed.store(true);
        }
      }
      try {
        const franka::GripperState gs = gripper->readOnce();
        gripper_width_m.store(gs.width);
        gripper_grasped.store(gs.is_grasped);
      } catch (const franka::Exception& e) {
        SetError(std::string("franka::Gripper state unreadable: ") + What(e));
        gripper_failed.store(true);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  void StopGripperThread() noexcept {
    gripper_run.store(false);
    if (gripper_thread.joinable()) gripper_thread.join();
  }
};

FrankaBackend::FrankaBackend(FrankaOptions options, const PandaKinematics* kinematics)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->kinematics = kinematics;
}

FrankaBackend::~FrankaBackend() { Stop(); }

void FrankaBackend::Configure() {
  Impl& m = *impl_;
  const std::string& ip = m.options.robot_ip;
  if (ip.empty()) throw BackendError("FrankaBackend: no robot address (pass --robot IP)");
  try {
    m.robot = std::make_unique<franka::Robot>(ip, m.options.enforce_realtime
                                                      ? franka::RealtimeConfig::kEnforce
                                                      : franka::RealtimeConfig::kIgnore);
    m.model = std::make_unique<franka::Model>(m.robot->loadModel());
    if (m.options.gripper.enabled) m.gripper = std::make_unique<franka::Gripper>(ip);
  } catch (const franka::NetworkException& e) {
    throw BackendError("FrankaBackend: cannot reach the Panda at " + ip + ": " + What(e) +
                       ". Check the cable to the control box, that FCI is activated in Desk, the "
                       "brakes are open, and `ping " +
                       ip + "`");
  } catch (const franka::IncompatibleVersionException& e) {
    throw BackendError(std::string("FrankaBackend: this libfranka does not match the robot's "
                                   "system version: ") +
                       What(e) + ". Build rad against the libfranka release the robot supports");
  } catch (const franka::Exception& e) {
    throw BackendError(std::string("FrankaBackend: connecting failed: ") + What(e));
  }
}

void FrankaBackend::Start() {
  Impl& m = *impl_;
  if (!m.robot) throw BackendError("FrankaBackend: Start before Configure");
  try {
    // Clears a reflex or a user stop left from before, so the session starts from a clean mode.
    m.robot->automaticErrorRecovery();
    const CollisionBehavior& c = m.options.collision;
    // The reflex thresholds sit above the strategy's hazardous force (35 N by default) on purpose:
    // lower, the robot would stop itself first on every escalating snag and the dressing strategy
    // (stop, yield, ask) could never run. The dry run enforces the margin.
    m.robot->setCollisionBehavior(c.lower_torque_nm, c.upper_torque_nm, c.lower_force,
                                  c.upper_force);
    const franka::RobotState rs = m.robot->readOnce();
    m.CheckModel(rs);
    if (m.gripper) {
      if (m.options.gripper.home_on_start) m.gripper->homing();
      const franka::GripperState gs = m.gripper->readOnce();
      m.gripper_width_m.store(gs.width);
      m.gripper_grasped.store(gs.is_grasped);
    }
    m.time_s = 0.0;
    m.Convert(rs, &m.latched);
    m.latched.time_s = 0.0;
    m.command = ArmCommand{};
  } catch (const franka::ControlException& e) {
    throw BackendError(std::string("FrankaBackend: error recovery failed: ") + What(e) +
                       ". Release the user stop, clear errors in Desk, and try again");
  } catch (const franka::Exception& e) {
    throw BackendError(std::string("FrankaBackend: start failed: ") + What(e));
  }
  if (m.gripper && !m.gripper_thread.joinable()) {
    m.gripper_failed.store(false);
    m.gripper_run.store(true);
    m.gripper_thread = std::thread([&m] { m.GripperLoop(); });
  }
  m.started = true;
}

BackendStatus FrankaBackend::Read(ArmState* state) {
  Impl& m = *impl_;
  *state = m.latched;
  state->gripper_width_m = m.gripper_width_m.load(std::memory_order_relaxed);
  state->gripper_grasped = m.gripper_grasped.load(std::memory_order_relaxed);
  if (m.gripper_failed.load(std::memory_order_relaxed)) return BackendStatus::kFault;
  switch (state->robot_mode) {
    case RobotMode::kReflex:
    case RobotMode::kUserStopped:
    case RobotMode::kCommunicationLost:
      return BackendStatus::kStopped;
    default:
      return BackendStatus::kOk;
  }
}

BackendStatus FrankaBackend::Write(const ArmCommand& command) {
  Impl& m = *impl_;
  m.command = command;
  if (command.gripper != GripperAction::kNone && m.gripper) {
    if (!m.gripper_actions.Push(command.gripper)) return BackendStatus::kFault;
  }
  return BackendStatus::kOk;
}

BackendStatus FrankaBackend::RunControl(PeriodCallback* callback) noexcept {
  Impl& m = *impl_;
  if (!m.started || !m.robot) {
    m.SetError("FrankaBackend: RunControl before Configure and Start");
    return BackendStatus::kFault;
  }
  const std::string& ip = m.options.robot_ip;
  try {
    m.robot->control(
        [&m, callback](const franka::RobotState& rs, franka::Duration period) -> franka::Torques {
          m.time_s += period.toSec();
          m.Convert(rs, &m.latched);
          m.latched.time_s = m.time_s;
          // The first call reports a zero period; later ones more than 1 ms when packets were lost.
          const int periods = std::max<int>(1, static_cast<int>(period.toMSec()));
          const bool go = callback->OnPeriod(periods);
          if (!go || m.command.motion_finished) {
            return franka::MotionFinished(franka::Torques(std::array<double, 7>{}));
          }
          return franka::Torques(m.command.tau_J_d);  // gravity is the robot's own
        },
        m.options.limit_rate, m.options.cutoff_frequency_hz);
    return BackendStatus::kOk;
  } catch (const franka::ControlException& e) {
    // The robot aborted the motion itself. Its state says why: reflex, user stop, lost packets.
    RobotMode mode = RobotMode::kReflex;
    try {
      const franka::RobotState rs = m.robot->readOnce();
      m.Convert(rs, &m.latched);
      mode = ToMode(rs.robot_mode);
      if (rs.last_motion_errors.communication_constraints_violation) {
        mode = RobotMode::kCommunicationLost;
      } else if (mode != RobotMode::kUserStopped) {
        mode = RobotMode::kReflex;
      }
    } catch (const franka::Exception&) {
    }
    m.latched.robot_mode = mode;
    m.SetError(std::string("the robot aborted the motion: ") + What(e) +
               (mode == RobotMode::kCommunicationLost
                    ? ". Control packets were lost: use a direct cable, a real-time kernel and "
                      "the performance CPU governor"
                    : ". Check the thresholds (rad hw --dry-run) and the robot's surroundings"));
    return BackendStatus::kStopped;
  } catch (const franka::NetworkException& e) {
    m.SetError("lost the connection to the Panda at " + ip + ": " + What(e));
  } catch (const franka::RealtimeException& e) {
    m.SetError(std::string("libfranka could not get real-time priority: ") + What(e) +
               ". Run on a PREEMPT_RT kernel with an rtprio limit, or set enforce_realtime: false "
               "(not for sessions with a person)");
  } catch (const franka::Exception& e) {
    m.SetError(std::string("libfranka error during control: ") + What(e));
  } catch (const std::exception& e) {
    m.SetError(std::string("control loop error: ") + What(e));
  }
  m.latched.robot_mode = RobotMode::kIdle;
  return BackendStatus::kFault;
}

void FrankaBackend::Stop() noexcept {
  Impl& m = *impl_;
  m.StopGripperThread();
  if (m.robot) {
    try {
      m.robot->stop();
    } catch (const std::exception& e) {
      m.SetError(std::string("stopping the robot failed: ") + What(e));
    }
  }
}

std::string FrankaBackend::LastError() const {
  std::lock_guard<std::mutex> lock(impl_->error_mutex);
  return impl_->last_error;
}

}  // namespace rad::hw
