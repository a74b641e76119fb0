// The person's left-arm keypoints as a pose camera (a ZED in the study) reports them.
#pragma once

#include <Eigen/Core>

namespace rad {

// Keypoints of the dressed (left) arm, base frame of the robot [m].
struct PersonPose {
  double stamp_s = -1.0;              // capture time [s] on the backend clock; < 0: never seen
  bool valid = false;                 // false while the camera has lost the person
  Eigen::Vector3d hand{0, 0, 0};      // middle of the hand (fingertips side of the wrist) [m]
  Eigen::Vector3d wrist{0, 0, 0};     // LWRS [m]
  Eigen::Vector3d elbow{0, 0, 0};     // LELB [m]
  Eigen::Vector3d shoulder{0, 0, 0};  // LSHO [m]
};

// Where the person's pose comes from: a simulated camera, or a fixed pose on the real arm.
class PoseSource {
 public:
  PoseSource() = default;
  PoseSource(const PoseSource&) = delete;
  PoseSource& operator=(const PoseSource&) = delete;
  virtual ~PoseSource() = default;
  // The newest observation available at `time_s` [s]. Allocation-free.
  virtual PersonPose Latest(double time_s) = 0;
};

}  // namespace rad
