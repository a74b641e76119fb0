#include "rad/hw/robot_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include "panda_model_params.h"
#include "rad/controller/impedance_controller.h"
#include "rad/hw/franka_wire.h"

namespace rad::hw {

namespace w = wire;

namespace {

constexpr std::size_t kMaxMessageBytes = 4096;  // larger than any request of the protocol
constexpr std::array<double, 7> kTauLimitNm{87, 87, 87, 87, 12, 12, 12};  // Panda's [N m]
// libfranka's default joint impedance (Robot::setJointImpedance's documentation) [N m/rad].
constexpr std::array<double, 7> kDefaultKTheta{3000, 3000, 3000, 2500, 2500, 2000, 2000};
constexpr double kImpedanceInertia = 0.5;  // [kg m^2] per joint, sets damping 2 sqrt(K I)
// libfranka's default Cartesian impedance (Robot::setCartesianImpedance) [N/m, N m/rad].
constexpr std::array<double, 6> kDefaultKX{3000, 3000, 3000, 300, 300, 300};
// Largest change of a commanded torque from one period to the next: twice the 1000 N m/s
// libfranka's rate limiter allows, over 1 ms [N m].
constexpr double kTauJumpNm = 2.0;

// What the Panda allows a joint motion generator to command (its datasheet's limits, which
// libfranka's rate limiter keeps inside with margins) [rad, rad/s, rad/s^2, rad/s^3].
constexpr std::array<double, 7> kQMin{-2.8973, -1.7628, -2.8973, -3.0718,
                                      -2.8973, -0.0175, -2.8973};
constexpr std::array<double, 7> kQMax{2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
constexpr std::array<double, 7> kDqMax{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
constexpr std::array<double, 7> kDdqMax{15, 7.5, 10, 12.5, 15, 20, 20};
constexpr std::array<double, 7> kDddqMax{7500, 3750, 5000, 6250, 7500, 10000, 10000};
// ... and a Cartesian one, translation then rotation [m or rad, /s, /s^2, /s^3].
constexpr std::array<double, 2> kCartVMax{2.0, 2.5};
constexpr std::array<double, 2> kCartAMax{13.0, 25.0};
constexpr std::array<double, 2> kCartJMax{6500.0, 12500.0};
// Finite differences of a rate-limited client's commands sit on the limits: 1 % beyond is a
// violation.
constexpr double kLimitSlack = 1.01;
// The first command of a position generator must start where the robot is [rad, m].
constexpr double kStartPoseTolerance = 1e-3;

// A figure for the log, to 0.1.
std::string Figure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", v);
  return buf;
}

// libfranka's name of a motion generator's error, for the log.
const char* ErrorName(w::Error e) {
  switch (e) {
    case w::Error::kJointPositionMotionGeneratorStartPoseInvalid:
      return "joint_position_motion_generator_start_pose_invalid";
    case w::Error::kJointMotionGeneratorPositionLimitsViolation:
      return "joint_motion_generator_position_limits_violation";
    case w::Error::kJointMotionGeneratorVelocityLimitsViolation:
      return "joint_motion_generator_velocity_limits_violation";
    case w::Error::kJointMotionGeneratorVelocityDiscontinuity:
      return "joint_motion_generator_velocity_discontinuity";
    case w::Error::kJointMotionGeneratorAccelerationDiscontinuity:
      return "joint_motion_generator_acceleration_discontinuity";
    case w::Error::kCartesianPositionMotionGeneratorStartPoseInvalid:
      return "cartesian_position_motion_generator_start_pose_invalid";
    case w::Error::kCartesianMotionGeneratorVelocityLimitsViolation:
      return "cartesian_motion_generator_velocity_limits_violation";
    case w::Error::kCartesianMotionGeneratorVelocityDiscontinuity:
      return "cartesian_motion_generator_velocity_discontinuity";
    case w::Error::kCartesianMotionGeneratorAccelerationDiscontinuity:
      return "cartesian_motion_generator_acceleration_discontinuity";
    default:
      return "motion generator error";
  }
}

// The robot's checks of a motion generator's commands: the position it asks for, and the
// velocity, acceleration and jerk its commands imply, each against the Panda's limits. Fed the
// commands that came in time; for a period whose command was lost the robot carries the motion
// on (constant acceleration, Extrapolate) and reports that, so that libfranka's rate limiter,
// which works from the reported q_d, dq_d and ddq_d, stays consistent with the checks.
class GeneratorCheck {
 public:
  // At rest at `q` with the end effector at `o_t_ee` (column-major).
  void Start(const JointVector& q, const std::array<double, 16>& o_t_ee) {
    q_ = q;
    dq_ = {};
    ddq_ = {};
    pose_ = Eigen::Map<const Eigen::Matrix4d>(o_t_ee.data());
    v_.setZero();
    a_.setZero();
    history_ = 2;  // at rest: velocity and acceleration are known to be zero
    first_ = true;
  }
  // A joint generator's command, one period after the last; the error it raises, if any.
  std::optional<w::Error> Joint(bool by_velocity, const w::MotionGeneratorCommand& c, double dt_s) {
    const double span = dt_s;
    const JointVector q_c = c.q_c;
    const JointVector dq_c = c.dq_c;
    JointVector q{};
    JointVector dq{};
    for (int j = 0; j < 7; ++j) {
      if (by_velocity) {
        dq[j] = dq_c[j];
        q[j] = q_[j] + dq_c[j] * span;
      } else {
        q[j] = q_c[j];
        dq[j] = (q_c[j] - q_[j]) / span;
      }
      if (!std::isfinite(q[j]) || !std::isfinite(dq[j])) {
        return w::Error::kJointMotionGeneratorVelocityLimitsViolation;
      }
    }
    if (!by_velocity && first_) {
      for (int j = 0; j < 7; ++j) {
        if (std::abs(q[j] - q_[j]) > kStartPoseTolerance) {
          return w::Error::kJointPositionMotionGeneratorStartPoseInvalid;
        }
      }
    }
    first_ = false;
    JointVector ddq{};
    for (int j = 0; j < 7; ++j) {
      if (!by_velocity && (q[j] < kQMin[j] || q[j] > kQMax[j])) {
        return w::Error::kJointMotionGeneratorPositionLimitsViolation;
      }
      if (std::abs(dq[j]) > kDqMax[j] * kLimitSlack) {
        return w::Error::kJointMotionGeneratorVelocityLimitsViolation;
      }
      ddq[j] = (dq[j] - dq_[j]) / span;
      if (history_ >= 1 && std::abs(ddq[j]) > kDdqMax[j] * kLimitSlack) {
        return w::Error::kJointMotionGeneratorVelocityDiscontinuity;
      }
      if (history_ >= 2 && std::abs(ddq[j] - ddq_[j]) / span > kDddqMax[j] * kLimitSlack) {
        return w::Error::kJointMotionGeneratorAccelerationDiscontinuity;
      }
    }
    q_ = q;
    dq_ = dq;
    ddq_ = ddq;
    history_ = std::min(history_ + 1, 2);
    return std::nullopt;
  }
  // A Cartesian generator's command: the pose it asks for (by_velocity: integrated from
  // O_dP_EE_c) becomes pose() when it passes.
  std::optional<w::Error> Cartesian(bool by_velocity, const w::MotionGeneratorCommand& c,
                                    double dt_s) {
    const double span = dt_s;
    Eigen::Matrix4d next = pose_;
    Eigen::Matrix<double, 6, 1> v;
    if (by_velocity) {
      const std::array<double, 6> d = c.O_dP_EE_c;
      v = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(d.data());
      next.block<3, 1>(0, 3) += v.head<3>() * span;
      const Eigen::Vector3d w = v.tail<3>() * span;
      if (w.norm() > 0.0) {
        next.block<3, 3>(0, 0) = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() *
                                 pose_.block<3, 3>(0, 0);
      }
    } else {
      const std::array<double, 16> m = c.O_T_EE_c;
      next = Eigen::Map<const Eigen::Matrix4d>(m.data());
      v.head<3>() = (next.block<3, 1>(0, 3) - pose_.block<3, 1>(0, 3)) / span;
      const Eigen::AngleAxisd turn(next.block<3, 3>(0, 0) * pose_.block<3, 3>(0, 0).transpose());
      v.tail<3>() = turn.axis() * turn.angle() / span;
    }
    if (!next.allFinite() || !v.allFinite()) {
      return w::Error::kCartesianMotionGeneratorVelocityLimitsViolation;
    }
    if (!by_velocity && first_ && v.norm() * span > kStartPoseTolerance) {
      return w::Error::kCartesianPositionMotionGeneratorStartPoseInvalid;
    }
    first_ = false;
    const Eigen::Matrix<double, 6, 1> a = (v - v_) / span;
    for (int k = 0; k < 2; ++k) {
      if (v.segment<3>(3 * k).norm() > kCartVMax[k] * kLimitSlack) {
        return w::Error::kCartesianMotionGeneratorVelocityLimitsViolation;
      }
      if (history_ >= 1 && a.segment<3>(3 * k).norm() > kCartAMax[k] * kLimitSlack) {
        return w::Error::kCartesianMotionGeneratorVelocityDiscontinuity;
      }
      if (history_ >= 2 &&
          (a.segment<3>(3 * k) - a_.segment<3>(3 * k)).norm() / span > kCartJMax[k] * kLimitSlack) {
        return w::Error::kCartesianMotionGeneratorAccelerationDiscontinuity;
      }
    }
    pose_ = next;
    v_ = v;
    a_ = a;
    history_ = std::min(history_ + 1, 2);
    return std::nullopt;
  }
  // A period with no command: the motion goes on at its acceleration.
  void Extrapolate(double dt_s) {
    for (int j = 0; j < 7; ++j) {
      dq_[j] += ddq_[j] * dt_s;
      q_[j] += dq_[j] * dt_s;
    }
    v_ += a_ * dt_s;
    pose_.block<3, 1>(0, 3) += v_.head<3>() * dt_s;
    const Eigen::Vector3d turn = v_.tail<3>() * dt_s;
    if (turn.norm() > 0.0) {
      pose_.block<3, 3>(0, 0) =
          Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() *
          pose_.block<3, 3>(0, 0);
    }
  }
  // The motion commanded so far, as the robot reports it back (q_d, dq_d, ddq_d; O_T_EE_c,
  // O_dP_EE_c, O_ddP_EE_c): libfranka's rate limiter works from these.
  [[nodiscard]] const JointVector& q() const { return q_; }
  [[nodiscard]] const JointVector& dq() const { return dq_; }
  [[nodiscard]] const JointVector& ddq() const { return ddq_; }
  [[nodiscard]] const Eigen::Matrix4d& pose() const { return pose_; }
  [[nodiscard]] const Eigen::Matrix<double, 6, 1>& twist() const { return v_; }
  [[nodiscard]] const Eigen::Matrix<double, 6, 1>& acceleration() const { return a_; }

 private:
  JointVector q_{};
  JointVector dq_{};
  JointVector ddq_{};
  Eigen::Matrix4d pose_ = Eigen::Matrix4d::Identity();
  Eigen::Matrix<double, 6, 1> v_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> a_ = Eigen::Matrix<double, 6, 1>::Zero();
  int history_ = 0;  // differences known: 1 velocity, 2 velocity and acceleration
  bool first_ = true;
};

std::array<double, 16> Identity() {
  std::array<double, 16> m{};
  m[0] = m[5] = m[10] = m[15] = 1.0;
  return m;
}

// The Franka Hand's flange-to-nominal-EE transform: 0.1034 m along z, -45 degrees about z.
std::array<double, 16> HandFlangeToNe() {
  const double c = std::sqrt(0.5);
  return {c, -c, 0, 0, c, c, 0, 0, 0, 0, 1, 0, 0, 0, 0.1034, 1};
}

std::array<double, 16> Multiply(const std::array<double, 16>& a, const std::array<double, 16>& b) {
  std::array<double, 16> c{};
  Eigen::Map<Eigen::Matrix4d>(c.data()) =
      Eigen::Map<const Eigen::Matrix4d>(a.data()) * Eigen::Map<const Eigen::Matrix4d>(b.data());
  return c;
}

// The Franka Hand of the URDF as the state's end effector, in the flange frame (libfranka adds
// the load to it).
struct EndEffector {
  double mass = 0.0;                // [kg]
  std::array<double, 3> com{};      // [m]
  std::array<double, 9> inertia{};  // about the com, column-major [kg m^2]
};

EndEffector UrdfHand() {
  const Eigen::Quaterniond mount(model::kHandQuat[0], model::kHandQuat[1], model::kHandQuat[2],
                                 model::kHandQuat[3]);
  const Eigen::Vector3d com =
      Eigen::Vector3d(model::kHandXyz[0], model::kHandXyz[1], model::kHandXyz[2]) +
      mount * Eigen::Vector3d(model::kHand.com[0], model::kHand.com[1], model::kHand.com[2]);
  const double* i = model::kHand.inertia;
  Eigen::Matrix3d local;
  local << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
  const Eigen::Matrix3d rot = mount.toRotationMatrix();
  EndEffector e;
  e.mass = model::kHand.mass;
  for (int k = 0; k < 3; ++k) e.com[k] = com[k];
  Eigen::Map<Eigen::Matrix3d>(e.inertia.data()) = rot * local * rot.transpose();
  return e;
}

template <std::size_t N>
bool AllFinite(const std::array<double, N>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Appends `n` bytes (resize and copy: GCC 12 misreads vector::insert of a struct's bytes).
void AppendBytes(std::vector<std::uint8_t>* out, const void* bytes, std::size_t n) {
  const std::size_t at = out->size();
  out->resize(at + n);
  std::memcpy(out->data() + at, bytes, n);
}

void CloseFd(int* fd) {
  if (*fd >= 0) ::close(*fd);
  *fd = -1;
}

}  // namespace

struct RobotServer::State {
  std::mutex m;  // guards everything below but the descriptors the threads own
  int listen_fd = -1;
  int udp_fd = -1;
  int client_fd = -1;  // the command connection, -1 none
  bool connected = false;
  sockaddr_in client_udp{};
  bool udp_known = false;
  std::vector<std::uint8_t> inbox;
  // The gripper's service.
  int g_listen_fd = -1;
  int g_client_fd = -1;
  bool g_connected = false;
  sockaddr_in g_udp{};
  bool g_udp_known = false;
  std::vector<std::uint8_t> g_inbox;
  bool g_pending = false;  // a homing, grasp or move under way, answered when done
  w::gripper::Command g_command = w::gripper::Command::kHoming;
  std::uint32_t g_command_id = 0;
  std::uint64_t g_due = 0;  // message_id at which it is done
  GripperAction g_action = GripperAction::kNone;
  std::uint32_t g_message_id = 0;

  w::RobotMode mode = w::RobotMode::kIdle;
  bool moving = false;
  w::MoveRequest move{};
  std::uint32_t move_id = 0;
  w::Aligned<w::RobotCommand> last{};
  bool have_command = false;
  int lost_in_row = 0;
  std::array<bool, w::kErrorCount> errors{};
  std::array<bool, 100> answered{};  // the last 100 periods of a motion: a command came in time
  int answered_at = 0;
  w::Aligned<w::SetCollisionBehaviorRequest> collision{};
  std::array<double, 7> k_theta = kDefaultKTheta;
  std::array<double, 16> ne_t_ee = Identity();
  const std::array<double, 16> f_t_ne = HandFlangeToNe();
  std::array<double, 16> f_t_ee = f_t_ne;  // F_T_NE * NE_T_EE, kept with ne_t_ee
  const EndEffector hand = UrdfHand();
  std::array<double, 16> ee_t_k = Identity();
  double m_load = 0.0;
  std::array<double, 3> f_x_cload{};
  std::array<double, 9> i_load{};
  JointVector tau_desired{};
  GeneratorCheck generator;
  // Cartesian motions: the law that pulls toward the generator's pose, and the posture its
  // redundant joint is held near.
  std::array<double, 6> k_x = kDefaultKX;
  CartesianImpedanceController cartesian;
  Vector7d q_nullspace = Vector7d::Zero();
  std::uint64_t message_id = 0;
  timespec sent_at{};                        // when the last state went out (CLOCK_REALTIME)
  std::array<std::uint64_t, 5001> rtt_us{};  // round trips per microsecond; the last: 5 ms or more
  ArmState arm{};
  RobotServerStats stats;
};

RobotServer::RobotServer(ArmBackend* arm, RobotServerOptions options)
    : arm_(arm), options_(std::move(options)), s_(std::make_unique<State>()) {
  // Until the client sets its own: thresholds no dressing force reaches [N m, N].
  s_->collision.upper_torque_thresholds_nominal.fill(100.0);
  s_->collision.upper_force_thresholds_nominal.fill(100.0);
}

RobotServer::~RobotServer() { Stop(); }

void RobotServer::Start() {
  State& s = *s_;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(options_.command_port);
  if (::inet_pton(AF_INET, options_.bind_address.c_str(), &addr.sin_addr) != 1) {
    throw std::runtime_error("sim serve: '" + options_.bind_address + "' is not an IPv4 address");
  }
  s.listen_fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int yes = 1;
  ::setsockopt(s.listen_fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  if (::bind(s.listen_fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(s.listen_fd, 2) != 0) {
    const std::string why = std::strerror(errno);
    CloseFd(&s.listen_fd);
    throw std::runtime_error("sim serve: cannot listen on " + options_.bind_address + ":" +
                             std::to_string(options_.command_port) + " (" + why + ")");
  }
  socklen_t len = sizeof(addr);
  ::getsockname(s.listen_fd, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  sockaddr_in gaddr = addr;
  gaddr.sin_port = htons(options_.gripper_port);
  s.g_listen_fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  ::setsockopt(s.g_listen_fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  if (::bind(s.g_listen_fd, reinterpret_cast<sockaddr*>(&gaddr), sizeof(gaddr)) != 0 ||
      ::listen(s.g_listen_fd, 2) != 0) {
    const std::string why = std::strerror(errno);
    CloseFd(&s.g_listen_fd);
    CloseFd(&s.listen_fd);
    throw std::runtime_error("sim serve: cannot listen on " + options_.bind_address + ":" +
                             std::to_string(options_.gripper_port) + " for the gripper (" + why +
                             ")");
  }
  len = sizeof(gaddr);
  ::getsockname(s.g_listen_fd, reinterpret_cast<sockaddr*>(&gaddr), &len);
  gripper_port_ = ntohs(gaddr.sin_port);
  // The state goes out from, and the commands come back to, one UDP socket on the same address.
  s.udp_fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  ::setsockopt(s.udp_fd, SOL_SOCKET, SO_TIMESTAMPNS, &yes, sizeof(yes));
  sockaddr_in udp = addr;
  udp.sin_port = 0;
  if (::bind(s.udp_fd, reinterpret_cast<sockaddr*>(&udp), sizeof(udp)) != 0) {
    const std::string why = std::strerror(errno);
    CloseFd(&s.udp_fd);
    CloseFd(&s.g_listen_fd);
    CloseFd(&s.listen_fd);
    throw std::runtime_error("sim serve: no UDP socket on " + options_.bind_address + " (" + why +
                             ")");
  }
  ArmState first;
  arm_->Read(&first);
  s.arm = first;
  s.generator.Start(first.q, first.O_T_EE);  // q_d: where the arm stands until a motion
  stop_ = false;
  command_thread_ = std::thread([this] { CommandThread(); });
  loop_thread_ = std::thread([this] { LoopThread(); });
}

void RobotServer::Stop() noexcept {
  stop_ = true;
  if (command_thread_.joinable()) command_thread_.join();
  if (loop_thread_.joinable()) loop_thread_.join();
  State& s = *s_;
  CloseFd(&s.client_fd);
  CloseFd(&s.listen_fd);
  CloseFd(&s.g_client_fd);
  CloseFd(&s.g_listen_fd);
  CloseFd(&s.udp_fd);
  arm_->Stop();
}

RobotServerStats RobotServer::stats() const {
  std::lock_guard lock(s_->m);
  RobotServerStats out = s_->stats;
  std::uint64_t total = 0;
  for (const std::uint64_t c : s_->rtt_us) total += c;
  out.round_trips = total;
  std::uint64_t seen = 0;
  for (std::size_t us = 0; us < s_->rtt_us.size() && total > 0; ++us) {
    const std::uint64_t before = seen;
    seen += s_->rtt_us[us];
    if (before * 2 < total && seen * 2 >= total) out.round_trip_p50_us = static_cast<double>(us);
    if (before * 100 < total * 99 && seen * 100 >= total * 99) {
      out.round_trip_p99_us = static_cast<double>(us);
    }
  }
  return out;
}

namespace {

// One response: the request's header with the response's size, then `payload`.
template <typename T>
void Append(std::vector<std::uint8_t>* out, w::Command command, std::uint32_t id,
            const T& payload) {
  const w::Header h{command, id, static_cast<std::uint32_t>(sizeof(w::Header) + sizeof(T))};
  AppendBytes(out, &h, sizeof(h));
  AppendBytes(out, &payload, sizeof(T));
}

void AppendStatus(std::vector<std::uint8_t>* out, w::Command command, std::uint32_t id,
                  std::uint8_t status) {
  Append(out, command, id, w::StatusResponse{status});
}

// One gripper response: its header (command, id, size) and `body`.
template <typename T>
void AppendGripper(std::vector<std::uint8_t>* out, w::gripper::Command command, std::uint32_t id,
                   const T& body) {
  const w::gripper::Header h{command, id,
                             static_cast<std::uint32_t>(sizeof(w::gripper::Header) + sizeof(T))};
  AppendBytes(out, &h, sizeof(h));
  AppendBytes(out, &body, sizeof(T));
}

// Sends a response from the control loop (the end of a motion).
void RespondStatus(int fd, w::Command command, std::uint32_t id, std::uint8_t status) {
  if (fd < 0) return;
  std::vector<std::uint8_t> out;
  AppendStatus(&out, command, id, status);
  ::send(fd, out.data(), out.size(), MSG_NOSIGNAL);
}

template <typename E>
std::uint8_t U8(E e) {
  return static_cast<std::uint8_t>(e);
}

}  // namespace

void RobotServer::CommandThread() {
  State& s = *s_;
  auto log = [this](const std::string& line) {
    if (options_.log) options_.log(line);
  };
  auto drop_client = [&](const std::string& why) {
    std::lock_guard lock(s.m);
    if (s.client_fd < 0) return;
    log("sim serve: connection closed (" + why + ")");
    CloseFd(&s.client_fd);
    s.connected = false;
    s.udp_known = false;
    s.inbox.clear();
    if (s.moving) {  // the client is gone: the robot stops its motion
      s.moving = false;
      s.mode = w::RobotMode::kIdle;
      arm_->Stop();
    }
  };
  while (!stop_) {
    pollfd fds[4] = {{s.listen_fd, POLLIN, 0},
                     {s.client_fd, POLLIN, 0},
                     {s.g_listen_fd, POLLIN, 0},
                     {s.g_client_fd, POLLIN, 0}};
    const int n = ::poll(fds, 4, 50);  // [ms]: how soon Stop is seen; fd -1 entries are skipped
    if (n <= 0) continue;
    if ((fds[2].revents & POLLIN) != 0 || (fds[3].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      ServeGripper((fds[2].revents & POLLIN) != 0,
                   (fds[3].revents & (POLLIN | POLLHUP | POLLERR)) != 0);
    }
    if ((fds[0].revents & POLLIN) != 0) {
      sockaddr_in peer{};
      socklen_t len = sizeof(peer);
      const int fd = ::accept4(s.listen_fd, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC);
      if (fd >= 0) {
        std::lock_guard lock(s.m);
        if (s.client_fd >= 0) {
          ::close(fd);  // one client at a time, as the robot
        } else {
          const int yes = 1;
          ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
          s.client_fd = fd;
          s.client_udp = peer;
          log(std::string("sim serve: connection from ") + ::inet_ntoa(peer.sin_addr));
        }
      }
    }
    if (s.client_fd < 0 || (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
    std::array<std::uint8_t, 4096> buf{};
    const ssize_t got = ::recv(s.client_fd, buf.data(), buf.size(), 0);
    if (got <= 0) {
      drop_client(got == 0 ? "the client closed it" : std::strerror(errno));
      continue;
    }
    s.inbox.insert(s.inbox.end(), buf.begin(), buf.begin() + got);
    while (s.inbox.size() >= sizeof(w::Header)) {
      w::Header h{};
      std::memcpy(&h, s.inbox.data(), sizeof(h));
      const std::string bad = w::CheckRequestHeader(h);
      if (!bad.empty() || h.size > kMaxMessageBytes) {
        {
          std::lock_guard lock(s.m);
          ++s.stats.malformed;
        }
        drop_client(bad.empty() ? "message too long" : bad);
        break;
      }
      if (s.inbox.size() < h.size) break;
      std::vector<std::uint8_t> payload(s.inbox.begin() + sizeof(h), s.inbox.begin() + h.size);
      s.inbox.erase(s.inbox.begin(), s.inbox.begin() + h.size);
      std::lock_guard lock(s.m);
      bool close = false;
      const std::vector<std::uint8_t> reply = HandleRequest(h, payload.data(), &close);
      if (!reply.empty()) ::send(s.client_fd, reply.data(), reply.size(), MSG_NOSIGNAL);
      if (close) {
        CloseFd(&s.client_fd);
        s.connected = false;
        s.udp_known = false;
        s.inbox.clear();
      }
      if (s.client_fd < 0) break;
    }
  }
}

std::vector<std::uint8_t> RobotServer::HandleRequest(const wire::Header& h,
                                                     const std::uint8_t* payload, bool* close) {
  State& s = *s_;
  std::vector<std::uint8_t> out;
  *close = false;
  auto log = [this](const std::string& line) {
    if (options_.log) options_.log(line);
  };
  if (h.command != w::Command::kConnect && !s.connected) {
    ++s.stats.malformed;
    log("sim serve: " + std::string(w::CommandName(static_cast<std::uint32_t>(h.command))) +
        " before connect: connection closed");
    *close = true;
    return out;
  }
  const bool idle = !s.moving;
  const auto setter = [&](bool ok) {
    const w::SetterStatus st = !idle ? w::SetterStatus::kCommandNotPossibleRejected
                               : !ok ? w::SetterStatus::kInvalidArgumentRejected
                                     : w::SetterStatus::kSuccess;
    AppendStatus(&out, h.command, h.command_id, U8(st));
    return st == w::SetterStatus::kSuccess;
  };
  switch (h.command) {
    case w::Command::kConnect: {
      w::ConnectRequest r{};
      std::memcpy(&r, payload, sizeof(r));
      if (r.version != w::kVersion) {
        Append(&out, h.command, h.command_id,
               w::ConnectResponse{w::ConnectStatus::kIncompatibleLibraryVersion, w::kVersion});
        log("sim serve: client of research interface version " + std::to_string(r.version) +
            " refused (this robot speaks " + std::to_string(w::kVersion) + ")");
        *close = true;
        break;
      }
      s.client_udp.sin_port = htons(r.udp_port);
      s.udp_known = true;
      s.connected = true;
      Append(&out, h.command, h.command_id,
             w::ConnectResponse{w::ConnectStatus::kSuccess, w::kVersion});
      break;
    }
    case w::Command::kMove: {
      w::MoveRequest r{};
      std::memcpy(&r, payload, sizeof(r));
      const bool torque = r.controller_mode == w::MoveControllerMode::kExternalController &&
                          static_cast<std::uint32_t>(r.motion_generator_mode) <= 3;
      const bool joint = r.controller_mode == w::MoveControllerMode::kJointImpedance &&
                         (r.motion_generator_mode == w::MoveMotionGeneratorMode::kJointPosition ||
                          r.motion_generator_mode == w::MoveMotionGeneratorMode::kJointVelocity);
      // A Cartesian generator needs the arm's Jacobian; either impedance controller follows it.
      const bool cartesian =
          options_.kinematics != nullptr &&
          (r.controller_mode == w::MoveControllerMode::kJointImpedance ||
           r.controller_mode == w::MoveControllerMode::kCartesianImpedance) &&
          (r.motion_generator_mode == w::MoveMotionGeneratorMode::kCartesianPosition ||
           r.motion_generator_mode == w::MoveMotionGeneratorMode::kCartesianVelocity);
      const bool faulted = std::find(s.errors.begin(), s.errors.end(), true) != s.errors.end();
      if (s.moving || faulted || s.mode != w::RobotMode::kIdle) {
        AppendStatus(&out, h.command, h.command_id, U8(w::MoveStatus::kCommandNotPossibleRejected));
        break;
      }
      if (!torque && !joint && !cartesian) {
        AppendStatus(&out, h.command, h.command_id, U8(w::MoveStatus::kInvalidArgumentRejected));
        break;
      }
      try {
        arm_->Start();
      } catch (const std::exception& e) {
        log(std::string("sim serve: the arm cannot start: ") + e.what());
        AppendStatus(&out, h.command, h.command_id, U8(w::MoveStatus::kAborted));
        break;
      }
      s.move = r;
      s.move_id = h.command_id;
      s.moving = true;
      s.mode = w::RobotMode::kMove;
      s.have_command = false;
      s.lost_in_row = 0;
      s.tau_desired = {};
      s.generator.Start(s.arm.q, s.arm.O_T_EE);
      s.q_nullspace = Eigen::Map<const Vector7d>(s.arm.q.data());
      {
        ImpedanceConfig ic;
        ic.trajectory = {(s.k_x[0] + s.k_x[1] + s.k_x[2]) / 3.0,
                         (s.k_x[3] + s.k_x[4] + s.k_x[5]) / 3.0};
        s.cartesian = CartesianImpedanceController(ic);
        s.cartesian.Reset(ImpedanceMode::kTrajectory);
      }
      s.answered.fill(true);
      ++s.stats.motions;
      AppendStatus(&out, h.command, h.command_id, U8(w::MoveStatus::kMotionStarted));
      break;
    }
    case w::Command::kStopMove:
      if (s.moving) {
        s.moving = false;
        s.mode = w::RobotMode::kIdle;
        arm_->Stop();
        AppendStatus(&out, w::Command::kMove, s.move_id, U8(w::MoveStatus::kAborted));
      }
      AppendStatus(&out, h.command, h.command_id, U8(w::StopMoveStatus::kSuccess));
      break;
    case w::Command::kGetCartesianLimit: {
      w::GetCartesianLimitResponse r{};  // no virtual walls are configured
      r.status = idle ? w::SetterStatus::kSuccess : w::SetterStatus::kCommandNotPossibleRejected;
      Append(&out, h.command, h.command_id, r);
      break;
    }
    case w::Command::kSetCollisionBehavior: {
      w::Aligned<w::SetCollisionBehaviorRequest> r{};
      std::memcpy(&r, payload, sizeof(w::SetCollisionBehaviorRequest));
      const bool ok = AllFinite(r.upper_torque_thresholds_nominal) &&
                      AllFinite(r.upper_force_thresholds_nominal);
      if (setter(ok)) s.collision = r;
      break;
    }
    case w::Command::kSetJointImpedance: {
      w::Aligned<w::SetJointImpedanceRequest> r{};
      std::memcpy(&r, payload, sizeof(w::SetJointImpedanceRequest));
      const bool ok =
          AllFinite(r.K_theta) && std::all_of(r.K_theta.begin(), r.K_theta.end(),
                                              [](double k) { return k >= 0.0 && k <= 14250.0; });
      if (setter(ok)) s.k_theta = r.K_theta;
      break;
    }
    case w::Command::kSetNEToEE: {
      w::Aligned<w::SetNEToEERequest> r{};
      std::memcpy(&r, payload, sizeof(w::SetNEToEERequest));
      if (setter(AllFinite(r.NE_T_EE))) {
        s.ne_t_ee = r.NE_T_EE;
        s.f_t_ee = Multiply(s.f_t_ne, s.ne_t_ee);
      }
      break;
    }
    case w::Command::kSetEEToK: {
      w::Aligned<w::SetEEToKRequest> r{};
      std::memcpy(&r, payload, sizeof(w::SetEEToKRequest));
      if (setter(AllFinite(r.EE_T_K))) s.ee_t_k = r.EE_T_K;
      break;
    }
    case w::Command::kSetLoad: {
      w::Aligned<w::SetLoadRequest> r{};
      std::memcpy(&r, payload, sizeof(w::SetLoadRequest));
      const bool ok = std::isfinite(r.m_load) && r.m_load >= 0.0 && AllFinite(r.F_x_Cload) &&
                      AllFinite(r.I_load);
      if (setter(ok)) {
        s.m_load = r.m_load;
        s.f_x_cload = r.F_x_Cload;
        s.i_load = r.I_load;
      }
      break;
    }
    case w::Command::kSetCartesianImpedance: {
      w::Aligned<w::SetCartesianImpedanceRequest> r{};
      std::memcpy(&r, payload, sizeof(w::SetCartesianImpedanceRequest));
      const bool ok = AllFinite(r.K_x) && std::all_of(r.K_x.begin(), r.K_x.end(), [](double k) {
                        return k >= 0.0 && k <= 3000.0;
                      });
      if (setter(ok)) s.k_x = r.K_x;
      break;
    }
    case w::Command::kSetGuidingMode:
    case w::Command::kSetFilters:
      setter(true);  // accepted; the served motions do not use them
      break;
    case w::Command::kAutomaticErrorRecovery:
      if (s.moving) {
        AppendStatus(&out, h.command, h.command_id,
                     U8(w::RecoveryStatus::kCommandNotPossibleRejected));
        break;
      }
      s.errors.fill(false);
      s.mode = w::RobotMode::kIdle;
      AppendStatus(&out, h.command, h.command_id, U8(w::RecoveryStatus::kSuccess));
      break;
    case w::Command::kLoadModelLibrary: {
      // Status, then the library's bytes: the header's size covers both.
      std::ifstream lib(options_.model_library, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(lib)),
                                    std::istreambuf_iterator<char>());
      if (options_.model_library.empty() || bytes.empty()) {
        log("sim serve: no model library to serve at '" + options_.model_library + "'");
        AppendStatus(&out, h.command, h.command_id, U8(w::ModelLibraryStatus::kError));
        break;
      }
      const w::Header rh{h.command, h.command_id,
                         static_cast<std::uint32_t>(sizeof(w::Header) + 1 + bytes.size())};
      const std::uint8_t ok = U8(w::ModelLibraryStatus::kSuccess);
      AppendBytes(&out, &rh, sizeof(rh));
      AppendBytes(&out, &ok, 1);
      AppendBytes(&out, bytes.data(), bytes.size());
      break;
    }
  }
  return out;
}

void RobotServer::ServeGripper(bool accept, bool readable) {
  State& s = *s_;
  if (accept) {
    sockaddr_in peer{};
    socklen_t len = sizeof(peer);
    const int fd = ::accept4(s.g_listen_fd, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC);
    std::lock_guard lock(s.m);
    if (fd >= 0 && s.g_client_fd >= 0) {
      ::close(fd);
    } else if (fd >= 0) {
      s.g_client_fd = fd;
      s.g_udp = peer;
    }
  }
  if (!readable || s.g_client_fd < 0) return;
  std::array<std::uint8_t, 1024> buf{};
  const ssize_t got = ::recv(s.g_client_fd, buf.data(), buf.size(), 0);
  std::lock_guard lock(s.m);
  auto drop = [&] {
    CloseFd(&s.g_client_fd);
    s.g_connected = false;
    s.g_udp_known = false;
    s.g_pending = false;
    s.g_inbox.clear();
  };
  if (got <= 0) {
    drop();
    return;
  }
  s.g_inbox.insert(s.g_inbox.end(), buf.begin(), buf.begin() + got);
  while (s.g_inbox.size() >= sizeof(w::gripper::Header)) {
    w::gripper::Header h{};
    std::memcpy(&h, s.g_inbox.data(), sizeof(h));
    if (!w::gripper::CheckRequestHeader(h).empty()) {
      ++s.stats.malformed;
      drop();
      return;
    }
    if (s.g_inbox.size() < h.size) return;
    bool close = false;
    const std::vector<std::uint8_t> reply =
        HandleGripperRequest(h, s.g_inbox.data() + sizeof(h), &close);
    s.g_inbox.erase(s.g_inbox.begin(), s.g_inbox.begin() + h.size);
    if (!reply.empty()) ::send(s.g_client_fd, reply.data(), reply.size(), MSG_NOSIGNAL);
    if (close) {
      drop();
      return;
    }
  }
}

std::vector<std::uint8_t> RobotServer::HandleGripperRequest(const wire::gripper::Header& h,
                                                            const std::uint8_t* payload,
                                                            bool* close) {
  namespace g = w::gripper;
  State& s = *s_;
  std::vector<std::uint8_t> out;
  *close = false;
  auto respond = [&](const auto& body) { AppendGripper(&out, h.command, h.command_id, body); };
  if (h.command != g::Command::kConnect && !s.g_connected) {
    ++s.stats.malformed;
    *close = true;
    return out;
  }
  // How long the hand takes: its motions are slow and the client waits for the answer [periods].
  constexpr std::uint64_t kGripperMotionTicks = 600;
  auto start = [&](GripperAction action) {
    if (s.g_pending) {  // one at a time: the one under way is aborted
      AppendGripper(&out, s.g_command, s.g_command_id, g::StatusResponse{g::Status::kAborted});
    }
    s.g_pending = true;
    s.g_command = h.command;
    s.g_command_id = h.command_id;
    s.g_due = s.message_id + kGripperMotionTicks;
    s.g_action = action;
  };
  switch (h.command) {
    case g::Command::kConnect: {
      g::ConnectRequest r{};
      std::memcpy(&r, payload, sizeof(r));
      if (r.version != g::kVersion) {
        respond(g::ConnectResponse{1, g::kVersion});
        *close = true;
        break;
      }
      s.g_udp.sin_port = htons(r.udp_port);
      s.g_udp_known = true;
      s.g_connected = true;
      respond(g::ConnectResponse{0, g::kVersion});
      break;
    }
    case g::Command::kHoming:
      start(GripperAction::kOpen);  // homing ends open
      break;
    case g::Command::kGrasp: {
      g::GraspRequest r{};
      std::memcpy(&r, payload, sizeof(r));
      if (!std::isfinite(r.width) || !std::isfinite(r.force) || r.width < 0.0 || r.force < 0.0) {
        respond(g::StatusResponse{g::Status::kFail});
        break;
      }
      start(GripperAction::kGrasp);
      break;
    }
    case g::Command::kMove: {
      g::MoveRequest r{};
      std::memcpy(&r, payload, sizeof(r));
      if (!std::isfinite(r.width) || r.width < 0.0 || r.width > 0.08) {
        respond(g::StatusResponse{g::Status::kFail});
        break;
      }
      start(GripperAction::kOpen);  // the garment is released by opening
      break;
    }
    case g::Command::kStop:
      s.g_pending = false;
      respond(g::StatusResponse{g::Status::kSuccess});
      break;
  }
  return out;
}

void RobotServer::LoopThread() {
  State& s = *s_;
  const auto period_ns = static_cast<long>(std::llround(options_.period_s * 1e9));
  timespec next{};
  ::clock_gettime(CLOCK_MONOTONIC, &next);
  auto reflex = [&](w::Error e, const std::string& what) {
    s.errors[static_cast<int>(e)] = true;
    s.mode = w::RobotMode::kReflex;
    s.moving = false;
    ++s.stats.reflexes;
    arm_->Stop();
    RespondStatus(s.client_fd, w::Command::kMove, s.move_id, U8(w::MoveStatus::kReflexAborted));
    if (options_.log) options_.log("sim serve: reflex: " + what);
  };
  while (!stop_) {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1000000000L) {
      next.tv_nsec -= 1000000000L;
      ++next.tv_sec;
    }
    ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    std::lock_guard lock(s.m);
    // 1. The command that answers the last state, if it came in time; anything else is dropped.
    bool fresh = false;
    w::Aligned<w::RobotCommand> got{};
    for (;;) {
      std::array<std::uint8_t, sizeof(w::RobotCommand) + 1> buf{};
      // The kernel's arrival time of each datagram (SO_TIMESTAMPNS), for the round trip.
      alignas(cmsghdr) std::array<char, CMSG_SPACE(sizeof(timespec))> control{};
      iovec iov{buf.data(), buf.size()};
      msghdr msg{};
      msg.msg_iov = &iov;
      msg.msg_iovlen = 1;
      msg.msg_control = control.data();
      msg.msg_controllen = control.size();
      const ssize_t n = ::recvmsg(s.udp_fd, &msg, 0);
      if (n < 0) break;
      if (n != static_cast<ssize_t>(sizeof(w::RobotCommand))) {
        ++s.stats.malformed;
        continue;
      }
      std::memcpy(&got, buf.data(), sizeof(w::RobotCommand));
      if (got.message_id == s.message_id) {
        fresh = true;
        for (cmsghdr* cm = CMSG_FIRSTHDR(&msg); cm != nullptr; cm = CMSG_NXTHDR(&msg, cm)) {
          if (cm->cmsg_level != SOL_SOCKET || cm->cmsg_type != SCM_TIMESTAMPNS) continue;
          timespec arrived{};
          std::memcpy(&arrived, CMSG_DATA(cm), sizeof(arrived));
          const double us = 1e6 * static_cast<double>(arrived.tv_sec - s.sent_at.tv_sec) +
                            1e-3 * static_cast<double>(arrived.tv_nsec - s.sent_at.tv_nsec);
          const auto bin = static_cast<std::size_t>(std::clamp(us, 0.0, 1e9));
          ++s.rtt_us[std::min(bin, s.rtt_us.size() - 1)];
        }
      }
      if (fresh) break;
    }
    // 2. The motion's bookkeeping: the generator's command against the robot's limits, lost
    // packets, the end of the motion.
    if (s.moving) {
      if (!fresh) s.generator.Extrapolate(options_.period_s);
      if (fresh) {
        const w::MoveMotionGeneratorMode g = s.move.motion_generator_mode;
        const bool by_velocity = g == w::MoveMotionGeneratorMode::kJointVelocity ||
                                 g == w::MoveMotionGeneratorMode::kCartesianVelocity;
        const bool joint_generator = g == w::MoveMotionGeneratorMode::kJointPosition ||
                                     g == w::MoveMotionGeneratorMode::kJointVelocity;
        const std::optional<w::Error> bad =
            joint_generator ? s.generator.Joint(by_velocity, got.motion, options_.period_s)
                            : s.generator.Cartesian(by_velocity, got.motion, options_.period_s);
        if (bad) {
          reflex(*bad, ErrorName(*bad));
          fresh = false;
        }
      }
    }
    if (s.moving) {
      s.answered[s.answered_at] = fresh;
      s.answered_at = (s.answered_at + 1) % static_cast<int>(s.answered.size());
      if (fresh) {
        s.last = got;
        s.have_command = true;
        s.lost_in_row = 0;
        ++s.stats.commands_received;
      } else {
        ++s.lost_in_row;
        ++s.stats.commands_lost;
      }
      if (s.lost_in_row >= options_.lost_limit) {
        reflex(w::Error::kCommunicationConstraintsViolation,
               "communication_constraints_violation (commands lost in a row)");
      } else if (fresh && got.motion.motion_generation_finished) {
        s.moving = false;
        s.mode = w::RobotMode::kIdle;
        arm_->Stop();
        RespondStatus(s.client_fd, w::Command::kMove, s.move_id, U8(w::MoveStatus::kSuccess));
      }
    }
    // 3. The torque this period: the client's, or the joint impedance toward its motion.
    ArmCommand command;
    if (s.moving && s.have_command) {
      const bool cartesian_generator =
          s.move.motion_generator_mode == w::MoveMotionGeneratorMode::kCartesianPosition ||
          s.move.motion_generator_mode == w::MoveMotionGeneratorMode::kCartesianVelocity;
      if (s.move.controller_mode == w::MoveControllerMode::kExternalController) {
        command.tau_J_d = w::CommandTorque(s.last);
      } else if (cartesian_generator) {
        // Toward the generator's pose, with the Jacobian of the project's Panda model.
        const Vector7d q = Eigen::Map<const Vector7d>(s.arm.q.data());
        const Vector7d dq = Eigen::Map<const Vector7d>(s.arm.dq.data());
        Eigen::Isometry3d tip;
        tip.matrix() = Eigen::Map<const Eigen::Matrix4d>(s.arm.O_T_EE.data());
        CartesianTarget goal;
        const Eigen::Matrix4d& pose = s.generator.pose();
        goal.position = pose.block<3, 1>(0, 3);
        goal.orientation = Eigen::Quaterniond(Eigen::Matrix3d(pose.block<3, 3>(0, 0)));
        command.tau_J_d =
            s.cartesian.Compute(s.arm.time_s, q, dq, tip, options_.kinematics->Jacobian(q),
                                Vector7d::Zero(), goal, s.q_nullspace);
      } else {
        // Toward the generator's motion (its command, or carried on over a lost period).
        for (int j = 0; j < 7; ++j) {
          const double k = s.k_theta[j];
          const double d = 2.0 * std::sqrt(k * kImpedanceInertia);
          command.tau_J_d[j] =
              k * (s.generator.q()[j] - s.arm.q[j]) + d * (s.generator.dq()[j] - s.arm.dq[j]);
        }
      }
      for (int j = 0; j < 7; ++j) {
        if (!std::isfinite(command.tau_J_d[j]) || std::abs(command.tau_J_d[j]) > kTauLimitNm[j]) {
          command.tau_J_d = {};
          reflex(w::Error::kTauJRangeViolation, "tau_J_range_violation (commanded torque)");
          break;
        }
        // A torque that jumps: the client's rate limiter (libfranka's limit_rate) keeps it
        // within 1000 N m/s, so twice that in one period is a discontinuity.
        if (s.move.controller_mode == w::MoveControllerMode::kExternalController &&
            std::abs(command.tau_J_d[j] - s.tau_desired[j]) > kTauJumpNm) {
          command.tau_J_d = {};
          reflex(w::Error::kControllerTorqueDiscontinuity,
                 "controller_torque_discontinuity (commanded torque jumped)");
          break;
        }
      }
    }
    s.tau_desired = command.tau_J_d;
    command.gripper = s.g_action;  // edge-triggered: once
    s.g_action = GripperAction::kNone;
    arm_->Write(command);
    arm_->Read(&s.arm);
    if (s.g_pending && s.message_id >= s.g_due) {
      namespace g = w::gripper;
      const bool ok = s.g_command != g::Command::kGrasp || s.arm.gripper_grasped;
      std::vector<std::uint8_t> msg;
      AppendGripper(&msg, s.g_command, s.g_command_id,
                    g::StatusResponse{ok ? g::Status::kSuccess : g::Status::kUnsuccessful});
      if (s.g_client_fd >= 0) ::send(s.g_client_fd, msg.data(), msg.size(), MSG_NOSIGNAL);
      s.g_pending = false;
    }
    if (s.g_udp_known && s.message_id % 10 == 0) {
      const w::gripper::GripperState gs{++s.g_message_id, s.arm.gripper_width_m, 0.08,
                                        s.arm.gripper_grasped, 30};
      ::sendto(s.udp_fd, &gs, sizeof(gs), 0, reinterpret_cast<const sockaddr*>(&s.g_udp),
               sizeof(s.g_udp));
    }
    // 4. The robot's reflexes on what it now measures.
    if (s.moving) {
      const double f = std::sqrt(s.arm.O_F_ext_hat_K[0] * s.arm.O_F_ext_hat_K[0] +
                                 s.arm.O_F_ext_hat_K[1] * s.arm.O_F_ext_hat_K[1] +
                                 s.arm.O_F_ext_hat_K[2] * s.arm.O_F_ext_hat_K[2]);
      s.stats.peak_force_n = std::max(s.stats.peak_force_n, f);
      for (int j = 0; j < 7 && s.moving; ++j) {
        if (std::abs(s.arm.tau_ext_hat_filtered[j]) >
            s.collision.upper_torque_thresholds_nominal[j]) {
          reflex(w::Error::kJointReflex,
                 "joint_reflex (external torque " + Figure(s.arm.tau_ext_hat_filtered[j]) +
                     " N m on joint " + std::to_string(j + 1) + ", threshold " +
                     Figure(s.collision.upper_torque_thresholds_nominal[j]) + ")");
        }
      }
      for (int k = 0; k < 6 && s.moving; ++k) {
        if (std::abs(s.arm.O_F_ext_hat_K[k]) > s.collision.upper_force_thresholds_nominal[k]) {
          static constexpr const char* kAxis[6] = {"force x",  "force y",  "force z",
                                                   "torque x", "torque y", "torque z"};
          reflex(w::Error::kCartesianReflex,
                 std::string("cartesian_reflex (external ") + kAxis[k] + " " +
                     Figure(s.arm.O_F_ext_hat_K[k]) + (k < 3 ? " N" : " N m") + ", threshold " +
                     Figure(s.collision.upper_force_thresholds_nominal[k]) + ")");
        }
      }
    }
    // 5. The state, to the client.
    w::Aligned<w::RobotState> r{};
    r.message_id = ++s.message_id;
    r.O_T_EE = s.arm.O_T_EE;
    r.O_T_EE_d = s.arm.O_T_EE;
    r.O_T_EE_c = s.arm.O_T_EE;
    const w::MoveMotionGeneratorMode generator = s.move.motion_generator_mode;
    if (s.moving && (generator == w::MoveMotionGeneratorMode::kCartesianPosition ||
                     generator == w::MoveMotionGeneratorMode::kCartesianVelocity)) {
      // The generator's pose: what libfranka's Cartesian examples start from and integrate.
      Eigen::Map<Eigen::Matrix4d>(r.O_T_EE_d.data()) = s.generator.pose();
      r.O_T_EE_c = r.O_T_EE_d;
      Eigen::Map<Eigen::Matrix<double, 6, 1>>(r.O_dP_EE_c.data()) = s.generator.twist();
      r.O_dP_EE_d = r.O_dP_EE_c;
      Eigen::Map<Eigen::Matrix<double, 6, 1>>(r.O_ddP_EE_c.data()) = s.generator.acceleration();
    }
    r.F_T_NE = s.f_t_ne;
    r.NE_T_EE = s.ne_t_ee;
    r.F_T_EE = s.f_t_ee;
    r.EE_T_K = s.ee_t_k;
    r.m_ee = s.hand.mass;
    r.F_x_Cee = s.hand.com;
    r.I_ee = s.hand.inertia;
    r.m_load = s.m_load;
    r.F_x_Cload = s.f_x_cload;
    r.I_load = s.i_load;
    r.tau_J = s.arm.tau_J;
    r.tau_J_d = s.tau_desired;
    r.q = s.arm.q;
    r.O_ddP_O = {0.0, 0.0, -9.81};  // an upright base: franka::Model::gravity reads it [m/s^2]
    r.q_d = s.generator.q();        // the motion commanded so far, or where the last one left it
    if (s.moving && (generator == w::MoveMotionGeneratorMode::kJointPosition ||
                     generator == w::MoveMotionGeneratorMode::kJointVelocity)) {
      r.dq_d = s.generator.dq();
      r.ddq_d = s.generator.ddq();
    }
    r.dq = s.arm.dq;
    r.theta = s.arm.q;
    r.dtheta = s.arm.dq;
    r.elbow = {s.arm.q[2], s.arm.q[3] < 0.0 ? -1.0 : 1.0};
    r.elbow_d = r.elbow;
    r.elbow_c = r.elbow;
    r.tau_ext_hat_filtered = s.arm.tau_ext_hat_filtered;
    r.O_F_ext_hat_K = s.arm.O_F_ext_hat_K;
    // K_F_ext_hat_K: the same wrench in the EE frame (K = EE here unless set otherwise).
    for (int row = 0; row < 3; ++row) {
      double f = 0.0;
      double m = 0.0;
      for (int k = 0; k < 3; ++k) {
        f += s.arm.O_T_EE[row * 4 + k] * s.arm.O_F_ext_hat_K[k];
        m += s.arm.O_T_EE[row * 4 + k] * s.arm.O_F_ext_hat_K[3 + k];
      }
      r.K_F_ext_hat_K[row] = f;
      r.K_F_ext_hat_K[3 + row] = m;
    }
    if (s.moving) {
      const bool by_velocity =
          s.move.motion_generator_mode == w::MoveMotionGeneratorMode::kJointVelocity;
      r.motion_generator_mode =
          by_velocity ? w::MotionGeneratorMode::kJointVelocity
          : s.move.motion_generator_mode == w::MoveMotionGeneratorMode::kJointPosition
              ? w::MotionGeneratorMode::kJointPosition
          : s.move.motion_generator_mode == w::MoveMotionGeneratorMode::kCartesianPosition
              ? w::MotionGeneratorMode::kCartesianPosition
              : w::MotionGeneratorMode::kCartesianVelocity;
      r.controller_mode = s.move.controller_mode == w::MoveControllerMode::kExternalController
                              ? w::ControllerMode::kExternalController
                              : w::ControllerMode::kJointImpedance;
    } else {
      r.motion_generator_mode = w::MotionGeneratorMode::kIdle;
      r.controller_mode = w::ControllerMode::kJointImpedance;
    }
    r.errors = s.errors;
    r.reflex_reason = s.errors;
    r.robot_mode =
        s.arm.robot_mode == RobotMode::kUserStopped ? w::RobotMode::kUserStopped : s.mode;
    r.control_command_success_rate =
        static_cast<double>(std::count(s.answered.begin(), s.answered.end(), true)) /
        static_cast<double>(s.answered.size());
    if (s.udp_known) {
      ::clock_gettime(CLOCK_REALTIME, &s.sent_at);  // the kernel stamps arrivals on this clock
      ::sendto(s.udp_fd, &r, sizeof(w::RobotState), 0,
               reinterpret_cast<const sockaddr*>(&s.client_udp), sizeof(s.client_udp));
      ++s.stats.states_sent;
    }
  }
}

}  // namespace rad::hw
