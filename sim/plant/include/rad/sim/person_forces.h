// The force on the person per body region (rad/common/body_regions.h): every contact between a
// person body and the sleeve or the robot, from mj_contactForce, plus the snag reactions acting
// on the limb, summed as a force vector per region. Which body is which region is one table
// (kPersonBodies); a body not in it takes its parent's region, so added hand or finger bodies
// count as the hand. Contacts on the upper arm or forearm within kElbowZoneM of the elbow joint,
// along the arm, count as the elbow.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "rad/common/body_regions.h"

namespace rad::sim {

struct PersonBodyRegion {
  std::string_view body;  // MJCF body name
  BodyRegion region;
  bool elbow_zone;  // contacts near the elbow joint count as the elbow
};
inline constexpr std::array<PersonBodyRegion, 5> kPersonBodies{{
    {"person_torso", BodyRegion::kShoulderTorso, false},
    {"person_upper_arm", BodyRegion::kUpperArm, true},
    {"person_forearm", BodyRegion::kForearm, true},
    {"person_wrist", BodyRegion::kForearm, false},  // lower arms and wrists share a limit
    {"person_hand", BodyRegion::kHand, false},
}};
// Along the arm from the elbow joint, contacts closer than this are on the elbow [m].
inline constexpr double kElbowZoneM = 0.05;
// Bodies whose contacts with the person count: the garment's and the robot's (name prefixes).
inline constexpr std::string_view kSleeveBodyPrefix = "sleeve";
inline constexpr std::string_view kRobotBodyPrefix = "panda";

class PersonForceMeter {
 public:
  // Looks the bodies up in `m`; `elbow_site` is the elbow joint's site (-1: no elbow zone).
  // Allocates; everything after it does not.
  void Configure(const mjModel* m, int elbow_site);
  // Starts a new sum.
  void Clear();
  // Adds every active contact between a person body and a sleeve or robot geom in `d`.
  void AddContacts(const mjModel* m, const mjData* d);
  // Adds `force_n` acting on `body` at world point `point` (a snag's reaction); no-op for a body
  // that is not the person's.
  void AddForce(const mjData* d, int body, const Eigen::Vector3d& force_n,
                const Eigen::Vector3d& point);
  // Sets the magnitudes from the vectors (after the additions).
  void Finish();

  // Region of a body, -1 when it is not the person's.
  [[nodiscard]] int RegionOf(const mjData* d, int body, const Eigen::Vector3d& point) const;
  [[nodiscard]] const std::array<Eigen::Vector3d, kBodyRegionCount>& vectors() const {
    return vectors_;
  }
  // Magnitude of each region's force [N].
  [[nodiscard]] const RegionForces& magnitudes() const { return magnitudes_; }
  // The fastest a sleeve or robot geom slid over the skin at a contact of the last sum, across
  // the contact normal [m/s]; 0 without contacts.
  [[nodiscard]] double sliding_speed_mps() const { return sliding_speed_mps_; }
  // Number of contacts counted in the last sum, per region.
  [[nodiscard]] const std::array<int, kBodyRegionCount>& contacts() const { return contacts_; }

 private:
  std::vector<int> body_region_;          // per body: region index, -1 not the person
  std::vector<std::uint8_t> elbow_zone_;  // per body
  std::vector<std::uint8_t> toucher_;     // per body: a sleeve or robot body
  int elbow_site_ = -1;
  std::array<Eigen::Vector3d, kBodyRegionCount> vectors_{};
  RegionForces magnitudes_{};
  std::array<int, kBodyRegionCount> contacts_{};
  double sliding_speed_mps_ = 0.0;
};

}  // namespace rad::sim
