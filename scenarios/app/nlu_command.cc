// rad nlu parse | evaluate | serve: the NLU pipeline of any Rasa 3 project folder on the command
// line, as `rasa shell nlu` and `rasa test nlu`, and behind Rasa's HTTP API, as `rasa run`.
#include <pthread.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "commands.h"
#include "data_paths.h"
#include "rad/dialogue/evaluation.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/nlu_server.h"
#include "rad/dialogue/rasa_api.h"
#include "rad/dialogue/rasa_json.h"
#include "rad/dialogue/training_data.h"

namespace rad::app {
namespace {

struct NluOptions {
  std::string data_dir = Data().models + "/dialogue";
  std::string test_file;
  std::string json_file;
  dialogue::NluServerOptions server;  // rad nlu serve
};

// Serves until SIGINT or SIGTERM (then exit 0); exit 2 when the data is malformed or the address
// cannot be bound.
int RunServe(const NluOptions& o) {
  const dialogue::DialogueData data = dialogue::LoadDialogueData(o.data_dir);
  dialogue::RasaApiOptions api_options;
  api_options.version = RAD_VERSION;
  dialogue::RasaApi api(data, o.data_dir, api_options);

  dialogue::NluServer server(&api, o.server);
  const int port = server.Bind();
  if (port <= 0) {
    std::cerr << "rad nlu serve: cannot listen on " << o.server.bind << ":" << o.server.port
              << " (in use, or not an address of this machine)\n";
    return 2;
  }
  // SIGINT and SIGTERM stop the server from a thread of their own (stop() is not safe in a
  // signal handler).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  std::atomic<bool> done{false};
  std::thread stopper([&] {
    const timespec poll{0, 100'000'000};  // 0.1 s: how soon the thread sees that serving ended
    bool stopping = false;
    while (!done) {
      stopping = stopping || sigtimedwait(&stop_signals, nullptr, &poll) > 0;
      // Once it runs (a signal may come before Listen() has started), and only once.
      if (stopping && server.IsRunning()) {
        server.Stop();
        break;
      }
    }
  });
  std::cout << "rad nlu serve: listening on http://" << o.server.bind << ":" << port << " (model "
            << api.model_id() << ", " << o.server.threads << " threads; Ctrl-C stops)" << std::endl;
  const bool served = server.Listen();
  done = true;
  stopper.join();
  std::cout << "rad nlu serve: stopped" << std::endl;
  return served ? 0 : 2;
}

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

  CLI::App* serve = nlu->add_subcommand(
      "serve",
      "A Rasa-compatible HTTP server: POST /model/parse, POST /webhooks/rest/webhook, GET "
      "/status, /version");
  serve
      ->add_option("--data", options->data_dir,
                   "Rasa 3 project with the dialogue's domain (responses)")
      ->capture_default_str();
  serve->add_option("--bind", options->server.bind, "Address to listen on")->capture_default_str();
  serve->add_option("--port", options->server.port, "Port (0: a free one, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve->add_option("--threads", options->server.threads, "Connections served at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  serve
      ->add_option("--max-body", options->server.max_body_bytes,
                   "Largest request body [bytes] (413 beyond)")
      ->check(CLI::Range(16, 16 * 1024 * 1024))
      ->capture_default_str();
  serve->add_option("--timeout", options->server.timeout_s, "Per read or write on a connection [s]")
      ->check(CLI::Range(1, 600))
      ->capture_default_str();
  serve->callback([options, handler] { *handler = [options] { return RunServe(*options); }; });
}

}  // namespace rad::app
