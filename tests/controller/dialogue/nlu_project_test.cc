// A lab's own Rasa 3 project: any intents, entities in both annotation forms, synonyms, regex
// and lookup entries, a data/ folder of several files beside stories and rules; and the entity
// figures of `rad nlu evaluate`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rad/dialogue/evaluation.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/rasa_json.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A pizza shop, written the way Rasa's own projects are laid out.
class ForeignProject : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rad_nlu_project_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    Write(dir_ / "domain.yml", R"(version: "3.1"
intents:
  - greet
  - order_pizza:
      use_entities: true
  - goodbye
entities:
  - size
  - topping
  - phone
slots:
  size:
    type: text
    mappings:
    - type: from_entity
      entity: size
forms: {}
responses:
  utter_greet:
  - text: "Hello! What would you like?"
    buttons:
    - title: "pizza"
      payload: "/order_pizza"
  utter_goodbye:
  - custom:
      kind: wave
actions:
  - utter_greet
  - action_take_order
session_config:
  session_expiration_time: 60
)");
    Write(dir_ / "config.yml", R"(recipe: default.v1
language: en
pipeline:
  - name: WhitespaceTokenizer
  - name: RegexFeaturizer
  - name: LexicalSyntacticFeaturizer
  - name: CountVectorsFeaturizer
    OOV_token: oov
  - name: CountVectorsFeaturizer
    analyzer: char_wb
    min_ngram: 1
    max_ngram: 4
  - name: DIETClassifier
    epochs: 100
    constrain_similarities: true
  - name: RegexEntityExtractor
    use_lookup_tables: true
  - name: EntitySynonymMapper
  - name: FallbackClassifier
    threshold: 0.3
policies:
  - name: RulePolicy
)");
    Write(dir_ / "data" / "nlu.yml", R"(version: "3.1"
nlu:
- intent: greet
  examples: |
    - hello
    - hi there
    - good evening
    - hey
- intent: order_pizza
  examples: |
    - i'd like a [large](size) pizza with [mushrooms](topping)
    - a [small](size) [margherita](topping) please
    - can i get a [medium](size) one with [ham](topping)
    - [large](size) [pepperoni](topping) pizza
    - one [big]{"entity": "size", "value": "large"} pizza with [olives](topping)
    - send a [small](size) pizza to [07700 900123](phone)
- synonym: large
  examples: |
    - huge
    - family size
)");
    Write(dir_ / "data" / "more" / "goodbye.yaml", R"(version: "3.1"
nlu:
- intent: goodbye
  examples:
  - text: bye
  - text: see you later
    metadata:
      sentiment: neutral
  - text: goodbye for now
- intent: order_pizza
  examples: |
    - [huge](size) pizza with [ham](topping) please
- regex: phone
  examples: |
    - \b0\d{4} ?\d{6}\b
- lookup: topping
  examples: |
    - mushrooms
    - ham
    - pineapple
    - sweet corn
)");
    // Dialogue training data: read past, not used.
    Write(dir_ / "data" / "stories.yml", R"(version: "3.1"
stories:
- story: order
  steps:
  - intent: greet
  - action: utter_greet
)");
    Write(dir_ / "data" / "rules.yml", R"(version: "3.1"
rules:
- rule: bye
  steps:
  - intent: goodbye
  - action: utter_goodbye
)");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

TEST_F(ForeignProject, LoadsWithItsOwnIntentsFromSeveralFiles) {
  const DialogueData d = LoadNluProject(dir_.string());
  ASSERT_EQ(d.nlu.intents.size(), 3u);
  EXPECT_EQ(d.nlu.intents[0].name, "goodbye");  // data/more/goodbye.yaml sorts first
  EXPECT_EQ(d.nlu.Find("goodbye")->examples.size(), 3u);
  EXPECT_EQ(d.nlu.Find("order_pizza")->examples.size(), 7u);  // both files' examples
  EXPECT_EQ(d.nlu.Find("goodbye")->examples[1].text, "see you later");
  EXPECT_EQ(d.domain.intents, (std::vector<std::string>{"greet", "order_pizza", "goodbye"}));
  EXPECT_EQ(d.domain.entities, (std::vector<std::string>{"size", "topping", "phone"}));
  EXPECT_TRUE(d.config.entity_extractor);  // DIETClassifier extracts entities
  EXPECT_TRUE(d.config.regex_entities);
  EXPECT_EQ(d.nlu.synonyms.at("huge"), "large");
  EXPECT_EQ(d.nlu.synonyms.at("big"), "large");  // from the annotated value
  ASSERT_EQ(d.nlu.regexes.size(), 1u);
  ASSERT_EQ(d.nlu.lookups.size(), 1u);
  EXPECT_EQ(d.nlu.lookups[0].items.size(), 4u);
  // The dressing dialogue cannot run on it: it lacks the dressing intents.
  EXPECT_THROW(LoadDialogueData(dir_.string()), ConfigError);
}

