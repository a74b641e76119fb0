// A set's `sim:` block overrides the shipped scene key by key, including keys the shipped
// sim.yaml leaves to their defaults (they used to fail with yaml-cpp's "invalid node").
#include <gtest/gtest.h>

#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"

namespace rad::runner {
namespace {

TEST(SimOverrides, KeysAbsentFromTheShippedSceneAreTakenAndTheRestKept) {
  const scenarios::TrialSet set = scenarios::ParseTrialSet(R"(
set: overrides
description: "sim overrides, one of a key the shipped file does not set"
sim: {physics: {tolerance: 1.0e-7}, sleeve: {model: tube, tube: {bend_damping_nms_per_rad: 0.006}}}
trials:
  - id: t
    seed: 3
)",
                                                           "overrides.yaml");
  const sim::SimConfig c = BuildSimConfig(set, set.trials[0], RAD_MODELS_DIR);
  EXPECT_DOUBLE_EQ(c.physics.tolerance, 1.0e-7);  // not in models/scene/sim.yaml
  EXPECT_EQ(c.sleeve.model, "tube");              // in it, replaced
  EXPECT_DOUBLE_EQ(c.sleeve.tube.bend_damping_nms_per_rad, 0.006);
  EXPECT_DOUBLE_EQ(c.physics.timestep_s, 0.001);  // in it, kept
  EXPECT_EQ(c.sleeve.tube.segments, 12);          // a sibling of an override, kept
}

TEST(SimOverrides, AnUnknownKeyIsStillAnError) {
  const scenarios::TrialSet set = scenarios::ParseTrialSet(R"(
set: overrides
description: "a misspelt sim key"
sim: {physics: {tolerence: 1.0e-7}}
trials:
  - id: t
    seed: 3
)",
                                                           "overrides.yaml");
  EXPECT_THROW((void)BuildSimConfig(set, set.trials[0], RAD_MODELS_DIR), ConfigError);
}

}  // namespace
}  // namespace rad::runner
