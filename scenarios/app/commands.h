// Each command group of the `rad` program registers its subcommands here. A handler returns the
// process exit code: 0 success, 1 results outside the reference, 2 usage or input errors.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rad::app {

// Set by a subcommand's callback; main() runs it after parsing.
using Handler = std::function<int()>;

void AddNluCommands(CLI::App& app, Handler* handler);

}  // namespace rad::app
