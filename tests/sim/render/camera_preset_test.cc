#include "rad/render/camera_preset.h"

#include <gtest/gtest.h>

#include <fstream>

#include "rad/common/config_error.h"
#include "rad/render/image.h"
#include "test_scene.h"

namespace rad::render {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  std::string path = testing::ScratchDir("camera_" + name) + "/cameras.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(CameraPresetTest, ShippedFileHasSideFrontAndArm) {
  const auto presets = LoadCameraPresets(DefaultCameraFile());
  ASSERT_EQ(presets.size(), 3u);
  EXPECT_EQ(FindCamera(presets, "side").azimuth_deg, 90.0);
  EXPECT_EQ(FindCamera(presets, "front").azimuth_deg, 0.0);
  EXPECT_EQ(FindCamera(presets, "arm").track_body, "person_forearm");
  // The built-in presets match the shipped file.
  const auto builtin = DefaultCameraPresets();
  ASSERT_EQ(builtin.size(), presets.size());
  for (const CameraPreset& b : builtin) {
    const CameraPreset& f = FindCamera(presets, b.name);
    EXPECT_EQ(b.lookat, f.lookat) << b.name;
    EXPECT_EQ(b.distance_m, f.distance_m) << b.name;
    EXPECT_EQ(b.elevation_deg, f.elevation_deg) << b.name;
    EXPECT_EQ(b.track_body, f.track_body) << b.name;
    EXPECT_EQ(b.model_camera, f.model_camera) << b.name;
  }
}

TEST(CameraPresetTest, UnknownKeyIsRejectedWithItsLine) {
  const std::string path =
      WriteFile("unknown", "cameras:\n  side:\n    distance_m: 2\n    zoom: 3\n");
  try {
    (void)LoadCameraPresets(path);
    FAIL() << "an unknown key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("zoom"), std::string::npos) << e.what();
  }
}

TEST(CameraPresetTest, OutOfRangeAndMalformedValuesAreRejected) {
  EXPECT_THROW(
      (void)LoadCameraPresets(WriteFile("range", "cameras:\n  a:\n    elevation_deg: 120\n")),
      ConfigError);
  EXPECT_THROW((void)LoadCameraPresets(WriteFile("short", "cameras:\n  a:\n    lookat: [1, 2]\n")),
               ConfigError);
  EXPECT_THROW((void)LoadCameraPresets(WriteFile("empty", "cameras: {}\n")), ConfigError);
  EXPECT_THROW((void)LoadCameraPresets(WriteFile("top", "camera:\n  a: {}\n")), ConfigError);
  EXPECT_THROW((void)LoadCameraPresets("/nonexistent/cameras.yaml"), ConfigError);
}

TEST(CameraPresetTest, UnknownNameListsTheKnownOnes) {
  try {
    (void)FindCamera(DefaultCameraPresets(), "top");
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("side, front, arm"), std::string::npos) << e.what();
  }
}

TEST(CameraPresetTest, TracksTheBodyWhenPresentAndFallsBackOtherwise) {
  auto model = testing::LoadModel();
  auto data = testing::MakeData(*model);
  CameraPreset preset = FindCamera(DefaultCameraPresets(), "arm");
  preset.track_offset = {0.1, 0.0, 0.0};
  ASSERT_TRUE(TracksBody(preset, *model));
  const int body = mj_name2id(model.get(), mjOBJ_BODY, "person_forearm");
  const auto at = CameraLookat(preset, *model, *data);
  EXPECT_DOUBLE_EQ(at[0], data->xpos[3 * body] + 0.1);
  EXPECT_DOUBLE_EQ(at[2], data->xpos[3 * body + 2]);

  preset.track_body = "no_such_body";
  EXPECT_FALSE(TracksBody(preset, *model));
  EXPECT_EQ(CameraLookat(preset, *model, *data), preset.lookat);
}

}  // namespace
}  // namespace rad::render
