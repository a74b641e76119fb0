#include "rad/dialogue/intent_classifier.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>

#include "rad/dialogue/evaluation.h"
#include "rad/dialogue/rasa_json.h"
#include "test_util.h"

namespace rad::dialogue {
namespace {

using testing::DataDir;
using testing::ShippedData;
using testing::ShippedModel;

TEST(IntentClassifier, HeldOutAccuracyAndSafetyRecall) {
  const NluData test = LoadNluFile(DataDir() + "/test_nlu.yml");
  const EvaluationReport r = Evaluate(ShippedModel(), test);
  EXPECT_GE(r.accuracy, 0.95) << FormatReport(r);
  for (const IntentMetrics& m : r.intents) {
    if (m.name == "report_pain" || m.name == "abort_task" || m.name == "pause_dressing") {
      EXPECT_EQ(m.recall, 1.0) << m.name << "\n" << FormatReport(r);
      EXPECT_GE(m.support, 8) << m.name;
    }
  }
}

// The issue's targets on the project's own held-out files: at least 90% of the out-of-scope
// messages answered out_of_scope or nlu_fallback; in-scope accuracy not below 0.979 (138/141,
// before the gate); every pain, abort and pause message still caught.
TEST(IntentClassifier, OutOfScopeTargetsOnTheProjectFiles) {
  const EvaluationReport oos =
      Evaluate(ShippedModel(), LoadNluFile(DataDir() + "/test_out_of_scope.yml"));
  ASSERT_GE(oos.out_of_scope_total, 60);
  EXPECT_GE(oos.out_of_scope_rejected, 0.9 * oos.out_of_scope_total) << FormatReport(oos);
  // A wrong reading of small talk may be a pain report (the safe error), never a move.
  for (const Misclassification& e : oos.errors) {
    EXPECT_NE(e.predicted, "garment_ready") << e.text;
    EXPECT_NE(e.predicted, "resume_dressing") << e.text;
    EXPECT_NE(e.predicted, "start_dressing") << e.text;
  }
  const EvaluationReport in = Evaluate(ShippedModel(), LoadNluFile(DataDir() + "/test_nlu.yml"));
  EXPECT_GE(in.correct, 138) << FormatReport(in);
  for (const IntentMetrics& m : in.intents) {
    if (m.name == "report_pain" || m.name == "abort_task" || m.name == "pause_dressing") {
      EXPECT_EQ(m.recall, 1.0) << m.name;
    }
  }
  // The body parts annotated in the test file are found.
  EXPECT_GE(in.entity.annotated, 8);
  EXPECT_GE(in.entity.micro_avg.f1, 0.9) << FormatReport(in);
}

TEST(IntentClassifier, TheIssuesSmallTalkIsNotACommand) {
  for (const char* text :
       {"what's the weather like today", "who won the football yesterday", "tell me a joke",
        "what time is my doctor's appointment", "what is your name", "my jacket is blue"}) {
    const ParseResult r = ShippedModel().Parse(text);
    EXPECT_TRUE(r.is_out_of_scope() || r.is_fallback()) << text << " -> " << r.intent;
  }
}

// A stop or pain cue is never small talk: "I hurt my knee last year" is read as a pain report
// (a false one is the safe error), and a stop inside chatter is a stop.
TEST(IntentClassifier, ACueIsNeverOutOfScope) {
  for (const char* text : {"I hurt my knee last year", "tell me a joke, no wait, stop",
                           "what's the weather like, ouch"}) {
    const ParseResult r = ShippedModel().Parse(text);
    EXPECT_FALSE(r.is_out_of_scope()) << text;
    EXPECT_TRUE(r.cues.any()) << text;
  }
  EXPECT_EQ(ShippedModel().Parse("I hurt my knee last year").intent, "report_pain");
}

// The gate stands beside the intent model: in-scope confidences are those of the softmax alone,
// so logs of in-scope turns do not change when small talk is added to the training data.
TEST(IntentClassifier, TheGateLeavesInScopeConfidencesAlone) {
  NluData without = ShippedData().nlu;
  std::erase_if(without.intents, [](const NluIntent& i) { return i.name == kOutOfScopeIntent; });
  NluConfig no_gate = ShippedData().config;
  no_gate.out_of_scope_gate = false;
  const IntentClassifier plain = IntentClassifier::Train(without, no_gate);
  EXPECT_FALSE(plain.gate().trained());
  EXPECT_TRUE(ShippedModel().gate().trained());
  for (const char* text :
       {"slow down please", "that hurts my arm", "the jacket is in the gripper"}) {
    EXPECT_EQ(plain.Parse(text).confidence, ShippedModel().Parse(text).confidence) << text;
  }
  EXPECT_EQ(plain.Parse("tell me a joke").intent == kOutOfScopeIntent, false);
}

TEST(IntentClassifier, APainReportNamesTheBodyPart) {
  const ParseResult r = ShippedModel().Parse("ow, my shoulders are sore");
  EXPECT_EQ(r.intent, "report_pain");
  ASSERT_EQ(r.entities.size(), 1u);
  EXPECT_EQ(r.entities[0].entity, "body_part");
  EXPECT_EQ(r.entities[0].value, "shoulder");  // the synonym of "shoulders"
  EXPECT_EQ(r.entities[0].start, 7u);
  EXPECT_EQ(r.entities[0].end, 16u);
  EXPECT_EQ(r.entities[0].extractor, "LinearEntityExtractor");
  // The gripper is not a body part.
  EXPECT_TRUE(ShippedModel().Parse("it's in your hand now").entities.empty());
}

TEST(IntentClassifier, EveryTrainingExampleIsLearnt) {
  int wrong = 0, total = 0, oos_wrong = 0, oos_total = 0;
  for (const NluIntent& i : ShippedData().nlu.intents) {
    for (const NluExample& ex : i.examples) {
      const ParseResult r = ShippedModel().Parse(ex.text);
      if (i.name == kOutOfScopeIntent) {
        // Small talk is learnt when it leaves the robot alone: out_of_scope or a fallback.
        ++oos_total;
        if (!r.is_out_of_scope() && !r.is_fallback()) ++oos_wrong;
        continue;
      }
      ++total;
      if (r.intent != i.name) ++wrong;
    }
  }
  EXPECT_LE(wrong, total / 50) << wrong << " of " << total;
  EXPECT_LE(oos_wrong, oos_total / 50) << oos_wrong << " of " << oos_total;
}

TEST(IntentClassifier, CaseAndPunctuationAndTyposDoNotMatter) {
  const IntentClassifier& m = ShippedModel();
  EXPECT_EQ(m.Parse("SLOW DOWN!!!").intent, "more_gentle");
  EXPECT_EQ(m.Parse("slow   down...").intent, "more_gentle");
  EXPECT_EQ(m.Parse("sloow downn").intent, "more_gentle");
  EXPECT_EQ(m.Parse("Pause!").intent, "pause_dressing");
  EXPECT_EQ(m.Parse("puase").intent, "pause_dressing");
  EXPECT_EQ(m.Parse("it hurtss").intent, "report_pain");
  EXPECT_EQ(m.Parse("I can\u2019t free it").intent, "cannot_resolve");
  EXPECT_EQ(m.Parse("Keep Going").intent, "resume_dressing");
  EXPECT_EQ(m.Parse("contineu please").intent, "resume_dressing");
  EXPECT_EQ(m.Parse("YES").intent, "affirm");
}

TEST(IntentClassifier, UnclearTextFallsBackTheRasaWay) {
  const IntentClassifier& m = ShippedModel();
  for (const char* text : {"", "   ", "?!", "xqzv wplk", "1234", "purple monkey dishwasher"}) {
    const ParseResult r = m.Parse(text);
    EXPECT_EQ(r.intent, "nlu_fallback") << text << " -> " << r.ranking[1].name;
    EXPECT_DOUBLE_EQ(r.confidence, 0.3) << text;
    ASSERT_GE(r.ranking.size(), 2u);
    EXPECT_EQ(r.ranking[0].name, "nlu_fallback");
    EXPECT_DOUBLE_EQ(r.ranking[0].confidence, 0.3);
  }
}

TEST(IntentClassifier, ThresholdsComeFromTheConfig) {
  NluConfig strict = ShippedData().config;
  strict.fallback_threshold = 0.999;
  const IntentClassifier m = IntentClassifier::Train(ShippedData().nlu, strict);
  const ParseResult r = m.Parse("could you please slow down a little");
  EXPECT_EQ(r.intent, "nlu_fallback");
  EXPECT_DOUBLE_EQ(r.confidence, 0.999);
  EXPECT_EQ(r.ranking[1].name, "more_gentle");  // the classifier's own top choice follows
  EXPECT_EQ(ShippedModel().Parse("could you please slow down a little").intent, "more_gentle");

  NluConfig ambiguous = ShippedData().config;
  ambiguous.fallback_threshold = 0.0;
  ambiguous.ambiguity_threshold = 1.0;  // every gap is too small
  EXPECT_EQ(IntentClassifier::Train(ShippedData().nlu, ambiguous).Parse("slow down").intent,
            "nlu_fallback");
}

TEST(IntentClassifier, RankingIsSortedAndTenLong) {
  const ParseResult r = ShippedModel().Parse("please go a bit slower");
  EXPECT_EQ(r.intent, "more_gentle");
  ASSERT_EQ(r.ranking.size(), IntentClassifier::kRankingLength);
  EXPECT_EQ(r.ranking[0].name, r.intent);
  EXPECT_DOUBLE_EQ(r.ranking[0].confidence, r.confidence);
  for (std::size_t i = 1; i < r.ranking.size(); ++i) {
    EXPECT_GE(r.ranking[i - 1].confidence, r.ranking[i].confidence);
  }
  const std::vector<double> p = ShippedModel().Probabilities("please go a bit slower");
  double sum = 0.0;
  for (const double v : p) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

TEST(IntentClassifier, TrainingIsDeterministic) {
  const IntentClassifier a = IntentClassifier::Train(ShippedData().nlu, ShippedData().config);
  const IntentClassifier b = IntentClassifier::Train(ShippedData().nlu, ShippedData().config);
  ASSERT_EQ(a.weights().size(), b.weights().size());
  EXPECT_EQ(std::memcmp(a.weights().data(), b.weights().data(), a.weights().size() * sizeof(float)),
            0);
  for (const char* text : {"ouch", "keep going", "I can't do it", "hmm", "slow down"}) {
    EXPECT_EQ(ToRasaJson(a.Parse(text)).dump(), ToRasaJson(b.Parse(text)).dump()) << text;
  }
  // And the data matters: a changed training set changes the model.
  NluData fewer = ShippedData().nlu;
  fewer.intents[0].examples.pop_back();
  const IntentClassifier c = IntentClassifier::Train(fewer, ShippedData().config);
  EXPECT_NE(ToRasaJson(a.Parse("slow down")).dump(), ToRasaJson(c.Parse("slow down")).dump());
}

TEST(IntentClassifier, TrainsQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  const IntentClassifier m = IntentClassifier::Train(ShippedData().nlu, ShippedData().config);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(ms, 500.0);  // generous for loaded machines and sanitizers; the benchmark reports it
  EXPECT_GT(m.num_features(), 100u);
}

TEST(RasaJson, ShapeMatchesTheParseEndpoint) {
  const nlohmann::json j = ToRasaJson(ShippedModel().Parse("Be more gentle please"));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.size(), 4u);
  EXPECT_EQ(j.at("text"), "Be more gentle please");
  EXPECT_EQ(j.at("intent").at("name"), "more_gentle");
  EXPECT_TRUE(j.at("intent").at("confidence").is_number_float());
  EXPECT_TRUE(j.at("entities").is_array());
  EXPECT_TRUE(j.at("entities").empty());
  ASSERT_EQ(j.at("intent_ranking").size(), 10u);
  for (const auto& e : j.at("intent_ranking")) {
    EXPECT_EQ(e.size(), 2u);
    EXPECT_TRUE(e.at("name").is_string());
    EXPECT_TRUE(e.at("confidence").is_number());
  }
}

TEST(RasaJson, BadLinesGetAnErrorObject) {
  const IntentClassifier& m = ShippedModel();
  EXPECT_EQ(ParseLine(m, "stop\r", 1).at("text"), "stop");
  const nlohmann::json long_line = ParseLine(m, std::string(2001, 'a'), 7);
  EXPECT_TRUE(long_line.contains("error"));
  EXPECT_EQ(long_line.at("line"), 7);
  EXPECT_FALSE(ParseLine(m, std::string(2000, 'a'), 1).contains("error"));
  EXPECT_TRUE(ParseLine(m, "bad \xC3\x28 utf8", 1).contains("error"));
  EXPECT_TRUE(ParseLine(m, "\xED\xA0\x80", 1).contains("error"));  // a UTF-16 surrogate
  EXPECT_TRUE(ParseLine(m, "ring \x07 bell", 1).contains("error"));
  EXPECT_TRUE(ParseLine(m, std::string("nul\0byte", 8), 1).contains("error"));
  EXPECT_EQ(ParseLine(m, "caf\xC3\xA9, stop", 1).at("text"), "caf\xC3\xA9, stop");
}

}  // namespace
}  // namespace rad::dialogue
