// rad_render_mjcf: renders any MJCF file to a PNG still or, stepping its physics, an MP4 clip.
//   rad_render_mjcf --model scene.xml --out still.png --camera front --quality paper
//   rad_render_mjcf --model scene.xml --out clip.mp4 --seconds 2
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "rad/common/config_error.h"
#include "rad/render/clip_recorder.h"
#include "rad/render/png_writer.h"

namespace {

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

int Run(int argc, char** argv) {
  CLI::App app{"Render an MJCF model off-screen to a PNG still or an MP4 clip"};
  std::string model_path;
  std::string out;
  std::string camera_name = "side";
  std::string camera_file = rad::render::DefaultCameraFile();
  std::string quality = "fast";
  int width = 640;
  int height = 480;
  double seconds = 2.0;
  bool hud = false;
  app.add_option("--model", model_path, "MJCF file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output file: .png for a still, .mp4 for a clip")->required();
  app.add_option("--camera", camera_name, "camera preset name")->capture_default_str();
  app.add_option("--cameras", camera_file, "camera preset YAML")->capture_default_str();
  app.add_option("--quality", quality, "fast or paper")->capture_default_str();
  app.add_option("--width", width, "pixels")->capture_default_str();
  app.add_option("--height", height, "pixels")->capture_default_str();
  app.add_option("--seconds", seconds, "sim time of a clip (s)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_flag("--hud", hud, "draw the HUD (time only: a bare model has no force or state)");
  CLI11_PARSE(app, argc, argv);

  char error[1000] = "";
  mjModel* m = mj_loadXML(model_path.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) {
    std::cerr << "rad_render_mjcf: cannot load '" << model_path << "': " << error << '\n';
    return 1;
  }
  mjData* d = mj_makeData(m);
  int status = 0;
  try {
    const auto presets = rad::render::LoadCameraPresets(camera_file);
    rad::render::RenderOptions options;
    options.width = width;
    options.height = height;
    options.quality = rad::render::ParseRenderQuality(quality);
    const rad::render::CameraPreset& camera = rad::render::FindCamera(presets, camera_name);
    if (!camera.track_body.empty() && !rad::render::TracksBody(camera, *m)) {
      std::clog << "rad_render_mjcf: body '" << camera.track_body
                << "' is not in the model; camera '" << camera.name << "' uses its fixed lookat\n";
    }
    mj_forward(m, d);
    rad::render::HudInfo info;
    if (EndsWith(out, ".png")) {
      rad::render::OffscreenRenderer renderer(*m, options);
      info.time_s = d->time;
      rad::render::WritePng(renderer.Render(*d, camera, hud ? &info : nullptr), out);
    } else if (EndsWith(out, ".mp4")) {
      rad::render::ClipOptions clip;
      clip.render = options;
      clip.camera = camera;
      rad::render::ClipRecorder recorder(*m, out, clip, d->time);
      const double end = d->time + seconds;
      recorder.Capture(*d, hud ? &info : nullptr);
      while (d->time < end - 0.5 * m->opt.timestep) {
        mj_step(m, d);
        info.time_s = d->time;
        recorder.Capture(*d, hud ? &info : nullptr);
      }
      recorder.Finish();
      std::clog << "rad_render_mjcf: " << recorder.frames() << " frames\n";
    } else {
      throw rad::render::RenderError("output '" + out + "' must end in .png or .mp4");
    }
    std::clog << "rad_render_mjcf: wrote " << out << '\n';
  } catch (const std::exception& e) {
    std::cerr << "rad_render_mjcf: " << e.what() << '\n';
    status = 1;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {  // e.g. out of memory while setting up the options
    std::cerr << "rad_render_mjcf: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << "rad_render_mjcf: unexpected failure\n";
    return 1;
  }
}
