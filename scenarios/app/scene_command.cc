#include "commands.h"

namespace rad::app {

// Registers nothing until this command group lands.
void AddSceneCommands(CLI::App& /*app*/, Handler* /*handler*/) {}

}  // namespace rad::app
