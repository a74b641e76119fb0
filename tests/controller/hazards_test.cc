// The hazard detectors one by one (a fake response records what they ask), and a detector added
// to the controller's list (the worked example of controller/README.md).
#include "rad/controller/hazards.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "controller_rig.h"

namespace rad::testing {
namespace {

struct FakeResponse final : HazardResponse {
  int stops = 0;
  int holds = 0;
  int pain_prompts = 0;
  std::vector<AbortReason> aborts;
  std::vector<double> speeds;  // asked by SlowDown [fraction]
  void StopForSnag() override { ++stops; }
  void Abort(AbortReason reason) override { aborts.push_back(reason); }
  void HoldForPerson() override { ++holds; }
  void AskGentlerOrAbort() override { ++pain_prompts; }
  void SlowDown(double speed_factor) override { speeds.push_back(speed_factor); }
};

// A detector's world: a force monitor, a pose filter and an event buffer, one tick at a time.
struct Bench {
  double now_s = 0.0;
  ControllerState state = ControllerState::kDressing;
  int last_waypoint = kWrist;
  double speed_factor = 1.0;
  Wrench wrench{};
  ForceMonitorConfig force_config;
  ForceMonitor force{force_config};
  MotionConfig motion;
  PoseFilter pose{motion};
  EventBuffer events;
  EventSink sink{now_s, force, events};
  FakeResponse response;

  void Tick(const std::vector<Hazard*>& hazards, double fy_n) {
    now_s += 1e-3;
    wrench[1] = fy_n;
    const HazardInput in{now_s, 1e-3, state, last_waypoint, speed_factor, wrench, force, pose};
    for (Hazard* h : hazards) h->Check(in, response);
  }
  void Report(const std::vector<Hazard*>& hazards, Request report) {
    const HazardInput in{now_s, 1e-3, state, last_waypoint, speed_factor, wrench, force, pose};
    for (Hazard* h : hazards) h->OnReport(report, in, response);
  }
  [[nodiscard]] int Count(EventType t) const {
    int n = 0;
    for (const Event& e : events) n += e.type() == t ? 1 : 0;
    return n;
  }
  // Events of payload type P for which `pred` holds.
  template <class P, class F>
  [[nodiscard]] int Count(F&& pred) const {
    int n = 0;
    for (const Event& e : events) {
      const P* p = e.As<P>();
      n += p != nullptr && pred(*p) ? 1 : 0;
    }
    return n;
  }
};

TEST(ForceBandHazard, StartsEscalatesStopsAndResolves) {
  for (const bool stops : {true, false}) {
    Bench b;
    SnagTracker snags(b.sink);
    ForceSensorHazard sensor(b.force, b.sink, stops);
    ForceBandHazard bands(sensor, snags, b.sink, stops);
    const std::vector<Hazard*> list{&sensor, &bands};
    b.Tick(list, 5.0);
    b.Tick(list, 20.0);  // potential: a snag starts, nothing stops
    EXPECT_EQ(b.Count(EventType::kSnagStarted), 1);
    EXPECT_EQ(b.response.stops, 0);
    b.Tick(list, 40.0);  // hazardous: escalates, stops in the same tick (unless the baseline)
    EXPECT_EQ(b.Count(EventType::kSnagEscalated), 1);
    EXPECT_EQ(b.response.stops, stops ? 1 : 0);
    EXPECT_NEAR(snags.current().peak_n, 40.0, 1e-9);
    b.Tick(list, 0.0);  // an escalated snag ends by force only without a strategy
    EXPECT_EQ(b.Count(EventType::kSnagResolved), stops ? 0 : 1);
    EXPECT_EQ(snags.current().active, stops);
    EXPECT_EQ(b.Count(EventType::kBandCrossed), 3);
    EXPECT_TRUE(b.response.aborts.empty());
  }
}

TEST(ForceBandHazard, ASnagThatNeverEscalatedEndsInTheNormalBand) {
  Bench b;
  SnagTracker snags(b.sink);
  ForceSensorHazard sensor(b.force, b.sink, true);
  ForceBandHazard bands(sensor, snags, b.sink, true);
  const std::vector<Hazard*> list{&sensor, &bands};
  b.Tick(list, 20.0);
  b.Tick(list, 25.0);
  b.Tick(list, 1.0);
  ASSERT_EQ(b.Count<ev::SnagResolved>([](const auto& p) { return !p.escalated; }), 1);
  EXPECT_EQ(snags.count(), 1);
  EXPECT_FALSE(snags.current().active);
}

TEST(ForceSensorHazard, InvalidReadingsFaultOnceAndAbortUnlessTheBaseline) {
  for (const bool aborts : {true, false}) {
    Bench b;
    ForceSensorHazard sensor(b.force, b.sink, aborts);
    const std::vector<Hazard*> list{&sensor};
    b.Tick(list, 1.0);
    for (int i = 0; i < b.force_config.max_invalid_samples + 5; ++i) {
      b.Tick(list, std::numeric_limits<double>::quiet_NaN());
    }
    EXPECT_EQ(b.Count<ev::SensorFault>(
                  [](const auto& p) { return p.kind == SensorFaultKind::kForceInvalid; }),
              1);
    EXPECT_EQ(b.response.aborts.size(), aborts ? 1u : 0u);
  }
}

TEST(PoseLossHazard, ReportsOncePerLossAndAbortsAfterTheLimitOnlyWhileThePathNeedsIt) {
  Bench b;
  PoseLossHazard loss(b.motion.pose_abort_s, b.sink);
  const std::vector<Hazard*> list{&loss};
  b.state = ControllerState::kWaypointPause;  // holding: no pose needed
  for (int i = 0; i < 100; ++i) {
    b.pose.Update(PersonPose{}, b.now_s, 1e-3);
    b.Tick(list, 0.0);
  }
  EXPECT_EQ(b.Count(EventType::kSensorFault), 0);
  b.state = ControllerState::kDressing;
  while (b.response.aborts.empty() && b.now_s < 2.0 * b.motion.pose_abort_s) {
    b.pose.Update(PersonPose{}, b.now_s, 1e-3);
    b.Tick(list, 0.0);
  }
  EXPECT_EQ(
      b.Count<ev::SensorFault>([](const auto& p) { return p.kind == SensorFaultKind::kPoseLost; }),
      1);
  ASSERT_EQ(b.response.aborts.size(), 1u);
  EXPECT_EQ(b.response.aborts[0], AbortReason::kPoseLost);
  // Timed from when the pose went stale (the first tick), not from when the path needed it.
  EXPECT_NEAR(b.now_s, b.motion.pose_abort_s, 0.01);
}

TEST(PainReportHazard, HoldsAsksSlowsDownAndAbortsBelowTheMinimum) {
  Bench b;
  const PainConfig pain;  // step 0.25, minimum 0.5
  PainReportHazard hazard(pain);
  const std::vector<Hazard*> list{&hazard};
  b.Tick(list, 20.0);  // readings alone ask nothing of it
  EXPECT_EQ(b.response.holds + b.response.stops + b.response.pain_prompts, 0);
  b.Report(list, Request::kReportPain);
  EXPECT_EQ(b.response.holds, 1);
  EXPECT_EQ(b.response.pain_prompts, 1);
  b.state = ControllerState::kPainPrompt;  // held already: no second hold
  b.Report(list, Request::kMoreGentle);
  EXPECT_EQ(b.response.holds, 1);
  ASSERT_EQ(b.response.speeds.size(), 1u);
  EXPECT_DOUBLE_EQ(b.response.speeds[0], 0.75);
  b.state = ControllerState::kDressing;  // asked while moving: hold first
  b.speed_factor = 0.5;
  b.Report(list, Request::kMoreGentle);  // 0.25 < the minimum: abort, no slower speed
  EXPECT_EQ(b.response.holds, 2);
  EXPECT_EQ(b.response.speeds.size(), 1u);
  ASSERT_EQ(b.response.aborts.size(), 1u);
  EXPECT_EQ(b.response.aborts[0], AbortReason::kMinimumSpeed);
  b.Report(list, Request::kPause);  // not a pain report
  EXPECT_EQ(b.response.holds, 2);
  EXPECT_EQ(b.response.aborts.size(), 1u);
}

// The worked example: a sleeve caught on the elbow. Past the elbow a force that stays in the
// potential band (which alone never stops the path) for more than `hold_s` counts as a snag.
// One class and one AddHazard line (a built-in one goes in the controller's list).
class ElbowCatchHazard final : public Hazard {
 public:
  static constexpr double kHoldS = 0.5;  // [s]
  void Reset() override { since_s_ = -1.0; }
  void Check(const HazardInput& in, HazardResponse& respond) override {
    const bool suspicious = in.state == ControllerState::kDressing && in.last_waypoint == kElbow &&
                            in.force.band() == ForceBand::kPotential;
    if (!suspicious) {
      since_s_ = -1.0;
      return;
    }
    if (since_s_ < 0.0) since_s_ = in.now_s;
    if (in.now_s - since_s_ > kHoldS) respond.StopForSnag();
  }

