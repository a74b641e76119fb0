#include "rad/sim/sim_backend.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "rad/common/config_error.h"

namespace rad::sim {
namespace {

constexpr double kSettleTimeS = 0.4;  // sleeve drops onto the hand before the controller starts

int MustId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw BackendError("sim: the scene lacks '" + name + "'");
  return id;
}

double Ramp(double t, double start, double duration) {
  return std::clamp((t - start) / duration, 0.0, 1.0);
}

}  // namespace

SimBackend::SimBackend(SimConfig config)
    : config_(std::move(config)),
      rng_(config_.seed),
      sensor_(config_.force_sensor, config_.seed + 1),
      pose_(config_.pose_sensor, config_.seed + 2) {}

SimBackend::~SimBackend() = default;

void SimBackend::Configure() {
  last_error_.clear();
  try {
    posture_ = ResolvePosture(config_);
    SimConfig neutral_config = config_;
    neutral_config.person.posture = "neutral";
    neutral_rad_ = {};
    try {
      const std::array<double, 6> to = ResolvePosture(neutral_config).JointAnglesRad();
      const std::array<double, 6> from = posture_.JointAnglesRad();
      for (int i = 0; i < 6; ++i) neutral_rad_[i] = to[i] - from[i];
    } catch (const ConfigError&) {
      // A library without a neutral posture: freeing moves nothing.
    }
    xml_ = AssembleScene(config_, posture_, &placement_, &model_);
  } catch (const ConfigError& e) {
    throw BackendError(std::string("sim: ") + e.what());
  }
  num_moves_ = 0;
  mjModel* m = model_.get();
  data_.reset(mj_makeData(m));
  mjData* d = data_.get();
  if (m->nkey < 1) throw BackendError("sim: the scene has no start keyframe");
  mj_resetDataKeyframe(m, d, 0);

  for (int j = 0; j < 7; ++j) {
    const std::string n = std::to_string(j + 1);
    const int jid = MustId(m, mjOBJ_JOINT, "panda_joint" + n);
    arm_qpos_[j] = m->jnt_qposadr[jid];
    arm_dof_[j] = m->jnt_dofadr[jid];
    arm_act_[j] = MustId(m, mjOBJ_ACTUATOR, "panda_motor" + n);
  }
  gripper_act_ = MustId(m, mjOBJ_ACTUATOR, "panda_gripper");
  finger_qpos_ = m->jnt_qposadr[MustId(m, mjOBJ_JOINT, "panda_finger_joint1")];
  for (int i = 0; i < 6; ++i) {
    const std::string n = std::string("person_") + kPersonJoints[i];
    person_act_[i] = MustId(m, mjOBJ_ACTUATOR, n);
    const int jid = MustId(m, mjOBJ_JOINT, n);
    person_qpos_[i] = m->jnt_qposadr[jid];
    person_dof_[i] = m->jnt_dofadr[jid];
  }
  const char* sites[4] = {"person_lhand", "person_lwrs", "person_lelb", "person_lsho"};
  for (int i = 0; i < 4; ++i) keypoint_site_[i] = MustId(m, mjOBJ_SITE, sites[i]);
  person_body_ = {MustId(m, mjOBJ_BODY, "person_upper_arm"),
                  MustId(m, mjOBJ_BODY, "person_forearm"), MustId(m, mjOBJ_BODY, "person_hand")};
  tcp_site_ = MustId(m, mjOBJ_SITE, kTcpSite);
  cuff_site_ = MustId(m, mjOBJ_SITE, kCuffSite);
  hand_body_ = MustId(m, mjOBJ_BODY, kHandBody);
  robot_anchor_body_ = MustId(m, mjOBJ_BODY, "panda_link4");
  weld_ = MustId(m, mjOBJ_EQUALITY, kGraspWeld);
  const SleeveLayout sleeve = LayoutSleeve(config_.sleeve);
  ring_body_.assign(sleeve.rings, -1);
  for (int i = 0; i < sleeve.rings; ++i) {
    ring_body_[i] = MustId(m, mjOBJ_BODY, "sleeve" + std::to_string(i));
  }
  jacp_.assign(3 * m->nv, 0.0);
  jacr_.assign(3 * m->nv, 0.0);
  snag_qfrc_.assign(m->nv, 0.0);
  person_forces_.Configure(m, keypoint_site_[2]);
  thumb_ = ThumbMove{};
  const int thumb_geom = mj_name2id(m, mjOBJ_GEOM, "person_hand_thumb");
  if (thumb_geom >= 0 && !config_.person.thumb_along_palm && !config_.person.fist) {
    thumb_.geom = thumb_geom;
    thumb_.out_pos = Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * thumb_geom);
    const mjtNum* q = m->geom_quat + 4 * thumb_geom;
    thumb_.out_quat = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    // Tucked: along the palm from its base there, as long as it is (the capsule's half-length).
    const ThumbCapsule tucked = HandThumb(config_.person, true);
    const Eigen::Vector3d axis = (tucked.to - tucked.from).normalized();
    thumb_.tucked_pos = tucked.from + axis * m->geom_size[3 * thumb_geom + 1];
    thumb_.tucked_quat = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  }
  const double ratio = config_.physics.control_period_s / m->opt.timestep;
  steps_per_tick_ = std::max(1, static_cast<int>(std::lround(ratio)));

  snags_.clear();
  for (std::size_t i = 0; i < config_.snags.size(); ++i) {
    SnagRuntime s;
    s.config = config_.snags[i];
    if (s.config.ring < 1 || s.config.ring >= sleeve.rings) {
      throw BackendError("sim: snag '" + s.config.name + "' names ring " +
                         std::to_string(s.config.ring) + ", the sleeve has rings 1.." +
                         std::to_string(sleeve.rings - 1));
    }
    s.ring_body = ring_body_[s.config.ring];
    s.site = MustId(m, mjOBJ_SITE, "snag" + std::to_string(i) + "_anchor");
    switch (s.config.anchor) {
      case SnagAnchor::kUpperArm:
        s.anchor_body = person_body_[0];
        break;
      case SnagAnchor::kForearm:
        s.anchor_body = person_body_[1];
        break;
      case SnagAnchor::kHand:
        s.anchor_body = person_body_[2];
        break;
      case SnagAnchor::kRobot:
        s.anchor_body = robot_anchor_body_;
        s.on_robot = true;
        break;
      case SnagAnchor::kWorld:
        s.anchor_body = 0;
        break;
      case SnagAnchor::kLimb:  // chosen when it catches (ActivateSnag)
        s.anchor_body = person_body_[1];
        break;
    }
    // Where the ring rests on the arm.
    s.attach_local = Eigen::Vector3d(0, 0, sleeve.EdgeRadius(s.config.ring));
    snags_.push_back(s);
  }

  // Fingers closed on the cuff (or open), the weld as configured.
  const double width =
      config_.gripper.start_grasped ? config_.gripper.closed_width_m : config_.gripper.open_width_m;
  SetGripperTarget(width);
  m->eq_active[weld_] = config_.gripper.start_grasped ? 1 : 0;
  mj_forward(m, d);
  start_keypoints_ = TrueKeypoints();
  {
    // A misalignment toward the thumb: the person's hand's +z axis at the start pose (row-major
    // xmat: its third column).
    const int h = person_body_[2];
    const Eigen::Vector3d thumb(d->xmat[9 * h + 2], d->xmat[9 * h + 5], d->xmat[9 * h + 8]);
    const auto& b = config_.pose_sensor.bias_m;
    pose_.SetBias(Eigen::Vector3d(b[0], b[1], b[2]) +
                  config_.pose_sensor.bias_toward_thumb_m * thumb.normalized());
  }
  path_ = {start_keypoints_.hand, start_keypoints_.wrist, start_keypoints_.elbow,
           start_keypoints_.shoulder};
  path_arc_m_[0] = 0.0;
  for (int i = 1; i < 4; ++i)
    path_arc_m_[i] = path_arc_m_[i - 1] + (path_[i] - path_[i - 1]).norm();
  path_length_m_ = std::max(1e-6, path_arc_m_[3]);
  forward_travel_m_ = 0.0;
  last_progress_ = PathProgress();

  // Settle: arm braked at its start pose while the sleeve drops onto the hand.
  for (int j = 0; j < 7; ++j) brake_q_[j] = d->qpos[arm_qpos_[j]];
  estop_ = false;
  running_ = false;
  holding_snag_ = -1;
  configured_ = true;
  const int settle_steps = static_cast<int>(kSettleTimeS / m->opt.timestep);
  mj_step1(m, d);
  for (int k = 0; k < settle_steps; ++k) {
    ApplyForces(d->time);
    mj_step2(m, d);
    mj_step1(m, d);
  }
  ComputeExternalWrench();
  MeasurePersonForces();
  if (WarningCount() > 0) {
    throw BackendError("sim: MuJoCo warned while the scene settled (check the sleeve settings)");
  }
  state_ = ArmState{};
  FillState();
  state_.robot_mode = RobotMode::kIdle;
}

