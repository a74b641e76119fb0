// Start placement of the robot and the sleeve: inverse kinematics of the TCP onto the hand, then
// ring 0 around the hand with its cuff between the fingers.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rad/common/config_error.h"
#include "rad/sim/scene_builder.h"

namespace rad::sim {
namespace {

int Id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ConfigError("scene", 0, 0, "the scene lacks '" + name + "'");
  return id;
}

Eigen::Vector3d SitePos(const mjModel* m, const mjData* d, const char* name) {
  const int id = Id(m, mjOBJ_SITE, name);
  return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * id);
}

}  // namespace

Keypoints ReadKeypoints(const mjModel* m, const mjData* d) {
  Keypoints k;
  k.hand = SitePos(m, d, "person_lhand");
  k.wrist = SitePos(m, d, "person_lwrs");
  k.elbow = SitePos(m, d, "person_lelb");
  k.shoulder = SitePos(m, d, "person_lsho");
  return k;
}

Eigen::Matrix3d GripperDownOrientation(const Eigen::Vector3d& path_dir) {
  Eigen::Vector3d y(path_dir.x(), path_dir.y(), 0.0);
  if (y.norm() < 1e-9) y = Eigen::Vector3d::UnitY();
  y.normalize();
  const Eigen::Vector3d z(0, 0, -1);
  Eigen::Matrix3d r;
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

namespace {

IkResult SolveFromSeed(const mjModel* m, mjData* d, const Eigen::Vector3d& position,
                       const Eigen::Matrix3d& orientation, const std::array<double, 7>& seed) {
  int qadr[7];
  int dadr[7];
  for (int j = 0; j < 7; ++j) {
    const int jid = Id(m, mjOBJ_JOINT, "panda_joint" + std::to_string(j + 1));
    qadr[j] = m->jnt_qposadr[jid];
    dadr[j] = m->jnt_dofadr[jid];
  }
  const int site = Id(m, mjOBJ_SITE, kTcpSite);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  Eigen::Matrix<double, 7, 1> q, q_seed;
  for (int j = 0; j < 7; ++j) q_seed[j] = seed[j];
  q = q_seed;
  IkResult out;
  for (int iter = 0; iter < 1000; ++iter) {
    for (int j = 0; j < 7; ++j) d->qpos[qadr[j]] = q[j];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
    const Eigen::Matrix3d r =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = position - p;
    e.tail<3>() = 0.5 * (r.col(0).cross(orientation.col(0)) + r.col(1).cross(orientation.col(1)) +
                         r.col(2).cross(orientation.col(2)));
    out.position_error_m = e.head<3>().norm();
    out.orientation_error_rad = Eigen::AngleAxisd(orientation * r.transpose()).angle();
    if (out.position_error_m < 1e-6 && out.orientation_error_rad < 1e-6) {
      out.converged = true;
      break;
    }
    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    Eigen::Matrix<double, 6, 7> jac;
    for (int j = 0; j < 7; ++j) {
      for (int r3 = 0; r3 < 3; ++r3) {
        jac(r3, j) = jacp[r3 * m->nv + dadr[j]];
        jac(3 + r3, j) = jacr[r3 * m->nv + dadr[j]];
      }
    }
    const Eigen::Matrix<double, 6, 6> jjt =
        jac * jac.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 7, 6> pinv = jac.transpose() * jjt.inverse();
    Eigen::Matrix<double, 7, 1> dq = pinv * e;
    dq += (Eigen::Matrix<double, 7, 7>::Identity() - pinv * jac) * (0.05 * (q_seed - q));
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > 0.2) dq *= 0.2 / step;
    q += dq;
    for (int j = 0; j < 7; ++j) {
      const int jid = m->dof_jntid[dadr[j]];
      q[j] = std::clamp(q[j], m->jnt_range[2 * jid] + 1e-3, m->jnt_range[2 * jid + 1] - 1e-3);
    }
  }
  for (int j = 0; j < 7; ++j) out.q[j] = q[j];
  return out;
}

}  // namespace

