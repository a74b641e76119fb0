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
#include "rad/common/yaml_reader.h"
#include "rad/controller/controller_config.h"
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

// Seeds named valid_* must load, so the corpus keeps reaching past the first error.
TEST(FuzzCorpus, ValidSeedsLoad) {
  for (const fs::path& p : Seeds("scenario")) {
    if (IsValidSeed(p)) {
      EXPECT_NO_THROW(scenarios::ParseTrialSet(Read(p), p.string())) << p;
    }
  }
  for (const fs::path& p : Seeds("controller_config")) {
    if (!IsValidSeed(p)) continue;
    EXPECT_NO_THROW({
      YamlMap map(LoadYamlString(Read(p), p.string()), p.string());
      ValidateControllerConfig(ParseControllerConfig(map), p.string());
      map.Finish();
    }) << p;
  }
  for (const fs::path& p : Seeds("sim_config")) {
    if (!IsValidSeed(p)) continue;
    const std::string text = Read(p);
    if (text.find("postures:") == 0) {
      EXPECT_NO_THROW(sim::PostureLibraryFromString(text, p.string())) << p;
    } else {
      EXPECT_NO_THROW(sim::SimConfigFromString(text, p.string(), RAD_MODELS_DIR)) << p;
    }
  }
  const dialogue::Domain domain = dialogue::LoadDomainFile(RAD_MODELS_DIR "/dialogue/domain.yml");
  for (const fs::path& p : Seeds("nlu_data")) {
    if (IsValidSeed(p)) {
      EXPECT_NO_THROW(dialogue::CheckConsistency(dialogue::ParseNlu(Read(p), p.string()), domain))
          << p;
    }
  }
}

TEST(FuzzCorpus, Scenario) { Replay("scenario", FuzzScenario); }
TEST(FuzzCorpus, ControllerConfig) { Replay("controller_config", FuzzControllerConfig); }
TEST(FuzzCorpus, NluData) { Replay("nlu_data", FuzzNluData); }
TEST(FuzzCorpus, NluParse) { Replay("nlu_parse", FuzzNluParse); }
TEST(FuzzCorpus, SimConfig) { Replay("sim_config", FuzzSimConfig); }

}  // namespace
}  // namespace rad::fuzz
