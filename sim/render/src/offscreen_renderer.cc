#include "rad/render/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>
#include <mutex>
#include <vector>

#include "hud_layout.h"

namespace rad::render {
namespace {

constexpr int kPaperSamples = 4;  // multisamples per pixel in the paper preset

// GL enums from GL 3.0 that Mesa's gl.h may leave to glext.h.
constexpr GLenum kGlMaxRenderbufferSize = 0x84E8;

// MuJoCo reports fatal errors through a global hook that by default ends the process. While the
// GL resources are made, route them into an exception (x86-64 C code carries unwind tables).
std::mutex g_error_hook_mutex;
[[noreturn]] void ThrowMujocoError(const char* message) {
  throw RenderError(std::string("MuJoCo could not set up off-screen rendering: ") + message);
}

class ScopedErrorHook {
 public:
  ScopedErrorHook() : lock_(g_error_hook_mutex), previous_(mju_user_error) {
    mju_user_error = ThrowMujocoError;
  }
  ~ScopedErrorHook() { mju_user_error = previous_; }
  ScopedErrorHook(const ScopedErrorHook&) = delete;
  ScopedErrorHook& operator=(const ScopedErrorHook&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
  void (*previous_)(const char*);
};

std::string GlString(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? std::string(text) : std::string("(unknown)");
}

}  // namespace

RenderQuality ParseRenderQuality(std::string_view name) {
  if (name == "fast") return RenderQuality::kFast;
  if (name == "paper") return RenderQuality::kPaper;
  throw RenderError("unknown render quality '" + std::string(name) +
                    "': use 'fast' (no multisampling, no shadows) or 'paper' (4x multisampling, "
                    "shadows)");
}

std::string_view RenderQualityName(RenderQuality quality) {
  return quality == RenderQuality::kPaper ? "paper" : "fast";
}

struct OffscreenRenderer::State {
  const mjModel* model = nullptr;
  RenderOptions options;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> window;  // OSMesa's own colour buffer; MuJoCo draws into its FBO
  mjrContext con{};
  mjvScene scene{};
  mjvOption option{};
  mjvPerturb perturb{};
  mjvCamera camera{};
  bool con_made = false;
  bool scene_made = false;
  std::vector<unsigned char> raw;  // bottom row first, as GL reads it
  Image image;
  std::string gl_renderer;
  std::string gl_version;

  void MakeCurrent() const {
    if (OSMesaGetCurrentContext() == gl) return;
    if (!OSMesaMakeCurrent(gl, const_cast<unsigned char*>(window.data()), GL_UNSIGNED_BYTE,
                           options.width, options.height)) {
      throw RenderError("OSMesaMakeCurrent failed when switching to this renderer's GL context");
    }
  }

  ~State() {
    if (gl != nullptr) {
      if (OSMesaGetCurrentContext() != gl) {
        OSMesaMakeCurrent(gl, window.data(), GL_UNSIGNED_BYTE, options.width, options.height);
      }
      if (con_made) mjr_freeContext(&con);
      OSMesaDestroyContext(gl);
    }
    if (scene_made) mjv_freeScene(&scene);
  }
};

OffscreenRenderer::OffscreenRenderer(const mjModel& model, const RenderOptions& options)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.model = &model;
  s.options = options;
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192) {
    throw RenderError("render size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) +
                      " is not supported: width and height must lie in [16, 8192] pixels");
  }
  if (options.max_geoms < 1) throw RenderError("render option max_geoms must be at least 1");

