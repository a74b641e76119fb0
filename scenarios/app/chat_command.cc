#include "commands.h"

namespace rad::app {

// Registers nothing until the interactive session lands.
void AddChatCommands(CLI::App& /*app*/, Handler* /*handler*/) {}

}  // namespace rad::app
