#include "rad/dialogue/dialogue_manager.h"

#include <gtest/gtest.h>

#include <vector>

#include "test_util.h"

namespace rad::dialogue {
namespace {

using S = ControllerState;
using testing::ShippedData;
using testing::ShippedModel;

// Plays the controller's side: emits the events a DressingController would, and collects the
// requests the dialogue sends.
class DialogueTest : public ::testing::Test {
 protected:
  DialogueTest() : dm_(ShippedModel(), ShippedData().domain, &queue_) {}

  template <class Payload>
  std::vector<std::string> Emit(const Payload& payload) {
    Event e;
    e.time_s = (t_ += 0.1);
    e.data = payload;
    return dm_.OnEvent(e);
  }
  std::vector<std::string> State(S s) { return Emit(ev::StateChanged{s, dm_.state()}); }
  std::vector<std::string> Prompt(PromptKind p) { return Emit(ev::PromptRequested{p}); }
  Turn Say(const char* text) { return dm_.OnUserText(t_ += 1.0, text); }
  // Requests the controller would pop this tick.
  std::vector<Request> Drain() {
    std::vector<Request> out;
    Request r;
    while (queue_.Pop(&r)) out.push_back(r);
    return out;
  }
  // A turn that sent exactly `r`.
  void ExpectSent(const Turn& t, Request r) {
    EXPECT_TRUE(t.request.has_value()) << t.text << " (" << t.intent << ")";
    if (t.request) {
      EXPECT_EQ(*t.request, r) << t.text << " (" << t.intent << ")";
    }
    EXPECT_TRUE(t.queued) << t.text;
    EXPECT_EQ(Drain(), std::vector<Request>{r}) << t.text;
    EXPECT_FALSE(t.reply.empty()) << t.text;
  }
  void ExpectNothingSent(const Turn& t) {
    EXPECT_FALSE(t.request.has_value()) << t.text << " sent " << RequestName(*t.request);
    EXPECT_TRUE(Drain().empty()) << t.text;
    EXPECT_FALSE(t.reply.empty()) << t.text;
  }
  // The start of a dressing up to the arm moving along the sleeve.
  void StartDressing() {
    ExpectSent(Say("hi, could you help me get my coat on?"), Request::kStartDressing);
    State(S::kAwaitGarment);
    EXPECT_EQ(Prompt(PromptKind::kPlaceGarment).size(), 1u);
    ExpectSent(Say("ok it's there now"), Request::kGarmentReady);
    State(S::kGrasping);
    State(S::kAligning);
    State(S::kDressing);
  }
  // A snag escalates, the arm stops, goes compliant and asks.
  void Snag() {
    Emit(ev::SnagStarted{1});
    Emit(ev::SnagEscalated{1});
    State(S::kSnagHold);
    Emit(ev::Paused{S::kSnagHold});
    EXPECT_EQ(Emit(ev::ComplianceOn{}).size(), 1u);
    State(S::kSnagPrompt);
    const auto replies = Prompt(PromptKind::kSnagAssistOrAbort);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(dm_.context(), PromptKind::kSnagAssistOrAbort);
  }
  // The last robot turn's response name.
  std::string LastResponse() const {
    for (auto it = dm_.log().rbegin(); it != dm_.log().rend(); ++it) {
      if (it->speaker == Turn::Speaker::kRobot) return it->response;
    }
    return {};
  }

