// Real-time discipline of the loop itself: after the first tick, the control thread allocates
// nothing, through a dressing run with state changes, events and requests arriving from the
// non-real-time side. Allocations are counted per thread, so the drain side may allocate freely.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

#include "counting_new.h"
#include "hw_rig.h"

namespace rad::hw::testing {
namespace {

using rad::testing::CountedAllocations;
using rad::testing::CountOnThisThread;

// Starts counting after the first tick; stops the run after 700 ticks (through the safe stop,
// whose emergency-stop tick is counted too).
class StartCounting final : public TickObserver {
 public:
  void AfterTick(const ArmState&, const ArmCommand&) noexcept override {
    CountOnThisThread(true);  // on the control thread, from its first tick on
    if (++ticks >= 700) loop->RequestStop();
  }
  RealtimeLoop* loop = nullptr;
  std::atomic<int> ticks{0};
};

TEST(LoopAllocations, CounterSeesThisThread) {
  const long before = CountedAllocations();
  CountOnThisThread(true);
  int* p = new int(1);
  asm volatile("" : : "g"(p) : "memory");
  delete p;
  CountOnThisThread(false);
  EXPECT_EQ(CountedAllocations() - before, 1);
}

TEST(LoopAllocations, ControlThreadAllocatesNothingAfterItsFirstTick) {
  Session s(FastConfig(), /*request_start=*/false);  // the requests come from the drain side
  StartCounting observer;
  RealtimeLoop loop(&s.arm, &s.controller, &s.pose, &s.requests, TestLoopOptions(30.0));
  observer.loop = &loop;
  loop.set_observer(&observer);
  const long before = CountedAllocations();
  int sent = 0;
  std::uint64_t events = 0;
  const LoopStats stats =
      loop.Run([&](const Event&) { ++events; },
               [&] {
                 // From the dialogue's side: start, hand over, pause, resume.
                 const int t = observer.ticks.load();
                 const Request script[] = {Request::kStartDressing, Request::kGarmentReady,
                                           Request::kPause, Request::kResume};
                 if (sent < 4 && t > 50 + 150 * sent) {
                   s.requests.Push(script[sent++]);
                 }
               });
  EXPECT_EQ(sent, 4);
  EXPECT_EQ(stats.stop_reason, StopReason::kStopRequested);
  EXPECT_GT(stats.ticks, 100u);
  EXPECT_GE(events, 6u);  // state changes and requests made it through
  EXPECT_EQ(CountedAllocations() - before, 0);
}

}  // namespace
}  // namespace rad::hw::testing
