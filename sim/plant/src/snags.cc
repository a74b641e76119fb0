// The snags of the simulated world: their forces on the sleeve, when they catch, and how they
// come free (the person's hands, a retraction, their own breakaway tension).
#include <algorithm>
#include <cmath>

#include "rad/sim/sim_backend.h"

namespace rad::sim {
namespace {

// Added to the tension of a snag that cannot slip free by itself, so that any such snag ranks
// above every light one when choosing the one holding the fabric [N].
constexpr double kCannotSlipBonusN = 1e6;

}  // namespace

void SimBackend::ApplySnagForces(double t, double dt_s) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mju_zero(snag_qfrc_.data(), m->nv);
  for (SnagRuntime& s : snags_) {
    s.anchor_force.setZero();
    if (!s.status.active) continue;
    if (s.config.kind == SnagKind::kDirectForce) {
      const auto& prof = s.config.profile_s_n;
      const double tau = t - s.status.trigger_time_s;
      double f = 0.0;
      if (tau >= prof.front()[0] && tau <= prof.back()[0]) {
        for (std::size_t k = 1; k < prof.size(); ++k) {
          if (tau <= prof[k][0]) {
            const double w = (tau - prof[k - 1][0]) / (prof[k][0] - prof[k - 1][0]);
            f = prof[k - 1][1] + w * (prof[k][1] - prof[k - 1][1]);
            break;
          }
        }
      }
      s.status.tension_n = std::abs(f);
      mjtNum force[3] = {f * s.config.direction[0], f * s.config.direction[1],
                         f * s.config.direction[2]};
      mjtNum torque[3] = {0, 0, 0};
      mj_applyFT(m, d, force, torque, d->xpos + 3 * s.ring_body, s.ring_body, d->qfrc_applied);
      continue;
    }
    const Eigen::Vector3d pr = BodyPoint(s.ring_body, s.attach_local);
    const Eigen::Vector3d pa = BodyPoint(s.anchor_body, s.anchor_local);
    const Eigen::Vector3d delta = pr - pa;
    const double length = delta.norm();
    const double rate = (length - s.last_length_m) / dt_s;
    s.last_length_m = length;
    const double stretch = length - s.config.slack_m;
    double tension = 0.0;
    if (stretch > 0.0) {
      tension =
          std::max(0.0, s.config.stiffness_n_per_m * stretch + s.config.damping_ns_per_m * rate);
    }
    s.status.tension_n = tension;
    if (tension <= 0.0 || length < 1e-9) continue;
    const Eigen::Vector3d u = delta / length;
    mjtNum torque[3] = {0, 0, 0};
    mjtNum on_ring[3] = {-tension * u.x(), -tension * u.y(), -tension * u.z()};
    mjtNum p_ring[3] = {pr.x(), pr.y(), pr.z()};
    mj_applyFT(m, d, on_ring, torque, p_ring, s.ring_body, d->qfrc_applied);
    if (s.anchor_body > 0) {
      mjtNum on_anchor[3] = {-on_ring[0], -on_ring[1], -on_ring[2]};
      mjtNum p_anchor[3] = {pa.x(), pa.y(), pa.z()};
      mj_applyFT(m, d, on_anchor, torque, p_anchor, s.anchor_body, d->qfrc_applied);
      if (s.on_robot) {  // kept apart: qfrc_constraint does not contain applied forces
        mj_applyFT(m, d, on_anchor, torque, p_anchor, s.anchor_body, snag_qfrc_.data());
      }
      s.anchor_force = tension * u;
      s.anchor_point = pa;
    }
  }
}

void SimBackend::ActivateSnag(SnagRuntime* s) {
  mjModel* m = model_.get();
  const double t = time_s();
  s->status.active = true;
  s->status.trigger_time_s = t;
  s->help_time_s = 0.0;
  s->max_progress_taut = -1e9;
  if (s->config.anchor == SnagAnchor::kLimb) {
    // The segment under the path here: the forearm up to the elbow, then the upper arm.
    const bool before_elbow = PathProgress() * path_length_m_ < path_arc_m_[2];
    s->anchor_body = before_elbow ? person_body_[1] : person_body_[0];
  }
  if (s->config.kind == SnagKind::kFabricCaught) {
    // Caught where the ring touches the arm now: the anchor takes that point on its body.
    const Eigen::Vector3d p = BodyPoint(s->ring_body, s->attach_local);
    const mjData* d = data_.get();
    const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * s->anchor_body);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d->xmat +
                                                                           9 * s->anchor_body);
    s->anchor_local = r.transpose() * (p - x);
    s->last_length_m = 0.0;
    m->site_bodyid[s->site] = s->anchor_body;
    m->site_sameframe[s->site] = 0;  // compiled at the body's origin: it has an offset now
    for (int k = 0; k < 3; ++k) m->site_pos[3 * s->site + k] = s->anchor_local[k];
  }
}

