#include "commands.h"

namespace rad::app {

// Placeholder until the chatbot lands: registers nothing.
void AddNluCommands(CLI::App& /*app*/, Handler* /*handler*/) {}

}  // namespace rad::app