TEST_F(ForeignProject, ParsesIntentsAndEntitiesTheRasaWay) {
  const DialogueData d = LoadNluProject(dir_.string());
  const IntentClassifier m = IntentClassifier::Train(d.nlu, d.config);
  EXPECT_EQ(m.Parse("hello there").intent, "greet");
  EXPECT_EQ(m.Parse("bye bye").intent, "goodbye");

  const ParseResult r = m.Parse("a huge pizza with pineapple, call 07700 900456");
  EXPECT_EQ(r.intent, "order_pizza");
  const nlohmann::json j = ToRasaJson(r);
  ASSERT_EQ(j.at("entities").size(), 3u) << j.dump();  // size, topping, phone: nothing else
  std::map<std::string, nlohmann::json> by_entity;
  for (const auto& e : j.at("entities")) by_entity[e.at("entity")] = e;
  ASSERT_EQ(by_entity.count("topping"), 1u) << j.dump();
  // Lookup match: "pineapple" (never annotated) at characters 18-27.
  EXPECT_EQ(by_entity["topping"].at("value"), "pineapple");
  EXPECT_EQ(by_entity["topping"].at("start"), 18);
  EXPECT_EQ(by_entity["topping"].at("end"), 27);
  EXPECT_EQ(by_entity["topping"].at("extractor"), "RegexEntityExtractor");
  // Regex match: the phone number at 34-46.
  ASSERT_EQ(by_entity.count("phone"), 1u) << j.dump();
  EXPECT_EQ(by_entity["phone"].at("value"), "07700 900456");
  EXPECT_EQ(by_entity["phone"].at("start"), 34);
  EXPECT_EQ(by_entity["phone"].at("end"), 46);
  // Learnt from the annotations, and mapped by the synonym: "huge" -> large.
  ASSERT_EQ(by_entity.count("size"), 1u) << j.dump();
  EXPECT_EQ(by_entity["size"].at("value"), "large");
  EXPECT_EQ(by_entity["size"].at("start"), 2);
  EXPECT_EQ(by_entity["size"].at("end"), 6);
  EXPECT_EQ(by_entity["size"].at("extractor"), "LinearEntityExtractor");
  EXPECT_EQ(by_entity["size"].at("processors"), nlohmann::json::array({"EntitySynonymMapper"}));
  for (const auto& [name, e] : by_entity) {
    for (const char* key : {"entity", "value", "start", "end", "confidence_entity", "extractor"}) {
      EXPECT_TRUE(e.contains(key)) << name << " lacks " << key;
    }
    EXPECT_GT(e.at("confidence_entity").get<double>(), 0.0);
    EXPECT_LE(e.at("confidence_entity").get<double>(), 1.0);
  }
  // Offsets count characters, not bytes, as Rasa's do.
  const ParseResult u = m.Parse("caf\xC3\xA9 pizza with ham");
  ASSERT_FALSE(u.entities.empty());
  EXPECT_EQ(u.entities.back().value, "ham");
  EXPECT_EQ(u.entities.back().start, 16u);
}

