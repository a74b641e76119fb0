// Real-time discipline: the control tick allocates nothing.
#include <gtest/gtest.h>

#include "controller_rig.h"
#include "counting_new.h"
#include "rad/verification/monitor.h"

namespace rad::testing {
namespace {

TEST(RealTime, CounterSeesAllocations) {
  const long before = AllocationCount();
  int* p = new int(3);
  asm volatile("" : : "g"(p) : "memory");  // keep the pair from being elided
  delete p;
  EXPECT_EQ(AllocationCount() - before, 1);
}

// 100,000 ticks through dressing, a snag with autonomous recovery, pain, pause and abort, with
// every shipped safety property monitored in the tick, counting only inside
// DressingController::Tick.
TEST(RealTime, ControllerTickAllocatesNothingOver100000Ticks) {
  ControllerConfig cfg = FastConfig("hybrid");
  FakeArm arm(cfg.motion.q_home);
  DressingController controller(cfg, TestKinematics());
  verification::Monitor monitor(verification::LoadPropertySet(std::string(RAD_MODELS_DIR) + "/" +
                                                              verification::kShippedPropertiesFile),
                                verification::ConfigConstants(cfg));
  controller.AttachMonitor(&monitor);
  SpringSnag snag;
  snag.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
  arm.SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  RequestQueue queue;
  ArmState state;
  arm.Read(&state);
  controller.Reset(state);
  queue.Push(Request::kStartDressing);
  queue.Push(Request::kGarmentReady);
  long allocations = 0;
  int ticks = 0;
  for (; ticks < 100000; ++ticks) {
    if (ticks == 30000) snag.released = true;
    if (ticks == 40000) queue.Push(Request::kReportPain);
    if (ticks == 40100) queue.Push(Request::kMoreGentle);
    if (ticks == 40200) queue.Push(Request::kSpeedOk);
    if (ticks == 45000) queue.Push(Request::kPause);
    if (ticks == 46000) queue.Push(Request::kResume);
    if (ticks == 47000 && controller.state() == ControllerState::kSnagPrompt) {
      queue.Push(Request::kSnagFixed);
    }
    arm.Read(&state);
    const PersonPose pose = TestPose(state.time_s);
    const long before = AllocationCount();
    const ArmCommand command = controller.Tick(state, pose, &queue);
    controller.ClearEvents();
    allocations += AllocationCount() - before;
    arm.Write(command);
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(ticks, 100000);
  EXPECT_GT(controller.telemetry().snag_count, 0);  // the snag path was exercised
}

}  // namespace
}  // namespace rad::testing
