// rad scene export: writes the assembled dressing scene as one MJCF file, so that the exact
// simulated world can be opened in mujoco-simulate or timed with mujoco-testspeed.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "data_paths.h"
#include "rad/common/config_error.h"
#include "rad/sim/scene_builder.h"
#include "rad/sim/sim_config.h"

namespace rad::app {
namespace {

struct SceneOptions {
  std::string out_file;
  std::string posture;
  std::string config_file = Data().models + "/scene/sim.yaml";
  std::string models_dir = Data().models;
};

int RunExport(const SceneOptions& o) {
  try {
    sim::SimConfig config = sim::LoadSimConfig(o.config_file, o.models_dir);
    if (!o.posture.empty()) config.person.posture = o.posture;
    const sim::Posture posture = sim::ResolvePosture(config);
    sim::ScenePlacement placement;
    sim::ModelPtr model;
    const std::string xml = sim::AssembleScene(config, posture, &placement, &model);
    // Written beside the target and renamed over it, so a failed write leaves no partial file.
    const std::string partial = o.out_file + ".partial";
    std::ofstream out(partial, std::ios::binary);
    const bool written = out && (out << xml) && (out.close(), !out.fail());
    std::error_code ec;
    if (written) std::filesystem::rename(partial, o.out_file, ec);
    if (!written || ec) {
      const std::string why = ec ? ec.message() : std::strerror(errno);
      std::filesystem::remove(partial, ec);
      std::cerr << "rad scene export: cannot write " << o.out_file << ": " << why << "\n";
      return 2;
    }
    std::cout << "wrote " << o.out_file << " (posture '" << posture.name << "', " << model->nbody
              << " bodies, " << model->nv << " degrees of freedom); load keyframe 'start' for "
              << "the start pose\n";
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "rad scene export: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void AddSceneCommands(CLI::App& app, Handler* handler) {
  auto options = std::make_shared<SceneOptions>();
  CLI::App* scene = app.add_subcommand("scene", "The simulated dressing scene");
  scene->require_subcommand(1);
  CLI::App* exp = scene->add_subcommand(
      "export", "Write the assembled MJCF (Panda, person, chair, sleeve) to a file");
  exp->add_option("--out", options->out_file, "MJCF file to write")->required();
  exp->add_option("--posture", options->posture,
                  "Posture from the posture library (default: the config's)");
  exp->add_option("--config", options->config_file, "Simulation configuration (YAML)")
      ->capture_default_str();
  exp->add_option("--models", options->models_dir, "Folder the config's model paths are under")
      ->capture_default_str();
  exp->callback([options, handler] { *handler = [options] { return RunExport(*options); }; });
}

}  // namespace rad::app
