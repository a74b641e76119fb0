#include "rad/controller/controller_config.h"

#include <gtest/gtest.h>

#include <fstream>

namespace rad {
namespace {

ControllerConfig Parse(const std::string& text) {
  YAML::Node root = LoadYamlString(text, "ctl.yaml");
  YamlMap map(root, "ctl.yaml");
  return ParseControllerConfig(map);
}

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerConfig, OverridesASubsetAndKeepsDefaults) {
  const ControllerConfig c =
      Parse("force:\n  potential_snag_n: 12\nsnag:\n  strategy: autonomous\n");
  EXPECT_DOUBLE_EQ(c.force.potential_snag_n, 12.0);
  EXPECT_DOUBLE_EQ(c.force.hazardous_n, 35.0);
  EXPECT_EQ(c.snag.strategy, "autonomous");
  EXPECT_DOUBLE_EQ(c.snag.recovery_timeout_s, 40.0);
}

TEST(ControllerConfig, RoundTripsThroughYaml) {
  ControllerConfig c;
  c.force.hazardous_n = 33.0;
  c.motion.cuff_offset_m = {0.01, -0.02, 0.07};
  c.snag.strategy = "hybrid";
  c.pain.enabled = false;
  YAML::Emitter out;
  out << ToYaml(c);
  const ControllerConfig back = Parse(out.c_str());
  YAML::Emitter again;
  again << ToYaml(back);
  EXPECT_EQ(std::string(out.c_str()), std::string(again.c_str()));
  EXPECT_DOUBLE_EQ(back.force.hazardous_n, 33.0);
  EXPECT_EQ(back.motion.cuff_offset_m[1], -0.02);
  EXPECT_EQ(back.snag.strategy, "hybrid");
}

TEST(ControllerConfig, BadValuesNameFileAndLine) {
  EXPECT_NE(
      ErrorOf("snag:\n  strategy: human\nforce:\n  potential_snag_n: 40\n")
          .find("ctl.yaml:4:3: force thresholds must satisfy 0 < potential_snag_n < hazardous_n"),
      std::string::npos);
  EXPECT_NE(ErrorOf("force:\n  potental_snag_n: 10\n")
                .find("ctl.yaml:2:3: unknown key 'force.potental_snag_n'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("snag:\n  strategy: brave\n").find("ctl.yaml:2:13"), std::string::npos);
  EXPECT_NE(ErrorOf("motion:\n  dressing_speed_mps: fast\n")
                .find("ctl.yaml:2:23: 'motion.dressing_speed_mps' must be a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("motion:\n  cuff_offset_m: [0, 0]\n").find("list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(ErrorOf("pain:\n  min_speed_factor: 1.0\n").find("min_speed_factor"),
            std::string::npos);
  EXPECT_NE(ErrorOf("force: 3\n").find("must be a mapping"), std::string::npos);
}

TEST(ControllerConfig, LoadsFromAFile) {
  const std::string path = std::string(RAD_BINARY_DIR) + "/ctl_test.yaml";
  {
    std::ofstream f(path);
    f << "gripper:\n  open_time_s: 1.5\n";
  }
  EXPECT_DOUBLE_EQ(LoadControllerConfig(path).gripper.open_time_s, 1.5);
  EXPECT_THROW(LoadControllerConfig(path + ".missing"), ConfigError);
}

}  // namespace
}  // namespace rad
