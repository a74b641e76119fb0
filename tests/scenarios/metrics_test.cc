// Table figures from synthetic event sequences, emitted in the order the dressing controller
// emits them (see controller/src/dressing_controller.cc); expectations are worked out by hand.
#include "rad/scenarios/metrics.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

#include "event_script.h"

namespace rad::scenarios {
namespace {

TEST(MetricsTest, HumanTrial) {
  const Log l = HumanTrial();
  const TrialSummary s = SummarizeTrial("t", StrategyMode::kHuman, l.events, HumanSamples());
  EXPECT_EQ(s.snags, 3);
  EXPECT_EQ(s.potential_snags, 1);
  EXPECT_EQ(s.potential_resolved, 1);
  EXPECT_EQ(s.escalated_snags, 2);
  EXPECT_EQ(s.escalated_resolved, 1);
  EXPECT_EQ(s.escalated_aborted, 1);
  EXPECT_EQ(s.aborts, 1);
  EXPECT_EQ(s.hazardous_entries, 1);  // snag 2's crossing was not logged as a band event here
  EXPECT_DOUBLE_EQ(s.potential_force_n.min, 22.0);
  EXPECT_DOUBLE_EQ(s.potential_time_s.max, 1.5);
  EXPECT_DOUBLE_EQ(s.resolved_force_n.max, 36.0);
  EXPECT_DOUBLE_EQ(s.resolved_time_s.min, 6.5);
  EXPECT_DOUBLE_EQ(s.aborted_force_n.max, 37.5);
  EXPECT_DOUBLE_EQ(s.aborted_time_s.min, 53.0 - 21.0);
  ASSERT_EQ(s.recovery_durations_s.size(), 1u);
  EXPECT_EQ(s.trajectory_pauses, 2);
  EXPECT_EQ(s.snag_prompts, 2);
  EXPECT_EQ(s.replies, 5);  // assist, fixed, assist, cannot resolve, abort
  EXPECT_EQ(s.waypoint_reached, "LWRS");
  EXPECT_EQ(s.outcome, "aborted");
  EXPECT_EQ(s.abort_reason, "user_request");
  EXPECT_DOUBLE_EQ(s.duration_s, 70.0);
  EXPECT_EQ(s.attempts, 0);
  EXPECT_EQ(s.timeouts, 0);
}

TEST(MetricsTest, AutonomousTrialCountsAttemptsPerSnag) {
  Log l;
  l.Add(8.0, ev::SnagStarted{0}, 15.0);
  l.Add(10.0, ev::SnagEscalated{0}, 35.3).Add(10.0, ev::Paused{});
  l.Add(10.4, ev::ComplianceOn{}).State(10.4, CS::kRecoveryCompliance, CS::kSnagHold);
  l.Add(11.4, ev::RecoveryAttempt{.attempt = 1}).Add(11.4, ev::ComplianceOff{});
  l.Add(20.0, ev::SnagResolved{0, 10.0, 1, 35.5, true}, 9.0);
  l.Add(30.0, ev::SnagStarted{1}, 15.5);
  l.Add(31.0, ev::SnagEscalated{1}, 35.05);
  for (int k = 1; k <= 3; ++k) l.Add(25.0 + 8.0 * k, ev::RecoveryAttempt{.attempt = k});
  l.Add(71.01, ev::RecoveryTimeout{1, 40.01}, 35.2)
      .Add(71.01, ev::AbortStarted{AbortReason::kRecoveryTimeout});
  l.State(90.0, CS::kAborted, CS::kAbortHome);
  const TrialSummary s = SummarizeTrial("a", StrategyMode::kAutonomous, l.events, {});
  EXPECT_EQ(s.snags, 2);
  EXPECT_EQ(s.escalated_snags, 2);
  EXPECT_EQ(s.attempts, 4);
  EXPECT_EQ(s.escalated_resolved, 1);
  EXPECT_EQ(s.resolved_attempts, 1);
  EXPECT_EQ(s.timeouts, 1);
  EXPECT_EQ(s.timeout_attempts, 3);
  EXPECT_DOUBLE_EQ(s.timeout_time_s.min, 40.01);
  EXPECT_DOUBLE_EQ(s.timeout_force_n.max, 35.2);  // from the timeout event's force
  EXPECT_DOUBLE_EQ(s.resolved_force_n.max, 35.5);
  EXPECT_EQ(s.escalated_aborted, 1);
  EXPECT_NEAR(s.aborted_time_s.max, 40.01, 1e-9);
  EXPECT_EQ(s.abort_reason, "recovery_timeout");
}

TEST(MetricsTest, PainTrialPauses) {
  Log l;
  for (int w = 0; w <= 2; ++w) l.Add(5.0 * (w + 1), ev::WaypointReached{w});
  l.Add(15.5, ev::Paused{CS::kWaypointPause})
      .State(15.5, CS::kPainPrompt, CS::kWaypointPause)
      .Prompt(15.5, PromptKind::kPainGentlerOrAbort)
      .Reply(15.5, Request::kReportPain);
  l.Add(19.0, ev::SpeedChanged{0.75, 1.0})
      .State(19.0, CS::kSpeedCheck, CS::kPainPrompt)
      .Prompt(19.0, PromptKind::kSpeedCheck)
      .Reply(19.0, Request::kMoreGentle);
  l.Add(23.0, ev::SpeedChanged{0.5, 0.75})
      .Prompt(23.0, PromptKind::kSpeedCheck)
      .Reply(23.0, Request::kMoreGentle);
  l.Add(27.0, ev::AbortStarted{AbortReason::kMinimumSpeed}).Reply(27.0, Request::kMoreGentle);
  l.State(40.0, CS::kAborted, CS::kAbortHome);
  const TrialSummary s = SummarizeTrial("p", StrategyMode::kPain, l.events, {});
  EXPECT_EQ(s.trajectory_pauses, 3);
  EXPECT_EQ(s.pain_pauses, 1);
  EXPECT_EQ(s.speed_check_pauses, 2);
  EXPECT_EQ(s.waypoint_reached, "LELB");
  EXPECT_EQ(s.outcome, "aborted");
  EXPECT_EQ(s.abort_reason, "minimum_speed");
  EXPECT_EQ(s.snags, 0);

  const SetSummary set = AggregateSet("pain", TableKind::kPain, {s});
  const nlohmann::json j = SetSummaryJson(set);
  ASSERT_EQ(j["trials"].size(), 1u);
  EXPECT_EQ(j["trials"][0]["trajectory_hri_pauses"], 3);
  EXPECT_EQ(j["trials"][0]["pain_hri_pauses"], 1);
  EXPECT_EQ(j["trials"][0]["speed_check_hri_pauses"], 2);
  EXPECT_EQ(j["trials"][0]["waypoint_reached"], "LELB");
  EXPECT_EQ(j["trials"][0]["status"], "aborted");
}

TEST(MetricsTest, BaselineForceRangeAndEmergencyStop) {
  Log l;
  l.Add(10.0, ev::SnagStarted{0}, 15.0)
      .Add(10.5, ev::SnagEscalated{0}, 35.0)
      .Add(12.0, ev::SnagResolved{0, 1.5, 0, 45.0, true}, 14.0);
  l.Add(20.0, ev::SnagStarted{1}, 15.0)
      .Add(20.4, ev::SnagEscalated{1}, 35.0)
      .Add(22.0, ev::SnagResolved{1, 1.6, 0, 52.0, true}, 14.0);
  l.Add(30.0, ev::SnagStarted{2}, 15.0).Add(30.3, ev::SnagEscalated{2}, 35.0);
  l.Add(33.0, ev::EmergencyStop{}, 49.0).State(33.0, CS::kEmergencyStopped, CS::kDressing);
  const TrialSummary s =
      SummarizeTrial("b", StrategyMode::kBaseline, l.events, {Sample(32.0, 58.3)});
  EXPECT_EQ(s.escalated_snags, 3);
  EXPECT_DOUBLE_EQ(s.escalated_force_n.min, 45.0);
  EXPECT_DOUBLE_EQ(s.escalated_force_n.max, 58.3);
  EXPECT_EQ(s.outcome, "emergency_stop");
  const nlohmann::json j = SetSummaryJson(AggregateSet("baseline", TableKind::kBaseline, {s}));
  EXPECT_EQ(j["trials"][0]["escalated_snags"], 3);
  EXPECT_DOUBLE_EQ(j["trials"][0]["force_n"][1].get<double>(), 58.3);
  EXPECT_EQ(j["trials"][0]["outcome"], "emergency_stop");
}

TEST(MetricsTest, AggregateMergesTrialsWithTheIssueKeys) {
  const Log h = HumanTrial();
  const TrialSummary a = SummarizeTrial("t1", StrategyMode::kHuman, h.events, HumanSamples());
  Log l;
  l.Add(3.0, ev::SnagStarted{0}, 15.3)
      .Add(3.5, ev::SnagResolved{0, 0.5, 0, 16.0, false}, 14.0)
      .Add(4.0, ev::SnagStarted{1}, 15.0)
      .Add(5.0, ev::SnagEscalated{1}, 35.0)
      .Add(7.5, ev::SnagResolved{1, 2.5, 0, 35.4, true}, 3.0);
  l.State(50.0, CS::kCompleted, CS::kFinishing);
  const TrialSummary b = SummarizeTrial("t2", StrategyMode::kHuman, l.events, {});
  const SetSummary set = AggregateSet("human_intervention", TableKind::kHumanIntervention, {a, b});
  const nlohmann::json j = SetSummaryJson(set);
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  const std::set<std::string> expected{"trials",
                                       "snags",
                                       "potential_snags",
                                       "escalated_snags",
                                       "escalated_resolved",
                                       "aborts",
                                       "potential_force_n",
                                       "potential_time_s",
                                       "resolved_force_n",
                                       "resolved_time_s",
                                       "aborted_force_n",
                                       "aborted_time_s",
                                       "mean_recovery_s",
                                       "person_peak_n"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["trials"], 2);
  EXPECT_EQ(j["snags"], 5);
  EXPECT_EQ(j["potential_snags"], 2);
  EXPECT_EQ(j["escalated_snags"], 3);
  EXPECT_EQ(j["escalated_resolved"], 2);
  EXPECT_EQ(j["aborts"], 1);
  EXPECT_DOUBLE_EQ(j["potential_force_n"][0].get<double>(), 16.0);
  EXPECT_DOUBLE_EQ(j["potential_force_n"][1].get<double>(), 22.0);
  EXPECT_DOUBLE_EQ(j["potential_time_s"][0].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["resolved_force_n"][0].get<double>(), 35.4);
  EXPECT_DOUBLE_EQ(j["resolved_time_s"][1].get<double>(), 6.5);
  EXPECT_DOUBLE_EQ(j["mean_recovery_s"].get<double>(), (6.5 + 2.5) / 2.0);
  EXPECT_EQ(set.total.potential_force_n.count, 2);

  const nlohmann::json auto_json =
      SetSummaryJson(AggregateSet("autonomous_recovery", TableKind::kAutonomousRecovery, {b}));
  for (const char* k : {"potential_resolved", "attempts", "resolved_attempts", "timeouts",
                        "timeout_attempts", "timeout_force_n", "timeout_time_s"}) {
    EXPECT_TRUE(auto_json.contains(k)) << k;
  }
  EXPECT_TRUE(auto_json["timeout_force_n"][0].is_null());  // no timeouts: an empty range
}

TEST(MetricsTest, FirstAssistedSnagKeyEvents) {
  const Log l = HumanTrial();
  const FirstSnagEvents f = FindFirstAssistedSnag("t", l.events);
  ASSERT_TRUE(f.found);
  EXPECT_DOUBLE_EQ(f.potential_s, 10.0);  // snag 0 never escalated: snag 1 is the first
  EXPECT_DOUBLE_EQ(f.potential_force_n, 15.1);
  EXPECT_DOUBLE_EQ(f.escalated_s, 12.0);
  EXPECT_DOUBLE_EQ(f.paused_s, 12.0);
  EXPECT_DOUBLE_EQ(f.compliance_s, 12.4);
  EXPECT_DOUBLE_EQ(f.prompted_s, 12.4);
  EXPECT_DOUBLE_EQ(f.confirmed_s, 18.5);
  EXPECT_DOUBLE_EQ(f.resumed_s, 18.5);
  EXPECT_DOUBLE_EQ(f.recovery_s, 6.5);
  EXPECT_DOUBLE_EQ(f.resolved_force_n, 2.0);
  // Without the person's confirmation there is no assisted snag to show.
  std::vector<Event> without;
  for (const Event& e : l.events) {
    const auto* reply = e.As<ev::RequestReceived>();
    if (reply == nullptr || reply->request != Request::kSnagFixed) {
      without.push_back(e);
    }
  }
  EXPECT_FALSE(FindFirstAssistedSnag("t", without).found);
}

TEST(MetricsTest, EveryTableColumnIsDefined) {
  std::set<std::string> pain_keys;
  for (const auto& d : ColumnDefinitions()) {
    EXPECT_FALSE(d.definition.empty()) << d.column;
    if (d.table == TableKind::kPain) pain_keys.insert(d.key);
  }
  EXPECT_EQ(pain_keys,
            (std::set<std::string>{"trajectory_hri_pauses", "pain_hri_pauses",
                                   "speed_check_hri_pauses", "waypoint_reached", "status",
                                   "person_peak_n"}));
}

// Every table is made of declared figures: each cell, summary.json key and per-trial column names
// one, and every figure has a key, a meaning and a value for an empty summary.
TEST(MetricsTest, EveryTableNamesDeclaredFigures) {
  std::set<std::string> keys;
  for (const auto& f : TrialFigures()) {
    EXPECT_TRUE(keys.insert(f.key).second) << "duplicate figure " << f.key;
    EXPECT_FALSE(f.definition.empty()) << f.key;
    EXPECT_NO_THROW((void)f.json(TrialSummary{})) << f.key;
    EXPECT_NO_THROW((void)f.cell(TrialSummary{})) << f.key;
  }
  EXPECT_THROW((void)TrialFigure("no_such_figure"), std::out_of_range);
  for (TableKind k : {TableKind::kHumanIntervention, TableKind::kAutonomousRecovery,
                      TableKind::kPain, TableKind::kBaseline}) {
    const TableLayout& l = LayoutFor(k);
    EXPECT_EQ(l.rows.empty(), !l.per_trial.empty()) << ToString(k);
    for (const auto& row : l.rows) {
      EXPECT_EQ(row.size(), l.header.size()) << ToString(k) << " " << row.front();
      for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] != "-") {
          EXPECT_NO_THROW((void)SetFigure(row[i])) << row[i];
        }
      }
    }
    for (const auto& key : l.set_keys) EXPECT_NO_THROW((void)SetFigure(key)) << key;
    if (!l.per_trial.empty()) {
      EXPECT_EQ(l.per_trial.size() + 1, l.header.size());
    }
    for (const auto& [json_key, figure] : l.per_trial) {
      EXPECT_NO_THROW((void)TrialFigure(figure)) << figure;
    }
  }
  // A trial's summary.json holds exactly the declared figures.
  const nlohmann::json j = TrialSummaryJson(TrialSummary{});
  EXPECT_EQ(j.size(), keys.size());
  for (const auto& key : keys) EXPECT_TRUE(j.contains(key)) << key;
}

}  // namespace
}  // namespace rad::scenarios

