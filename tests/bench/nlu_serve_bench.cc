// rad nlu serve over loopback: 8 concurrent clients, each on a kept-alive connection, send
// POST /model/parse (BM_NluServeParse) or POST /webhooks/rest/webhook (BM_NluServeWebhook) 250
// times; reports requests per second and the median, p99 and largest latency (counters
// req_per_s, p50_ms, p99_ms, max_ms). The server is the one `rad nlu serve` runs (rad::nlu_server),
// in-process.
#include <benchmark/benchmark.h>
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rad/dialogue/nlu_server.h"
#include "rad/dialogue/rasa_api.h"
#include "rad/dialogue/training_data.h"

namespace {

constexpr int kClients = 8;
constexpr int kRequestsPerClient = 250;

const std::vector<std::string> kMessages = {
    "slow down please",         "ouch",         "I can't free it, the sleeve is stuck on my elbow",
    "have a go yourself",       "contniue",     "stop!",
    "purple monkey dishwasher", "yes carry on",
};

void Serve(benchmark::State& state, const std::string& path, bool webhook) {
  rad::dialogue::RasaApi api(
      rad::dialogue::LoadDialogueData(std::string(RAD_MODELS_DIR) + "/dialogue"), "bench");
  rad::dialogue::NluServerOptions options;
  options.port = 0;
  options.threads = kClients;
  rad::dialogue::NluServer server(&api, options);
  const int port = server.Bind();
  if (port <= 0) {
    state.SkipWithError("cannot bind a loopback port");
    return;
  }
  std::thread listener([&server] { server.Listen(); });
  std::vector<double> latencies_ms;
  std::mutex mutex;
  int failures = 0;
  for (auto _ : state) {
    latencies_ms.clear();
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> clients;
    clients.reserve(kClients);
    for (int c = 0; c < kClients; ++c) {
      clients.emplace_back([&, c] {
        httplib::Client client("127.0.0.1", port);
        client.set_keep_alive(true);
        client.set_tcp_nodelay(true);
        std::vector<double> mine;
        int failed = 0;
        for (int i = 0; i < kRequestsPerClient; ++i) {
          const std::string& text = kMessages[(c + i) % kMessages.size()];
          const std::string body =
              webhook ? R"({"sender": "c)" + std::to_string(c) + R"(", "message": ")" + text + "\"}"
                      : R"({"text": ")" + text + "\"}";
          const auto t0 = std::chrono::steady_clock::now();
          const auto r = client.Post(path.c_str(), body, "application/json");
          mine.push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                  .count());
          failed += (r && r->status == 200) ? 0 : 1;
        }
        const std::lock_guard<std::mutex> lock(mutex);
        latencies_ms.insert(latencies_ms.end(), mine.begin(), mine.end());
        failures += failed;
      });
    }
    for (auto& t : clients) t.join();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(wall);
  }
  server.Stop();
  listener.join();
  if (failures > 0) state.SkipWithError("some requests failed");
  std::sort(latencies_ms.begin(), latencies_ms.end());
  const auto at = [&](double q) {
    return latencies_ms[static_cast<std::size_t>(q * static_cast<double>(latencies_ms.size() - 1))];
  };
  const double n = static_cast<double>(kClients * kRequestsPerClient);
  state.counters["req_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["p50_ms"] = at(0.50);
  state.counters["p99_ms"] = at(0.99);
  state.counters["max_ms"] = latencies_ms.back();
}

void BM_NluServeParse(benchmark::State& state) { Serve(state, "/model/parse", false); }
void BM_NluServeWebhook(benchmark::State& state) { Serve(state, "/webhooks/rest/webhook", true); }
BENCHMARK(BM_NluServeParse)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_NluServeWebhook)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
BENCHMARK_MAIN();
