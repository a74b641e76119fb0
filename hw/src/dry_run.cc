#include "rad/hw/dry_run.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <iomanip>
#include <sstream>
#include <utility>

#include "rad/controller/dressing_controller.h"

namespace rad::hw {
namespace {

// ISO/TS 15066 quasi-static contact limit of the most sensitive region the arm meets (hands,
// chest) [N]: a reflex set above it would not protect the person.
constexpr double kInjuryLimitN = 140.0;

std::string Fixed(double v, int digits = 2) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

Eigen::Vector3d OrientationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.axis() * aa.angle();
}

void Add(DryRunReport* r, std::string name, bool ok, std::string detail) {
  r->checks.push_back({std::move(name), ok, std::move(detail)});
}

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

IkResult SolveIk(const PandaKinematics& kin, const Eigen::Isometry3d& target, const Vector7d& seed,
                 const IkOptions& o) {
  const Vector7d lo = kin.lower_limits().array() + o.limit_margin_rad;
  const Vector7d hi = kin.upper_limits().array() - o.limit_margin_rad;
  IkResult r;
  r.q = seed.cwiseMax(lo).cwiseMin(hi);
  for (r.iterations = 0; r.iterations <= o.max_iterations; ++r.iterations) {
    Eigen::Isometry3d tip;
    Matrix67d jac;
    kin.ForwardAndJacobian(r.q, &tip, &jac);
    const Eigen::Vector3d ep = target.translation() - tip.translation();
    const Eigen::Vector3d eo = OrientationError(target.rotation(), tip.rotation());
    r.position_error_m = ep.norm();
    r.orientation_error_rad = eo.norm();
    r.converged = r.position_error_m < o.position_tolerance_m &&
                  r.orientation_error_rad < o.orientation_tolerance_rad;
    // Polish well past the tolerance so that reported errors mean something.
    if ((r.position_error_m < 0.01 * o.position_tolerance_m &&
         r.orientation_error_rad < 0.01 * o.orientation_tolerance_rad) ||
        r.iterations == o.max_iterations) {
      break;
    }
    Eigen::Matrix<double, 6, 1> e;
    e << ep, o.orientation_weight * eo;
    Matrix67d jw = jac;
    jw.bottomRows<3>() *= o.orientation_weight;
    const Eigen::Matrix<double, 6, 6> jjt =
        jw * jw.transpose() + o.damping * o.damping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 7, 6> pinv =
        jw.transpose() * jjt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
    Vector7d dq = pinv * e;
    // The seventh degree of freedom drifts toward the seed, which keeps the arm in one branch.
    const Eigen::Matrix<double, 7, 7> null = Eigen::Matrix<double, 7, 7>::Identity() - pinv * jw;
    // Faded out near the goal: with damping the projection is not exact and would hold an error.
    dq += null * (0.1 * std::min(1.0, ep.norm() / 0.01) * (seed - r.q));
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > o.max_step_rad) dq *= o.max_step_rad / biggest;
    r.q = (r.q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  return r;
}

bool DryRunReport::ok() const {
  return std::all_of(checks.begin(), checks.end(), [](const DryRunCheck& c) { return c.ok; });
}

DryRunReport DryRun(const DryRunInput& in, const PandaKinematics& kin) {
  DryRunReport report;
  const ControllerConfig& cc = in.controller;
  const CollisionBehavior& cb = in.robot.collision;

  // 1. The controller's own cross-field rules.
  bool config_ok = true;
  try {
    ValidateControllerConfig(cc, "<controller>");
    Add(&report, "controller configuration", true, "cross-field rules hold");
  } catch (const std::exception& e) {
    config_ok = false;
    Add(&report, "controller configuration", false, e.what());
  }

  // 2. Force bands against the robot's reflex.
  const double hazardous = cc.force.hazardous_n;
  const double margin = in.robot.reflex_margin_n;
  Add(&report, "force bands",
      cc.force.potential_snag_n > 0.0 && cc.force.potential_snag_n < hazardous,
      "0 < potential " + Fixed(cc.force.potential_snag_n) + " N < hazardous " + Fixed(hazardous) +
          " N");
  const double upper_force_min =
      std::min({cb.upper_force[0], cb.upper_force[1], cb.upper_force[2]});
  Add(&report, "reflex force above the hazardous threshold", hazardous + margin <= upper_force_min,
      "hazardous " + Fixed(hazardous) + " N + margin " + Fixed(margin) + " N <= smallest upper " +
          "force threshold " + Fixed(upper_force_min) +
          " N (else the robot's reflex stops the arm before the snag strategy can answer)");
  const double upper_force_max =
      std::max({cb.upper_force[0], cb.upper_force[1], cb.upper_force[2]});
  Add(&report, "reflex force below injury limits", upper_force_max <= kInjuryLimitN,
      "largest upper force threshold " + Fixed(upper_force_max) + " N <= " + Fixed(kInjuryLimitN) +
          " N (ISO/TS 15066 quasi-static limit, hands and chest)");
  bool ordered = true;
  std::string order_detail = "every lower (contact) threshold <= its upper (reflex) threshold";
  for (int i = 0; i < 7; ++i) {
    if (cb.lower_torque_nm[i] > cb.upper_torque_nm[i]) {
      ordered = false;
      order_detail = "joint " + std::to_string(i + 1) + ": lower torque " +
                     Fixed(cb.lower_torque_nm[i]) + " N m > upper " + Fixed(cb.upper_torque_nm[i]) +
                     " N m";
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (cb.lower_force[i] > cb.upper_force[i]) {
      ordered = false;
      order_detail = "force component " + std::to_string(i) + ": lower " +
                     Fixed(cb.lower_force[i]) + " > upper " + Fixed(cb.upper_force[i]);
    }
  }
  Add(&report, "contact thresholds below reflex thresholds", ordered, order_detail);

  // 3. The loop and the gripper.
  Add(&report, "control period", std::abs(in.loop.period_s - 1e-3) < 1e-9,
      "loop period " + Fixed(in.loop.period_s * 1e3, 3) + " ms (the Panda runs at 1 kHz)");
  Add(&report, "overrun rule",
      in.loop.overrun_limit >= 1 && in.loop.overrun_limit <= kMaxOverrunLimit &&
          in.loop.overrun_window_s > 0.0 && in.loop.overrun_window_s <= 1.0,
      std::to_string(in.loop.overrun_limit) + " missed deadlines within " +
          Fixed(in.loop.overrun_window_s, 3) + " s stop the run");
  const GripperOptions& g = in.robot.gripper;
  Add(&report, "gripper widths",
      !g.enabled || (g.open_width_m > g.grasp_width_m + g.epsilon_inner_m),
      "open " + Fixed(g.open_width_m * 1e3, 1) + " mm > grasp " + Fixed(g.grasp_width_m * 1e3, 1) +
          " mm + inner tolerance " + Fixed(g.epsilon_inner_m * 1e3, 1) + " mm");

  // 4. The person's keypoints.
  const PersonPose& p = in.pose;
  const bool finite = Finite(p.hand) && Finite(p.wrist) && Finite(p.elbow) && Finite(p.shoulder);
  const double hand_len = (p.hand - p.wrist).norm();
  const double forearm = (p.wrist - p.elbow).norm();
  const double upper_arm = (p.elbow - p.shoulder).norm();
  const bool plausible = finite && hand_len >= 0.03 && hand_len <= 0.30 && forearm >= 0.15 &&
                         forearm <= 0.40 && upper_arm >= 0.18 && upper_arm <= 0.45;
  Add(&report, "person keypoints", plausible,
      "hand-wrist " + Fixed(hand_len) + " m [0.03, 0.30], forearm " + Fixed(forearm) +
          " m [0.15, 0.40], upper arm " + Fixed(upper_arm) + " m [0.18, 0.45]");
  if (!config_ok || !finite) {
    Add(&report, "reachability", false, "not checked: fix the configuration and keypoints first");
    return report;
  }

  // 5. The path the controller builds from this pose, point by point.
  DressingController controller(cc, kin);
  ArmState s;
  s.q = cc.motion.q_home;
  s.O_T_EE = ToTransform(kin.Forward(ToVector(cc.motion.q_home)));
  controller.Reset(s);
  PersonPose stamped = p;
  stamped.valid = true;
  stamped.stamp_s = 0.0;
  controller.Tick(s, stamped, nullptr);  // the first pose is taken as is
  const Eigen::Isometry3d home = kin.Forward(ToVector(cc.motion.q_home));
  const Eigen::Vector3d retreat(cc.motion.safe_retreat_m[0], cc.motion.safe_retreat_m[1],
                                cc.motion.safe_retreat_m[2]);

  std::vector<std::pair<std::string, Eigen::Vector3d>> targets;
  targets.emplace_back("home", home.translation());
  Eigen::Vector3d previous = home.translation();
  for (int w = kHandAlign; w < kNumWaypoints; ++w) {
    const Eigen::Vector3d to = controller.WaypointPosition(w);
    const double len = (to - previous).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / in.segment_step_m)));
    const std::string from_name = w == kHandAlign ? "home" : WaypointName(w - 1);
    for (int k = 1; k < steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      targets.emplace_back(from_name + "->" + WaypointName(w) + " " +
                               std::to_string(static_cast<int>(std::lround(f * 100))) + "%",
                           previous + f * (to - previous));
    }
    targets.emplace_back(WaypointName(w), to);
    previous = to;
  }
  for (int w = kHandAlign; w < kNumWaypoints; ++w) {
    targets.emplace_back(std::string("safe after ") + WaypointName(w),
                         controller.WaypointPosition(w) + retreat);
  }