void SimBackend::Start() {
  if (!configured_) throw BackendError("sim: Start before Configure");
  if (estop_) throw BackendError("sim: release the emergency stop before Start");
  running_ = true;
  start_time_s_ = data_->time;
  sensor_.Reset(true_wrench_, config_.seed + 1);
  pose_.Reset(config_.seed + 2);
  rng_.Seed(config_.seed);
  FillState();
}

void SimBackend::Stop() noexcept {
  if (!configured_) return;
  if (running_) {
    for (int j = 0; j < 7; ++j) brake_q_[j] = data_->qpos[arm_qpos_[j]];
  }
  running_ = false;
  state_.robot_mode = estop_ ? RobotMode::kUserStopped : RobotMode::kIdle;
}

void SimBackend::PressEmergencyStop() {
  if (!configured_) return;
  if (!estop_) {
    for (int j = 0; j < 7; ++j) brake_q_[j] = data_->qpos[arm_qpos_[j]];
  }
  estop_ = true;
  state_.robot_mode = RobotMode::kUserStopped;
}

void SimBackend::ReleaseEmergencyStop() {
  estop_ = false;
  running_ = false;
  state_.robot_mode = RobotMode::kIdle;
}

double SimBackend::time_s() const { return data_ ? data_->time - start_time_s_ : 0.0; }

