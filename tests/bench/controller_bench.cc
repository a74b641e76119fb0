// BM_ControllerTick: one DressingController tick while dressing (target: median <= 2 us,
// p99.9 <= 10 us, zero allocations). The fake arm runs outside the timed region.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "fake_arm.h"

namespace rad::testing {
namespace {

void BM_ControllerTick(benchmark::State& bench) {
  ControllerConfig cfg;
  FakeArm arm(cfg.motion.q_home);
  DressingController controller(cfg, TestKinematics());
  RequestQueue queue;
  ArmState state;
  arm.Read(&state);
  controller.Reset(state);
  queue.Push(Request::kStartDressing);
  queue.Push(Request::kGarmentReady);
  std::vector<double> samples_us;
  samples_us.reserve(1 << 20);
  for (auto _ : bench) {
    bench.PauseTiming();
    arm.Read(&state);
    const PersonPose pose = TestPose(state.time_s);
    bench.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const ArmCommand command = controller.Tick(state, pose, &queue);
    const auto t1 = std::chrono::steady_clock::now();
    bench.PauseTiming();
    controller.ClearEvents();
    if (samples_us.size() < samples_us.capacity()) {
      samples_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    arm.Write(command);
    if (IsTerminal(controller.state())) {  // start a new dressing: keep measuring real work
      arm.Read(&state);
      controller.Reset(state);
      queue.Push(Request::kStartDressing);
      queue.Push(Request::kGarmentReady);
    }
    bench.ResumeTiming();
  }
  if (!samples_us.empty()) {
    std::sort(samples_us.begin(), samples_us.end());
    auto at = [&](double q) {
      return samples_us[static_cast<std::size_t>(q * (samples_us.size() - 1))];
    };
    bench.counters["median_us"] = at(0.5);
    bench.counters["p99_us"] = at(0.99);
    bench.counters["p999_us"] = at(0.999);
  }
}
BENCHMARK(BM_ControllerTick)->Iterations(200000);

}  // namespace
}  // namespace rad::testing

BENCHMARK_MAIN();
