#include "rad/scenarios/participant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "event_script.h"

namespace rad::scenarios {
namespace {

using Kind = ParticipantAction::Kind;

// One trial of `mode` with short, known phrases; typing at 10 characters per second.
TrialSpec Trial(const std::string& mode, const std::string& body,
                const std::string& participant = "") {
  const std::string text =
      "set: s\n"
      "defaults:\n"
      "  participant: {reaction_delay_s: 1.5, typing_speed_cps: 10, "
      "fixing_time_s: 3" +
      participant +
      "}\n"
      "  phrases: {start: start dressing, garment_ready: ready, "
      "snag_assist: I will help, snag_fixed: fixed it, cannot_resolve: "
      "cannot, try_autonomous: you try, abort: abort, pain: it hurts, "
      "more_gentle: gentler, speed_ok: fine, resume: go}\n"
      "trials:\n"
      "  - id: t\n"
      "    seed: 5\n"
      "    mode: " +
      mode + "\n" + body;
  return ParseTrialSet(text, "p.yaml").trials.at(0);
}

Event E(double t, const EventData& data) { return Event{t, 0.0, data}; }
Event PromptAt(double t, PromptKind k) { return E(t, ev::PromptRequested{k}); }
Event Ack(double t, Request r) { return E(t, ev::RequestReceived{r, true}); }

TEST(ParticipantTest, AnswersAfterReactionAndTypingThenFreesTheSnag) {
  SimulatedParticipant p(
      Trial("human", "    snags:\n      - {at: {path_fraction: 0.5}, fixing_time_s: 2}\n"));
  p.Start(0.0);
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_DOUBLE_EQ(p.pending()[0].time_s, 1.5 + 14 / 10.0);  // "start dressing": 14 characters
  EXPECT_EQ(p.pending()[0].text, "start dressing");
  EXPECT_TRUE(p.Poll(2.8).empty());
  ASSERT_EQ(p.Poll(2.9).size(), 1u);

  p.OnEvent(PromptAt(5.0, PromptKind::kPlaceGarment));
  p.OnEvent(PromptAt(12.4, PromptKind::kSnagAssistOrAbort));
  // The snag prompt supersedes the unsent garment reply.
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_EQ(p.pending()[0].situation, "snag_assist");
  EXPECT_DOUBLE_EQ(p.pending()[0].time_s, 12.4 + 1.5 + 11 / 10.0);
  p.Poll(100.0);
  p.OnEvent(Ack(15.0, Request::kSnagAssist));
  const std::vector<ParticipantAction> next = p.Poll(100.0);
  ASSERT_EQ(next.size(), 2u);
  EXPECT_EQ(next[0].kind, Kind::kFreeSnag);
  EXPECT_EQ(next[0].snag, 0);
  EXPECT_DOUBLE_EQ(next[0].time_s, 15.0 + 2.0);  // the snag's own fixing time
  EXPECT_EQ(next[1].situation, "snag_fixed");
  EXPECT_DOUBLE_EQ(next[1].time_s, 17.0 + 8 / 10.0);
}

// A light snag held the fabric and slipped free just before the prompt: the participant frees
// that one (a no-op now), not the next severe snag, which has not caught yet.
TEST(ParticipantTest, FreesTheSnagThatHeldTheFabricNotTheNextOne) {
  SimulatedParticipant p(Trial("human",
                               "    snags:\n"
                               "      - {at: {path_fraction: 0.2}, breakaway_n: 20}\n"
                               "      - {at: {path_fraction: 0.6}}\n"));
  p.SetHoldingSnag(10.0, 0);
  p.SetHoldingSnag(10.5, -1);  // slipped free at its breakaway tension
  p.OnEvent(PromptAt(10.6, PromptKind::kSnagAssistOrAbort));
  p.Poll(100.0);
  p.OnEvent(Ack(14.0, Request::kSnagAssist));
  const std::vector<ParticipantAction> next = p.Poll(100.0);
  ASSERT_FALSE(next.empty());
  EXPECT_EQ(next[0].kind, Kind::kFreeSnag);
  EXPECT_EQ(next[0].snag, 0);
}

TEST(ParticipantTest, GivesUpThenAborts) {
  SimulatedParticipant p(Trial("human",
                               "    snags:\n      - {at: {path_fraction: 0.5}, release: never, "
                               "response: assist_then_abort, give_up_after_s: 30}\n"));
  p.OnEvent(PromptAt(10.0, PromptKind::kSnagAssistOrAbort));
  p.Poll(100.0);
  p.OnEvent(Ack(13.0, Request::kSnagAssist));
  auto a = p.Poll(1000.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "cannot_resolve");
  EXPECT_DOUBLE_EQ(a[0].time_s, 13.0 + 30.0 + 6 / 10.0);
  p.OnEvent(PromptAt(43.6, PromptKind::kSnagFollowUp));
  a = p.Poll(1000.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "abort");
  EXPECT_DOUBLE_EQ(a[0].time_s, 43.6 + 1.5 + 0.5);
}

// Handed over to the robot, which could not free it either: asked about it again, the
// participant stops the task instead of handing it over once more.
TEST(ParticipantTest, HandsOverOnceThenAbortsWhenAskedAgain) {
  SimulatedParticipant p(Trial("hybrid",
                               "    snags:\n      - {at: {path_fraction: 0.5}, release: never, "
                               "breakaway_n: 60, response: assist_then_autonomous, "
                               "give_up_after_s: 20}\n"));
  p.SetHoldingSnag(9.0, 0);
  p.OnEvent(PromptAt(10.0, PromptKind::kSnagAssistOrAbort));
  auto a = p.Poll(100.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "snag_assist");
  p.OnEvent(Ack(13.0, Request::kSnagAssist));
  a = p.Poll(1000.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "cannot_resolve");
  p.OnEvent(PromptAt(34.0, PromptKind::kSnagFollowUp));
  a = p.Poll(1000.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "try_autonomous");
  p.OnEvent(PromptAt(60.0, PromptKind::kSnagAssistOrAbort));  // the robot's attempts failed
  a = p.Poll(1000.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "abort");
}

TEST(ParticipantTest, PainAtWaypointUntilMinimum) {
  SimulatedParticipant p(Trial(
      "pain", "    pain: [{at_waypoint: LELB, gentler_requests: 0, finally: until_minimum}]\n"));
  p.OnEvent(E(10.0, ev::WaypointReached{1}));
  EXPECT_TRUE(p.pending().empty());
  p.OnEvent(E(20.0, ev::WaypointReached{2}));
  auto a = p.Poll(100.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "pain");
  EXPECT_DOUBLE_EQ(a[0].time_s, 20.0 + SimulatedParticipant::kPainSendDelayS + 0.8);
  p.OnEvent(PromptAt(21.0, PromptKind::kPainGentlerOrAbort));
  p.OnEvent(PromptAt(25.0, PromptKind::kSpeedCheck));  // supersedes: one reply pending
  a = p.Poll(100.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "more_gentle");
  for (double t : {30.0, 35.0}) {
    p.OnEvent(PromptAt(t, PromptKind::kSpeedCheck));
    a = p.Poll(100.0);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].situation, "more_gentle");
  }
  p.OnEvent(E(40.0, ev::AbortStarted{AbortReason::kMinimumSpeed}));
  p.OnEvent(E(60.0, ev::StateChanged{ControllerState::kAborted, ControllerState::kAbortHome}));
  p.OnEvent(PromptAt(61.0, PromptKind::kSpeedCheck));
  EXPECT_TRUE(p.Poll(1000.0).empty());
}

