// Controller configuration loader: any text either gives a validated configuration that reads
// back from its own YAML, or throws ConfigError.
#include <cstdlib>
#include <string>

#include "fuzz_target.h"
#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"
#include "rad/controller/controller_config.h"

namespace rad::fuzz {

RAD_FUZZ_TARGET(FuzzControllerConfig) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ControllerConfig config;
  try {
    YamlMap map(LoadYamlString(text, "fuzz.yaml"), "fuzz.yaml");
    config = ParseControllerConfig(map);
    map.Finish();
    ValidateControllerConfig(config, "fuzz.yaml");
  } catch (const ConfigError&) {
    return 0;
  }
  // A configuration that was accepted must be accepted again from what ToYaml writes.
  try {
    YamlMap again(ToYaml(config), "round-trip.yaml");
    const ControllerConfig back = ParseControllerConfig(again);
    again.Finish();
    ValidateControllerConfig(back, "round-trip.yaml");
  } catch (const ConfigError&) {
    std::abort();
  }
  return 0;
}

}  // namespace rad::fuzz