  RequestQueue queue_;
  DialogueManager dm_;
  double t_ = 0.0;
};

TEST_F(DialogueTest, SnagWithThePersonsHelp) {
  StartDressing();
  Snag();
  const Turn help = Say("sure, I can help");
  ExpectSent(help, Request::kSnagAssist);
  EXPECT_EQ(help.context, "snag_assist_or_abort");
  Emit(ev::RequestReceived{Request::kSnagAssist, true});
  EXPECT_EQ(State(S::kSnagAssisting).size(), 1u);  // go ahead, tell me when
  EXPECT_FALSE(dm_.context().has_value());
  ExpectSent(Say("done, keep going"), Request::kSnagFixed);
  Emit(ev::ComplianceOff{});
  Emit(ev::SnagResolved{.duration_s = 3.02});
  State(S::kDressing);
  const auto resumed = Emit(ev::Resumed{});
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(LastResponse(), "utter_resumed");
  Emit(ev::WaypointReached{3});
  State(S::kFinishing);
  Emit(ev::HomeReached{});
  EXPECT_EQ(State(S::kCompleted).size(), 1u);
  EXPECT_EQ(LastResponse(), "utter_completed");
}

TEST_F(DialogueTest, SnagThePersonCannotFixThenAutonomousRecovery) {
  StartDressing();
  Snag();
  ExpectSent(Say("I can't fix it"), Request::kCannotResolve);
  State(S::kSnagFollowUp);
  Prompt(PromptKind::kSnagFollowUp);
  EXPECT_EQ(LastResponse(), "utter_prompt_snag_follow_up");
  const Turn go = Say("have a go yourself");
  ExpectSent(go, Request::kTryAutonomous);
  EXPECT_EQ(go.context, "snag_follow_up");
  State(S::kRecoveryCompliance);
  Emit(ev::ComplianceOn{});
  EXPECT_EQ(LastResponse(), "utter_recovery_compliance");
  const auto attempt = Emit(ev::RecoveryAttempt{.attempt = 1});
  ASSERT_EQ(attempt.size(), 1u);
  EXPECT_NE(attempt[0].find("attempt 1"), std::string::npos) << attempt[0];
  State(S::kRetracting);
  State(S::kReapproaching);
  Emit(ev::SnagResolved{.duration_s = 15.2});
  EXPECT_EQ(LastResponse(), "utter_recovery_done");
  State(S::kDressing);
  Emit(ev::Resumed{});
  EXPECT_EQ(LastResponse(), "utter_resumed");
}

TEST_F(DialogueTest, AYesAfterTheFollowUpMeansTryYourself) {
  StartDressing();
  Snag();
  ExpectSent(Say("no"), Request::kCannotResolve);  // not helping: offer both ways out
  State(S::kSnagFollowUp);
  Prompt(PromptKind::kSnagFollowUp);
  ExpectNothingSent(Say("nope"));  // ambiguous between the two: ask again
  ExpectSent(Say("yes"), Request::kTryAutonomous);
}

TEST_F(DialogueTest, RecoveryTimeoutAborts) {
  StartDressing();
  Snag();
  ExpectSent(Say("you try it"), Request::kTryAutonomous);
  State(S::kRecoveryCompliance);
  Emit(ev::RecoveryTimeout{.since_escalation_s = 40.8});
  const auto r = Emit(ev::AbortStarted{AbortReason::kRecoveryTimeout});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(LastResponse(), "utter_abort_recovery_timeout");
}

TEST_F(DialogueTest, PainGentlerTwiceThenMinimumSpeedAbort) {
  StartDressing();
  Emit(ev::WaypointReached{2});
  ExpectSent(Say("ouch, that hurts my elbow"), Request::kReportPain);
  State(S::kPainPrompt);
  Prompt(PromptKind::kPainGentlerOrAbort);
  const Turn gentler = Say("yes please, gentler");
  ExpectSent(gentler, Request::kMoreGentle);
  EXPECT_EQ(gentler.context, "pain_gentler_or_abort");
  auto r = Emit(ev::SpeedChanged{0.75, 1.0});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].find("75%"), std::string::npos) << r[0];
  State(S::kSpeedCheck);
  r = Prompt(PromptKind::kSpeedCheck);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].find("75%"), std::string::npos) << r[0];
  ExpectSent(Say("no, still too fast"), Request::kMoreGentle);
  Emit(ev::SpeedChanged{0.5, 0.75});
  EXPECT_DOUBLE_EQ(dm_.speed_factor(), 0.5);
  State(S::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
  ExpectSent(Say("it still hurts"), Request::kMoreGentle);  // pain after a reduction: slower
  r = Emit(ev::AbortStarted{AbortReason::kMinimumSpeed});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(LastResponse(), "utter_abort_minimum_speed");
  State(S::kAbortOpening);
  EXPECT_FALSE(dm_.context().has_value());
  State(S::kAbortSafe);
  State(S::kAbortHome);
  Emit(ev::HomeReached{});
  EXPECT_EQ(LastResponse(), "utter_home_reached");
  State(S::kAborted);
}

