// The person's pose on the real arm, where no camera is wired in: keypoints measured once (tape
// measure or a one-off camera capture) and read from YAML. The schema is in hw/README.md:
//   hand: [x, y, z]       # middle of the hand [m], robot base frame
//   wrist: [x, y, z]      # LWRS [m]
//   elbow: [x, y, z]      # LELB [m]
//   shoulder: [x, y, z]   # LSHO [m]
#pragma once

#include <string>

#include "rad/common/yaml_reader.h"
#include "rad/controller/person_pose.h"

namespace rad::hw {

// Reads the four keypoints (all required, unknown keys rejected). @throws ConfigError.
PersonPose ParsePersonPose(YamlMap& map);
// @throws ConfigError naming file:line:column.
PersonPose LoadPersonPose(const std::string& path);

// A pose that never changes, stamped with the time it is asked for (always fresh).
class FixedPoseSource final : public PoseSource {
 public:
  explicit FixedPoseSource(const PersonPose& pose) : pose_(pose) { pose_.valid = true; }
  PersonPose Latest(double time_s) override {
    pose_.stamp_s = time_s;
    return pose_;
  }

 private:
  PersonPose pose_;
};

}  // namespace rad::hw