TEST(ParticipantTest, PainOnThePathThenGentlerOnceThenFine) {
  SimulatedParticipant p(Trial(
      "pain", "    pain: [{at: {segment: LELB, segment_fraction: 0.5}, gentler_requests: 1}]\n"));
  p.OnProgress(10.0, 0.4);
  EXPECT_TRUE(p.pending().empty());
  p.OnProgress(11.0, 0.5);  // LELB segment midpoint: (1 + 0.5) / 3 = 0.5
  auto a = p.Poll(100.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].situation, "pain");
  p.OnProgress(12.0, 0.6);  // reported once only
  EXPECT_TRUE(p.pending().empty());
  p.OnEvent(PromptAt(13.0, PromptKind::kPainGentlerOrAbort));
  EXPECT_EQ(p.Poll(100.0).at(0).situation, "more_gentle");
  p.OnEvent(PromptAt(16.0, PromptKind::kSpeedCheck));
  EXPECT_EQ(p.Poll(100.0).at(0).situation, "speed_ok");
}

TEST(ParticipantTest, BaselineEmergencyStopAfterToleranceTime) {
  SimulatedParticipant p(Trial("baseline",
                               "    snags:\n"
                               "      - {at: {path_fraction: 0.2}, release: person}\n"
                               "      - {at: {path_fraction: 0.6}, release: never}\n",
                               ", force_tolerance_n: 45, tolerance_time_s: 2"));
  // The first snag is tugged free by hand, fixing_time_s after it starts holding.
  p.SetHoldingSnag(5.0, 0);
  auto a = p.Poll(100.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].kind, Kind::kFreeSnag);
  EXPECT_DOUBLE_EQ(a[0].time_s, 8.0);
  p.SetHoldingSnag(20.0, 1);
  EXPECT_TRUE(p.pending().empty());  // release: never
  // Above the tolerance for 1.9 s, then below: no stop.
  for (double t = 10.0; t < 11.95; t += 0.1) p.OnForce(t, 50.0);
  p.OnForce(12.0, 40.0);
  EXPECT_TRUE(p.pending().empty());
  for (int k = 0; k <= 20; ++k) p.OnForce(30.0 + 0.1 * k, 50.0);
  a = p.Poll(100.0);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].kind, Kind::kPressEmergencyStop);
  EXPECT_NEAR(a[0].time_s, 32.0, 1e-9);
  EXPECT_TRUE(p.emergency_stop_pressed());
}

