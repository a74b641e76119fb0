// Simulation configuration and posture library loaders: any text either gives a configuration
// that loads back equal from what SimConfigToYaml writes, or throws ConfigError.
#include <cstdlib>
#include <string>

#include "fuzz_target.h"
#include "rad/common/config_error.h"
#include "rad/sim/sim_config.h"

namespace rad::fuzz {

RAD_FUZZ_TARGET(FuzzSimConfig) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sim::PostureLibrary library = sim::PostureLibraryFromString(text, "postures.yaml");
    // An accepted library must be accepted again from its own YAML.
    try {
      (void)sim::PostureLibraryFromString(sim::PostureLibraryToYaml(library), "round-trip.yaml");
    } catch (const ConfigError&) {
      std::abort();
    }
  } catch (const ConfigError&) {
  }
  sim::SimConfig config;
  try {
    config = sim::SimConfigFromString(text, "sim.yaml", "models");
  } catch (const ConfigError&) {
    return 0;
  }
  std::string again;
  try {
    again = sim::SimConfigToYaml(
        sim::SimConfigFromString(sim::SimConfigToYaml(config), "round-trip.yaml", "models"));
  } catch (const ConfigError&) {
    std::abort();
  }
  if (again != sim::SimConfigToYaml(config)) std::abort();  // written, read, written: the same
  return 0;
}

}  // namespace rad::fuzz
