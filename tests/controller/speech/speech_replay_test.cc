// A replay through speech: a scenario whose participant says a recorded phrase ("audio:FILE")
// has it transcribed and handed to the chatbot, and the trial goes as the words say; a missing
// recording is refused at load, and a run with no speech recognition refuses such a trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rad/common/config_error.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/scenario.h"
#include "rad/speech/recognizer.h"
#include "rad/speech/synthesis.h"
#include "scratch.h"

namespace rad::runner {
namespace {

namespace fs = std::filesystem;

// tests/controller/speech/spoken.yaml, the recording it names replaced by `abort_wav`.
std::string Scenario(const std::string& abort_wav) {
  std::ifstream in(RAD_SPOKEN_SCENARIO);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string named = "audio:abort.wav";
  s.replace(s.find(named), named.size(), "audio:" + abort_wav);
  return s;
}

class SpeechReplay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(speech::testing::Scratch("speech_replay"));
    fs::create_directories(dir_);
    if (!speech::Speak("abort the dressing", (dir_ / "abort.wav").string())) {
      GTEST_SKIP() << "espeak-ng and sox are needed (scripts/setup.sh installs them)";
    }
    std::ofstream(dir_ / "spoken.yaml") << Scenario("abort.wav");
    std::ofstream(dir_ / "missing.yaml") << Scenario("no_such.wav");
  }
  fs::path dir_;
};

TEST_F(SpeechReplay, TheSpokenAnswerIsHeardAndTheTrialAborts) {
  const scenarios::TrialSet set = scenarios::LoadTrialSet((dir_ / "spoken.yaml").string());
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  RunOptions options;
  options.models_dir = RAD_MODELS_DIR;
  options.out_dir = dir_ / "out";
  options.listen = speech::MakeReplayListener(models->dialogue.nlu, models->classifier);
  const TrialResult r = RunTrial(set, set.trials.front(), *models, options);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.summary.outcome, "aborted");
  EXPECT_EQ(r.summary.escalated_aborted, 1);
  // Because the person asked: not the unanswered prompt's timeout, which would abort it too.
  EXPECT_EQ(r.summary.abort_reason, "user_request");
  std::ifstream in(options.out_dir / "spoken" / "trial_01" / "dialogue.jsonl");
  std::stringstream dialogue;
  dialogue << in.rdbuf();
  EXPECT_NE(dialogue.str().find("\"audio\":\"" + (dir_ / "abort.wav").string()), std::string::npos)
      << dialogue.str();
  EXPECT_NE(dialogue.str().find("\"transcript\":"), std::string::npos);
}

TEST_F(SpeechReplay, AMissingRecordingOrNoRecognizerIsRefused) {
  try {
    scenarios::LoadTrialSet((dir_ / "missing.yaml").string());
    ADD_FAILURE() << "a missing recording was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no recording at"), std::string::npos) << e.what();
  }
  const scenarios::TrialSet set = scenarios::LoadTrialSet((dir_ / "spoken.yaml").string());
  const auto models = SharedModels::Load(RAD_MODELS_DIR);
  RunOptions options;  // no listen
  options.models_dir = RAD_MODELS_DIR;
  options.out_dir = dir_ / "out_none";
  const TrialResult r = RunTrial(set, set.trials.front(), *models, options);
  EXPECT_NE(r.error.find("no speech recognition"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace rad::runner
