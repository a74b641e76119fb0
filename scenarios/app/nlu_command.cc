// rad nlu parse | evaluate: the NLU pipeline of any Rasa 3 project folder on the command line, as
// `rasa shell nlu` and `rasa test nlu`.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "data_paths.h"
#include "rad/dialogue/evaluation.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/rasa_json.h"
#include "rad/dialogue/training_data.h"

namespace rad::app {
namespace {

struct NluOptions {
  std::string data_dir = Data().models + "/dialogue";
  std::string test_file;
  std::string json_file;
};

dialogue::IntentClassifier TrainFrom(const std::string& dir) {
  const dialogue::DialogueData data = dialogue::LoadNluProject(dir);
  return dialogue::IntentClassifier::Train(data.nlu, data.config);
}

// One JSON object per input line; bad lines get an "error" object and the stream goes on.
int RunParse(const NluOptions& o) {
  const dialogue::IntentClassifier model = TrainFrom(o.data_dir);
  std::string line;
  std::size_t number = 0;
  while (std::getline(std::cin, line)) {
    ++number;
    std::cout << dialogue::ParseLine(model, line, number).dump() << "\n" << std::flush;
  }
  return 0;
}

int RunEvaluate(const NluOptions& o) {
  const dialogue::IntentClassifier model = TrainFrom(o.data_dir);
  const dialogue::NluData test = dialogue::LoadNluFile(o.test_file);
  const dialogue::EvaluationReport report = dialogue::Evaluate(model, test);
  std::cout << dialogue::FormatReport(report);
  if (!o.json_file.empty()) {
    // Written beside the target and renamed over it, so a failed write leaves no partial file.
    const std::string partial = o.json_file + ".partial";
    std::ofstream out(partial);
    const bool written =
        out && (out << dialogue::ToJson(report).dump(2) << "\n") && (out.close(), !out.fail());
    std::error_code ec;
    if (written) std::filesystem::rename(partial, o.json_file, ec);
    if (!written || ec) {
      const std::string why = ec ? ec.message() : std::strerror(errno);
      std::filesystem::remove(partial, ec);
      std::cerr << "rad nlu evaluate: cannot write " << o.json_file << ": " << why << "\n";
      return 2;
    }
  }
  return 0;
}

}  // namespace

void AddNluCommands(CLI::App& app, Handler* handler) {
  auto options = std::make_shared<NluOptions>();
  CLI::App* nlu = app.add_subcommand("nlu", "Intent recognition: parse messages, evaluate");
  nlu->require_subcommand(1);

  CLI::App* parse = nlu->add_subcommand(
      "parse", "Classify one message per stdin line; print one Rasa-style JSON object per line");
  parse
      ->add_option("--data", options->data_dir,
                   "Rasa 3 project: nlu.yml or data/*.yml, domain.yml, config.yml (optional)")
      ->capture_default_str();
  parse->callback([options, handler] { *handler = [options] { return RunParse(*options); }; });

  CLI::App* evaluate = nlu->add_subcommand(
      "evaluate", "Accuracy, per-intent precision/recall/F1 and confusion matrix on a test file");
  evaluate->add_option("--test", options->test_file, "Held-out examples in nlu.yml format")
      ->required();
  evaluate
      ->add_option("--data", options->data_dir,
                   "Rasa 3 project: nlu.yml or data/*.yml, domain.yml, config.yml (optional)")
      ->capture_default_str();
  evaluate->add_option("--json", options->json_file, "Also write the report as JSON here");
  evaluate->callback(
      [options, handler] { *handler = [options] { return RunEvaluate(*options); }; });
}

}  // namespace rad::app
