// The control side of a Session is what runs on the real-time thread in `rad run --realtime`:
// reading the simulator through the robot's model and the faults, the tick, the world step
// (reports, the person's actions, sampling) and the write must allocate nothing. Here both sides
// run on one thread, period by period, with allocations counted only around the control side,
// through a trial with a snag, a NaN force fault and a pose jump, while the participant talks.
#include <gtest/gtest.h>

#include <algorithm>

#include "counting_new.h"
#include "rad/runner/session.h"

namespace rad::runner {
namespace {

using rad::testing::CountedAllocations;
using rad::testing::CountOnThisThread;

constexpr const char* kSet = R"(
set: alloc
description: "a snag, a NaN reading and a pose jump"
defaults:
  mode: human
  time_limit_s: 60
  participant: {reaction_delay_s: 0.2, typing_speed_cps: 40}
trials:
  - id: t
    seed: 5
    snags:
      - {at: {path_fraction: 0.1}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 350, slack_m: 0.0, breakaway_n: 20.0}
    faults:
      - {kind: force_nan, at_s: 3.0, duration_s: 0.005}
      - {kind: pose_jump, at_s: 2.5, duration_s: 0.5, value: 0.02}
)";

TEST(SessionAllocations, TheControlSideAllocatesNothing) {
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  const scenarios::TrialSet set = scenarios::ParseTrialSet(kSet, "alloc.yaml");
  RunOptions options;
  options.models_dir = RAD_MODELS_DIR;
  hw::FaultPlan robot;  // the real robot's model in front, as in --realtime
  robot.reflex_force_n = 200.0;
  Session session(set, set.trials[0], *models, options, nullptr, nullptr, &robot);
  session.Begin();
  const long start = CountedAllocations();
  int periods = 0;
  long worst = 0;
  for (; periods < 20000; ++periods) {
    ArmState state;
    const long before = CountedAllocations();
    CountOnThisThread(periods > 0);  // the first period may touch lazily built state
    session.backend().Read(&state);
    const ArmCommand command =
        session.controller().Tick(state, session.pose().Latest(state.time_s), &session.requests());
    CountOnThisThread(false);
    for (const Event& e : session.controller().events()) session.Deliver(e);
    session.controller().ClearEvents();
    CountOnThisThread(periods > 0);
    session.BeforeWrite(state, command);
    if (!command.motion_finished) session.backend().Write(command);
    CountOnThisThread(false);
    worst = std::max(worst, CountedAllocations() - before);
    session.Converse();
    if (command.motion_finished) break;
  }
  session.End();
  EXPECT_EQ(CountedAllocations() - start, 0) << "worst period: " << worst;
  // The run did what it should: the participant talked, the snag caught and slipped free, and
  // samples were taken.
  EXPECT_GT(periods, 3000);
  EXPECT_TRUE(session.sim().Snag(0).released);
  EXPECT_FALSE(session.record().chat.empty());
  EXPECT_GT(session.record().samples.size(), 100u);
}

}  // namespace
}  // namespace rad::runner
