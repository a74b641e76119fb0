#include "rad/common/yaml_reader.h"

#include <gtest/gtest.h>

namespace rad {
namespace {

TEST(YamlReader, ReadsValuesAndRejectsUnknownKeysWithLineAndColumn) {
  YAML::Node root = LoadYamlString("a_n: 15\nb: true\nc_typo: 3\n", "cfg.yaml");
  YamlMap map(root, "cfg.yaml");
  EXPECT_DOUBLE_EQ(map.Double("a_n", 0.0, 0.0, 100.0), 15.0);
  EXPECT_TRUE(map.Bool("b", false));
  EXPECT_DOUBLE_EQ(map.Double("missing", 7.0), 7.0);
  try {
    map.Finish();
    FAIL() << "unknown key accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 1);
    EXPECT_NE(std::string(e.what()).find("cfg.yaml:3:1: unknown key 'c_typo'"), std::string::npos)
        << e.what();
  }
}

TEST(YamlReader, OutOfRangeAndWrongTypeNameTheLine) {
  YAML::Node root = LoadYamlString("x:\n  y: 200\n  z: hello\n", "f.yaml");
  YamlMap map(root, "f.yaml");
  YamlMap x = map.Map("x");
  try {
    x.Double("y", 0.0, 0.0, 100.0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("'x.y' = 200 is out of range"), std::string::npos);
  }
  EXPECT_THROW(x.Double("z", 0.0), ConfigError);
}

TEST(YamlReader, MalformedEmptyBinaryAndMissingFiles) {
  try {
    LoadYamlString("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos);
  }
  EXPECT_THROW(LoadYamlString("", "empty.yaml"), ConfigError);
  EXPECT_THROW(LoadYamlString(std::string("a\0b", 3), "bin.yaml"), ConfigError);
  EXPECT_THROW(LoadYamlFile("/nonexistent/rad.yaml"), ConfigError);
}

TEST(YamlReader, NonMappingDocumentIsRejected) {
  YAML::Node root = LoadYamlString("- 1\n- 2\n", "list.yaml");
  EXPECT_THROW(YamlMap(root, "list.yaml"), ConfigError);
}

}  // namespace
}  // namespace rad
