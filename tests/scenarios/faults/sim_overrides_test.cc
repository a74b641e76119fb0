// A set's `sim:` block overrides the shipped scene key by key, including keys the shipped
// sim.yaml leaves to their defaults (they used to fail with yaml-cpp's "invalid node").
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"
#include "rad/sim/pose_sensor.h"

namespace rad::runner {
namespace {

TEST(SimOverrides, KeysAbsentFromTheShippedSceneAreTakenAndTheRestKept) {
  const scenarios::TrialSet set = scenarios::ParseTrialSet(R"(
set: overrides
description: "sim overrides, one of a key the shipped file does not set"
sim: {physics: {tolerance: 1.0e-7}, sleeve: {model: hoops, tube: {bend_damping_nms_per_rad: 0.006}}}
trials:
  - id: t
    seed: 3
)",
                                                           "overrides.yaml");
  const sim::SimConfig c = BuildSimConfig(set, set.trials[0], RAD_MODELS_DIR);
  EXPECT_DOUBLE_EQ(c.physics.tolerance, 1.0e-7);  // not in models/scene/sim.yaml
  EXPECT_EQ(c.sleeve.model, "hoops");             // in it, replaced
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

// The participant's pose_error_m: a constant error of that size on every keypoint the camera
// reports, in a direction of the trial's seed.
TEST(SimOverrides, PoseErrorShiftsEveryKeypointByItsSizeInTheSeedsDirection) {
  const scenarios::TrialSet set = scenarios::ParseTrialSet(R"(
set: pose_error
description: "the same person seen with and without a pose error"
trials:
  - {id: a, seed: 3, participant: {pose_error_m: 0.02}}
  - {id: b, seed: 3, participant: {pose_error_m: 0.02}}
  - {id: c, seed: 4, participant: {pose_error_m: 0.02}}
  - {id: none, seed: 3}
)",
                                                           "pose_error.yaml");
  auto bias = [&](int i) {
    const auto b = BuildSimConfig(set, set.trials[i], RAD_MODELS_DIR).pose_sensor.bias_m;
    return Eigen::Vector3d(b[0], b[1], b[2]);
  };
  EXPECT_NEAR(bias(0).norm(), 0.02, 1e-12);
  EXPECT_EQ(bias(0), bias(1));
  EXPECT_GT((bias(0) - bias(2)).norm(), 1e-3);
  EXPECT_EQ(bias(3).norm(), 0.0);
  // The camera reports the truth shifted by it (without noise or dropouts here).
  sim::PoseSensorConfig config = BuildSimConfig(set, set.trials[0], RAD_MODELS_DIR).pose_sensor;
  config.noise_std_m = 0.0;
  config.dropout_probability = 0.0;
  config.latency_s = 0.0;
  sim::SimPoseSource camera(config, 1);
  sim::Keypoints truth;
  truth.elbow = Eigen::Vector3d(0.4, 0.1, 0.3);
  camera.Capture(0.0, truth);
  EXPECT_NEAR((camera.Latest(0.0).elbow - truth.elbow - bias(0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace rad::runner
