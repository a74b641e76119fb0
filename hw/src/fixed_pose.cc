#include "rad/hw/fixed_pose.h"

#include <vector>

namespace rad::hw {
namespace {

Eigen::Vector3d Point(YamlMap& map, const std::string& key) {
  map.Required(key);
  const std::vector<double> v = map.Doubles(key, {}, 3, -3.0, 3.0);
  return {v[0], v[1], v[2]};
}

}  // namespace

PersonPose ParsePersonPose(YamlMap& map) {
  PersonPose p;
  p.hand = Point(map, "hand");
  p.wrist = Point(map, "wrist");
  p.elbow = Point(map, "elbow");
  p.shoulder = Point(map, "shoulder");
  map.Finish();
  p.valid = true;
  p.stamp_s = 0.0;
  return p;
}

PersonPose LoadPersonPose(const std::string& path) {
  YAML::Node root = LoadYamlFile(path);
  YamlMap map(root, path);
  return ParsePersonPose(map);
}

}  // namespace rad::hw