TEST(ParticipantTest, NoEmergencyStopOutsideTheBaseline) {
  SimulatedParticipant p(Trial("human", "", ", force_tolerance_n: 45, tolerance_time_s: 1"));
  for (int k = 0; k <= 50; ++k) p.OnForce(0.1 * k, 80.0);
  EXPECT_TRUE(p.pending().empty());
}

TEST(ParticipantTest, TyposAreSeededAndKeepTheLetters) {
  const TrialSpec t = Trial("human", "    phrases: {snag_fixed: the fabric is free now}\n",
                            ", typo_probability: 1");
  SimulatedParticipant a(t), b(t);
  const std::string ta = a.Type("snag_fixed");
  EXPECT_EQ(ta, b.Type("snag_fixed"));  // same seed, same text
  EXPECT_NE(ta, "the fabric is free now");
  std::string sorted_typed = ta, sorted_phrase = "the fabric is free now";
  std::sort(sorted_typed.begin(), sorted_typed.end());
  std::sort(sorted_phrase.begin(), sorted_phrase.end());
  EXPECT_EQ(sorted_typed, sorted_phrase);
  SimulatedParticipant clean(Trial("human", "    phrases: {snag_fixed: the fabric is free now}\n"));
  EXPECT_EQ(clean.Type("snag_fixed"), "the fabric is free now");
}