namespace rad::scenarios {
namespace {

// A known series on the forearm (limit 160 N) and the hand (140 N), one sample per 0.1 s: the
// peak is the largest sample, and each sample above the limit counts until the next one.
TEST(MetricsTest, PersonForcePeakAndTimeAboveTheLimitFromAKnownSeries) {
  const int forearm = RegionIndex(BodyRegion::kForearm);
  const int hand = RegionIndex(BodyRegion::kHand);
  ASSERT_DOUBLE_EQ(kBodyRegions[forearm].quasi_static_limit_n, 160.0);
  ASSERT_DOUBLE_EQ(kBodyRegions[hand].quasi_static_limit_n, 140.0);
  const double forearm_n[] = {10.0, 150.0, 161.0, 175.0, 159.0, 170.0, 20.0};
  const double hand_n[] = {0.0, 0.0, 140.0, 0.0, 0.0, 0.0, 141.0};  // equal is not above
  std::vector<TimeSample> samples;
  for (int i = 0; i < 7; ++i) {
    TimeSample s;
    s.time_s = 0.1 * i;
    s.person_force_n[forearm] = forearm_n[i];
    s.person_force_n[hand] = hand_n[i];
    samples.push_back(s);
  }
  const TrialSummary t = SummarizeTrial("t", StrategyMode::kBaseline, {}, samples);
  EXPECT_DOUBLE_EQ(t.person_peak_n[forearm], 175.0);
  EXPECT_NEAR(t.person_above_limit_s[forearm], 0.3, 1e-12);  // 161, 175 and 170 N
  EXPECT_DOUBLE_EQ(t.person_peak_n[hand], 141.0);
  EXPECT_DOUBLE_EQ(t.person_above_limit_s[hand], 0.0);  // the last sample has no interval
  EXPECT_DOUBLE_EQ(t.PersonPeakN(), 175.0);
  const nlohmann::json j = TrialSummaryJson(t);
  EXPECT_DOUBLE_EQ(j.at("person_forearm_peak_n").get<double>(), 175.0);
  EXPECT_DOUBLE_EQ(j.at("person_forearm_above_limit_s").get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j.at("person_peak_n").get<double>(), 175.0);

  // A set: the peak over the trials, the times summed.
  const SetSummary set = AggregateSet("s", TableKind::kBaseline, {t, t});
  EXPECT_DOUBLE_EQ(set.total.person_peak_n[forearm], 175.0);
  EXPECT_NEAR(set.total.person_above_limit_s[forearm], 0.6, 1e-12);
}

}  // namespace
}  // namespace rad::scenarios
