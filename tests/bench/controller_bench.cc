// BM_ControllerTick: one DressingController tick while dressing (target: median <= 2 us,
// p99.9 <= 10 us, zero allocations); /0 without the safety monitors, /1 with every shipped
// property of models/verification/properties.yaml monitored in the tick (target: within 1.5x of
// /0, compared in one run; counters monitor_bytes and properties). A closed-loop dressing against
// the fake arm is recorded first; the timed loop replays its states into the controller, which then
// takes exactly the recorded path, so nothing but the tick is timed and no PauseTiming (about 2 us
// a pair, more than the tick) sits inside the loop. The latency counters come from a second pass
// that times each tick on its own over kLatencyDressings replays of the recording (about 200,000
// ticks, so p99.9 rests on some 200 samples above it, not on 25).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "fake_arm.h"
#include "rad/verification/monitor.h"

namespace rad::testing {
namespace {

// Replays of the recorded dressing in the latency pass.
constexpr int kLatencyDressings = 8;

struct TickInput {
  ArmState state;
  PersonPose pose;
};

// The dressing's requests, queued at every restart.
void QueueDressing(RequestQueue* queue) {
  queue->Push(Request::kStartDressing);
  queue->Push(Request::kGarmentReady);
}

// One whole dressing, to its terminal state, as the controller sees it tick by tick.
std::vector<TickInput> RecordDressing(const ControllerConfig& cfg) {
  FakeArm arm(cfg.motion.q_home);
  DressingController controller(cfg, TestKinematics());
  RequestQueue queue;
  std::vector<TickInput> ticks;
  ticks.reserve(200000);
  TickInput in;
  arm.Read(&in.state);
  controller.Reset(in.state);
  QueueDressing(&queue);
  while (!IsTerminal(controller.state()) && ticks.size() < 200000) {
    arm.Read(&in.state);
    in.pose = TestPose(in.state.time_s);
    ticks.push_back(in);
    arm.Write(controller.Tick(in.state, in.pose, &queue));
    controller.ClearEvents();
  }
  return ticks;
}

void BM_ControllerTick(benchmark::State& bench) {
  const ControllerConfig cfg;
  const std::vector<TickInput> ticks = RecordDressing(cfg);
  DressingController controller(cfg, TestKinematics());
  verification::Monitor monitor(verification::LoadPropertySet(std::string(RAD_MODELS_DIR) + "/" +
                                                              verification::kShippedPropertiesFile),
                                verification::ConfigConstants(cfg));
  const bool monitored = bench.range(0) != 0;
  if (monitored) controller.AttachMonitor(&monitor);
  RequestQueue queue;
  auto restart = [&] {
    controller.Reset(ticks.front().state);
    QueueDressing(&queue);
  };
  restart();
  std::size_t i = 0;
  for (auto _ : bench) {
    const TickInput& in = ticks[i];
    benchmark::DoNotOptimize(controller.Tick(in.state, in.pose, &queue));
    controller.ClearEvents();
    if (++i == ticks.size()) {  // once per dressing (tens of thousands of ticks)
      i = 0;
      restart();
    }
  }
  // Latency distribution: each tick of several replayed dressings timed on its own.
  std::vector<double> samples_us;
  samples_us.reserve(ticks.size() * kLatencyDressings);
  for (int d = 0; d < kLatencyDressings; ++d) {
    restart();
    for (const TickInput& in : ticks) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(controller.Tick(in.state, in.pose, &queue));
      const auto t1 = std::chrono::steady_clock::now();
      controller.ClearEvents();
      samples_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  std::sort(samples_us.begin(), samples_us.end());
  auto at = [&](double q) {
    return samples_us[static_cast<std::size_t>(q * static_cast<double>(samples_us.size() - 1))];
  };
  bench.counters["median_us"] = at(0.5);
  bench.counters["p99_us"] = at(0.99);
  bench.counters["p999_us"] = at(0.999);
  bench.counters["ticks_per_dressing"] = static_cast<double>(ticks.size());
  bench.counters["latency_samples"] = static_cast<double>(samples_us.size());
  bench.counters["properties"] = monitored ? monitor.size() : 0;
  bench.counters["monitor_bytes"] = monitored ? static_cast<double>(monitor.StateBytes()) : 0.0;
  if (monitored) {
    // Per property: its nodes' and rings' state, the figure verification.md reports.
    for (int p = 0; p < monitor.size(); ++p) {
      bench.counters["bytes_" + monitor.property(p).name] =
          static_cast<double>(monitor.StateBytes(p));
    }
  }
}
BENCHMARK(BM_ControllerTick)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(200000)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace rad::testing

BENCHMARK_MAIN();