// Fabric the arm holds by itself (no scheduled snag): the participant straightens the part that
// feels the most force, says it is done, and after two tries asks to abort.
TEST(ParticipantTest, FreesFabricTheArmHoldsByMovingThenGivesUp) {
  SimulatedParticipant p(Trial("human", "", ", freeing_fraction: 0.4"));
  Feeling f;
  f.time_s = 20.0;
  f.force_n[RegionIndex(BodyRegion::kElbow)] = 30.0;
  f.force_n[RegionIndex(BodyRegion::kForearm)] = 5.0;
  p.OnFeel(f);
  for (int attempt = 0; attempt < SimulatedParticipant::kFreeingTries; ++attempt) {
    const double t = 21.0 + 20.0 * attempt;
    p.OnEvent(PromptAt(t, PromptKind::kSnagAssistOrAbort));
    EXPECT_EQ(p.Poll(100.0).at(0).situation, "snag_assist");
    p.OnEvent(Ack(t + 3.0, Request::kSnagAssist));
    const std::vector<ParticipantAction> a = p.Poll(100.0);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].kind, Kind::kMoveArm);
    EXPECT_EQ(a[0].region, RegionIndex(BodyRegion::kElbow));
    EXPECT_DOUBLE_EQ(a[0].fraction, 0.4);
    EXPECT_DOUBLE_EQ(a[0].duration_s, 3.0);  // the fixing time
    EXPECT_DOUBLE_EQ(a[0].time_s, t + 3.0);
    EXPECT_EQ(a[1].situation, "snag_fixed");
    EXPECT_DOUBLE_EQ(a[1].time_s, t + 6.0 + 8 / 10.0);  // "fixed it": 8 characters
  }
  p.OnEvent(PromptAt(80.0, PromptKind::kSnagAssistOrAbort));
  EXPECT_EQ(p.Poll(200.0).at(0).situation, "abort");
}

// A feeling of `forearm_n` on the forearm only, the sleeve at `speed_mps`, the arm pushed `push`.
Feeling Felt(double t, double forearm_n, double speed_mps = 0.0, double push_rad = 0.0) {
  Feeling f;
  f.time_s = t;
  f.force_n[RegionIndex(BodyRegion::kForearm)] = forearm_n;
  f.sleeve_speed_mps = speed_mps;
  f.push_rad = push_rad;
  return f;
}

constexpr const char* kSensitiveForearm =
    ", comfort: {enabled: true, tolerance_n: {forearm: 20}, dwell_s: 0.5}";

TEST(ParticipantComfortTest, ReportsPainAfterTheDwellAndNotForABriefPeak) {
  SimulatedParticipant p(Trial("pain", "", kSensitiveForearm));
  // 0.4 s above the tolerance, then below: too brief.
  for (int k = 0; k <= 4; ++k) p.OnFeel(Felt(10.0 + 0.1 * k, 25.0));
  p.OnFeel(Felt(10.5, 15.0));
  EXPECT_TRUE(p.pending().empty());
  for (int k = 0; k <= 5; ++k) p.OnFeel(Felt(20.0 + 0.1 * k, 25.0));
  ASSERT_EQ(p.pending().size(), 1u);
  const ParticipantAction& a = p.pending()[0];
  EXPECT_EQ(a.situation, "pain");
  EXPECT_EQ(a.text, "it hurts");
  EXPECT_NEAR(a.time_s, 20.5 + 8 / 10.0, 1e-9);  // "it hurts": 8 characters at 10/s
  EXPECT_EQ(a.cause, "forearm 25.0 N over 20 N");
  // Still hurting while that report is on its way: no second report.
  for (int k = 6; k <= 30; ++k) p.OnFeel(Felt(20.0 + 0.1 * k, 25.0));
  EXPECT_EQ(p.pending().size(), 1u);
}

TEST(ParticipantComfortTest, AsksGentlerThenTriesTheSpeedAndComplainsAgainAfterANewDwell) {
  SimulatedParticipant p(Trial("pain", "", kSensitiveForearm));
  for (int k = 0; k <= 5; ++k) p.OnFeel(Felt(10.0 + 0.1 * k, 30.0));
  ASSERT_EQ(p.Poll(100.0).at(0).situation, "pain");
  p.OnEvent(PromptAt(12.0, PromptKind::kPainGentlerOrAbort));
  EXPECT_EQ(p.Poll(100.0).at(0).situation, "more_gentle");
  // Held at the slower speed with nothing pressing: they try it.
  p.OnFeel(Felt(15.0, 2.0));
  p.OnEvent(PromptAt(15.0, PromptKind::kSpeedCheck));
  const std::vector<ParticipantAction> ok = p.Poll(100.0);
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].situation, "speed_ok");
  const double resumed = ok[0].time_s;  // 15 + 1.5 + 0.4
  // It hurts again at the new speed: a new report after a new dwell from when it starts.
  for (int k = 0; k <= 4; ++k) p.OnFeel(Felt(resumed + 1.0 + 0.1 * k, 30.0));
  EXPECT_TRUE(p.pending().empty());
  p.OnFeel(Felt(resumed + 1.5, 30.0));
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_EQ(p.pending()[0].situation, "pain");
}

