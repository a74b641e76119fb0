// Named viewpoints for renders: one of the model's own cameras, a free camera following a body,
// or a free camera aimed at a fixed world point; each falls back to the next when the model lacks
// the named camera or body.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace rad::render {

struct CameraPreset {
  std::string name;
  std::array<double, 3> lookat{0.0, 0.0, 0.5};  // world point aimed at when no body is tracked (m)
  double distance_m = 2.0;                      // from the look-at point (m)
  double azimuth_deg = 90.0;                    // about world z, 0 looks along +x (deg)
  double elevation_deg = -20.0;                 // negative looks down (deg)
  std::string track_body;                       // body to follow; empty: fixed look-at
  std::array<double, 3> track_offset{0.0, 0.0, 0.0};  // added to the body's position (m)
  std::string model_camera;  // camera defined in the MJCF to use instead, when the model has it
};

// The built-in presets: "side", "front" and "arm" (close-up following `person_forearm`), aimed
// at the dressing scene: robot base at the origin, the person's left shoulder near (0.6, 0.2, 0.2).
[[nodiscard]] std::vector<CameraPreset> DefaultCameraPresets();

// Reads presets from YAML (`cameras: {name: {lookat, distance_m, azimuth_deg, elevation_deg,
// track_body, track_offset, model_camera}}`), strictly: unknown keys and out-of-range values are
// errors.
// @throws ConfigError naming file, line and column.
[[nodiscard]] std::vector<CameraPreset> LoadCameraPresets(const std::string& path);

// The shipped file, models/render/cameras.yaml.
[[nodiscard]] std::string DefaultCameraFile();

// The preset called `name`. @throws RenderError listing the known names.
[[nodiscard]] const CameraPreset& FindCamera(const std::vector<CameraPreset>& presets,
                                             const std::string& name);

// The point the camera aims at for this state: the tracked body's position plus the offset when
// the body exists, otherwise the fixed look-at (m).
[[nodiscard]] std::array<double, 3> CameraLookat(const CameraPreset& preset, const mjModel& model,
                                                 const mjData& data);

// True when the preset follows a body the model has.
[[nodiscard]] bool TracksBody(const CameraPreset& preset, const mjModel& model);

// Id of the model camera the preset names, or -1 when it names none or the model lacks it.
[[nodiscard]] int ModelCameraId(const CameraPreset& preset, const mjModel& model);

}  // namespace rad::render