TEST_F(DialogueTest, SpeedCheckAnswers) {
  StartDressing();
  ExpectSent(Say("my arm hurts"), Request::kReportPain);
  State(S::kPainPrompt);
  Prompt(PromptKind::kPainGentlerOrAbort);
  ExpectNothingSent(Say("no"));  // gentler or abort? a bare no picks neither
  EXPECT_EQ(dm_.log().back().response, "utter_ask_pain_choice_again");
  ExpectSent(Say("yes"), Request::kMoreGentle);
  Emit(ev::SpeedChanged{0.75, 1.0});
  State(S::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
  ExpectSent(Say("yes"), Request::kSpeedOk);
  State(S::kDressing);
  Emit(ev::Resumed{});
  State(S::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
  ExpectSent(Say("that's much better, thanks"), Request::kSpeedOk);
}

TEST_F(DialogueTest, AbortAtThePainPrompt) {
  StartDressing();
  ExpectSent(Say("too tight"), Request::kReportPain);
  State(S::kPainPrompt);
  Prompt(PromptKind::kPainGentlerOrAbort);
  ExpectSent(Say("abort please"), Request::kAbort);
  Emit(ev::AbortStarted{AbortReason::kUserRequest});
  EXPECT_EQ(LastResponse(), "utter_abort_user");
}

TEST_F(DialogueTest, PauseAndResume) {
  StartDressing();
  ExpectSent(Say("pause"), Request::kPause);
  Emit(ev::Paused{S::kUserPaused});
  State(S::kUserPaused);
  const auto r = Prompt(PromptKind::kPaused);
  ASSERT_EQ(r.size(), 1u);
  ExpectNothingSent(Say("ok"));  // a yes answers nothing here
  ExpectSent(Say("resume"), Request::kResume);
  State(S::kDressing);
  EXPECT_EQ(Emit(ev::Resumed{}).size(), 1u);
}

TEST_F(DialogueTest, FallbackAsksAgainAndLeavesTheRobotAlone) {
  StartDressing();
  const Turn t = Say("purple monkey dishwasher");
  EXPECT_EQ(t.intent, "nlu_fallback");
  ExpectNothingSent(t);
  EXPECT_EQ(t.response, "utter_ask_rephrase");
}

TEST_F(DialogueTest, UnclearStopOrPainCueHaltsAMovingRobot) {
  const char* unclear_cues[] = {"erm ow", "wait what", "stop purple monkey", "hmm hurts?",
                                "argh the purple thing"};
  for (S moving : {S::kAligning, S::kDressing, S::kRetracting, S::kReapproaching}) {
    State(moving);
    for (const char* text : unclear_cues) {
      const Turn t = Say(text);
      ASSERT_TRUE(t.request.has_value()) << text;
      // Fallback with a cue pauses; a clear reading may do more (pain, pause), never continue.
      if (t.intent == "nlu_fallback") {
        EXPECT_EQ(*t.request, Request::kPause) << text;
        EXPECT_EQ(t.response, "utter_paused_unclear");
      }
      EXPECT_NE(*t.request, Request::kResume) << text;
      Drain();
    }
  }
  // The same unclear cue while the arm is still: nothing is sent.
  State(S::kIdle);
  const Turn still = Say("wait what");
  if (still.intent == "nlu_fallback") ExpectNothingSent(still);
}

// A spoken message whose transcript has no cue, but whose safety words the spotter heard, halts a
// moving robot as a typed cue would and is never read as "carry on"; the intent stays the
// transcript's, and the turn keeps how it was heard. Without the spotter's word it goes ahead.
TEST_F(DialogueTest, ASpottedSafetyWordHaltsWhatTheTranscriptMissed) {
  State(S::kDressing);
  const Heard stop{"stop.wav", "carry on", 0.4, {"stop"}};
  const Turn t = dm_.OnUserSpeech(t_ += 1.0, "carry on", stop);
  ExpectSent(t, Request::kPause);
  EXPECT_EQ(t.intent, "resume_dressing");
  ASSERT_TRUE(t.heard.has_value());
  EXPECT_EQ(t.heard->safety_words, std::vector<std::string>{"stop"});
  ASSERT_TRUE(dm_.log().back().heard.has_value());
  // A pain word the spotter heard at the speed check is not "that's fine".
  State(S::kDressing);
  Prompt(PromptKind::kSpeedCheck);
  const Turn pain = dm_.OnUserSpeech(t_ += 1.0, "yes that's fine", {"a.wav", "", 0.3, {"hurts"}});
  ASSERT_TRUE(pain.request.has_value());
  EXPECT_NE(*pain.request, Request::kSpeedOk);
  Drain();
  // The same words with nothing spotted are what they say.
  State(S::kUserPaused);
  Prompt(PromptKind::kPaused);
  const Turn calm = dm_.OnUserSpeech(t_ += 1.0, "carry on", {"c.wav", "carry on", 0.9, {}});
  ExpectSent(calm, Request::kResume);
}

TEST_F(DialogueTest, FallbackWithACueIsForcedToFallBack) {
  // A scripted fallback: a threshold nobody reaches makes every message unclear.
  NluConfig strict = ShippedData().config;
  strict.fallback_threshold = 0.9999;
  RequestQueue queue;
  DialogueManager dm(IntentClassifier::Train(ShippedData().nlu, strict), ShippedData().domain,
                     &queue);
  Event e;
  e.data = ev::StateChanged{S::kDressing, S::kIdle};
  dm.OnEvent(e);
  const Turn hurt = dm.OnUserText(1.0, "it hurts");
  EXPECT_EQ(hurt.intent, "nlu_fallback");
  ASSERT_TRUE(hurt.request.has_value());
  EXPECT_EQ(*hurt.request, Request::kPause);
  const Turn calm = dm.OnUserText(2.0, "keep going");
  EXPECT_EQ(calm.intent, "nlu_fallback");
  EXPECT_FALSE(calm.request.has_value());
  e.data = ev::StateChanged{S::kSnagPrompt, S::kDressing};
  dm.OnEvent(e);
  EXPECT_FALSE(dm.OnUserText(3.0, "it hurts").request.has_value());  // not moving
}

TEST_F(DialogueTest, CueMessagesNeverSendAContinueRequest) {
  const char* texts[] = {
      "yes, ouch",       "ok it's in, wait", "keep going, it hurts", "that's better but sore",
      "resume, no stop", "done, hang on"};
  const PromptKind prompts[] = {PromptKind::kPlaceGarment, PromptKind::kSnagAssistOrAbort,
                                PromptKind::kSnagFollowUp, PromptKind::kPainGentlerOrAbort,
                                PromptKind::kSpeedCheck,   PromptKind::kPaused};
  for (S s : {S::kDressing, S::kAwaitGarment, S::kSnagPrompt, S::kSpeedCheck, S::kUserPaused}) {
    for (PromptKind p : prompts) {
      State(s);
      Prompt(p);
      for (const char* text : texts) {
        const Turn t = Say(text);
        if (!t.request) continue;
        for (Request bad : {Request::kResume, Request::kSpeedOk, Request::kSnagFixed,
                            Request::kGarmentReady, Request::kStartDressing}) {
          EXPECT_NE(*t.request, bad) << text << " in " << ContextName(p);
        }
      }
      Drain();
    }
  }
}

TEST_F(DialogueTest, GlobalIntentsWorkAnywhere) {
  for (S s : {S::kIdle, S::kDressing, S::kSnagAssisting, S::kSpeedCheck, S::kUserPaused}) {
    State(s);
    ExpectSent(Say("stop the task"), Request::kAbort);
    // After a speed reduction, pain means "slower again" (see README).
    ExpectSent(Say("that hurts"),
               s == S::kSpeedCheck ? Request::kMoreGentle : Request::kReportPain);
    ExpectSent(Say("hold on"), Request::kPause);
    ExpectSent(Say("slow down"), Request::kMoreGentle);
  }
}

TEST_F(DialogueTest, EveryTurnIsLogged) {
  StartDressing();
  const std::size_t before = dm_.log().size();
  const Turn t = Say("slow down please");
  ASSERT_EQ(dm_.log().size(), before + 1);
  const Turn& logged = dm_.log().back();
  EXPECT_EQ(logged.speaker, Turn::Speaker::kPerson);
  EXPECT_DOUBLE_EQ(logged.time_s, t.time_s);
  EXPECT_EQ(logged.text, "slow down please");
  EXPECT_EQ(logged.intent, "more_gentle");
  EXPECT_GT(logged.confidence, 0.3);
  EXPECT_EQ(logged.reply, t.reply);
  ASSERT_TRUE(logged.request.has_value());
  EXPECT_EQ(*logged.request, Request::kMoreGentle);
  Emit(ev::SpeedChanged{0.75, 1.0});
  EXPECT_EQ(dm_.log().back().speaker, Turn::Speaker::kRobot);
  EXPECT_EQ(dm_.log().back().response, "utter_speed_changed");
}

TEST_F(DialogueTest, AFullQueueIsReportedNotWaitedOn) {
  for (int i = 0; i < 64; ++i) ASSERT_TRUE(queue_.Push(Request::kPause));
  const Turn t = Say("hold on");
  EXPECT_FALSE(t.queued);
  EXPECT_EQ(t.response, "utter_queue_full");
}

TEST_F(DialogueTest, IgnoredRequestsAreExplained) {
  State(S::kDressing);
  ExpectSent(Say("resume"), Request::kResume);
  const auto r = Emit(ev::RequestReceived{Request::kResume, false});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(LastResponse(), "utter_request_not_now");
  EXPECT_TRUE(Emit(ev::RequestReceived{Request::kResume, true}).empty());
}

TEST_F(DialogueTest, PromptContextEndsWhenTheStateMovesOn) {
  State(S::kDressing);
  Prompt(PromptKind::kSnagAssistOrAbort);  // prompt first, state change after: still open
  State(S::kSnagPrompt);
  EXPECT_EQ(dm_.context(), PromptKind::kSnagAssistOrAbort);
  State(S::kDressing);
  EXPECT_FALSE(dm_.context().has_value());
  ExpectNothingSent(Say("yes"));
  EXPECT_EQ(dm_.log().back().response, "utter_nothing_to_confirm");
  State(S::kAwaitGarment);  // no prompt event: the state implies it
  EXPECT_EQ(dm_.context(), PromptKind::kPlaceGarment);
  ExpectSent(Say("yes"), Request::kGarmentReady);
}

// Small talk gets a short reply and changes nothing, whatever the state and prompt.
TEST_F(DialogueTest, OutOfScopeIsAnsweredAndChangesNothing) {
  const char* chatter[] = {"what's the weather like today", "who won the football yesterday",
                           "what is your name"};
  for (const char* text : chatter) {
    const Turn t = Say(text);
    EXPECT_EQ(t.intent, "out_of_scope") << text;
    EXPECT_EQ(t.response, "utter_out_of_scope") << text;
    ExpectNothingSent(t);
  }
  StartDressing();
  for (const char* text : chatter) ExpectNothingSent(Say(text));
  EXPECT_EQ(dm_.state(), S::kDressing);
  State(S::kSpeedCheck);
  Prompt(PromptKind::kSpeedCheck);
  for (const char* text : chatter) ExpectNothingSent(Say(text));
  EXPECT_EQ(ContextName(dm_.context()), "speed_check");  // the question stays open
}

// The safety guard still halts a moving robot on a stop or pain cue inside chatter.
TEST_F(DialogueTest, AStopCueInsideSmallTalkStillPausesAMovingRobot) {
  StartDressing();
  ExpectSent(Say("tell me a joke, no wait, stop"), Request::kPause);
  State(S::kUserPaused);
  State(S::kDressing);
  const Turn pain = Say("I hurt my knee last year");
  EXPECT_EQ(pain.intent, "report_pain");
  ExpectSent(pain, Request::kReportPain);
}

// A pain report's body part is kept in the turn (and so in dialogue.jsonl).
TEST_F(DialogueTest, APainReportKeepsItsBodyPart) {
  StartDressing();
  const Turn t = Say("my elbow hurts");
  ExpectSent(t, Request::kReportPain);
  ASSERT_EQ(t.entities.size(), 1u);
  EXPECT_EQ(t.entities[0].entity, "body_part");
  EXPECT_EQ(t.entities[0].value, "elbow");
  EXPECT_TRUE(dm_.log().back().entities.size() == 1);
}

// A project's intents the dressing dialogue does not know are classified, answered with their
// own utter_<intent> when the domain has one (else the out-of-scope reply), and never sent.
TEST(DialogueUnknownIntents, AreIgnored) {
  NluData nlu = ShippedData().nlu;
  nlu.intents.push_back(
      {"greet",
       1,
       1,
       "extra.yml",
       {{"hello robot", 1, {}}, {"hiya robot", 2, {}}, {"good morning robot", 3, {}}}});
  nlu.intents.push_back(
      {"weather_chat", 1, 1, "extra.yml", {{"lovely sunshine", 4, {}}, {"sunny and warm", 5, {}}}});
  Domain domain = ShippedData().domain;
  domain.intents.emplace_back("greet");
  domain.intent_lines["greet"] = 1;
  domain.intents.emplace_back("weather_chat");
  domain.intent_lines["weather_chat"] = 1;
  domain.responses["utter_greet"] = {"Hello there."};
  CheckConsistency(nlu, domain);
  NluConfig config = ShippedData().config;
  config.out_of_scope_gate = false;  // so that the new intents meet the softmax, not the gate
  RequestQueue queue;
  DialogueManager dm(IntentClassifier::Train(nlu, config), domain, &queue);
  const Turn hi = dm.OnUserText(1.0, "hello robot");
  EXPECT_EQ(hi.intent, "greet");
  EXPECT_EQ(hi.response, "utter_greet");
  EXPECT_EQ(hi.reply, "Hello there.");
  EXPECT_FALSE(hi.request.has_value());
  const Turn sun = dm.OnUserText(2.0, "sunny and warm");
  EXPECT_EQ(sun.intent, "weather_chat");
  EXPECT_EQ(sun.response, "utter_out_of_scope");
  EXPECT_FALSE(sun.request.has_value());
  Request r;
  EXPECT_FALSE(queue.Pop(&r));
}

}  // namespace
}  // namespace rad::dialogue