  Vector7d seed = ToVector(cc.motion.q_home);
  std::vector<Vector7d> waypoint_q(kNumWaypoints, seed);  // seeds of the safe poses
  int unreachable = 0;
  double worst_ratio = 0.0;
  std::string worst_ratio_at;
  double worst_margin = 1e9;
  std::string worst_margin_at;
  for (const auto& [label, position] : targets) {
    PathPoint pt;
    pt.label = label;
    pt.target = position;
    Eigen::Isometry3d goal = home;
    goal.translation() = position;
    // A safe pose is reached from the waypoint where the abort began.
    const bool is_safe = label.rfind("safe", 0) == 0;
    int safe_from = -1;
    for (int w = 0; is_safe && w < kNumWaypoints; ++w) {
      if (label == std::string("safe after ") + WaypointName(w)) safe_from = w;
    }
    pt.ik = SolveIk(kin, goal, safe_from >= 0 ? waypoint_q[safe_from] : seed);
    if (pt.ik.converged && !is_safe) seed = pt.ik.q;
    for (int w = 0; !is_safe && w < kNumWaypoints; ++w) {
      if (label == WaypointName(w)) waypoint_q[w] = pt.ik.q;
    }
    pt.limit_margin_rad = 1e9;
    for (int j = 0; j < kNumJoints; ++j) {
      const double m =
          std::min(pt.ik.q[j] - kin.lower_limits()[j], kin.upper_limits()[j] - pt.ik.q[j]);
      if (m < pt.limit_margin_rad) {
        pt.limit_margin_rad = m;
        pt.closest_joint = j + 1;
      }
    }
    const Matrix67d jac = kin.Jacobian(pt.ik.q);
    for (int j = 0; j < kNumJoints; ++j) {
      // The worst force direction loads joint j with |F| times the norm of its linear column.
      const double tau = (hazardous + margin) * jac.col(j).head<3>().norm();
      const double ratio = cb.upper_torque_nm[j] > 0.0 ? tau / cb.upper_torque_nm[j] : 1e9;
      if (ratio > pt.torque_ratio) {
        pt.torque_ratio = ratio;
        pt.torque_joint = j + 1;
      }
    }
    pt.reachable = pt.ik.converged;
    if (!pt.reachable) ++unreachable;
    if (pt.torque_ratio > worst_ratio) {
      worst_ratio = pt.torque_ratio;
      worst_ratio_at = label + " (joint " + std::to_string(pt.torque_joint) + ")";
    }
    if (pt.limit_margin_rad < worst_margin) {
      worst_margin = pt.limit_margin_rad;
      worst_margin_at = label + " (joint " + std::to_string(pt.closest_joint) + ")";
    }
    report.points.push_back(std::move(pt));
  }
  std::string first_bad;
  for (const PathPoint& pt : report.points) {
    if (!pt.reachable) {
      first_bad = pt.label + ": position error " + Fixed(pt.ik.position_error_m * 1e3, 1) +
                  " mm, orientation error " + Fixed(pt.ik.orientation_error_rad, 3) + " rad";
      break;
    }
  }
  Add(&report, "reachability", unreachable == 0,
      unreachable == 0
          ? std::to_string(report.points.size()) +
                " points reachable within the joint limits; smallest margin " +
                Fixed(worst_margin, 3) + " rad at " + worst_margin_at
          : std::to_string(unreachable) + " of " + std::to_string(report.points.size()) +
                " points unreachable, first " + first_bad);
  Add(&report, "reflex torque above the hazardous load", worst_ratio < 1.0,
      "largest (hazardous + margin) joint load / upper torque threshold " + Fixed(worst_ratio) +
          " at " + worst_ratio_at + " (must stay below 1)");
  return report;
}

