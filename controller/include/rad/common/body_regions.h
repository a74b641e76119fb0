// The regions of the person's body the force on the person is reported for, and the ISO/TS 15066
// quasi-static contact force limit of each. The simulator sums the forces per region, the
// summaries compare them with the limits; both read this one table.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace rad {

enum class BodyRegion : std::uint8_t { kHand, kForearm, kElbow, kUpperArm, kShoulderTorso };
inline constexpr int kBodyRegionCount = 5;

struct BodyRegionInfo {
  BodyRegion region;
  std::string_view name;        // in column and figure names (person_<name>_force_n)
  double quasi_static_limit_n;  // ISO/TS 15066:2016 Table A.2, quasi-static contact [N]
};

// ISO/TS 15066:2016 Annex A, Table A.2 (quasi-static; transient contact allows twice these):
// hands and fingers 140 N, lower arms and wrists 160 N, upper arms and elbows 150 N, chest
// 140 N (the shoulder/torso region takes the chest's, the lowest of the trunk's).
inline constexpr std::array<BodyRegionInfo, kBodyRegionCount> kBodyRegions{{
    {BodyRegion::kHand, "hand", 140.0},
    {BodyRegion::kForearm, "forearm", 160.0},
    {BodyRegion::kElbow, "elbow", 150.0},
    {BodyRegion::kUpperArm, "upper_arm", 150.0},
    {BodyRegion::kShoulderTorso, "shoulder_torso", 140.0},
}};

// A force magnitude per region, in kBodyRegions' order [N].
using RegionForces = std::array<double, kBodyRegionCount>;

[[nodiscard]] constexpr int RegionIndex(BodyRegion r) { return static_cast<int>(r); }

// The load on the whole arm: the regions' magnitudes summed [N].
[[nodiscard]] constexpr double TotalForce(const RegionForces& forces) {
  double sum = 0.0;
  for (double f : forces) sum += f;
  return sum;
}

}  // namespace rad