  s.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (s.gl == nullptr) {
    throw RenderError(
        "OSMesa could not create a GL context (RGBA, 24-bit depth, 8-bit stencil). Check that "
        "Mesa's off-screen library is installed (apt-get install libosmesa6-dev) and, if "
        "MESA_* or LIBGL_* variables are set in the environment, that they allow software "
        "rendering.");
  }
  s.window.assign(static_cast<std::size_t>(options.width) * options.height * 4, 0);
  if (!OSMesaMakeCurrent(s.gl, s.window.data(), GL_UNSIGNED_BYTE, options.width, options.height)) {
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) +
                      " buffer: try a smaller size or check the Mesa installation");
  }
  s.gl_renderer = GlString(GL_RENDERER);
  s.gl_version = GlString(GL_VERSION);
  GLint max_buffer = 0;
  glGetIntegerv(kGlMaxRenderbufferSize, &max_buffer);
  if (max_buffer > 0 && (options.width > max_buffer || options.height > max_buffer)) {
    throw RenderError("render size exceeds this GL's largest framebuffer (" +
                      std::to_string(max_buffer) + " pixels a side)");
  }

  // The offscreen buffer's size and samples come from the model's visual settings: hand MuJoCo a
  // shallow copy with ours so the caller's model stays untouched.
  mjModel tuned = model;
  tuned.vis.global.offwidth = options.width;
  tuned.vis.global.offheight = options.height;
  tuned.vis.quality.offsamples = options.quality == RenderQuality::kPaper ? kPaperSamples : 0;
  const int font_scale = FontScaleFor(options.height);
  {
    ScopedErrorHook hook;
    mjr_defaultContext(&s.con);
    s.con_made = true;
    mjr_makeContext(&tuned, &s.con, font_scale);
    mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
    mjv_defaultScene(&s.scene);
    mjv_makeScene(&model, &s.scene, options.max_geoms);
    s.scene_made = true;
  }
  if (s.con.offFBO == 0 || s.con.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("MuJoCo could not create its off-screen framebuffer in this GL context (" +
                      s.gl_renderer + ", " + s.gl_version + ")");
  }
  mjv_defaultOption(&s.option);
  mjv_defaultPerturb(&s.perturb);
  mjv_defaultCamera(&s.camera);
  const bool paper = options.quality == RenderQuality::kPaper;
  s.scene.flags[mjRND_SHADOW] = paper ? 1 : 0;
  s.scene.flags[mjRND_REFLECTION] = paper ? 1 : 0;
  // Keypoint, cuff and snag-anchor sites are debugging aids: a paper figure leaves them out.
  if (paper) std::fill(std::begin(s.option.sitegroup), std::end(s.option.sitegroup), 0);

  s.raw.resize(static_cast<std::size_t>(options.width) * options.height * 3);
  s.image.width = options.width;
  s.image.height = options.height;
  s.image.rgb.resize(s.raw.size());

  const std::string line = "render: OSMesa GL renderer \"" + s.gl_renderer + "\", version \"" +
                           s.gl_version + "\", " + std::to_string(options.width) + "x" +
                           std::to_string(options.height) + ", quality " +
                           std::string(RenderQualityName(options.quality));
  if (options.log) {
    options.log(line);
  } else {
    static std::atomic<bool> logged{false};
    if (!logged.exchange(true)) std::clog << line << '\n';
  }
}

OffscreenRenderer::~OffscreenRenderer() = default;

int OffscreenRenderer::width() const { return state_->options.width; }
int OffscreenRenderer::height() const { return state_->options.height; }
RenderQuality OffscreenRenderer::quality() const { return state_->options.quality; }
const std::string& OffscreenRenderer::gl_renderer() const { return state_->gl_renderer; }
const std::string& OffscreenRenderer::gl_version() const { return state_->gl_version; }

const Image& OffscreenRenderer::Render(const mjData& data, const CameraPreset& camera,
                                       const HudInfo* hud) {
  State& s = *state_;
  s.MakeCurrent();
  const int fixed = ModelCameraId(camera, *s.model);
  if (fixed >= 0) {
    s.camera.type = mjCAMERA_FIXED;
    s.camera.fixedcamid = fixed;
  } else {
    const std::array<double, 3> lookat = CameraLookat(camera, *s.model, data);
    s.camera.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) s.camera.lookat[i] = lookat[i];
    s.camera.distance = camera.distance_m;
    s.camera.azimuth = camera.azimuth_deg;
    s.camera.elevation = camera.elevation_deg;
  }

  // mjv_updateScene takes a mutable mjData for historical reasons; it only reads the state here
  // (no skins are edited, no perturbation is applied), which the determinism test checks.
  mjv_updateScene(s.model, const_cast<mjData*>(&data), &s.option, &s.perturb, &s.camera, mjCAT_ALL,
                  &s.scene);
  const mjrRect viewport{0, 0, s.options.width, s.options.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  mjr_render(viewport, &s.scene, &s.con);
  if (hud != nullptr) DrawHud(*hud, s.options.width, s.options.height, s.con);
  mjr_readPixels(s.raw.data(), nullptr, viewport, &s.con);

  const std::size_t row = static_cast<std::size_t>(s.options.width) * 3;
  for (int y = 0; y < s.options.height; ++y) {
    std::memcpy(s.image.rgb.data() + row * y, s.raw.data() + row * (s.options.height - 1 - y), row);
  }
  return s.image;
}

}  // namespace rad::render
