// The `rad` command-line program.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.h"

namespace {

int Run(int argc, char** argv) {
  CLI::App app{"rad: simulation and evaluation harness for robot-assisted dressing"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rad " RAD_VERSION);
  rad::app::Handler handler;
  rad::app::AddNluCommands(app, &handler);
  rad::app::AddSceneCommands(app, &handler);
  rad::app::AddSimCommands(app, &handler);
  rad::app::AddAsrCommands(app, &handler);
  rad::app::AddRunCommands(app, &handler);
  rad::app::AddHwCommands(app, &handler);
  rad::app::AddChatCommands(app, &handler);
  rad::app::AddVerifyCommands(app, &handler);
  rad::app::AddStudyCommands(app, &handler);
  rad::app::AddRosCommands(app, &handler);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors are exit code 2
  }
  if (!handler) return 0;
  try {
    return handler();
  } catch (const std::exception& e) {
    std::cerr << "rad: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {  // e.g. out of memory while building the command table
    std::cerr << "rad: error: " << e.what() << "\n";
    return 2;
  } catch (...) {
    std::cerr << "rad: error: unexpected failure\n";
    return 2;
  }
}
