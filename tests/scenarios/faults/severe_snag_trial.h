// The trial the fault tests disturb: a short human-strategy dressing with one severe snag
// (caught on the robot's side, freed by the person), and run options writing to a fresh folder.
#pragma once

#include <filesystem>
#include <string>

#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"

namespace rad::runner::testing {

// The set `name` with its one trial `base`; `sections` (YAML, e.g. a `controller:` or `sim:`
// block) go between the description and the defaults; `response` is the person's answer when
// asked about the snag.
inline scenarios::TrialSet SevereSnagSet(const std::string& name, const std::string& description,
                                         const std::string& sections,
                                         const std::string& response = "assist") {
  const std::string yaml = "set: " + name + "\ndescription: \"" + description + "\"\n" + sections +
                           R"(
defaults:
  mode: human
  time_limit_s: 150
  participant: {reaction_delay_s: 0.5, typing_speed_cps: 40, fixing_time_s: 2.0}
trials:
  - id: base
    seed: 7
    snags:
      - {at: {path_fraction: 0.4}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: )" +
                           response + R"(, fixing_time_s: 2.0}
)";
  return scenarios::ParseTrialSet(yaml, name + ".yaml");
}

// Options for the test's models, writing under the build folder's `folder`, emptied first.
inline RunOptions FreshRunOptions(const std::string& folder) {
  RunOptions options;
  options.models_dir = RAD_MODELS_DIR;
  options.out_dir = std::filesystem::path(RAD_BINARY_DIR) / folder;
  std::filesystem::remove_all(options.out_dir);
  return options;
}

}  // namespace rad::runner::testing
