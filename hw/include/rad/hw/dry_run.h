// The dry run: everything that can be checked before the real arm moves. Configuration (the
// controller's own rules), thresholds (force bands below the robot's reflex thresholds with a
// margin, the reflex below injury limits, joint-torque thresholds that a hazardous force cannot
// trip), the person's keypoints, and the reachability of every point of the path for that pose:
// an inverse-kinematics solve within the joint limits at the waypoints, along the segments and at
// the safe poses of an abort.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "rad/controller/controller_config.h"
#include "rad/controller/kinematics.h"
#include "rad/controller/person_pose.h"
#include "rad/hw/franka_config.h"
#include "rad/hw/realtime_loop.h"

namespace rad::hw {

struct IkOptions {
  int max_iterations = 300;
  double damping = 0.05;  // damped least squares lambda [m, rad]
  double position_tolerance_m = 1e-3;
  double orientation_tolerance_rad = 1e-2;
  double orientation_weight = 0.5;  // [m/rad]: how much a radian of error counts against a metre
  double max_step_rad = 0.2;        // per iteration, per joint [rad]
  double limit_margin_rad = 0.02;   // solutions stay this far inside the joint limits [rad]
};

struct IkResult {
  Vector7d q = Vector7d::Zero();  // [rad], always within the limits less the margin
  bool converged = false;
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  int iterations = 0;
};

// Damped-least-squares IK for the tip pose `target` from `seed`, with the joints clamped inside
// the limits at every step and a weak pull toward the seed in the null space.
IkResult SolveIk(const PandaKinematics& kinematics, const Eigen::Isometry3d& target,
                 const Vector7d& seed, const IkOptions& options = {});

struct DryRunCheck {
  std::string name;
  bool ok = true;
  std::string detail;  // what was compared, with figures and units
};

// One point the arm would be commanded to.
struct PathPoint {
  std::string label;  // "HAND", "LWRS", "LWRS->LELB 40%", "safe after LELB", "home"
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // tip position [m]
  IkResult ik;
  double limit_margin_rad = 0.0;  // smallest distance of any joint to its limit [rad]
  int closest_joint = -1;         // 1-based joint with that margin
  // Largest ratio, over the joints, of the torque a hazardous force (+ margin) can load it with
  // in the worst direction to the joint's reflex threshold; >= 1 means the reflex fires first.
  double torque_ratio = 0.0;
  int torque_joint = -1;  // 1-based joint with that ratio
  bool reachable = false;
};

struct DryRunReport {
  std::vector<DryRunCheck> checks;
  std::vector<PathPoint> points;
  [[nodiscard]] bool ok() const;
};

struct DryRunInput {
  ControllerConfig controller;
  FrankaOptions robot;
  LoopOptions loop;
  PersonPose pose;
  double segment_step_m = 0.02;  // spacing of the checked points along each segment [m]
};

// Runs every check; never throws for bad input (a failing check says why).
DryRunReport DryRun(const DryRunInput& input, const PandaKinematics& kinematics);
// A readable report: one line per check, then a table of the path points.
std::string FormatReport(const DryRunReport& report);

}  // namespace rad::hw