TEST(ParticipantComfortTest, StillHurtingAtTheSpeedCheckAsksGentlerAgain) {
  SimulatedParticipant p(Trial("pain", "", kSensitiveForearm));
  for (int k = 0; k <= 5; ++k) p.OnFeel(Felt(10.0 + 0.1 * k, 30.0));
  p.Poll(100.0);
  p.OnEvent(PromptAt(12.0, PromptKind::kPainGentlerOrAbort));
  p.Poll(100.0);
  p.OnFeel(Felt(15.0, 28.0));  // the robot holds and the sleeve still presses
  p.OnEvent(PromptAt(15.0, PromptKind::kSpeedCheck));
  EXPECT_EQ(p.Poll(100.0).at(0).situation, "more_gentle");
}

TEST(ParticipantComfortTest, AFlickeringContactKeepsTheDwellAndALongGapBreaksIt) {
  SimulatedParticipant p(Trial("pain", "", kSensitiveForearm));
  // At 1 kHz the contact is there 2 ms of every 5: a sensation bridges the gaps.
  for (int k = 0; k < 520; ++k) p.OnFeel(Felt(10.0 + 0.001 * k, k % 5 < 2 ? 25.0 : 0.0));
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_GE(p.pending()[0].time_s, 10.5);
  // A 0.2 s break restarts the dwell: 0.4 s, a break, 0.4 s is not enough.
  SimulatedParticipant q(Trial("pain", "", kSensitiveForearm));
  for (int k = 0; k <= 400; ++k) q.OnFeel(Felt(10.0 + 0.001 * k, 25.0));
  for (int k = 1; k <= 200; ++k) q.OnFeel(Felt(10.4 + 0.001 * k, 0.0));
  for (int k = 1; k <= 400; ++k) q.OnFeel(Felt(10.6 + 0.001 * k, 25.0));
  EXPECT_TRUE(q.pending().empty());
}

TEST(ParticipantComfortTest, AReportTheRobotIgnoresEndsTheExchange) {
  SimulatedParticipant p(Trial("pain", "", kSensitiveForearm));
  for (int k = 0; k <= 50; ++k) p.OnFeel(Felt(10.0 + 0.01 * k, 30.0));
  ASSERT_EQ(p.Poll(100.0).size(), 1u);
  // Sent during a snag prompt, where the robot does not take pain reports. Still hurting, they
  // say it again after the reaction delay (1.5 s), not at once.
  p.OnEvent(E(11.3, ev::RequestReceived{Request::kReportPain, false}));
  for (int k = 0; k <= 145; ++k) p.OnFeel(Felt(11.3 + 0.01 * k, 30.0));
  EXPECT_TRUE(p.pending().empty());
  for (int k = 146; k <= 155; ++k) p.OnFeel(Felt(11.3 + 0.01 * k, 30.0));
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_EQ(p.pending()[0].situation, "pain");
  // Relieved in between, the dwell starts again when it hurts again.
  SimulatedParticipant q(Trial("pain", "", kSensitiveForearm));
  for (int k = 0; k <= 50; ++k) q.OnFeel(Felt(10.0 + 0.01 * k, 30.0));
  q.Poll(100.0);
  q.OnEvent(E(11.3, ev::RequestReceived{Request::kReportPain, false}));
  q.OnFeel(Felt(11.4, 0.0));
  q.OnFeel(Felt(11.6, 0.0));
  for (int k = 0; k <= 45; ++k) q.OnFeel(Felt(12.9 + 0.01 * k, 30.0));
  EXPECT_TRUE(q.pending().empty());
  q.OnFeel(Felt(13.4, 30.0));
  EXPECT_EQ(q.pending().size(), 1u);
}

