// Frames per second of the off-screen renderer at 640x480, fast and paper presets, on a small
// scene of capsules over a textured floor (the software rasteriser's cost is mostly per pixel).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "rad/render/offscreen_renderer.h"
#include "rad/render/png_writer.h"

namespace {

constexpr const char* kScene = R"(
<mujoco>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.15 0.2"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="4 4" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" castshadow="true"/>
    <geom type="plane" size="3 3 0.1" material="grid"/>
    <body name="a" pos="0 0 1"><joint type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" rgba="0.9 0.6 0.2 1"/>
      <body pos="0.4 0 0"><joint type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.035" rgba="0.2 0.6 0.9 1"/>
      </body>
    </body>
    <body name="person_forearm" pos="0.6 0.2 0.8">
      <geom type="capsule" fromto="0 0 0 0.28 0 0" size="0.04" rgba="0.85 0.7 0.6 1"/>
    </body>
  </worldbody>
</mujoco>)";

mjModel* LoadScene() {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(std::strlen(kScene)));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], kScene, std::strlen(kScene));
  char error[1000] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(error);
  return m;
}

void BM_RenderFrame(benchmark::State& state) {
  const auto quality = static_cast<rad::render::RenderQuality>(state.range(0));
  mjModel* m = LoadScene();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  {
    rad::render::RenderOptions options;
    options.width = 640;
    options.height = 480;
    options.quality = quality;
    rad::render::OffscreenRenderer renderer(*m, options);
    const rad::render::CameraPreset camera =
        rad::render::FindCamera(rad::render::DefaultCameraPresets(), "side");
    rad::render::HudInfo hud{1.0, 20.0, "DRESSING", "Robot: moving to your elbow."};
    for (auto _ : state) {
      mj_step(m, d);  // a new state each frame, as in a recording (about 1% of the time)
      hud.time_s = d->time;
      benchmark::DoNotOptimize(renderer.Render(*d, camera, &hud).rgb.data());
    }
    state.SetLabel(std::string(rad::render::RenderQualityName(quality)) + ", " +
                   renderer.gl_renderer());
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_RenderFrame)
    ->Arg(static_cast<int>(rad::render::RenderQuality::kFast))
    ->Arg(static_cast<int>(rad::render::RenderQuality::kPaper))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Encoding one rendered 640x480 frame as PNG (zlib level 6), for the cost of stills.
void BM_EncodePng(benchmark::State& state) {
  mjModel* m = LoadScene();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  {
    rad::render::RenderOptions options;
    options.log = [](const std::string&) {};
    rad::render::OffscreenRenderer renderer(*m, options);
    const rad::render::Image image =
        renderer.Render(*d, rad::render::FindCamera(rad::render::DefaultCameraPresets(), "side"));
    size_t bytes = 0;
    for (auto _ : state) bytes = rad::render::EncodePng(image).size();
    state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
