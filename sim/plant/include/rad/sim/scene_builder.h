// Assembles the whole dressing scene (Panda, seated person in a posture, chair, sleeve, snag
// anchors) as one MJCF document, and loads it into MuJoCo.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "rad/sim/sim_config.h"

namespace rad::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Where the movable parts start, computed from a first load of the scene (robot IK on the hand,
// sleeve around the hand). Baked into the second build as body poses, weld pose and keyframe.
struct ScenePlacement {
  bool valid = false;
  std::array<double, 7> robot_q{};     // start joint angles [rad]
  std::array<double, 3> sleeve_pos{};  // ring 0 centre, base frame [m]
  std::array<double, 4> sleeve_quat{1, 0, 0, 0};
  std::array<double, 7> weld_relpose{0, 0, 0, 1, 0, 0, 0};  // ring 0 in the hand frame
};

// Names the backend looks up.
inline constexpr const char* kTcpSite = "panda_hand_tcp";
inline constexpr const char* kHandBody = "panda_hand";
inline constexpr const char* kGraspWeld = "sleeve_grasp";
inline constexpr const char* kCuffSite = "sleeve_cuff";        // top of the held opening
inline constexpr const char* kSleeveSkin = "sleeve_skin";      // the cloth drawn over the rings
inline constexpr const char* kSleeveRgba = "0.2 0.35 0.75 1";  // denim blue, RGBA in [0, 1]

// The scene as MJCF text. @throws ConfigError when the Panda model file cannot be read or lacks
// a section. Without a valid placement the sleeve and robot sit at rough default poses.
std::string BuildSceneXml(const SimConfig& config, const Posture& posture,
                          const ScenePlacement& placement);

// Compiles MJCF text (through an in-memory file). @throws ConfigError with MuJoCo's message,
// which names the line.
ModelPtr LoadModelFromXml(const std::string& xml, const std::string& source_name);

// The posture named in the config, from its posture library. @throws ConfigError.
Posture ResolvePosture(const SimConfig& config);

// Both passes: build, load, place robot and sleeve, build again. Returns the final XML and
// model. `placement` receives the computed start placement.
std::string AssembleScene(const SimConfig& config, const Posture& posture,
                          ScenePlacement* placement, ModelPtr* model);

// The shaped hand's thumb (tube sleeve, not a fist) as its capsule's end points in the hand's
// frame (x from the wrist to the fingertips, the palm facing -y, the thumb on +z) [m]: pointing
// a little out past the hand's edge, or tucked in along the palm.
struct ThumbCapsule {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // base, near the wrist
  Eigen::Vector3d to = Eigen::Vector3d::Zero();    // tip
};
ThumbCapsule HandThumb(const PersonConfig& p, bool tucked);

// Ground-truth left-arm keypoints of the person, base frame [m].
struct Keypoints {
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  Eigen::Vector3d elbow = Eigen::Vector3d::Zero();
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();
};
// Reads the keypoint sites (kinematics of `d` must be current). @throws ConfigError if absent.
Keypoints ReadKeypoints(const mjModel* m, const mjData* d);

// TCP orientation for dressing: z pointing down, y along the horizontal part of `path_dir`
// (so the fingers close across the sleeve's edge), x = y cross z.
Eigen::Matrix3d GripperDownOrientation(const Eigen::Vector3d& path_dir);

struct IkResult {
  bool converged = false;
  std::array<double, 7> q{};
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
};
// Damped least squares on the model's TCP site, within joint limits, starting at `seed`.
// Uses `scratch` (its qpos is overwritten; only the arm's joints are moved).
IkResult SolveTcpIk(const mjModel* m, mjData* scratch, const Eigen::Vector3d& position,
                    const Eigen::Matrix3d& orientation, const std::array<double, 7>& seed);

}  // namespace rad::sim