int SimBackend::WarningCount() const {
  if (!data_) return 0;
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += data_->warning[i].number;
  return n;
}

void SimBackend::SetGripperTarget(double width_m) {
  data_->ctrl[gripper_act_] = std::clamp(width_m / 2.0, 0.0, 0.04);
}

Eigen::Vector3d SimBackend::BodyPoint(int body, const Eigen::Vector3d& local) const {
  const mjData* d = data_.get();
  const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * body);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * body);
  return x + r * local;
}

Keypoints SimBackend::TrueKeypoints() const {
  Keypoints k;
  const mjtNum* s = data_->site_xpos;
  k.hand = Eigen::Map<const Eigen::Vector3d>(s + 3 * keypoint_site_[0]);
  k.wrist = Eigen::Map<const Eigen::Vector3d>(s + 3 * keypoint_site_[1]);
  k.elbow = Eigen::Map<const Eigen::Vector3d>(s + 3 * keypoint_site_[2]);
  k.shoulder = Eigen::Map<const Eigen::Vector3d>(s + 3 * keypoint_site_[3]);
  return k;
}

Eigen::Vector3d SimBackend::TcpPosition() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * tcp_site_);
}

Eigen::Vector3d SimBackend::CuffPosition() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * cuff_site_);
}

int SimBackend::CaughtRegion() const {
  const RegionForces& f = PersonForces();
  if (!(TotalForce(f) >= kCaughtN)) return -1;
  return static_cast<int>(std::max_element(f.begin(), f.end()) - f.begin());
}

