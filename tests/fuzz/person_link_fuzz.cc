// The person link on arbitrary bytes: each line as the served world takes it from a driver, then
// one period of the participant with whatever it took, and each line as a driver takes it from a
// world. Nothing may crash or throw; a line the link refuses changes nothing.
#include <string>
#include <vector>

#include "fuzz_target.h"
#include "rad/runner/served_trial.h"
#include "rad/runner/served_world.h"
#include "rad/scenarios/scenario.h"

namespace rad::fuzz {
namespace {

// One human-intervention trial with a snag the participant frees, built once: the scene is
// compiled a single time and the participant lives on across inputs, as in a long session.
runner::ServedWorld& World() {
  static runner::ServedWorld* world = [] {
    const scenarios::TrialSet set = scenarios::ParseTrialSet(R"(set: fuzz
description: "person link fuzzing"
controller: {}
sim: {}
defaults: {mode: human}
trials:
  - id: trial_01
    seed: 7
    snags:
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, release: person, response: assist}
)",
                                                             "person_link_fuzz");
    runner::ServedWorldOptions o;
    o.models_dir = RAD_MODELS_DIR;
    auto* w = new runner::ServedWorld(set, set.trials.front(), o);
    w->Configure();
    w->Start();
    return w;
  }();
  return *world;
}

}  // namespace

RAD_FUZZ_TARGET(FuzzPersonLink) {
  runner::ServedWorld& world = World();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::vector<runner::PersonLink::Said> said;
  runner::PersonLink::World report;
  std::size_t start = 0;
  while (start <= bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    const std::string line = bytes.substr(start, end - start);
    std::string why;
    if (!world.TakeLine(line, &why) && why.empty()) __builtin_trap();  // a refusal says why
    runner::PersonLink::TakeLine(line, &said, &report);
    start = end + 1;
  }
  ArmState state;
  world.Read(&state);  // the participant's period with what was taken
  return 0;
}

}  // namespace rad::fuzz
