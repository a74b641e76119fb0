// The dressing path's waypoints and their names: the one table every log, table, scenario file
// and plot label uses (scripts/plot_trial.py keeps a copy of the names, pointing here).
#pragma once

#include <array>
#include <string_view>

namespace rad {

// Waypoint indices along the dressing path.
enum Waypoint : int { kHandAlign = 0, kWrist = 1, kElbow = 2, kShoulder = 3, kNumWaypoints = 4 };

// Names by index: the hand alignment point, then the keypoint names of the pose camera.
inline constexpr std::array<const char*, kNumWaypoints> kWaypointNames{"HAND", "LWRS", "LELB",
                                                                       "LSHO"};

// The name of `waypoint`, or `fallback` outside 0..3.
constexpr const char* WaypointName(int waypoint, const char* fallback = "NONE") {
  return waypoint >= 0 && waypoint < kNumWaypoints ? kWaypointNames[waypoint] : fallback;
}

// The index of the waypoint called `name`, -1 when there is none.
constexpr int WaypointIndex(std::string_view name) {
  for (int i = 0; i < kNumWaypoints; ++i) {
    if (kWaypointNames[i] == name) return i;
  }
  return -1;
}

}  // namespace rad