double SimBackend::PersonPush() const {
  double most = 0.0;
  for (int i = 0; i < 6; ++i) {
    // A position actuator's ctrl is the angle the muscles hold, relative to the posture [rad].
    most = std::max(most, std::abs(data_->qpos[person_qpos_[i]] - data_->ctrl[person_act_[i]]));
  }
  return most;
}

Eigen::Vector3d SimBackend::RingPosition(int ring) const {
  return Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * ring_body_.at(ring));
}

double SimBackend::PathProgress() const {
  const Eigen::Vector3d p =
      TcpPosition() -
      Eigen::Vector3d(config_.cuff_offset_m[0], config_.cuff_offset_m[1], config_.cuff_offset_m[2]);
  double best_dist = 1e300;
  double best_arc = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d d = path_[i + 1] - path_[i];
    const double len = d.norm();
    if (len < 1e-9) continue;
    double t = (p - path_[i]).dot(d) / len;
    if (i > 0) t = std::max(t, 0.0);  // only the end segments extend beyond the path
    if (i < 2) t = std::min(t, len);
    const double dist = (p - path_[i] - d * (t / len)).norm();
    if (dist < best_dist) {
      best_dist = dist;
      best_arc = path_arc_m_[i] + t;
    }
  }
  return best_arc / path_length_m_;
}

// Generalised gravity force on one hinge: axis . ((c - p) x M g) over the subtree it carries.
double SimBackend::GravityTorque(int dof) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const int jnt = m->dof_jntid[dof];
  const int body = m->jnt_bodyid[jnt];
  const Eigen::Map<const Eigen::Vector3d> c(d->subtree_com + 3 * body);
  const Eigen::Map<const Eigen::Vector3d> p(d->xanchor + 3 * jnt);
  const Eigen::Map<const Eigen::Vector3d> a(d->xaxis + 3 * jnt);
  const Eigen::Map<const Eigen::Vector3d> g(m->opt.gravity);
  return a.dot((c - p).cross(m->body_subtreemass[body] * g));
}

void SimBackend::ApplyForces(double t_s) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mju_zero(d->qfrc_applied, m->nv);
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  // The robot carries its own weight (hand and fingers are its declared load); the person
  // carries the weight of their arm. Neither carries the garment.
  if (config_.robot.gravity_compensation) {
    for (int j = 0; j < 7; ++j) d->qfrc_applied[arm_dof_[j]] -= GravityTorque(arm_dof_[j]);
  }
  for (int i = 0; i < 6; ++i) d->qfrc_applied[person_dof_[i]] -= GravityTorque(person_dof_[i]);
  // Brakes: the user stop, or an arm not under control.
  if (estop_ || !running_) {
    for (int j = 0; j < 7; ++j) {
      const double tau =
          config_.robot.brake_stiffness_nm_per_rad * (brake_q_[j] - d->qpos[arm_qpos_[j]]) -
          config_.robot.brake_damping_nms_per_rad * d->qvel[arm_dof_[j]];
      d->ctrl[arm_act_[j]] = tau;
    }
  }
  // The person's arm: posture plus the configured drifts and sudden flexions.
  const double t = t_s - start_time_s_;
  for (int i = 0; i < 6; ++i) d->ctrl[person_act_[i]] = 0.0;
  if (running_ || estop_) {
    for (const PersonMotionConfig& mo : config_.motions) {
      for (int i = 0; i < 6; ++i) {
        if (mo.joint == kPersonJoints[i]) {
          d->ctrl[person_act_[i]] += mo.amplitude_rad * Ramp(t, mo.start_s, mo.duration_s);
        }
      }
    }
  }
  if (running_ || estop_) {
    for (int k = 0; k < num_moves_; ++k) {
      const PersonMove& mv = moves_[k];
      d->ctrl[person_act_[mv.joint]] += mv.amplitude_rad * Ramp(t, mv.start_s, mv.duration_s);
    }
  }
  if (thumb_.geom >= 0) PlaceThumb();
  ApplySnagForces(t, m->opt.timestep);
}

