// Replays every seed in tests/fuzz/corpus/<target>/ through its fuzz entry point, so the corpus
// (and every crash input added to it) is a regression test in every build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_target.h"
#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"
#include "rad/controller/controller_config.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/rasa_json.h"
#include "rad/dialogue/training_data.h"
#include "rad/scenarios/scenario.h"
#include "rad/sim/sim_config.h"

namespace rad::fuzz {
namespace {

namespace fs = std::filesystem;
using Entry = int (*)(const std::uint8_t*, std::size_t);

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool IsValidSeed(const fs::path& p) { return p.filename().string().rfind("valid_", 0) == 0; }

std::vector<fs::path> Seeds(const std::string& target) {
  const fs::path dir = fs::path(RAD_FUZZ_CORPUS_DIR) / target;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void Replay(const std::string& target, Entry entry) {
  const std::vector<fs::path> seeds = Seeds(target);
  ASSERT_GE(seeds.size(), 3u) << "corpus of " << target << " is missing";
  for (const fs::path& p : seeds) {
    SCOPED_TRACE(p.string());
    const std::string bytes = Read(p);
    EXPECT_NO_THROW(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
  // Nothing at all is an input too.
  EXPECT_NO_THROW(entry(nullptr, 0));
}

bool IsBadSeed(const fs::path& p) { return p.filename().string().rfind("bad_", 0) == 0; }

// Loads a seed of `target` the way its users would: @throws ConfigError as documented.
void Load(const std::string& target, const fs::path& p) {
  const std::string text = Read(p);
  if (target == "scenario") {
    (void)scenarios::ParseTrialSet(text, p.string());
  } else if (target == "controller_config") {
    YamlMap map(LoadYamlString(text, p.string()), p.string());
    ValidateControllerConfig(ParseControllerConfig(map), p.string());
    map.Finish();
  } else if (target == "sim_config") {
    if (text.find("postures:") == 0) {
      (void)sim::PostureLibraryFromString(text, p.string());
    } else {
      (void)sim::SimConfigFromString(text, p.string(), RAD_MODELS_DIR);
    }
  } else if (target == "nlu_data") {
    static const dialogue::Domain kDomain =
        dialogue::LoadDomainFile(RAD_MODELS_DIR "/dialogue/domain.yml");
    dialogue::CheckConsistency(dialogue::ParseNlu(text, p.string()), kDomain);
  }
}

const std::vector<std::string> kFileTargets = {"scenario", "controller_config", "sim_config",
                                               "nlu_data"};

// Seeds named valid_* must load, so the corpus keeps reaching past the first error.
TEST(FuzzCorpus, ValidSeedsLoad) {
  for (const std::string& target : kFileTargets) {
    for (const fs::path& p : Seeds(target)) {
      if (IsValidSeed(p)) {
        EXPECT_NO_THROW(Load(target, p)) << p;
      }
    }
  }
}

// Seeds named bad_* must raise the documented error: a ConfigError naming the file, with a line
// and column where the mistake has a place in the text. Passing silently or failing some other
// way is a regression.
TEST(FuzzCorpus, BadSeedsRaiseTheirError) {
  int checked = 0;
  for (const std::string& target : kFileTargets) {
    for (const fs::path& p : Seeds(target)) {
      if (!IsBadSeed(p)) continue;
      SCOPED_TRACE(p.string());
      ++checked;
      try {
        Load(target, p);
        ADD_FAILURE() << "loaded without an error";
      } catch (const ConfigError& e) {
        EXPECT_EQ(e.file(), p.string());
        EXPECT_EQ(std::string(e.what()).rfind(p.string() + ":", 0), 0u) << e.what();
        EXPECT_GT(e.line(), 0) << e.what();
        EXPECT_GT(e.column(), 0) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not a ConfigError: " << e.what();
      }
    }
  }
  EXPECT_GE(checked, 15);
  // A bad line for `rad nlu parse` gets an error object, never an intent.
  const dialogue::DialogueData data = dialogue::LoadDialogueData(RAD_MODELS_DIR "/dialogue");
  const auto model = dialogue::IntentClassifier::Train(data.nlu, data.config);
  for (const fs::path& p : Seeds("nlu_parse")) {
    if (!IsBadSeed(p)) continue;
    const nlohmann::json j = dialogue::ParseLine(model, Read(p), 1);
    EXPECT_TRUE(j.contains("error") && !j.contains("intent")) << p << ": " << j.dump();
  }
}

TEST(FuzzCorpus, Scenario) { Replay("scenario", FuzzScenario); }
TEST(FuzzCorpus, ControllerConfig) { Replay("controller_config", FuzzControllerConfig); }
TEST(FuzzCorpus, NluData) { Replay("nlu_data", FuzzNluData); }
TEST(FuzzCorpus, NluParse) { Replay("nlu_parse", FuzzNluParse); }
TEST(FuzzCorpus, SimConfig) { Replay("sim_config", FuzzSimConfig); }
TEST(FuzzCorpus, RasaApi) { Replay("rasa_api", FuzzRasaApi); }
TEST(FuzzCorpus, RobotProtocol) { Replay("robot_protocol", FuzzRobotProtocol); }
TEST(FuzzCorpus, PersonLink) { Replay("person_link", FuzzPersonLink); }
#ifdef RAD_FUZZ_AUDIO
TEST(FuzzCorpus, Audio) { Replay("audio", FuzzAudio); }
#endif

}  // namespace
}  // namespace rad::fuzz
