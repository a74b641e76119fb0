#include "rad/render/camera_preset.h"

#include <cmath>

#include "rad/common/yaml_reader.h"
#include "rad/render/image.h"

namespace rad::render {
namespace {

std::array<double, 3> ToArray(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

int BodyId(const CameraPreset& preset, const mjModel& model) {
  if (preset.track_body.empty()) return -1;
  return mj_name2id(&model, mjOBJ_BODY, preset.track_body.c_str());
}

}  // namespace

std::vector<CameraPreset> DefaultCameraPresets() {
  std::vector<CameraPreset> presets(3);
  presets[0].name = "side";
  presets[0].lookat = {0.35, 0.1, 0.25};
  presets[0].distance_m = 2.4;
  presets[0].azimuth_deg = 90.0;
  presets[0].elevation_deg = -15.0;
  presets[1].name = "front";
  presets[1].lookat = {0.35, 0.1, 0.25};
  presets[1].distance_m = 2.4;
  presets[1].azimuth_deg = 0.0;
  presets[1].elevation_deg = -20.0;
  presets[2].name = "arm";
  presets[2].lookat = {0.5, 0.15, 0.1};
  presets[2].distance_m = 0.8;
  presets[2].azimuth_deg = 45.0;
  presets[2].elevation_deg = -30.0;
  presets[2].track_body = "person_forearm";
  return presets;
}

std::string DefaultCameraFile() { return std::string(RAD_MODELS_DIR) + "/render/cameras.yaml"; }

std::vector<CameraPreset> LoadCameraPresets(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  YamlMap top(root, path);
  const YAML::Node cameras = top.Required("cameras");
  top.Finish();
  if (!cameras.IsMap() || cameras.size() == 0) {
    throw YamlError(path, cameras, "'cameras' must be a non-empty mapping of name to preset");
  }
  std::vector<CameraPreset> presets;
  for (const auto& entry : cameras) {
    CameraPreset preset;
    preset.name = entry.first.as<std::string>();
    for (const CameraPreset& earlier : presets) {
      if (earlier.name == preset.name) {
        throw YamlError(path, entry.first, "camera preset '" + preset.name + "' is defined twice");
      }
    }
    YamlMap map(entry.second, path, "cameras." + preset.name);
    preset.lookat = ToArray(map.Doubles("lookat", {0.0, 0.0, 0.5}, 3, -100.0, 100.0));
    preset.distance_m = map.Double("distance_m", 2.0, 0.01, 100.0);
    preset.azimuth_deg = map.Double("azimuth_deg", 90.0, -360.0, 360.0);
    preset.elevation_deg = map.Double("elevation_deg", -20.0, -90.0, 90.0);
    preset.track_body = map.String("track_body", "");
    preset.track_offset = ToArray(map.Doubles("track_offset", {0.0, 0.0, 0.0}, 3, -10.0, 10.0));
    preset.model_camera = map.String("model_camera", "");
    map.Finish();
    presets.push_back(std::move(preset));
  }
  return presets;
}

const CameraPreset& FindCamera(const std::vector<CameraPreset>& presets, const std::string& name) {
  std::string known;
  for (const CameraPreset& preset : presets) {
    if (preset.name == name) return preset;
    known += (known.empty() ? "" : ", ") + preset.name;
  }
  throw RenderError("no camera preset named '" + name + "'; known presets: " + known);
}

int ModelCameraId(const CameraPreset& preset, const mjModel& model) {
  if (preset.model_camera.empty()) return -1;
  return mj_name2id(&model, mjOBJ_CAMERA, preset.model_camera.c_str());
}

bool TracksBody(const CameraPreset& preset, const mjModel& model) {
  return BodyId(preset, model) >= 0;
}

std::array<double, 3> CameraLookat(const CameraPreset& preset, const mjModel& model,
                                   const mjData& data) {
  const int body = BodyId(preset, model);
  if (body < 0) return preset.lookat;
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = data.xpos[3 * body + i] + preset.track_offset[i];
  if (!std::isfinite(out[0]) || !std::isfinite(out[1]) || !std::isfinite(out[2])) {
    return preset.lookat;  // a diverged body must not take the camera with it
  }
  return out;
}

}  // namespace rad::render
