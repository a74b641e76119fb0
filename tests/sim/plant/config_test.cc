#include <gtest/gtest.h>

#include <string>

#include "rad/common/config_error.h"
#include "rad/sim/sim_config.h"

namespace rad::sim {
namespace {

const std::string kModels = RAD_MODELS_DIR;

TEST(SimConfig, ShippedFileLoadsAndRoundTrips) {
  const SimConfig a = LoadSimConfig(kModels + "/scene/sim.yaml", kModels);
  EXPECT_DOUBLE_EQ(a.physics.timestep_s, 0.001);
  EXPECT_EQ(a.person.posture, "neutral");
  const std::string text = SimConfigToYaml(a);
  const SimConfig b = SimConfigFromString(text, "roundtrip.yaml", kModels);
  EXPECT_EQ(SimConfigToYaml(b), text);
}

TEST(SimConfig, SnagsAndMotionsRoundTrip) {
  const std::string yaml = R"(seed: 7
snags:
  - name: cuff_on_forearm
    kind: fabric_caught
    ring: 2
    trigger_progress: 0.3
    anchor: forearm
    stiffness_n_per_m: 900
    release: retraction
    retract_distance_m: 0.04
    release_probability: 0.5
  - name: tug
    kind: direct_force
    ring: 1
    trigger_time_s: 2.0
    profile_s_n: [[0, 0], [0.5, 20], [1.0, 0]]
    direction: [0, 2, 0]
motions:
  - joint: elbow_flexion
    start_s: 3
    duration_s: 0.2
    amplitude_rad: 0.4
)";
  const SimConfig c = SimConfigFromString(yaml, "trial.yaml", kModels);
  ASSERT_EQ(c.snags.size(), 2u);
  EXPECT_EQ(c.snags[0].release, SnagRelease::kRetraction);
  EXPECT_EQ(c.snags[1].kind, SnagKind::kDirectForce);
  EXPECT_DOUBLE_EQ(c.snags[1].direction[1], 1.0);  // normalised
  ASSERT_EQ(c.motions.size(), 1u);
  const SimConfig d = SimConfigFromString(SimConfigToYaml(c), "again.yaml", kModels);
  EXPECT_EQ(SimConfigToYaml(d), SimConfigToYaml(c));
}

struct BadCase {
  const char* yaml;
  int line;
  const char* words;
};

class BadSimConfig : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSimConfig, IsRejectedWithFileAndLine) {
  const BadCase& c = GetParam();
  try {
    (void)SimConfigFromString(c.yaml, "bad.yaml", kModels);
    FAIL() << "accepted: " << c.yaml;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSimConfig,
    ::testing::Values(BadCase{"seed: 1\nphysics:\n  timestep: 0.001\n", 3, "timestep"},
                      BadCase{"physics:\n  timestep_s: -1\n", 2, "timestep_s"},
                      BadCase{"sleeve:\n  rings: one\n", 2, "rings"},
                      BadCase{"force_sensor:\n  bias_n: [1, 2]\n", 2, "bias_n"},
                      BadCase{"snags:\n  - kind: glue\n", 2, "glue"},
                      BadCase{"snags:\n  - kind: direct_force\n    ring: 2\n", 2, "profile_s_n"},
                      BadCase{"motions:\n  - joint: knee\n", 2, "knee"},
                      BadCase{"snags:\n  - ring: 30\n", 2, "ring"}));

TEST(PostureLibrary, ShippedPosturesLoad) {
  const PostureLibrary lib = LoadPostureLibrary(kModels + "/person/postures.yaml");
  EXPECT_EQ(lib.size(), 5u);
  for (const char* name : {"neutral", "shoulder_adduction_internal_rotation", "elbow_flexion",
                           "forearm_pronation", "wrist_flexion"}) {
    EXPECT_EQ(lib.count(name), 1u) << name;
  }
  const PostureLibrary again = PostureLibraryFromString(PostureLibraryToYaml(lib), "again.yaml");
  EXPECT_EQ(PostureLibraryToYaml(again), PostureLibraryToYaml(lib));
}

TEST(PostureLibrary, RejectsUnknownKeyAndMissingNeutral) {
  try {
    (void)PostureLibraryFromString("postures:\n  neutral:\n    elbow_deg: 3\n", "p.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  EXPECT_THROW(
      (void)PostureLibraryFromString("postures:\n  odd:\n    elbow_flexion_deg: 3\n", "p.yaml"),
      ConfigError);
  // A list as a posture's name (found by fuzz_sim_config) is a ConfigError at its line.
  try {
    (void)PostureLibraryFromString("postures:\n  ? [neutral, raised]\n  : {}\n", "p.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
  }
}

}  // namespace
}  // namespace rad::sim
