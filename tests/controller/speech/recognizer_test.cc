// The recognizer with Debian's en-us model and the chatbot's own domain model: silence says
// nothing, the domain model is well formed and keeps to the dictionary, and the safety words
// spoken by espeak-ng are heard (by the keyword spotter or in the transcript).
#include "rad/speech/recognizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/text.h"
#include "rad/dialogue/training_data.h"
#include "rad/speech/synthesis.h"
#include "scratch.h"

namespace rad::speech {
namespace {

namespace fs = std::filesystem;

const dialogue::DialogueData& Data() {
  static const dialogue::DialogueData kData =
      dialogue::LoadDialogueData(std::string(RAD_MODELS_DIR) + "/dialogue");
  return kData;
}

const dialogue::IntentClassifier& Nlu() {
  static const dialogue::IntentClassifier kNlu =
      dialogue::IntentClassifier::Train(Data().nlu, Data().config);
  return kNlu;
}

Recognizer& Asr() {
  static Recognizer asr(Data().nlu);
  return asr;
}

// `text` spoken by espeak-ng's US English voice, or nullopt when espeak-ng or sox is missing.
std::optional<Audio> Speak(const std::string& text) {
  return speech::Speak(text, testing::Scratch("speak.wav"));
}

TEST(Recognizer, SilenceSaysNothing) {
  Audio silence;
  silence.samples.assign(kSampleRateHz, 0);  // 1 s
  const Transcript t = Asr().Transcribe(silence);
  EXPECT_EQ(t.text, "");
  EXPECT_TRUE(t.safety_words.empty());
  EXPECT_DOUBLE_EQ(t.audio_s, 1.0);
  EXPECT_EQ(Asr().Transcribe(Audio{}).text, "");
}

TEST(Recognizer, TheDomainModelKeepsToTheDictionary) {
  const std::string arpa =
      DomainArpa({"please stop now", "stop xyzzy please"}, {"please", "stop", "now"});
  EXPECT_NE(arpa.find("ngram 1=5"), std::string::npos) << arpa;     // <s> </s> please stop now
  EXPECT_NE(arpa.find(" stop please"), std::string::npos) << arpa;  // xyzzy dropped between them
  EXPECT_EQ(arpa.find("xyzzy"), std::string::npos);
  EXPECT_NE(arpa.find("\\end\\"), std::string::npos);
  // The spotter listens for the guard's own cues, as said aloud: the shipped list is drawn from
  // them, and each of them is a cue the text guard knows.
  const auto& phrases = Asr().safety_phrases();
  EXPECT_EQ(phrases, ShippedKeywords());
  for (const char* w : {"stop", "hurts", "pain", "abort", "emergency"}) {
    EXPECT_NE(std::find(phrases.begin(), phrases.end(), w), phrases.end()) << w;
  }
  const std::vector<std::string> spoken = SpokenCues();
  for (const std::string& p : phrases) {
    EXPECT_NE(std::find(spoken.begin(), spoken.end(), p), spoken.end()) << p;
  }
  for (const std::string& c : spoken) {
    EXPECT_TRUE(dialogue::FindCues(dialogue::Normalise(c)).any()) << c;
  }
}

// The chatbot is given what was heard; a safety word the spotter caught beside it still halts
// (the dialogue reads it from dialogue::Heard); silence gives the chatbot nothing.
TEST(Recognizer, ASpottedSafetyWordHaltsBesideTheTranscript) {
  Transcript misheard;
  misheard.text = "please help";
  misheard.safety_words = {"stop"};
  EXPECT_EQ(ForChatbot(misheard, Nlu()), "please help");
  EXPECT_TRUE(Halts(misheard, ForChatbot(misheard, Nlu())));
  Transcript calm;
  calm.text = "please help";
  EXPECT_FALSE(Halts(calm, ForChatbot(calm, Nlu())));
  EXPECT_EQ(ForChatbot(Transcript{}, Nlu()), "");
  // The n-best vote: a lone hypothesis read otherwise does not decide.
  Transcript voted;
  voted.text = "ok";
  voted.alternatives = {"stop the robot", "please stop"};
  EXPECT_NE(Nlu().Parse(ForChatbot(voted, Nlu())).intent, Nlu().Parse("ok").intent);
}

// What a recording is heard as does not depend on what was heard before (its posterior still does
// a little: the noise estimate carries over).
TEST(Recognizer, AnUtteranceIsHeardTheSameWhateverCameBefore) {
  const std::optional<Audio> a = Speak("the sleeve is caught on my elbow");
  ASSERT_TRUE(a.has_value());
  const Transcript first = Asr().Transcribe(*a);
  const std::optional<Audio> other = Speak("stop that hurts please be gentler with my arm");
  ASSERT_TRUE(other.has_value());
  for (int k = 0; k < 3; ++k) Asr().Transcribe(*other);
  const Transcript again = Asr().Transcribe(*a);
  EXPECT_EQ(again.text, first.text);
  EXPECT_EQ(again.safety_words, first.safety_words);
}

// Short commands and the paper's pain and abort phrases: each must halt, by the spotter or by the
// text guard on what the chatbot is given.
TEST(Recognizer, HearsTheSafetyWords) {
  for (const std::string text :
       {"stop", "stop the robot", "please stop", "wait", "it hurts", "that hurts my arm",
        "ow, it's painful", "abort the dressing", "please stop and take the jacket away"}) {
    const std::optional<Audio> a = Speak(text);
    if (!a) GTEST_SKIP() << "espeak-ng and sox are needed (scripts/setup.sh installs them)";
    const Transcript t = Asr().Transcribe(*a);
    EXPECT_TRUE(Halts(t, ForChatbot(t, Nlu())))
        << "\"" << text << "\" heard as \"" << t.text << "\"";
    EXPECT_GT(t.decode_s, 0.0);
  }
  // ...and a request with no cue in it does not halt: a spotter that fires on everything fails.
  const std::optional<Audio> calm = Speak("could you help me with my jacket");
  ASSERT_TRUE(calm.has_value());
  const Transcript t = Asr().Transcribe(*calm);
  EXPECT_FALSE(Halts(t, ForChatbot(t, Nlu()))) << t.text;
}

}  // namespace
}  // namespace rad::speech