 private:
  double since_s_ = -1.0;  // when the force entered the potential band past the elbow [s]
};

TEST(Hazard, OneAddedDetectorRunsInTheTick) {
  for (const bool with_detector : {false, true}) {
    ElbowCatchHazard elbow;
    Rig rig(FastConfig());
    if (with_detector) rig.controller().AddHazard(&elbow);
    // 20 N (potential band) once past the elbow.
    rig.arm().SetForce([&](double, const Eigen::Vector3d&) {
      return Eigen::Vector3d(0.0, rig.controller().telemetry().last_waypoint >= kElbow ? 20.0 : 0.0,
                             0.0);
    });
    rig.Begin();
    if (with_detector) {
      ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 60.0));
      EXPECT_EQ(rig.Count(EventType::kSnagEscalated), 0);  // a potential-band snag
      EXPECT_EQ(rig.Count(EventType::kSnagStarted), 1);
    } else {
      ASSERT_TRUE(rig.RunToEnd(120.0));
      EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
      EXPECT_FALSE(rig.visited().count(ControllerState::kSnagHold));
    }
  }
}

TEST(Hazard, TheListHasRoomForAFewDetectors) {
  Rig rig(FastConfig());
  std::vector<ElbowCatchHazard> extra(DressingController::kMaxHazards);
  std::size_t added = 0;
  EXPECT_THROW(
      {
        for (ElbowCatchHazard& h : extra) {
          rig.controller().AddHazard(&h);
          ++added;
        }
      },
      std::length_error);
  EXPECT_EQ(added, DressingController::kMaxHazards - 4);  // four built-in detectors
}

}  // namespace
}  // namespace rad::testing
