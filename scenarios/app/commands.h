// Each command group of the `rad` program registers its subcommands here. A handler returns the
// process exit code: 0 success, 1 results outside the reference, 2 usage or input errors.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace rad::app {

// Set by a subcommand's callback; main() runs it after parsing.
using Handler = std::function<int()>;

void AddNluCommands(CLI::App& app, Handler* handler);     // rad nlu parse|evaluate
void AddSceneCommands(CLI::App& app, Handler* handler);   // rad scene export
void AddRunCommands(CLI::App& app, Handler* handler);     // rad run|paper|diff|validate
void AddHwCommands(CLI::App& app, Handler* handler);      // rad hw
void AddChatCommands(CLI::App& app, Handler* handler);    // rad chat
void AddVerifyCommands(CLI::App& app, Handler* handler);  // rad verify
void AddStudyCommands(CLI::App& app, Handler* handler);   // rad study
void AddRosCommands(CLI::App& app, Handler* handler);     // rad ros run|chat
void AddSimCommands(CLI::App& app, Handler* handler);     // rad sim serve
void AddAsrCommands(CLI::App& app, Handler* handler);     // rad asr transcribe|evaluate

}  // namespace rad::app
