#include "rad/dialogue/training_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "rad/dialogue/text.h"
#include "test_util.h"

namespace rad::dialogue {
namespace {

using testing::DataDir;
using testing::ShippedData;

// Expects `fn` to throw a ConfigError whose message starts with "<file>:<line>".
template <typename Fn>
void ExpectErrorAt(Fn&& fn, const std::string& file, int line, const std::string& words) {
  try {
    fn();
    FAIL() << "no error for " << file << ", expected line " << line;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(what.rfind(file + ":" + std::to_string(line), 0), 0u) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(TrainingData, ShippedFilesLoadWithEveryIntentAndTwentyVariedExamples) {
  const DialogueData& d = ShippedData();
  ASSERT_EQ(d.nlu.intents.size(), static_cast<std::size_t>(kNumIntents) + 1);  // + out_of_scope
  ASSERT_NE(d.nlu.Find(kOutOfScopeIntent), nullptr);
  EXPECT_GE(d.nlu.Find(kOutOfScopeIntent)->examples.size(), 150u);
  std::set<std::string> names;
  for (const NluIntent& i : d.nlu.intents) {
    names.insert(i.name);
    EXPECT_GE(i.examples.size(), 20u) << i.name;
    std::set<std::string> distinct;
    for (const NluExample& ex : i.examples) distinct.insert(Normalise(ex.text));
    EXPECT_GE(distinct.size(), 20u) << i.name << " needs 20 different examples";
  }
  for (const char* n : kIntentNames) EXPECT_EQ(names.count(n), 1u) << n;
  EXPECT_DOUBLE_EQ(d.config.fallback_threshold, 0.3);
  EXPECT_DOUBLE_EQ(d.config.ambiguity_threshold, 0.1);
  EXPECT_EQ(d.config.char_min_ngram, 1);
  EXPECT_EQ(d.config.char_max_ngram, 4);
  for (const std::string_view r : RequiredResponses()) {
    EXPECT_EQ(d.domain.responses.count(std::string(r)), 1u) << r;
  }
}

TEST(TrainingData, ExampleLinesPointAtTheFile) {
  const NluData d = ParseNlu(
      "version: \"3.1\"\nnlu:\n- intent: affirm\n  examples: |\n    - yes\n    - sure thing\n",
      "x.yml");
  ASSERT_EQ(d.intents.size(), 1u);
  EXPECT_EQ(d.intents[0].line, 3);
  ASSERT_EQ(d.intents[0].examples.size(), 2u);
  EXPECT_EQ(d.intents[0].examples[0].line, 5);
  EXPECT_EQ(d.intents[0].examples[1].text, "sure thing");
  EXPECT_EQ(d.intents[0].examples[1].line, 6);
}

TEST(TrainingData, TestSetsNeverAppearInTraining) {
  std::set<std::string> train_raw, train_normalised;
  for (const NluIntent& i : ShippedData().nlu.intents) {
    for (const NluExample& ex : i.examples) {
      train_raw.insert(ex.text);
      train_normalised.insert(Normalise(ex.text));
    }
  }
  for (const auto& [file, at_least] :
       {std::pair<std::string, std::size_t>{"test_nlu.yml", 100}, {"test_out_of_scope.yml", 60}}) {
    const NluData test = LoadNluFile(DataDir() + "/" + file);
    std::size_t n = 0;
    for (const NluIntent& i : test.intents) {
      for (const NluExample& ex : i.examples) {
        ++n;
        EXPECT_EQ(train_raw.count(ex.text), 0u) << file << " example in nlu.yml: " << ex.text;
        EXPECT_EQ(train_normalised.count(Normalise(ex.text)), 0u)
            << file
            << " example differs from a training one only in case or punctuation: " << ex.text;
      }
    }
    EXPECT_GE(n, at_least) << file;
  }
}

TEST(TrainingData, MalformedYamlNamesFileAndLine) {
  ExpectErrorAt([] { ParseNlu("nlu:\n- intent: affirm\n  examples: [unclosed\n", "nlu.yml"); },
                "nlu.yml", 4, "malformed YAML");
}

TEST(TrainingData, IntentWithoutExamplesIsRejected) {
  ExpectErrorAt(
      [] {
        ParseNlu("nlu:\n- intent: affirm\n  examples: |\n    - yes\n- intent: deny\n", "nlu.yml");
      },
      "nlu.yml", 5, "'deny' has no examples");
  ExpectErrorAt(
      [] { ParseNlu("nlu:\n- intent: deny\n  examples: |\n\n\n- intent: affirm\n", "nlu.yml"); },
      "nlu.yml", 2, "has no examples");
}

TEST(TrainingData, BadExampleLinesUnknownIntentsAndConflictsAreRejected) {
  ExpectErrorAt(
      [] { ParseNlu("nlu:\n- intent: affirm\n  examples: |\n    - yes\n    sure\n", "n.yml"); },
      "n.yml", 5, "must start with '- '");
  // Any intent name is a project's own (the dialogue ignores those it does not know).
  EXPECT_EQ(ParseNlu("nlu:\n- intent: greet\n  examples: |\n    - hi\n", "n.yml").intents[0].name,
            "greet");
  ExpectErrorAt(
      [] {
        ParseNlu(
            "nlu:\n- intent: greet\n  examples: |\n    - hi\n- intent: greet\n  "
            "examples: |\n    - hello\n",
            "n.yml");
      },
      "n.yml", 5, "listed twice");
  ExpectErrorAt(
      [] {
        ParseNlu(
            "nlu:\n- intent: affirm\n  examples: |\n    - yes\n- intent: deny\n  examples: |\n"
            "    - Yes!\n",
            "n.yml");
      },
      "n.yml", 7, "also an example of 'affirm'");
  ExpectErrorAt([] { ParseNlu("nlu:\n- intent: affirm\n  exmples: |\n    - yes\n", "n.yml"); },
                "n.yml", 3, "unknown key");
}

const char* const kDomainHead = "version: \"3.1\"\nintents:\n  - affirm\n  - deny\nresponses:\n";

TEST(TrainingData, DomainErrorsNameTheLine) {
  ExpectErrorAt(
      [] {
        ParseDomain(std::string(kDomainHead) +
                        "  utter_a:\n  - text: hi\nactions:\n  - utter_a\n  - utter_missing\n",
                    "domain.yml");
      },
      "domain.yml", 10, "'utter_missing' names a response");
  ExpectErrorAt([] { ParseDomain(std::string(kDomainHead) + "  utter_a: hello\n", "domain.yml"); },
                "domain.yml", 6, "list of '- text:'");
  ExpectErrorAt(
      [] { ParseDomain("intents:\n  - affirm\n  - affirm\nresponses: {}\n", "domain.yml"); },
      "domain.yml", 3, "'affirm' is listed twice");
}

TEST(TrainingData, AResponseTheDialogueNeedsMustExist) {
  const NluData nlu = ShippedData().nlu;
  Domain domain = ShippedData().domain;
  domain.responses.erase("utter_prompt_pain");
  ExpectErrorAt([&] { CheckConsistency(nlu, domain); }, domain.file, domain.responses_line,
                "needs response 'utter_prompt_pain'");
}

TEST(TrainingData, NluAndDomainMustAgreeOnIntents) {
  NluData nlu = ShippedData().nlu;
  Domain domain = ShippedData().domain;
  const int line = domain.intent_lines.at("deny");
  nlu.intents.erase(std::find_if(nlu.intents.begin(), nlu.intents.end(),
                                 [](const NluIntent& i) { return i.name == "deny"; }));
  ExpectErrorAt([&] { CheckConsistency(nlu, domain); }, domain.file, line,
                "'deny' has no examples");
}

TEST(TrainingData, ConfigIsStrict) {
  const std::string base =
      "pipeline:\n  - name: WhitespaceTokenizer\n  - name: CountVectorsFeaturizer\n"
      "  - name: LinearIntentClassifier\n";
  const NluConfig c = ParseNluConfig(base +
                                         "  - name: FallbackClassifier\n    threshold: 0.4\n"
                                         "    ambiguity_threshold: 0.05\n",
                                     "config.yml");
  EXPECT_DOUBLE_EQ(c.fallback_threshold, 0.4);
  EXPECT_DOUBLE_EQ(c.ambiguity_threshold, 0.05);
  ExpectErrorAt([&] { ParseNluConfig(base + "  - name: lab.CustomClassifier\n", "config.yml"); },
                "config.yml", 5, "unknown pipeline component 'lab.CustomClassifier'");
  ExpectErrorAt(
      [&] {
        ParseNluConfig(base + "  - name: FallbackClassifier\n    threshold: 3\n", "config.yml");
      },
      "config.yml", 6, "out of range");
}

TEST(TrainingData, MissingDirectoryNamesTheFile) {
  try {
    LoadDialogueData("/nonexistent-rad-dir");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-rad-dir/nlu.yml"), std::string::npos);
  }
}

}  // namespace
}  // namespace rad::dialogue
