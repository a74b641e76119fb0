// rad verify: the safety properties over logged trials, offline.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "data_paths.h"
#include "rad/scenarios/verify.h"
#include "rad/verification/property.h"

namespace rad::app {
namespace {

struct VerifyArgs {
  std::string dir;
  std::string properties;
  bool json = false;
};

// 0 when every property holds in every trial, 1 on a violation; bad input throws (exit 2).
int RunVerify(const VerifyArgs& a) {
  const std::string file = a.properties.empty()
                               ? Data().models + "/" + verification::kShippedPropertiesFile
                               : a.properties;
  const verification::PropertySet properties = verification::LoadPropertySet(file);
  if (!std::filesystem::is_directory(a.dir)) {
    std::cerr << "rad: " << a.dir << " is not a folder (a run, a set or a trial of rad run)\n";
    return 2;
  }
  const auto dirs = scenarios::FindTrialDirs(a.dir);
  if (dirs.empty()) {
    std::cerr << "rad: no trial under " << a.dir
              << " (a trial folder has events.jsonl and timeseries.csv)\n";
    return 2;
  }
  std::vector<scenarios::TrialVerdict> verdicts;
  verdicts.reserve(dirs.size());
  for (const auto& d : dirs) verdicts.push_back(scenarios::VerifyTrialDir(d, properties));
  if (a.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& v : verdicts) j.push_back(scenarios::VerdictJson(v));
    std::cout << j.dump(2) << "\n";
  }
  int failing = 0;
  for (std::size_t i = 0; i < properties.properties.size(); ++i) {
    const verification::Property& p = properties.properties[i];
    int violations = 0;
    int trials = 0;
    for (const auto& v : verdicts) {
      violations += v.properties[i].violations;
      trials += v.properties[i].violations > 0 ? 1 : 0;
    }
    failing += violations > 0 ? 1 : 0;
    if (a.json) continue;
    std::cout << (violations == 0 ? "holds     " : "VIOLATED  ") << p.name << ": "
              << verdicts.size() << " trials checked, " << violations << " violations"
              << (violations > 0 ? " in " + std::to_string(trials) + " trials" : "") << "\n";
    for (const auto& v : verdicts) {
      for (const auto& d : v.properties[i].details) {
        std::cout << "    " << v.set << "/" << v.trial << " at " << FormatTime(d.time_s) << " s:\n";
        for (const std::string& line : d.trace) std::cout << "      " << line << "\n";
      }
    }
  }
  if (!a.json) {
    std::cout << (failing == 0
                      ? "all " + std::to_string(properties.properties.size()) + " properties hold"
                      : std::to_string(failing) + " of " +
                            std::to_string(properties.properties.size()) + " properties violated")
              << " over " << verdicts.size() << " trials (" << file << ")\n";
  }
  return failing == 0 ? 0 : 1;
}

}  // namespace

void AddVerifyCommands(CLI::App& app, Handler* handler) {
  auto args = std::make_shared<VerifyArgs>();
  CLI::App* verify = app.add_subcommand(
      "verify",
      "Check logged trials against the safety properties; exit 0 when all hold, 1 on a "
      "violation, 2 on bad input");
  verify->add_option("dir", args->dir, "A run's folder (--out of rad run/paper), a set or a trial")
      ->required();
  verify
      ->add_option("--properties", args->properties,
                   "Properties file (YAML; default models/verification/properties.yaml)")
      ->check(CLI::ExistingFile);
  verify->add_flag("--json", args->json, "Print the verdicts as JSON (one object per trial)");
  verify->callback([args, handler] { *handler = [args] { return RunVerify(*args); }; });
}

}  // namespace rad::app