void SimBackend::PlaceThumb() {
  const double s = ThumbTuck();
  if (s == thumb_.placed) return;  // only while it moves: the pose is model data, set once
  thumb_.placed = s;
  mjModel* m = model_.get();
  const Eigen::Vector3d p = thumb_.out_pos + s * (thumb_.tucked_pos - thumb_.out_pos);
  const Eigen::Quaterniond q = thumb_.out_quat.slerp(s, thumb_.tucked_quat);
  for (int k = 0; k < 3; ++k) m->geom_pos[3 * thumb_.geom + k] = p[k];
  m->geom_quat[4 * thumb_.geom + 0] = q.w();
  m->geom_quat[4 * thumb_.geom + 1] = q.x();
  m->geom_quat[4 * thumb_.geom + 2] = q.y();
  m->geom_quat[4 * thumb_.geom + 3] = q.z();
}

double SimBackend::ThumbTuck() const {
  if (thumb_.geom < 0) return 0.0;
  return thumb_.from +
         (thumb_.to - thumb_.from) * Ramp(time_s(), thumb_.start_s, thumb_.duration_s);
}

void SimBackend::MovePersonTowardNeutral(BodyRegion region, double fraction, double duration_s) {
  // Per region (kBodyRegions' order), the joints that move it, in kPersonJoints' order:
  // 0-2 shoulder, 3 elbow, 4 pronation, 5 wrist flexion.
  constexpr std::array<std::array<bool, 6>, kBodyRegionCount> kJointsOf{{
      {false, false, false, false, true, true},   // hand
      {false, false, false, true, true, true},    // forearm
      {false, false, false, true, false, false},  // elbow
      {false, false, true, true, false, false},   // upper arm
      {true, true, true, false, false, false},    // shoulder/torso
  }};
  const std::array<bool, 6>& moves = kJointsOf[RegionIndex(region)];
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  const double ramp_s = std::isfinite(duration_s) ? std::max(duration_s, 1e-3) : 1.0;
  if (region == BodyRegion::kHand && thumb_.geom >= 0 && f > 0.0) {
    // A thumb is tucked in or not: the whole way, whatever share the limb's joints go.
    thumb_.from = ThumbTuck();
    thumb_.to = 1.0;
    thumb_.start_s = time_s();
    thumb_.duration_s = ramp_s;
  }
  for (int i = 0; i < 6; ++i) {
    if (!moves[i] || neutral_rad_[i] == 0.0 || num_moves_ >= kMaxPersonMoves) continue;
    // What earlier moves already did is not done again.
    const double done = PersonMoves()[i];
    moves_[num_moves_++] = {i, f * (neutral_rad_[i] - done), time_s(), ramp_s};
  }
}

std::array<double, 6> SimBackend::PersonMoves() const {
  std::array<double, 6> out{};
  for (int k = 0; k < num_moves_; ++k) out[moves_[k].joint] += moves_[k].amplitude_rad;
  return out;
}

