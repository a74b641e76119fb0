// Renders MuJoCo states without a display: an OSMesa software GL context and a MuJoCo offscreen
// framebuffer, owned together. Rendering only reads the model and the data.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "rad/render/camera_preset.h"
#include "rad/render/hud.h"
#include "rad/render/image.h"

namespace rad::render {

enum class RenderQuality {
  kFast,   // no multisampling, no shadows, no reflections: for long trial sets
  kPaper,  // 4x multisampling, shadows and reflections: for figures and videos shown to people
};

// "fast" or "paper". @throws RenderError naming the choices.
[[nodiscard]] RenderQuality ParseRenderQuality(std::string_view name);
[[nodiscard]] std::string_view RenderQualityName(RenderQuality quality);

struct RenderOptions {
  int width = 640;   // pixels
  int height = 480;  // pixels
  RenderQuality quality = RenderQuality::kFast;
  int max_geoms = 10000;  // scene capacity; cloth and rope composites need many
  // Receives the GL renderer line once the context exists; unset: std::clog, once per process.
  std::function<void(const std::string&)> log;
};

class OffscreenRenderer {
 public:
  // Creates the GL context and uploads the model's meshes and textures. `model` must outlive the
  // renderer. @throws RenderError when OSMesa cannot make a context or the size is not supported.
  OffscreenRenderer(const mjModel& model, const RenderOptions& options);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws `data` seen from `camera`, with the HUD when `hud` is given, and returns the image
  // (valid until the next call). Does not modify `data`.
  const Image& Render(const mjData& data, const CameraPreset& camera, const HudInfo* hud = nullptr);

  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  [[nodiscard]] RenderQuality quality() const;
  // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] const std::string& gl_renderer() const;
  [[nodiscard]] const std::string& gl_version() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rad::render