void SimBackend::TriggerSnag(int id) {
  SnagRuntime& s = snags_.at(id);
  if (!s.status.active && !s.status.released) ActivateSnag(&s);
}

void SimBackend::ReleaseSnag(int id) {
  SnagRuntime& s = snags_.at(id);
  if (s.status.released) return;
  s.status.active = false;
  s.status.released = true;
  s.status.release_time_s = time_s();
  s.status.tension_n = 0.0;
  s.status.release_travel_m = forward_travel_m_;
}

void SimBackend::UpdateSnags(double dt_s) {
  const double t = time_s();
  const double progress = PathProgress();
  if (running_) forward_travel_m_ += std::max(0.0, progress - last_progress_) * path_length_m_;
  last_progress_ = progress;
  for (std::size_t i = 0; i < snags_.size(); ++i) {
    SnagRuntime& s = snags_[i];
    if (s.status.released) continue;
    if (!s.status.active) {
      const bool by_time = s.config.trigger_time_s >= 0.0 && t >= s.config.trigger_time_s;
      bool by_progress = false;
      if (s.config.trigger_after_previous_m >= 0.0) {
        // Counted from the previous snag's release (the first snag's: from the start).
        const SnagStatus* before = i > 0 ? &snags_[i - 1].status : nullptr;
        if (before == nullptr || before->released) {
          const double since = before == nullptr ? 0.0 : before->release_travel_m;
          by_progress = forward_travel_m_ - since >= s.config.trigger_after_previous_m;
        }
      } else {
        by_progress = s.config.trigger_progress >= 0.0 && progress >= s.config.trigger_progress;
      }
      if (running_ && (by_time || by_progress)) ActivateSnag(&s);
      continue;
    }
    s.status.peak_tension_n = std::max(s.status.peak_tension_n, s.status.tension_n);
    if (s.config.kind == SnagKind::kDirectForce) {
      if (t - s.status.trigger_time_s > s.config.profile_s_n.back()[0]) {
        ReleaseSnag(static_cast<int>(i));
      }
      continue;
    }
    if (s.config.release == SnagRelease::kPersonHelp && helping_) {
      s.help_time_s += dt_s;
      if (s.help_time_s >= s.config.fixing_time_s) ReleaseSnag(static_cast<int>(i));
      continue;
    }
    if (s.config.release == SnagRelease::kRetraction) {
      if (s.status.tension_n > 0.0) s.max_progress_taut = std::max(s.max_progress_taut, progress);
      if ((s.max_progress_taut - progress) * path_length_m_ >= s.config.retract_distance_m) {
        if (rng_.Uniform() < s.config.release_probability) {
          ReleaseSnag(static_cast<int>(i));
        } else {
          s.max_progress_taut = -1e9;  // stays caught: the next retraction draws again
        }
      }
    }
  }
  // The snag holding the fabric (the one a person frees when asked) is the tightest that cannot
  // slip free by itself, else the tightest light one; light snags slip free at their breakaway.
  holding_snag_ = -1;
  double holding_score = 0.0;
  for (std::size_t i = 0; i < snags_.size(); ++i) {
    const SnagRuntime& s = snags_[i];
    if (!s.status.active || s.status.tension_n <= 0.0) continue;
    const double breakaway = s.config.breakaway_n;
    const double score = s.status.tension_n + (breakaway > 0.0 ? 0.0 : kCannotSlipBonusN);
    if (score > holding_score) {
      holding_snag_ = static_cast<int>(i);
      holding_score = score;
    }
    if (breakaway > 0.0 && s.status.tension_n >= breakaway) ReleaseSnag(static_cast<int>(i));
  }
}

}  // namespace rad::sim
