// Scenario loader: any text either parses into a trial set or throws ConfigError.
#include <string>

#include "fuzz_target.h"
#include "rad/common/config_error.h"
#include "rad/scenarios/scenario.h"

namespace rad::fuzz {

RAD_FUZZ_TARGET(FuzzScenario) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const scenarios::TrialSet set = scenarios::ParseTrialSet(text, "fuzz.yaml");
    (void)set;
  } catch (const ConfigError&) {
  }
  return 0;
}

}  // namespace rad::fuzz