std::string FormatReport(const DryRunReport& report) {
  std::ostringstream out;
  out << "Dry run: " << (report.ok() ? "every check passed" : "CHECKS FAILED") << "\n\n";
  for (const DryRunCheck& c : report.checks) {
    out << (c.ok ? "  [ok]   " : "  [FAIL] ") << c.name << ": " << c.detail << "\n";
  }
  if (!report.points.empty()) {
    out << "\n  " << std::left << std::setw(22) << "point" << std::right << std::setw(8) << "x [m]"
        << std::setw(8) << "y [m]" << std::setw(8) << "z [m]" << std::setw(11) << "err [mm]"
        << std::setw(14) << "limit [rad]" << std::setw(10) << "torque"
        << "  reachable\n";
    for (const PathPoint& p : report.points) {
      out << "  " << std::left << std::setw(22) << p.label << std::right << std::setw(8)
          << Fixed(p.target.x(), 3) << std::setw(8) << Fixed(p.target.y(), 3) << std::setw(8)
          << Fixed(p.target.z(), 3) << std::setw(11) << Fixed(p.ik.position_error_m * 1e3, 2)
          << std::setw(9) << Fixed(p.limit_margin_rad, 3) << " (j" << p.closest_joint << ")"
          << std::setw(6) << Fixed(p.torque_ratio) << " j" << p.torque_joint << "  "
          << (p.reachable ? "yes" : "NO") << "\n";
    }
    out << "\n  torque: (hazardous + margin) load on the worst joint / its reflex threshold\n";
  }
  return out.str();
}

}  // namespace rad::hw