// tau_ext = constraint forces on the arm's joints without its joint-limit forces (the real
// robot's residual sees the environment, not its own end stops); F = pinv(J^T) tau_ext at the
// TCP, base frame, acting on the robot. Called between mj_step2 and mj_step1, where the
// constraint rows, their forces and the kinematics belong to the same state.
void SimBackend::ComputeExternalWrench() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  Eigen::Matrix<double, 7, 1> tau;
  // A snag anchored on a link pulls on the robot as the environment does: its residual sees it.
  for (int j = 0; j < 7; ++j) {
    tau[j] = d->qfrc_constraint[arm_dof_[j]] + snag_qfrc_[arm_dof_[j]];
  }
  for (int i = 0; i < d->nefc; ++i) {
    if (d->efc_type[i] != mjCNSTR_LIMIT_JOINT) continue;
    const int dof = m->jnt_dofadr[d->efc_id[i]];
    for (int j = 0; j < 7; ++j) {
      if (dof != arm_dof_[j]) continue;
      double jij = 0.0;  // the row's Jacobian entry for this dof (+-1)
      if (mj_isSparse(m)) {
        for (int k = 0; k < d->efc_J_rownnz[i]; ++k) {
          if (d->efc_J_colind[d->efc_J_rowadr[i] + k] == dof)
            jij = d->efc_J[d->efc_J_rowadr[i] + k];
        }
      } else {
        jij = d->efc_J[i * m->nv + dof];
      }
      tau[j] -= jij * d->efc_force[i];
    }
  }
  mj_jacSite(m, d, jacp_.data(), jacr_.data(), tcp_site_);
  Eigen::Matrix<double, 6, 7> jac;
  for (int j = 0; j < 7; ++j) {
    for (int r = 0; r < 3; ++r) {
      jac(r, j) = jacp_[r * m->nv + arm_dof_[j]];
      jac(3 + r, j) = jacr_[r * m->nv + arm_dof_[j]];
    }
  }
  const Eigen::Matrix<double, 6, 6> jjt =
      jac * jac.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 6, 1> f = jjt.ldlt().solve(jac * tau);
  for (int i = 0; i < 6; ++i) true_wrench_[i] = f[i];
  for (int j = 0; j < 7; ++j) tau_ext_[j] = tau[j];
}

// Between mj_step2 and mj_step1, like the wrench: the contacts, their forces and the snag pulls
// of the step just taken.
void SimBackend::MeasurePersonForces() {
  const mjData* d = data_.get();
  person_forces_.Clear();
  person_forces_.AddContacts(model_.get(), d);
  for (const SnagRuntime& s : snags_) {
    if (s.status.active && s.anchor_body > 0 && !s.on_robot) {
      person_forces_.AddForce(d, s.anchor_body, s.anchor_force, s.anchor_point);
    }
  }
  person_forces_.Finish();
}

void SimBackend::FillState() {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  state_.time_s = time_s();
  for (int j = 0; j < 7; ++j) {
    const int dof = arm_dof_[j];
    state_.q[j] = d->qpos[arm_qpos_[j]];
    state_.dq[j] = d->qvel[dof];
    const double gravity = config_.robot.gravity_compensation ? -GravityTorque(dof) : 0.0;
    state_.tau_J[j] = d->actuator_force[arm_act_[j]] + gravity;
    // qfrc_bias = C(q, dq) dq + g(q), with g(q) = -(generalised gravity force)
    state_.coriolis[j] = d->qfrc_bias[dof] + GravityTorque(dof);
  }
  const double alpha =
      config_.force_sensor.cutoff_hz > 0
          ? ControlPeriod() / (ControlPeriod() + 1.0 / (2 * M_PI * config_.force_sensor.cutoff_hz))
          : 1.0;
  for (int j = 0; j < 7; ++j) {
    state_.tau_ext_hat_filtered[j] += alpha * (tau_ext_[j] - state_.tau_ext_hat_filtered[j]);
  }
  const mjtNum* p = d->site_xpos + 3 * tcp_site_;
  const mjtNum* r = d->site_xmat + 9 * tcp_site_;  // row-major
  Transform t{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) t[4 * col + row] = r[3 * row + col];
    t[12 + row] = p[row];
  }
  t[15] = 1.0;
  state_.O_T_EE = t;
  state_.O_F_ext_hat_K = sensor_.output();
  state_.gripper_width_m = 2.0 * d->qpos[finger_qpos_];
  state_.gripper_grasped = m->eq_active[weld_] != 0;
  state_.robot_mode = estop_     ? RobotMode::kUserStopped
                      : running_ ? RobotMode::kMove
                                 : RobotMode::kIdle;
  state_.control_command_success_rate = 1.0;
}

