// Speaker adaptation: the transform's file format, recordings that cannot be used named, too little
// speech leaving the model as shipped, an adapted model that explains its speaker better and loads
// in a recognizer, and the spotter's calibration leaving out a phrase it hears where none was said.
#include "rad/speech/adaptation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rad/dialogue/training_data.h"
#include "rad/speech/synthesis.h"
#include "scratch.h"

namespace rad::speech {
namespace {

namespace fs = std::filesystem;

std::optional<Audio> Spoken(const std::string& text, const std::string& voice = "en-us+f3") {
  static int n = 0;
  const std::string wav = testing::Scratch("adapt" + std::to_string(n++) + ".wav");
  return speech::Speak(text, wav, voice, 160);
}

const dialogue::NluData& TrainingData() {
  static const dialogue::NluData kNlu =
      dialogue::LoadDialogueData(std::string(RAD_MODELS_DIR) + "/dialogue").nlu;
  return kNlu;
}

TEST(Adaptation, TheTransformIsWrittenInPocketSphinxsFormat) {
  Mllr t;
  t.a = {{1, 0, 0, 1}};
  t.b = {{0.5, -0.5}};
  t.h = {{1, 2}};
  // Classes, streams, then per stream its length, A's rows, b and h.
  EXPECT_EQ(t.Text(), "1\n1\n2\n1 0\n0 1\n0.5 -0.5\n1 2\n");
  EXPECT_THROW(t.Write("/nonexistent-dir/mllr"), std::runtime_error);
}

TEST(Adaptation, UnusableRecordingsAreNamedAndTooLittleSpeechChangesNothing) {
  const std::optional<Audio> a = Spoken("please stop");
  if (!a) GTEST_SKIP() << "espeak-ng and sox are needed (scripts/setup.sh installs them)";
  Audio blip;
  blip.samples.assign(800, 0);  // 50 ms: too short for any prompt
  const std::vector<Prompted> recordings = {
      {"unsayable.wav", *a, "please xyzzyq"},
      {"blip.wav", blip, "please stop and take the jacket away"},
      {"empty-prompt.wav", *a, "  "},
      {"good.wav", *a, "please stop"},
  };
  AdaptationReport report;
  const Adaptation out = Adapt(recordings, {}, {}, &report);
  EXPECT_EQ(report.used, 1);
  ASSERT_GE(report.skipped.size(), 4U);
  EXPECT_NE(report.skipped[0].find("unsayable.wav: the dictionary cannot say \"xyzzyq\""),
            std::string::npos);
  EXPECT_NE(report.skipped[1].find("blip.wav: too short"), std::string::npos);
  EXPECT_NE(report.skipped[2].find("empty-prompt.wav: no words"), std::string::npos);
  EXPECT_NE(report.skipped.back().find("left as shipped"), std::string::npos);
  // One short recording is far below the speech needed: the identity, the means as shipped.
  for (std::size_t s = 0; s < out.mllr.a.size(); ++s) {
    const std::size_t l = out.mllr.b[s].size();
    for (std::size_t i = 0; i < l; ++i) {
      EXPECT_EQ(out.mllr.b[s][i], 0.0);
      EXPECT_EQ(out.mllr.h[s][i], 1.0);
      for (std::size_t j = 0; j < l; ++j) EXPECT_EQ(out.mllr.a[s][i * l + j], i == j ? 1.0 : 0.0);
    }
  }
  RecognizerOptions with_speaker;
  with_speaker.speaker = "/somewhere";
  EXPECT_THROW(Adapt(recordings, with_speaker), std::invalid_argument);
}

// Forty of the chatbot's training examples in one synthetic voice: the adapted model explains that
// voice better than the shipped one, is written as a folder a recognizer loads, and still hears.
TEST(Adaptation, AnAdaptedModelExplainsItsSpeakerBetterAndLoads) {
  std::vector<Prompted> recordings;
  std::vector<std::string> texts;
  for (const dialogue::NluIntent& i : TrainingData().intents) {
    for (const dialogue::NluExample& e : i.examples) texts.push_back(e.text);
  }
  for (std::size_t k = 0; k < 40; ++k) {
    const std::string& text = texts[k * texts.size() / 40];
    const std::optional<Audio> a = Spoken(text);
    if (!a) GTEST_SKIP() << "espeak-ng and sox are needed (scripts/setup.sh installs them)";
    recordings.push_back({text, *a, text});
  }
  AdaptationReport report;
  const Adaptation out = Adapt(recordings, {}, {}, &report);
  EXPECT_GE(report.used, 35);
  EXPECT_GT(report.frames, 2000);
  EXPECT_GT(report.log_likelihood_after, report.log_likelihood_before + 3.0)
      << report.log_likelihood_before << " -> " << report.log_likelihood_after;
  ASSERT_EQ(out.means.size(), out.variances.size());
  EXPECT_FALSE(out.means.empty());
  const std::string dir = testing::Scratch("speaker");
  out.Write(dir);
  for (const char* f : {"means", "variances", "mllr"})
    EXPECT_TRUE(fs::is_regular_file(dir + "/" + f));
  RecognizerOptions o;
  o.speaker = dir;
  Recognizer asr(TrainingData(), o);
  const std::optional<Audio> stop = Spoken("please stop the robot");
  ASSERT_TRUE(stop.has_value());
  const Transcript t = asr.Transcribe(*stop);
  EXPECT_NE(t.text.find("stop"), std::string::npos) << t.text;
  // A folder without the model's files is refused by name.
  o.speaker = ::testing::TempDir();
  try {
    Recognizer bad(TrainingData(), o);
    ADD_FAILURE() << "a folder without means and variances was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a speaker's adaptation"), std::string::npos)
        << e.what();
  }
}

// Recordings whose prompts carry no cue but in which "wait" is said: the spotter hears it where
// the guard would not, so the calibration leaves it out; phrases never heard there stay.
TEST(Adaptation, TheSpotterKeepsOnlyWhatItDoesNotHearInCalmSpeech) {
  std::vector<Prompted> recordings;
  for (const char* said : {"wait a moment", "wait for me", "just wait there"}) {
    const std::optional<Audio> a = Spoken(said, "en-us");
    if (!a) GTEST_SKIP() << "espeak-ng and sox are needed (scripts/setup.sh installs them)";
    recordings.push_back({said, *a, "a moment please"});  // the prompt carries no cue
  }
  std::map<std::string, int> false_alarms;
  int without_cue = 0;
  const std::vector<std::string> kept =
      CalibrateKeywords(recordings, {}, 0.01, &false_alarms, &without_cue);
  EXPECT_EQ(without_cue, 3);
  EXPECT_GE(false_alarms["wait"], 2);
  EXPECT_EQ(std::find(kept.begin(), kept.end(), "wait"), kept.end());
  EXPECT_NE(std::find(kept.begin(), kept.end(), "emergency"), kept.end());
  for (const std::string& k : kept) {
    const std::vector<std::string> all = SpokenCues();
    EXPECT_NE(std::find(all.begin(), all.end(), k), all.end()) << k;
  }
  // Recordings that all carry a cue calibrate nothing.
  std::vector<Prompted> cued = recordings;
  for (Prompted& p : cued) p.text = "wait";
  EXPECT_TRUE(CalibrateKeywords(cued, {}).empty());
}

}  // namespace
}  // namespace rad::speech
