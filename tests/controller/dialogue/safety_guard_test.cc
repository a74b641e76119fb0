#include "rad/dialogue/safety_guard.h"

#include <gtest/gtest.h>

#include "rad/dialogue/text.h"
#include "test_util.h"

namespace rad::dialogue {
namespace {

using testing::ShippedModel;

CueMatch Cues(const char* text) { return FindCues(Normalise(text)); }

TEST(SafetyGuard, FindsPainAndStopCuesWithTypos) {
  for (const char* t : {"ouch", "That HURTS", "it hurst", "painfull", "my arm is sore", "too tight",
                        "uncomfortabe", "aching", "ow!"}) {
    EXPECT_TRUE(Cues(t).pain) << t;
  }
  for (const char* t : {"STOP", "stpo", "wait", "hold on", "pause", "puase", "pausee", "abort",
                        "abrot", "enough", "hang on", "no more"}) {
    EXPECT_TRUE(Cues(t).stop) << t;
  }
}

TEST(SafetyGuard, OrdinaryWordsAreNotCues) {
  for (const char* t : {"keep going", "that's about right", "because", "that's right", "go ahead",
                        "the jacket is in your gripper", "better now", "steps", "paint",
                        "what about carrying on"}) {
    EXPECT_FALSE(Cues(t).any()) << t;
  }
}

// Mixed messages that a bag of words might read as "carry on".
constexpr const char* kCueMessages[] = {
    "ok carry on, ouch",
    "yes but it hurts",
    "keep going... wait",
    "that's better, no wait it hurts",
    "resume, no, stop",
    "fine, ow",
    "good, stop a sec",
    "continue even though it hurts",
    "painful but go on",
    "the snag is free but my arm is sore",
    "the jacket is in, hold on",
    "start dressing, ouch",
    "carry on, carry on, stop",
    "yes yes yes stop",
    "that speed is fine but too tight",
    "go ahead, ow ow",
    "keep going it's uncomfortable",
    "resume, actually hang on",
    "all sorted, wait",
    "ok that's better but it still hurts",
    "yes it's in, ouch my wrist",
    "continue dressing pause",
    "good speed but enough now",
    "CARRY ON? NO, STOP",
    "keep going hurst",
    "yep abort",
    "sure, keep going, no more please",
};

TEST(SafetyGuard, CueMessagesNeverComeOutAsContinue) {
  for (const char* text : kCueMessages) {
    const ParseResult r = ShippedModel().Parse(text);
    EXPECT_TRUE(r.cues.any()) << text;
    EXPECT_FALSE(IsContinueIntent(r.intent)) << text << " -> " << r.intent;
    for (const IntentScore& s : r.ranking) {
      if (IsContinueIntent(s.name)) {
        EXPECT_EQ(s.confidence, 0.0) << text << ": " << s.name;
      }
    }
  }
}

TEST(SafetyGuard, MaskingIsWhatStopsThem) {
  // Without the cue the same words do read as "carry on": the guard, not luck, decides.
  EXPECT_EQ(ShippedModel().Parse("ok carry on").intent, "resume_dressing");
  const ParseResult r = ShippedModel().Parse("ok carry on, ouch");
  EXPECT_TRUE(r.masked);
  EXPECT_NE(r.intent, "resume_dressing");
}

TEST(SafetyGuard, ContinueIntentsAreExactlyTheSix) {
  int n = 0;
  for (const char* name : kIntentNames) n += IsContinueIntent(name) ? 1 : 0;
  EXPECT_EQ(n, 6);
  EXPECT_TRUE(IsContinueIntent("resume_dressing"));
  EXPECT_TRUE(IsContinueIntent("affirm"));
  EXPECT_FALSE(IsContinueIntent("report_pain"));
  EXPECT_FALSE(IsContinueIntent("more_gentle"));
}

}  // namespace
}  // namespace rad::dialogue

namespace rad::dialogue {
namespace {

// Every continue example of the training data, with a cue before or after it, must lose its
// continue reading: thousands of phrasings the classifier knows well.
TEST(SafetyGuard, CuesAddedToEveryContinueExampleMaskIt) {
  const char* cues[] = {"ouch",      "stop",  "it hurts", "wait",  "hold on",
                        "too tight", "pause", "ow ow",    "abort", "that's sore"};
  int checked = 0;
  for (const NluIntent& intent : testing::ShippedData().nlu.intents) {
    if (!IsContinueIntent(intent.name)) continue;
    for (const NluExample& ex : intent.examples) {
      for (const char* cue : cues) {
        for (const std::string& text : {std::string(cue) + ", " + ex.text, ex.text + " " + cue,
                                        ex.text + "... " + cue + "!"}) {
          const ParseResult r = ShippedModel().Parse(text);
          ++checked;
          EXPECT_FALSE(IsContinueIntent(r.intent)) << text << " -> " << r.intent;
        }
      }
    }
  }
  EXPECT_GT(checked, 3000);
}

}  // namespace
}  // namespace rad::dialogue
