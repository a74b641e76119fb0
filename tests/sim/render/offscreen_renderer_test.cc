#include "rad/render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rad/render/png_writer.h"
#include "test_scene.h"

namespace rad::render {
namespace {

struct Stats {
  double variance = 0.0;  // of the grey level over all pixels
  size_t colours = 0;     // distinct RGB values
};

Stats ImageStats(const Image& image) {
  Stats s;
  double sum = 0.0;
  double sum2 = 0.0;
  std::set<uint32_t> colours;
  const size_t n = static_cast<size_t>(image.width) * image.height;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = image.rgb.data() + 3 * i;
    const double grey = (p[0] + p[1] + p[2]) / 3.0;
    sum += grey;
    sum2 += grey * grey;
    if (colours.size() < 1000) colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  }
  s.variance = sum2 / n - (sum / n) * (sum / n);
  s.colours = colours.size();
  return s;
}

// Share of the rectangle's pixels that are strongly of one hue.
double ShareInRect(const Image& image, const PixelRect& r, bool (*test)(const uint8_t*)) {
  int hits = 0;
  for (int y = r.top; y < r.top + r.height; ++y) {
    for (int x = r.left; x < r.left + r.width; ++x) hits += test(image.Pixel(x, y)) ? 1 : 0;
  }
  return static_cast<double>(hits) / (r.width * r.height);
}
bool IsRed(const uint8_t* p) { return p[0] > 180 && p[1] < 70 && p[2] < 70; }
bool IsGreen(const uint8_t* p) { return p[1] > 150 && p[0] < 80 && p[2] < 100; }
bool IsAmber(const uint8_t* p) { return p[0] > 200 && p[1] > 140 && p[1] < 220 && p[2] < 60; }

class OffscreenRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::LoadModel();
    data_ = testing::MakeData(*model_);
  }
  RenderOptions Options(RenderQuality quality, int width = 640, int height = 480) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.quality = quality;
    o.log = [this](const std::string& line) { log_ += line; };
    return o;
  }
  testing::ModelPtr model_;
  testing::DataPtr data_;
  std::string log_;
};

TEST_F(OffscreenRendererTest, FastFrameHasTheRightSizeAndIsNotBlank) {
  OffscreenRenderer renderer(*model_, Options(RenderQuality::kFast));
  const Image& image = renderer.Render(*data_, FindCamera(DefaultCameraPresets(), "side"));
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  ASSERT_EQ(image.rgb.size(), 640u * 480u * 3u);
  const Stats s = ImageStats(image);
  EXPECT_GT(s.variance, 100.0);
  EXPECT_GT(s.colours, 50u);
  EXPECT_NE(log_.find("render: OSMesa GL renderer"), std::string::npos) << log_;
  EXPECT_FALSE(renderer.gl_renderer().empty());
  EXPECT_FALSE(renderer.gl_version().empty());
}

TEST_F(OffscreenRendererTest, PaperPresetRendersAndDiffersFromFast) {
  const CameraPreset camera = FindCamera(DefaultCameraPresets(), "side");
  OffscreenRenderer fast(*model_, Options(RenderQuality::kFast, 320, 240));
  const Image fast_image = fast.Render(*data_, camera);
  OffscreenRenderer paper(*model_, Options(RenderQuality::kPaper, 320, 240));
  const Image& paper_image = paper.Render(*data_, camera);
  EXPECT_EQ(paper.quality(), RenderQuality::kPaper);
  EXPECT_GT(ImageStats(paper_image).variance, 100.0);
  // Shadows, reflections and smoothed edges change a good share of the pixels.
  size_t differ = 0;
  for (size_t i = 0; i < paper_image.rgb.size(); i += 3) {
    differ += std::abs(paper_image.rgb[i] - fast_image.rgb[i]) > 8 ? 1 : 0;
  }
  EXPECT_GT(differ, 320u * 240u / 100u);
}

TEST_F(OffscreenRendererTest, ImageIsTheRightWayUp) {
  // Looking level at a tall red wall whose top half is red and bottom half blue.
  const char* xml = R"(
<mujoco>
  <worldbody>
    <geom type="box" pos="0 0 1.5" size="0.01 3 1.5" rgba="1 0 0 1"/>
    <geom type="box" pos="0 0 -1.5" size="0.01 3 1.5" rgba="0 0 1 1"/>
  </worldbody>
</mujoco>)";
  auto model = testing::LoadModel(xml);
  auto data = testing::MakeData(*model);
  CameraPreset camera;
  camera.lookat = {0.0, 0.0, 0.0};
  camera.distance_m = 2.0;
  camera.azimuth_deg = 180.0;  // looking along -x at the wall's +x face
  camera.elevation_deg = 0.0;
  OffscreenRenderer renderer(*model, Options(RenderQuality::kFast, 160, 120));
  const Image& image = renderer.Render(*data, camera);
  const uint8_t* top = image.Pixel(80, 10);
  const uint8_t* bottom = image.Pixel(80, 110);
  EXPECT_GT(top[0], top[2]) << "top row should be red";
  EXPECT_GT(bottom[2], bottom[0]) << "bottom row should be blue";
}

