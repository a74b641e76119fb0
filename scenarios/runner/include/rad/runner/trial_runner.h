// Replays one trial of a scenario: the simulated Panda and person (rad::sim), the dressing
// controller (rad::controller), the chatbot (rad::dialogue) and the simulated participant, who
// types text that the chatbot has to understand. Everything the trial logged comes back as a
// TrialRecord; the tables are computed from it afterwards, never from the scenario.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "rad/controller/dressing_controller.h"
#include "rad/controller/kinematics.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"
#include "rad/scenarios/participant.h"
#include "rad/scenarios/scenario.h"
#include "rad/scenarios/verify.h"
#include "rad/scenarios/writers.h"
#include "rad/sim/sim_backend.h"
#include "rad/sim/sim_config.h"
#include "rad/verification/property.h"

namespace rad::runner {

enum class RenderMode : std::uint8_t { kNone, kStills, kVideo };
RenderMode ParseRenderMode(const std::string& name);  // none | stills | video; throws otherwise

struct RunOptions {
  std::string models_dir;         // the models folder (robot, person, dialogue)
  std::filesystem::path out_dir;  // results go to out_dir/SET/TRIAL/
  RenderMode render = RenderMode::kNone;
  std::string camera = "side";    // render camera preset
  std::string quality = "fast";   // render quality preset
  double sample_period_s = 0.01;  // time-series sampling [s]
  double abort_grace_s = 60.0;    // after the time limit: time allowed for the abort [s]
  long long seed_override = -1;   // >= 0: replaces every trial's seed
  // Real-time mode: missed deadlines within 0.1 s that stop the run (the robot's rule: 10).
  int overrun_limit = 10;  // [count]
  // Transcribes a recording the participant says (a phrase "audio:FILE", scenario.h): the text
  // the chatbot is given (empty for silence) and how it was heard; throws, naming the file, when
  // the recording cannot be read. Empty: trials with recorded phrases are refused. Called from
  // every thread that runs trials (rad::speech::MakeReplayListener keeps one recognizer each).
  std::function<std::string(const std::string& wav, dialogue::Heard* heard)> listen;
  // Called with each trial's folder and record once its outputs are written (a rosbag, say);
  // what it throws fails that trial.
  std::function<void(const std::filesystem::path& trial_dir, const scenarios::TrialRecord&)>
      extra_output;
};

// Shared, read-only across threads: the robot model and the trained chatbot.
struct SharedModels {
  PandaKinematics kinematics;
  dialogue::DialogueData dialogue;
  dialogue::IntentClassifier classifier;
  // The safety properties every trial's controller monitors in its tick and its logs are
  // checked against afterwards.
  verification::PropertySet properties;
  // `properties_file` empty: the shipped models/verification/properties.yaml.
  // @throws ConfigError when a model file is missing or malformed.
  static std::shared_ptr<const SharedModels> Load(const std::string& models_dir,
                                                  const std::string& properties_file = "");
};

// The simulator configuration for `trial`: the shipped scene, the set's `sim:` overrides, the
// trial's posture, seed and snags. @throws ConfigError.
sim::SimConfig BuildSimConfig(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                              const std::string& models_dir);

// Lengths of the path segments ending at LWRS, LELB and LSHO, from the person's dimensions [m]:
// the hand keypoint sits mid-hand, so the first segment is half a hand.
std::array<double, 3> SegmentLengths(const sim::SimConfig& config);

struct TrialResult {
  scenarios::TrialRecord record;
  scenarios::TrialSummary summary;
  scenarios::TrialVerdict verdict;  // the safety properties over the trial's logs
  std::string error;                // non-empty when the trial could not run (the run goes on)
  double wall_time_s = 0.0;         // [s]
  int mujoco_warnings = 0;
};

// Every turn of the conversation, one JSON object per line (time, speaker, text, intent,
// confidence, context, reply, the request it caused): written as dialogue.jsonl beside the logs.
std::string FormatDialogueJsonl(const std::vector<dialogue::Turn>& turns);

// Runs one trial to its end (or its time limit, then a safe abort) and writes its outputs under
// out_dir/SET/TRIAL/. Never throws: a failure is reported in TrialResult::error.
TrialResult RunTrial(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                     const SharedModels& models, const RunOptions& options);

}  // namespace rad::runner