// The given seed first, then a few spread-out postures; the best solution wins.
IkResult SolveTcpIk(const mjModel* m, mjData* d, const Eigen::Vector3d& position,
                    const Eigen::Matrix3d& orientation, const std::array<double, 7>& seed) {
  IkResult best = SolveFromSeed(m, d, position, orientation, seed);
  const std::array<std::array<double, 7>, 4> others{{
      {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785},
      {-0.6, -0.3, 0.0, -2.0, 0.0, 1.8, 0.785},
      {0.6, -0.3, 0.0, -2.0, 0.0, 1.8, 0.785},
      {0.0, 0.3, 0.0, -1.6, 0.0, 1.9, 0.785},
  }};
  for (const auto& s : others) {
    if (best.converged) break;
    const IkResult r = SolveFromSeed(m, d, position, orientation, s);
    if (r.position_error_m + 0.1 * r.orientation_error_rad <
        best.position_error_m + 0.1 * best.orientation_error_rad) {
      best = r;
    }
  }
  return best;
}

std::string AssembleScene(const SimConfig& config, const Posture& posture,
                          ScenePlacement* placement, ModelPtr* model) {
  ScenePlacement place;
  std::string xml = BuildSceneXml(config, posture, place);
  ModelPtr first = LoadModelFromXml(xml, "scene (first pass)");
  DataPtr d(mj_makeData(first.get()));
  mj_kinematics(first.get(), d.get());
  const Keypoints k = ReadKeypoints(first.get(), d.get());
  const Eigen::Vector3d dir = (k.shoulder - k.hand).normalized();
  const Eigen::Vector3d offset(config.cuff_offset_m[0], config.cuff_offset_m[1],
                               config.cuff_offset_m[2]);
  const Eigen::Matrix3d r_tcp = GripperDownOrientation(dir);
  if (config.robot.start_at_hand) {
    const IkResult ik =
        SolveTcpIk(first.get(), d.get(), k.hand + offset, r_tcp, config.robot.seed_q_rad);
    if (ik.position_error_m > 1e-3 || ik.orientation_error_rad > 1e-2) {
      throw ConfigError("scene", 0, 0,
                        "the robot cannot reach the hand of posture '" + posture.name +
                            "' with the gripper down (error " +
                            std::to_string(ik.position_error_m) +
                            " m): move person.shoulder_in_base_m");
    }
    place.robot_q = ik.q;
  } else {
    place.robot_q = config.robot.seed_q_rad;
    for (int j = 0; j < 7; ++j) d->qpos[j] = place.robot_q[j];
  }
  for (int j = 0; j < 7; ++j) d->qpos[j] = place.robot_q[j];
  mj_kinematics(first.get(), d.get());
  const int tcp = mj_name2id(first.get(), mjOBJ_SITE, kTcpSite);
  const int hand = mj_name2id(first.get(), mjOBJ_BODY, kHandBody);
  const Eigen::Vector3d p_tcp = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tcp);
  // Ring frame: x along the arm toward the shoulder, z the ring's "up" (toward the gripper).
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - dir.z() * dir;
  up.normalize();
  Eigen::Matrix3d r_ring;
  r_ring.col(0) = dir;
  r_ring.col(1) = up.cross(dir);
  r_ring.col(2) = up;
  const double rc = LayoutSleeve(config.sleeve).EdgeRadius(0);
  const Eigen::Vector3d ring_pos = p_tcp - rc * up;
  const Eigen::Quaterniond q_ring(r_ring);
  place.sleeve_pos = {ring_pos.x(), ring_pos.y(), ring_pos.z()};
  place.sleeve_quat = {q_ring.w(), q_ring.x(), q_ring.y(), q_ring.z()};
  const Eigen::Vector3d p_hand = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * hand);
  const Eigen::Quaterniond q_hand(d->xquat[4 * hand], d->xquat[4 * hand + 1],
                                  d->xquat[4 * hand + 2], d->xquat[4 * hand + 3]);
  const Eigen::Vector3d rel_p = q_hand.conjugate() * (ring_pos - p_hand);
  const Eigen::Quaterniond rel_q = q_hand.conjugate() * q_ring;
  place.weld_relpose = {rel_p.x(), rel_p.y(), rel_p.z(), rel_q.w(),
                        rel_q.x(), rel_q.y(), rel_q.z()};
  place.valid = true;
  xml = BuildSceneXml(config, posture, place);
  *model = LoadModelFromXml(xml, "scene");
  if (placement != nullptr) *placement = place;
  return xml;
}

}  // namespace rad::sim
