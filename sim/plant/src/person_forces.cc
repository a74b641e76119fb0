#include "rad/sim/person_forces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

namespace rad::sim {
namespace {

bool StartsWith(const char* name, std::string_view prefix) {
  return name != nullptr && std::string_view(name).substr(0, prefix.size()) == prefix;
}

// Velocity of the point `p` (world) moving with `body` [m/s], from the last forward pass.
Eigen::Vector3d PointVelocity(const mjModel* m, const mjData* d, int body,
                              const Eigen::Vector3d& p) {
  mjtNum v[6];  // rotation then translation at the body's origin, world frame
  mj_objectVelocity(m, d, mjOBJ_BODY, body, v, 0);
  const Eigen::Vector3d omega(v[0], v[1], v[2]);
  const Eigen::Vector3d origin(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  return Eigen::Vector3d(v[3], v[4], v[5]) + omega.cross(p - origin);
}

}  // namespace

void PersonForceMeter::Configure(const mjModel* m, int elbow_site) {
  elbow_site_ = elbow_site;
  body_region_.assign(m->nbody, -1);
  elbow_zone_.assign(m->nbody, 0);
  toucher_.assign(m->nbody, 0);
  for (const PersonBodyRegion& e : kPersonBodies) {
    const int id = mj_name2id(m, mjOBJ_BODY, std::string(e.body).c_str());
    if (id < 0) continue;
    body_region_[id] = RegionIndex(e.region);
    elbow_zone_[id] = e.elbow_zone ? 1 : 0;
  }
  // Bodies are numbered parents first: a body not in the table takes its parent's region.
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    toucher_[b] = StartsWith(name, kSleeveBodyPrefix) || StartsWith(name, kRobotBodyPrefix);
    bool listed = false;
    for (const PersonBodyRegion& e : kPersonBodies) listed |= name != nullptr && e.body == name;
    const int parent = m->body_parentid[b];
    if (!listed && body_region_[b] < 0 && !toucher_[b] && parent > 0) {
      body_region_[b] = body_region_[parent];
    }
  }
  Clear();
}

void PersonForceMeter::Clear() {
  sliding_speed_mps_ = 0.0;
  for (auto& v : vectors_) v.setZero();
  magnitudes_.fill(0.0);
  contacts_.fill(0);
}

int PersonForceMeter::RegionOf(const mjData* d, int body, const Eigen::Vector3d& point) const {
  if (body < 0 || body >= static_cast<int>(body_region_.size())) return -1;
  const int region = body_region_[body];
  if (region < 0 || !elbow_zone_[body] || elbow_site_ < 0) return region;
  // Arm bodies run along their local x (scene_builder): the distance along the arm.
  const Eigen::Map<const Eigen::Vector3d> elbow(d->site_xpos + 3 * elbow_site_);
  const Eigen::Vector3d axis(d->xmat[9 * body], d->xmat[9 * body + 3], d->xmat[9 * body + 6]);
  if (std::abs((point - elbow).dot(axis)) < kElbowZoneM) return RegionIndex(BodyRegion::kElbow);
  return region;
}

void PersonForceMeter::AddContacts(const mjModel* m, const mjData* d) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.efc_address < 0) continue;  // excluded or beyond the margin: no force
    const int b1 = m->geom_bodyid[c.geom1];
    const int b2 = m->geom_bodyid[c.geom2];
    int person = -1;
    double sign = 0.0;  // the contact force acts from geom1 on geom2 along the frame
    if (body_region_[b2] >= 0 && toucher_[b1]) {
      person = b2;
      sign = 1.0;
    } else if (body_region_[b1] >= 0 && toucher_[b2]) {
      person = b1;
      sign = -1.0;
    }
    if (person < 0) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
    const Eigen::Vector3d f =
        sign * (frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]));
    const Eigen::Vector3d p(c.pos[0], c.pos[1], c.pos[2]);
    const int region = RegionOf(d, person, p);
    vectors_[region] += f;
    ++contacts_[region];
    // How fast the toucher slides over the skin here: the two bodies' velocities at the contact
    // point, the part across the contact normal (the frame's first row).
    const int toucher = person == b1 ? b2 : b1;
    const Eigen::Vector3d slip = PointVelocity(m, d, toucher, p) - PointVelocity(m, d, person, p);
    const Eigen::Vector3d normal(c.frame[0], c.frame[1], c.frame[2]);
    sliding_speed_mps_ = std::max(sliding_speed_mps_, (slip - slip.dot(normal) * normal).norm());
  }
}

void PersonForceMeter::AddForce(const mjData* d, int body, const Eigen::Vector3d& force_n,
                                const Eigen::Vector3d& point) {
  const int region = RegionOf(d, body, point);
  if (region >= 0) vectors_[region] += force_n;
}

void PersonForceMeter::Finish() {
  for (int r = 0; r < kBodyRegionCount; ++r) magnitudes_[r] = vectors_[r].norm();
}

}  // namespace rad::sim
