// rad run | paper | validate | chat: the scenario runner on the command line. Only `validate`
// is registered until the simulator can be plugged in.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "rad/common/config_error.h"
#include "rad/scenarios/scenario.h"

namespace rad::app {
namespace {

// Loads every file; prints one line per file (ok with counts, or file:line:column: message).
int RunValidate(const std::vector<std::string>& files) {
  int code = 0;
  for (const std::string& file : files) {
    try {
      const scenarios::TrialSet set = scenarios::LoadTrialSet(file);
      std::size_t snags = 0;
      for (const auto& t : set.trials) snags += t.snags.size();
      std::cout << file << ": ok, set '" << set.name << "', " << set.trials.size() << " trials, "
                << snags << " snags scheduled\n";
    } catch (const ConfigError& e) {
      std::cerr << e.what() << "\n";
      code = 2;
    }
  }
  return code;
}

}  // namespace

void AddRunCommands(CLI::App& app, Handler* handler) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* validate =
      app.add_subcommand("validate", "Check scenario files; errors name file:line:column");
  validate->add_option("files", *files, "Scenario files (YAML)")->required();
  validate->callback([files, handler] { *handler = [files] { return RunValidate(*files); }; });
}

}  // namespace rad::app
