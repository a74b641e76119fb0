// Rendering reads the simulation and never steers it: the same run with and without frames
// taken every 1/30 s ends in bitwise the same state.
#include <gtest/gtest.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rad/render/frame_clock.h"
#include "rad/render/offscreen_renderer.h"
#include "test_scene.h"

namespace rad::render {
namespace {

struct Final {
  std::vector<mjtNum> qpos, qvel, qacc, act;
  mjtNum time = 0.0;
  int frames = 0;
};

Final Simulate(const mjModel& model, OffscreenRenderer* renderer) {
  auto data = testing::MakeData(model);
  FrameClock clock(30.0);
  const CameraPreset camera = FindCamera(DefaultCameraPresets(), "arm");
  Final out;
  while (data->time < 2.0 - 1e-9) {
    mj_step(&model, data.get());
    if (renderer != nullptr && clock.FramesDue(data->time) > 0) {
      const HudInfo hud{data->time, 10.0, "DRESSING", "hello"};
      renderer->Render(*data, camera, &hud);
      ++out.frames;
    }
  }
  testing::ExpectNoWarnings(*data);
  out.qpos.assign(data->qpos, data->qpos + model.nq);
  out.qvel.assign(data->qvel, data->qvel + model.nv);
  out.qacc.assign(data->qacc, data->qacc + model.nv);
  out.act.assign(data->act, data->act + model.na);
  out.time = data->time;
  return out;
}

// Bit for bit (an empty vector, as for a model without actuator states, equals another).
bool SameBits(const std::vector<mjtNum>& a, const std::vector<mjtNum>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

TEST(DeterminismTest, RenderingEveryFrameLeavesTheStateBitwiseUnchanged) {
  auto model = testing::LoadModel();
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.log = [](const std::string&) {};
  OffscreenRenderer renderer(*model, options);
  const Final plain = Simulate(*model, nullptr);
  const Final rendered = Simulate(*model, &renderer);
  EXPECT_EQ(rendered.frames, 61);  // frames 0 to 60; frame 0 is taken after the first step
  EXPECT_TRUE(SameBits(plain.qpos, rendered.qpos));
  EXPECT_TRUE(SameBits(plain.qvel, rendered.qvel));
  EXPECT_TRUE(SameBits(plain.qacc, rendered.qacc));
  EXPECT_TRUE(SameBits(plain.act, rendered.act));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(plain.time), std::bit_cast<std::uint64_t>(rendered.time));
  // The scene moved, so the comparison is not between two resting states.
  auto start = testing::MakeData(*model);
  EXPECT_FALSE(SameBits(plain.qpos, std::vector<mjtNum>(start->qpos, start->qpos + model->nq)));
}

}  // namespace
}  // namespace rad::render