TEST_F(OffscreenRendererTest, HudForceSwatchTakesTheBandColour) {
  OffscreenRenderer renderer(*model_, Options(RenderQuality::kFast));
  const CameraPreset camera = FindCamera(DefaultCameraPresets(), "front");
  const PixelRect swatch = HudForceSwatch(640, 480);
  HudInfo hud{12.5, 40.0, "PAUSED", "Robot: I have stopped. Are you alright?"};
  double red = ShareInRect(renderer.Render(*data_, camera, &hud), swatch, IsRed);
  EXPECT_GT(red, 0.6) << "severe force should paint the swatch red";
  hud.force_n = 10.0;
  const Image& safe = renderer.Render(*data_, camera, &hud);
  EXPECT_LT(ShareInRect(safe, swatch, IsRed), 0.01);
  EXPECT_GT(ShareInRect(safe, swatch, IsGreen), 0.6);
  hud.force_n = 25.0;
  EXPECT_GT(ShareInRect(renderer.Render(*data_, camera, &hud), swatch, IsAmber), 0.6);
  // Without the HUD the corner shows the scene, not a swatch.
  EXPECT_LT(ShareInRect(renderer.Render(*data_, camera), swatch, IsRed), 0.01);
  EXPECT_LT(ShareInRect(renderer.Render(*data_, camera), swatch, IsGreen), 0.01);
}

TEST_F(OffscreenRendererTest, HudTextIsDrawnTopLeftAndBottomLeft) {
  OffscreenRenderer renderer(*model_, Options(RenderQuality::kFast));
  const CameraPreset camera = FindCamera(DefaultCameraPresets(), "side");
  const Image plain = renderer.Render(*data_, camera);
  const HudInfo hud{3.25, 5.0, "DRESSING", std::string(500, 'W') + " a very long chat line"};
  const Image& with = renderer.Render(*data_, camera, &hud);
  auto changed = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) n += std::memcmp(plain.Pixel(x, y), with.Pixel(x, y), 3) != 0;
    }
    return n;
  };
  EXPECT_GT(changed(0, 0, 200, 60), 200);     // time and state
  EXPECT_GT(changed(0, 440, 640, 480), 200);  // chat line
  EXPECT_EQ(changed(200, 150, 440, 330), 0);  // the middle of the frame is left alone
}

TEST_F(OffscreenRendererTest, TwoRenderersInOneThreadKeepTheirOwnContexts) {
  const CameraPreset camera = FindCamera(DefaultCameraPresets(), "arm");
  OffscreenRenderer a(*model_, Options(RenderQuality::kFast, 200, 100));
  OffscreenRenderer b(*model_, Options(RenderQuality::kFast, 100, 200));
  const Image first = a.Render(*data_, camera);
  EXPECT_EQ(b.Render(*data_, camera).height, 200);
  const Image& again = a.Render(*data_, camera);
  EXPECT_EQ(again.rgb, first.rgb);
}

TEST_F(OffscreenRendererTest, ArmCameraFallsBackWhenTheBodyIsMissing) {
  const char* xml = R"(
<mujoco><worldbody>
  <geom type="plane" size="2 2 0.1" rgba="0.4 0.5 0.6 1"/>
  <geom type="capsule" fromto="0.5 0 0.5 0.7 0.2 0.9" size="0.05" rgba="1 0.5 0 1"/>
</worldbody></mujoco>)";
  auto model = testing::LoadModel(xml);
  auto data = testing::MakeData(*model);
  OffscreenRenderer renderer(*model, Options(RenderQuality::kFast, 320, 240));
  const Image& image = renderer.Render(*data, FindCamera(DefaultCameraPresets(), "arm"));
  EXPECT_GT(ImageStats(image).variance, 50.0);
}

TEST_F(OffscreenRendererTest, ModelCameraIsUsedWhenPresentAndSkippedWhenAbsent) {
  const char* xml = R"(
<mujoco><worldbody>
  <camera name="overhead" pos="0 0 4" xyaxes="1 0 0 0 1 0"/>
  <geom type="plane" size="2 2 0.1" rgba="0.4 0.5 0.6 1"/>
  <geom type="sphere" pos="0.5 0.5 0.2" size="0.2" rgba="1 0.2 0.2 1"/>
</worldbody></mujoco>)";
  auto model = testing::LoadModel(xml);
  auto data = testing::MakeData(*model);
  OffscreenRenderer renderer(*model, Options(RenderQuality::kFast, 160, 120));
  CameraPreset free_camera = FindCamera(DefaultCameraPresets(), "side");
  const Image free_image = renderer.Render(*data, free_camera);
  CameraPreset overhead = free_camera;
  overhead.model_camera = "overhead";
  EXPECT_EQ(ModelCameraId(overhead, *model), 0);
  EXPECT_NE(renderer.Render(*data, overhead).rgb, free_image.rgb);
  overhead.model_camera = "no_such_camera";
  EXPECT_EQ(ModelCameraId(overhead, *model), -1);
  EXPECT_EQ(renderer.Render(*data, overhead).rgb, free_image.rgb);
}

TEST_F(OffscreenRendererTest, RejectsUnsupportedSizesAndQualityNames) {
  EXPECT_THROW(OffscreenRenderer(*model_, Options(RenderQuality::kFast, 0, 480)), RenderError);
  EXPECT_THROW(OffscreenRenderer(*model_, Options(RenderQuality::kFast, 640, 100000)), RenderError);
  EXPECT_EQ(ParseRenderQuality("fast"), RenderQuality::kFast);
  EXPECT_EQ(ParseRenderQuality("paper"), RenderQuality::kPaper);
  try {
    (void)ParseRenderQuality("ultra");
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'fast'"), std::string::npos);
  }
}

}  // namespace
}  // namespace rad::render