BackendStatus SimBackend::Read(ArmState* state) {
  if (!configured_) {
    last_error_ = "sim: Read before Configure";
    return BackendStatus::kFault;
  }
  *state = state_;
  if (!last_error_.empty()) return BackendStatus::kFault;
  return (estop_ || !running_) ? BackendStatus::kStopped : BackendStatus::kOk;
}

BackendStatus SimBackend::Write(const ArmCommand& command) {
  if (!configured_) {
    last_error_ = "sim: Write before Configure";
    return BackendStatus::kFault;
  }
  if (!last_error_.empty()) return BackendStatus::kFault;
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const bool moving = running_ && !estop_;
  if (moving) {
    for (int j = 0; j < 7; ++j) {
      if (!std::isfinite(command.tau_J_d[j])) {
        last_error_ = "sim: non-finite torque command on joint " + std::to_string(j + 1);
        return BackendStatus::kFault;
      }
      d->ctrl[arm_act_[j]] = command.tau_J_d[j];  // ctrlrange clamps to the Panda's limits
    }
    if (command.gripper != last_gripper_) {
      if (command.gripper == GripperAction::kGrasp) {
        SetGripperTarget(config_.gripper.closed_width_m);
        if ((CuffPosition() - TcpPosition()).norm() <= config_.gripper.capture_radius_m &&
            m->eq_active[weld_] == 0) {
          // Hold the cuff where it is now: the weld's reference becomes the current offset.
          const Eigen::Map<const Eigen::Vector3d> ph(d->xpos + 3 * hand_body_);
          const Eigen::Quaterniond qh(d->xquat[4 * hand_body_], d->xquat[4 * hand_body_ + 1],
                                      d->xquat[4 * hand_body_ + 2], d->xquat[4 * hand_body_ + 3]);
          const int rb = ring_body_[0];
          const Eigen::Map<const Eigen::Vector3d> pr(d->xpos + 3 * rb);
          const Eigen::Quaterniond qr(d->xquat[4 * rb], d->xquat[4 * rb + 1], d->xquat[4 * rb + 2],
                                      d->xquat[4 * rb + 3]);
          const Eigen::Vector3d rel_p = qh.conjugate() * (pr - ph);
          const Eigen::Quaterniond rel_q = qh.conjugate() * qr;
          mjtNum* data = m->eq_data + mjNEQDATA * weld_;
          data[0] = data[1] = data[2] = 0.0;
          data[3] = rel_p.x();
          data[4] = rel_p.y();
          data[5] = rel_p.z();
          data[6] = rel_q.w();
          data[7] = rel_q.x();
          data[8] = rel_q.y();
          data[9] = rel_q.z();
          m->eq_active[weld_] = 1;
        }
      } else if (command.gripper == GripperAction::kOpen) {
        SetGripperTarget(config_.gripper.open_width_m);
        m->eq_active[weld_] = 0;
      }
      last_gripper_ = command.gripper;
    }
  }
  for (int k = 0; k < steps_per_tick_; ++k) {
    ApplyForces(d->time);
    mj_step2(m, d);
    if (k == steps_per_tick_ - 1) {
      ComputeExternalWrench();
      MeasurePersonForces();
    }
    mj_step1(m, d);
  }
  if (d->warning[mjWARN_BADQACC].number != bad_qacc_warnings_ ||
      d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0) {
    bad_qacc_warnings_ = d->warning[mjWARN_BADQACC].number;
    last_error_ = "sim: the physics diverged (MuJoCo reset the state)";
    return BackendStatus::kFault;
  }
  UpdateSnags(ControlPeriod());
  sensor_.Update(true_wrench_, ControlPeriod());
  pose_.Capture(time_s(), TrueKeypoints());
  FillState();
  if (command.motion_finished && running_) Stop();
  return (estop_ || !running_) ? BackendStatus::kStopped : BackendStatus::kOk;
}

}  // namespace rad::sim