TEST_F(ForeignProject, OneExampleUnderTwoIntentsAcrossFilesIsRejected) {
  Write(dir_ / "data" / "zz.yml",
        "version: \"3.1\"\nnlu:\n- intent: greet\n  examples: |\n    - Bye!\n");
  try {
    LoadNluProject(dir_.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_NE(std::string(e.what()).find("also an example of 'goodbye'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("goodbye.yaml:"), std::string::npos) << e.what();
  }
}

TEST(NluAnnotations, BothFormsGivePlainTextOffsetsAndValues) {
  const NluData d = ParseNlu(
      "nlu:\n- intent: report_pain\n  examples: |\n"
      "    - my [left elbow](body_part) hurts\n"
      "    - ouch my [upper arm]{\"entity\": \"body_part\", \"value\": \"arm\", \"role\": \"x\"}\n"
      "    - [a] bracket is text, as is [this]\n",
      "n.yml");
  const auto& ex = d.intents[0].examples;
  ASSERT_EQ(ex.size(), 3u);
  EXPECT_EQ(ex[0].text, "my left elbow hurts");
  ASSERT_EQ(ex[0].entities.size(), 1u);
  EXPECT_EQ(ex[0].entities[0].entity, "body_part");
  EXPECT_EQ(ex[0].entities[0].value, "left elbow");
  EXPECT_EQ(ex[0].entities[0].start, 3u);
  EXPECT_EQ(ex[0].entities[0].end, 13u);
  EXPECT_EQ(ex[1].text, "ouch my upper arm");
  ASSERT_EQ(ex[1].entities.size(), 1u);
  EXPECT_EQ(ex[1].entities[0].value, "arm");
  EXPECT_EQ(ex[1].entities[0].role, "x");
  EXPECT_EQ(ex[1].entities[0].start, 8u);
  EXPECT_EQ(ex[1].entities[0].end, 17u);
  EXPECT_EQ(d.synonyms.at("upper arm"), "arm");
  EXPECT_EQ(ex[2].text, "[a] bracket is text, as is [this]");
  EXPECT_TRUE(ex[2].entities.empty());
}

TEST(NluAnnotations, BrokenAnnotationsNameLineAndColumn) {
  auto expect = [](const std::string& example, int column, const std::string& words) {
    try {
      ParseNlu("nlu:\n- intent: affirm\n  examples: |\n    - " + example + "\n", "n.yml");
      ADD_FAILURE() << "no error for " << example;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), 4) << e.what();
      EXPECT_EQ(e.column(), column) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect("my [elbow](body_part hurts", 17, "not closed");
  expect("my [elbow]{\"entity\": } hurts", 17, "JSON object");
  expect("my [elbow]{\"entity\": \"a\", \"colour\": \"b\"}", 17, "unknown key 'colour'");
  expect("my [](body_part)", 10, "empty");
  try {
    ParseNlu(
        "nlu:\n- intent: affirm\n  examples: |\n    - yes\n- regex: n\n  examples: |\n"
        "    - ([0-9]\n",
        "n.yml");
    ADD_FAILURE() << "a bad regex loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 7) << e.what();
    EXPECT_EQ(e.column(), 7) << e.what();
  }
}

// Exact spans, by hand: "large" annotated and found (right), "medium" annotated but not in the
// lookup (missed), the unannotated "large" found (wrong). size: P = 1/2, R = 1/2, F1 = 1/2.
TEST(NluEvaluate, EntityFiguresByHand) {
  NluData train = ParseNlu(
      "nlu:\n- intent: order\n  examples: |\n    - a [large](size) pizza\n    - [small](size) one\n"
      "- intent: greet\n  examples: |\n    - hello\n    - hi\n"
      "- lookup: size\n  examples: |\n    - large\n    - small\n",
      "train.yml");
  NluConfig config;
  config.regex_entities = true;  // lookup matches only: no learnt tagger, so the outcome is exact
  const IntentClassifier m = IntentClassifier::Train(train, config);
  const NluData test = ParseNlu(
      "nlu:\n- intent: order\n  examples: |\n    - one [large](size) pizza please\n"
      "    - a [medium](size) pizza\n    - large pizza\n",
      "test.yml");
  const EvaluationReport r = Evaluate(m, test);
  ASSERT_EQ(r.entity.entities.size(), 1u);
  const IntentMetrics& size = r.entity.entities[0];
  EXPECT_EQ(size.name, "size");
  EXPECT_EQ(size.support, 2);
  EXPECT_DOUBLE_EQ(size.precision, 0.5);
  EXPECT_DOUBLE_EQ(size.recall, 0.5);
  EXPECT_DOUBLE_EQ(size.f1, 0.5);
  EXPECT_EQ(r.entity.annotated, 2);
  EXPECT_EQ(r.entity.found, 2);
  EXPECT_EQ(r.entity.correct, 1);
  EXPECT_NE(FormatReport(r).find("Entity evaluation"), std::string::npos);
  const nlohmann::json j = ToJson(r);
  EXPECT_DOUBLE_EQ(j.at("entity_report").at("size").at("f1-score").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j.at("entity_report").at("micro avg").at("precision").get<double>(), 0.5);
}

}  // namespace
}  // namespace rad::dialogue