TEST(ParticipantComfortTest, SpeedAndPushLimitsAndTheirCauses) {
  SimulatedParticipant p(Trial(
      "pain", "",
      ", comfort: {enabled: true, comfortable_speed_mps: 0.04, max_push_rad: 0.3, dwell_s: 0}"));
  // Fast, but the sleeve does not touch the arm: nothing slides on the skin.
  EXPECT_EQ(p.Discomfort(Felt(1.0, 0.5, 0.06)), "");
  EXPECT_EQ(p.Discomfort(Felt(1.0, 3.0, 0.06)), "sleeve at 0.060 m/s over 0.04 m/s");
  EXPECT_EQ(p.Discomfort(Felt(1.0, 3.0, 0.03)), "");
  EXPECT_EQ(p.Discomfort(Felt(1.0, 3.0, 0.03, 0.35)), "arm pushed 0.35 rad over 0.3 rad");
  // The default tolerances are ISO/TS 15066's quasi-static limits.
  EXPECT_EQ(p.Discomfort(Felt(1.0, 159.0)), "");
  EXPECT_EQ(p.Discomfort(Felt(1.0, 161.0)), "forearm 161.0 N over 160 N");
  p.OnFeel(Felt(2.0, 3.0, 0.06));
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_EQ(p.pending()[0].cause, "sleeve at 0.060 m/s over 0.04 m/s");
}

TEST(ParticipantComfortTest, OffByDefaultAndScheduledReportsTakePrecedence) {
  SimulatedParticipant off(Trial("pain", ""));
  for (int k = 0; k <= 50; ++k) off.OnFeel(Felt(0.1 * k, 500.0));
  EXPECT_TRUE(off.pending().empty());

  SimulatedParticipant p(Trial(
      "pain", "    pain: [{at: {path_fraction: 0.5}, finally: speed_ok}]\n", kSensitiveForearm));
  p.OnProgress(5.0, 0.6);
  ASSERT_EQ(p.Poll(100.0).size(), 1u);
  // The scheduled report's exchange runs: what is felt meanwhile is not reported on top.
  for (int k = 0; k <= 20; ++k) p.OnFeel(Felt(7.0 + 0.1 * k, 30.0));
  EXPECT_TRUE(p.pending().empty());
}

}  // namespace
}  // namespace rad::scenarios

namespace rad::scenarios {
namespace {

TEST(ParticipantTest, PainOnASegmentFollowsTheSegmentLengths) {
  PathLocation on_elbow_segment;
  on_elbow_segment.segment = 2;  // LWRS -> LELB
  on_elbow_segment.segment_fraction = 0.5;
  // Segments of 0.1, 0.3 and 0.2 m: halfway along the second is (0.1 + 0.15) / 0.6 of the path.
  EXPECT_NEAR(on_elbow_segment.PathShare({0.1, 0.3, 0.2}), 0.25 / 0.6, 1e-12);
  EXPECT_NEAR(on_elbow_segment.PathShare({1.0, 1.0, 1.0}), on_elbow_segment.Ordinal(), 1e-12);
  PathLocation by_fraction;
  by_fraction.path_fraction = 0.3;
  EXPECT_DOUBLE_EQ(by_fraction.PathShare({0.1, 0.3, 0.2}), 0.3);

  SimulatedParticipant p(Trial(
      "pain", "    pain: [{at: {segment: LELB, segment_fraction: 0.5}, finally: speed_ok}]\n"));
  p.SetSegmentLengths({0.1, 0.3, 0.2});
  p.OnProgress(10.0, 0.41);  // below 0.4167
  EXPECT_TRUE(p.pending().empty());
  p.OnProgress(10.5, 0.42);
  ASSERT_EQ(p.pending().size(), 1u);
  EXPECT_EQ(p.pending()[0].situation, "pain");
}

}  // namespace
}  // namespace rad::scenarios
