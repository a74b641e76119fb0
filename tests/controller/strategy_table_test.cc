// The strategies as a transition table: every request in every waiting or moving state, and a
// property test over random force traces and random requests.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "controller_rig.h"
#include "rad/controller/request_table.h"
#include "rad/verification/monitor.h"

namespace rad::testing {
namespace {

using S = ControllerState;
using R = Request;

// Brings a fresh rig into `target`; false if the script cannot.
bool DriveTo(Rig& rig, SpringSnag& snag, S target) {
  switch (target) {
    case S::kIdle:
      return true;
    case S::kAwaitGarment:
      rig.Send(R::kStartDressing);
      rig.Tick();
      return rig.controller().state() == target;
    default:
      break;
  }
  rig.Begin();
  switch (target) {
    case S::kDressing:
      return rig.RunUntil(
          [&] {
            return rig.controller().state() == S::kDressing &&
                   rig.controller().telemetry().last_waypoint == kHandAlign;
          },
          30.0);
    case S::kWaypointPause:
      return rig.RunUntilState(S::kWaypointPause, 30.0);
    case S::kUserPaused:
      if (!DriveTo(rig, snag, S::kDressing)) return false;
      rig.Send(R::kPause);
      rig.Tick();
      return rig.controller().state() == target;
    case S::kPainPrompt:
    case S::kSpeedCheck:
      if (!DriveTo(rig, snag, S::kDressing)) return false;
      rig.Send(R::kReportPain);
      if (target == S::kSpeedCheck) rig.Send(R::kMoreGentle);
      rig.Tick();
      return rig.controller().state() == target;
    case S::kSnagPrompt:
    case S::kSnagAssisting:
    case S::kSnagFollowUp: {
      rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
      if (!rig.RunUntilState(S::kSnagPrompt, 30.0)) return false;
      snag.released = true;  // so that a resume meets no force
      if (target == S::kSnagAssisting) rig.Send(R::kSnagAssist);
      if (target == S::kSnagFollowUp) rig.Send(R::kCannotResolve);
      rig.Tick();
      return rig.controller().state() == target;
    }
    default:
      return false;
  }
}

// The states DriveTo reaches: every waiting state and the dressing motion.
constexpr S kDrivable[] = {S::kIdle,          S::kAwaitGarment, S::kDressing,   S::kWaypointPause,
                           S::kUserPaused,    S::kPainPrompt,   S::kSpeedCheck, S::kSnagPrompt,
                           S::kSnagAssisting, S::kSnagFollowUp};

// Every request in every drivable state does what kRequestTable says: the row's next state one
// tick later (a request matching no row leaves the state alone), logged as acted on or not.
TEST(StrategyTable, EveryRequestInEveryWaitingOrMovingState) {
  for (const S from : kDrivable) {
    for (int ri = 0; ri < kNumRequests; ++ri) {
      const R r = static_cast<R>(ri);
      Rig rig(FastConfig());
      SpringSnag snag;
      snag.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
      ASSERT_TRUE(DriveTo(rig, snag, from)) << ToString(from);
      rig.Send(r);
      rig.Tick();
      const RequestRow* row = FindRequestRow(r, from, RequestConditions{});
      const S expected = row != nullptr ? row->next : from;
      EXPECT_EQ(rig.controller().state(), expected)
          << "from " << ToString(from) << " on " << ToString(r) << " got "
          << ToString(rig.controller().state());
      const Event* received = rig.Last(EventType::kRequestReceived);
      ASSERT_NE(received, nullptr);
      EXPECT_EQ(received->As<ev::RequestReceived>()->request, r);
      EXPECT_EQ(received->As<ev::RequestReceived>()->acted, row != nullptr)
          << ToString(from) << " " << ToString(r);
    }
  }
}

// The table's conditions: the baseline hears only start and garment_ready (and the emergency
// stop), pain off ignores pain requests, and the finishing travel can be paused only while it
// moves.
TEST(StrategyTable, ConditionsGateRows) {
  const RequestConditions baseline{.listening = false, .pain_enabled = false, .moving = true};
  EXPECT_NE(FindRequestRow(R::kStartDressing, S::kIdle, baseline), nullptr);
  EXPECT_NE(FindRequestRow(R::kGarmentReady, S::kAwaitGarment, baseline), nullptr);
  EXPECT_NE(FindRequestRow(R::kEmergencyStop, S::kDressing, baseline), nullptr);
  EXPECT_EQ(FindRequestRow(R::kAbort, S::kDressing, baseline), nullptr);
  EXPECT_EQ(FindRequestRow(R::kPause, S::kDressing, baseline), nullptr);
  const RequestConditions no_pain{.listening = true, .pain_enabled = false, .moving = true};
  EXPECT_EQ(FindRequestRow(R::kReportPain, S::kDressing, no_pain), nullptr);
  EXPECT_EQ(FindRequestRow(R::kMoreGentle, S::kDressing, no_pain), nullptr);
  EXPECT_NE(FindRequestRow(R::kPause, S::kDressing, no_pain), nullptr);
  EXPECT_NE(FindRequestRow(R::kPause, S::kFinishing, no_pain), nullptr);
  EXPECT_EQ(FindRequestRow(R::kPause, S::kFinishing, RequestConditions{}), nullptr);
  for (int i = 0; i < kNumControllerStates; ++i) {
    const auto s = static_cast<S>(i);
    for (int ri = 0; ri < kNumRequests; ++ri) {
      if (IsTerminal(s)) {
        EXPECT_EQ(FindRequestRow(static_cast<R>(ri), s, RequestConditions{}), nullptr)
            << ToString(s);
      }
    }
    EXPECT_EQ(FindRequestRow(R::kEmergencyStop, s, baseline) != nullptr, !IsTerminal(s))
        << ToString(s);
  }
}

// controller/README.md's "Requests by state" is kRequestTable rendered: a README drifting from
// the code fails here (paste the rendering printed below between the markers).
TEST(StrategyTable, ReadmeTableIsTheRequestTable) {
  std::ifstream in(std::string(RAD_SOURCE_DIR) + "/controller/README.md");
  ASSERT_TRUE(in) << "controller/README.md not found";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- request-table:begin -->\n";
  const std::string end = "<!-- request-table:end -->";
  const std::size_t a = text.find(begin);
  const std::size_t b = text.find(end);
  ASSERT_NE(a, std::string::npos) << "marker " << begin;
  ASSERT_NE(b, std::string::npos) << "marker " << end;
  ASSERT_LT(a, b);
  const std::string section = text.substr(a + begin.size(), b - a - begin.size());
  EXPECT_EQ(section, RequestTableMarkdown()) << "README section should read:\n"
                                             << RequestTableMarkdown();
}

// How many random traces the property test runs: 1,000 unless RAD_PROPERTY_TRACES says otherwise
// (the sanitizer suite runs 200, the instrumentation makes each trace about 15 times slower).
int PropertyTraces() {
  const char* text = std::getenv("RAD_PROPERTY_TRACES");
  const int n = text != nullptr ? std::atoi(text) : 0;
  return n > 0 ? n : 1000;
}

// Random snags, random requests, random modes: the path never advances into a hazardous force
// (every mode but the baseline), every run ends in a terminal state, at rest, and the online
// monitors of every shipped safety property (models/verification/properties.yaml) stay silent.
TEST(StrategyProperty, RandomTracesNeverAdvanceWhileHazardousAndAlwaysEnd) {
  const char* const modes[] = {"human", "autonomous", "hybrid"};
  const int traces = PropertyTraces();
  const verification::PropertySet properties = verification::LoadPropertySet(
      std::string(RAD_MODELS_DIR) + "/" + verification::kShippedPropertiesFile);
  int completed = 0;
  int aborted = 0;
  int stopped = 0;
  for (int seed = 0; seed < traces; ++seed) {
    std::mt19937 rng(seed);
    ControllerConfig cfg = FastConfig(modes[seed % 3]);
    cfg.motion.dressing_speed_mps = 0.25;
    cfg.motion.transit_speed_mps = 0.4;
    cfg.motion.max_accel_mps2 = 1.0;
    cfg.motion.waypoint_pause_s = 0.05;
    cfg.motion.pause_timeout_s = 2.0;
    cfg.snag.hold_before_compliance_s = 0.05;
    cfg.snag.recovery_compliance_s = 0.1;
    cfg.snag.reply_timeout_s = 1.5;
    cfg.snag.recovery_timeout_s = 3.0;
    cfg.gripper.grasp_time_s = 0.02;
    cfg.gripper.open_time_s = 0.02;
    Rig rig(cfg);
    verification::Monitor monitor(properties, verification::ConfigConstants(cfg));
    rig.controller().AttachMonitor(&monitor);
    // Up to three force bumps of random height, start and length.
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Bump {
      double t0, len, peak;
    };
    std::vector<Bump> bumps;
    const int n_bumps = static_cast<int>(u(rng) * 4);
    bumps.reserve(n_bumps);
    for (int i = 0; i < n_bumps; ++i)
      bumps.push_back({u(rng) * 6.0, 0.2 + u(rng) * 4.0, u(rng) * 60.0});
    rig.arm().SetForce([bumps](double t, const Eigen::Vector3d&) {
      double f = 0.0;
      for (const Bump& b : bumps) {
        if (t > b.t0 && t < b.t0 + b.len) f += b.peak * std::sin(M_PI * (t - b.t0) / b.len);
      }
      return Eigen::Vector3d(0.0, -f, 0.0);
    });
    // Random requests at random times.
    std::vector<std::pair<double, R>> requests;
    const int n_requests = static_cast<int>(u(rng) * 8);
    for (int i = 0; i < n_requests; ++i) {
      R r = static_cast<R>(static_cast<int>(u(rng) * (kNumRequests - 1)));  // no e-stop here
      requests.emplace_back(u(rng) * 8.0, r);
    }
    if (u(rng) < 0.05) requests.emplace_back(u(rng) * 8.0, R::kEmergencyStop);
    std::size_t violations = 0;
    rig.set_on_tick([&](Rig& r) {
      const auto& t = r.controller().telemetry();
      const bool advancing =
          t.state == S::kAligning || t.state == S::kDressing || t.state == S::kReapproaching;
      if (advancing && t.band == ForceBand::kHazardous) {
        if (violations == 0) {
          ADD_FAILURE() << "seed " << seed << " t=" << t.time_s << " " << ToString(t.state);
        }
        ++violations;
      }
      for (const auto& [when, req] : requests) {
        if (when > t.time_s - 5e-4 && when <= t.time_s + 5e-4) r.Send(req);
      }
    });
    rig.Begin();
    const bool ended = rig.RunToEnd(60.0);
    ASSERT_TRUE(ended) << "seed " << seed << " stuck in " << ToString(rig.controller().state());
    ASSERT_EQ(violations, 0u) << "seed " << seed;
    for (const Event& e : rig.events()) {
      if (const auto* v = e.As<ev::PropertyViolated>()) {
        ADD_FAILURE() << "seed " << seed << " (" << modes[seed % 3] << ") t=" << e.time_s
                      << ": property " << monitor.property(v->property).name << " violated";
      }
    }
    ASSERT_TRUE(IsTerminal(rig.controller().state()));
    completed += rig.controller().state() == S::kCompleted;
    aborted += rig.controller().state() == S::kAborted;
    stopped += rig.controller().state() == S::kEmergencyStopped;
  }
  // The traces must exercise every ending, or the property says little.
  // Every ending is reached often, in proportion to the traces run.
  EXPECT_GT(completed, traces / 20);
  EXPECT_GT(aborted, traces / 20);
  EXPECT_GT(stopped, traces / 200);
}

// Across the scenario tests every controller state is reachable; this one checks the rest.
TEST(StrategyTable, EveryStateIsReachable) {
  std::set<S> seen;
  auto run = [&](const ControllerConfig& cfg, bool snag_on, std::vector<std::pair<S, R>> replies) {
    Rig rig(cfg);
    SpringSnag snag;
    snag.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
    if (snag_on)
      rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
    rig.set_on_tick([&](Rig& r) {
      for (auto& [when, what] : replies) {
        if (r.controller().state() == when) {
          r.Send(what);
          when = S::kIdle;  // once
        }
      }
    });
    rig.Begin();
    rig.RunToEnd(120.0);
    seen.insert(rig.visited().begin(), rig.visited().end());
  };
  run(FastConfig(), false, {{S::kDressing, R::kPause}, {S::kUserPaused, R::kResume}});
  run(FastConfig(), true,
      {{S::kSnagPrompt, R::kSnagAssist},
       {S::kSnagAssisting, R::kCannotResolve},
       {S::kSnagFollowUp, R::kAbort}});
  run(FastConfig("autonomous"), true, {});
  run(FastConfig(), false,
      {{S::kDressing, R::kReportPain},
       {S::kPainPrompt, R::kMoreGentle},
       {S::kSpeedCheck, R::kEmergencyStop}});
  for (int i = 0; i < kNumControllerStates; ++i) {
    EXPECT_EQ(seen.count(static_cast<S>(i)), 1u) << ToString(static_cast<S>(i));
  }
}

}  // namespace
}  // namespace rad::testing
