// rad::DressingController against rad::sim::SimBackend: the same controller the real arm runs,
// closed through MuJoCo's physics of the sleeve, the arm and the snag.
#include <gtest/gtest.h>

#include <algorithm>

#include "rad/controller/dressing_controller.h"
#include "sim_test_util.h"

namespace rad::sim::testing {
namespace {

const PandaKinematics& Kinematics() {
  static const PandaKinematics kKinematics =
      PandaKinematics::FromUrdfFile(RAD_MODELS_DIR "/panda.urdf");
  return kKinematics;
}

// Fabric caught on the robot's fixed frame a third of the way along the path: it never lets go.
SnagConfig SevereSnag() {
  SnagConfig s;
  s.name = "severe";
  s.kind = SnagKind::kFabricCaught;
  s.ring = 1;
  s.trigger_progress = 0.35;
  s.anchor = SnagAnchor::kWorld;
  s.stiffness_n_per_m = 1100.0;
  s.damping_ns_per_m = 10.0;
  s.slack_m = 0.005;
  s.release = SnagRelease::kNever;
  return s;
}

struct LoopRun {
  std::vector<Event> events;
  double max_force_n = 0.0;             // filtered magnitude the controller saw [N]
  double max_force_after_stop_n = 0.0;  // from the first hazardous crossing on [N]
  ControllerState final_state = ControllerState::kIdle;
  bool crossed = false;
  ControllerState state_at_crossing = ControllerState::kIdle;
  int warnings = 0;
};

// Runs the controller until `stop` holds or `max_s` of simulated time passed.
LoopRun Drive(SimConfig config, const std::string& strategy, bool pain,
              const std::function<bool(const DressingController&, double)>& stop, double max_s) {
  SimBackend sim(std::move(config));
  sim.Configure();
  sim.Start();
  ControllerConfig cc;
  cc.snag.strategy = strategy;
  cc.pain.enabled = pain;
  DressingController controller(cc, Kinematics());
  RequestQueue queue;
  ArmState state;
  sim.Read(&state);
  controller.Reset(state);
  queue.Push(Request::kStartDressing);
  queue.Push(Request::kGarmentReady);
  LoopRun run;
  while (state.time_s < max_s) {
    sim.Read(&state);
    const ArmCommand command =
        controller.Tick(state, sim.pose_source().Latest(state.time_s), &queue);
    const double f = controller.telemetry().force_n;
    run.max_force_n = std::max(run.max_force_n, f);
    for (const Event& e : controller.events()) {
      run.events.push_back(e);
      if (!run.crossed && e.type == EventType::kBandCrossed &&
          e.a == static_cast<uint8_t>(ForceBand::kHazardous)) {
        run.crossed = true;
        run.state_at_crossing = controller.state();  // after this very tick
      }
    }
    controller.ClearEvents();
    if (run.crossed) run.max_force_after_stop_n = std::max(run.max_force_after_stop_n, f);
    if (command.motion_finished || stop(controller, state.time_s)) break;
    EXPECT_NE(sim.Write(command), BackendStatus::kFault) << sim.LastError();
  }
  run.final_state = controller.state();
  run.warnings = sim.WarningCount();
  return run;
}

class ClosedLoop : public MujocoTest {};

TEST_F(ClosedLoop, NoSnagDressesToTheShoulderBelowThePotentialBand) {
  SimConfig config = DefaultConfig();
  config.snags.clear();
  const LoopRun run = Drive(
      config, "human", true, [](const DressingController&, double) { return false; }, 90.0);
  EXPECT_EQ(run.final_state, ControllerState::kCompleted);
  std::vector<int> reached;
  for (const Event& e : run.events) {
    if (e.type == EventType::kWaypointReached) reached.push_back(e.index);
  }
  EXPECT_EQ(reached, (std::vector<int>{kHandAlign, kWrist, kElbow, kShoulder}));
  EXPECT_LT(run.max_force_n, 15.0);
  EXPECT_GT(run.max_force_n, 0.5);  // the sleeve does drag: the force is measured, not absent
  EXPECT_EQ(run.warnings, 0);
}

TEST_F(ClosedLoop, SevereSnagWithTheHumanStrategyPausesInTheCrossingTickAndStaysBelow40N) {
  SimConfig config = DefaultConfig();
  config.snags = {SevereSnag()};
  const LoopRun run = Drive(
      config, "human", true,
      [](const DressingController& c, double) { return c.state() == ControllerState::kSnagPrompt; },
      90.0);
  ASSERT_TRUE(run.crossed);
  EXPECT_EQ(run.state_at_crossing, ControllerState::kSnagHold);
  EXPECT_EQ(run.final_state, ControllerState::kSnagPrompt);
  EXPECT_GT(run.max_force_n, 35.0);
  EXPECT_LT(run.max_force_after_stop_n, 40.0);
  EXPECT_EQ(run.warnings, 0);
}

TEST_F(ClosedLoop, TheSameSnagInTheBaselinePassesFortyNewtons) {
  SimConfig config = DefaultConfig();
  config.snags = {SevereSnag()};
  const LoopRun run = Drive(
      config, "none", false,
      [](const DressingController& c, double) { return c.telemetry().force_n > 45.0; }, 90.0);
  EXPECT_TRUE(run.crossed);
  EXPECT_GT(run.max_force_n, 40.0);
  bool paused = false;
  for (const Event& e : run.events) paused = paused || e.type == EventType::kPaused;
  EXPECT_FALSE(paused);  // nothing stopped the robot
}

}  // namespace
}  // namespace rad::sim::testing
