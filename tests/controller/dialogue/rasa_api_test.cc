// Rasa's HTTP API without the network: the answers' shapes, every hostile body answered with a
// Rasa error object, conversations kept per sender and bounded, and concurrent callers.
#include "rad/dialogue/rasa_api.h"

#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "test_util.h"

namespace rad::dialogue {
namespace {

using Json = nlohmann::json;

RasaApi& Api() {
  static RasaApi api(testing::ShippedData(), "models/dialogue");
  return api;
}

TEST(RasaApi, ParseAnswersLikeRasa) {
  const ApiResponse r =
      Api().Handle("POST", "/model/parse", R"({"text": "it hurts my elbow", "message_id": "m7"})");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  EXPECT_EQ(j["text"], "it hurts my elbow");
  EXPECT_EQ(j["intent"]["name"], "report_pain");
  EXPECT_GT(j["intent"]["confidence"].get<double>(), 0.5);
  EXPECT_FALSE(j["intent_ranking"].empty());
  EXPECT_EQ(j["message_id"], "m7");
  ASSERT_FALSE(j["entities"].empty());
  EXPECT_EQ(j["entities"][0]["entity"], "body_part");
  EXPECT_EQ(j["entities"][0]["value"], "elbow");
  // The same as rad nlu parse would say.
  EXPECT_EQ(j["intent"], Json::parse(Api()
                                         .Handle("POST", "/model/parse?emulation_mode=rasa",
                                                 R"({"text": "it hurts my elbow"})")
                                         .body)["intent"]);
}

TEST(RasaApi, StatusAndVersionDescribeTheModel) {
  const Json status = Json::parse(Api().Handle("GET", "/status", "").body);
  EXPECT_EQ(status["model_file"], "models/dialogue");
  EXPECT_EQ(status["model_id"].get<std::string>().size(), 16u);
  EXPECT_EQ(status["num_active_training_jobs"], 0);
  // Deterministic training: another server of the same data has the same id.
  EXPECT_EQ(RasaApi(testing::ShippedData(), "x").model_id(), Api().model_id());
  EXPECT_EQ(Json::parse(Api().Handle("GET", "/version", "").body)["version"], "0.1.0");
  EXPECT_EQ(Api().Handle("HEAD", "/", "").status, 200);
}

TEST(RasaApi, WebhookRepliesAndReportsTheRequest) {
  const ApiResponse r = Api().Handle("POST", "/webhooks/rest/webhook",
                                     R"({"sender": "ann", "message": "stop please"})");
  ASSERT_EQ(r.status, 200) << r.body;
  const Json j = Json::parse(r.body);
  ASSERT_TRUE(j.is_array());
  ASSERT_GE(j.size(), 1u);
  EXPECT_EQ(j[0]["recipient_id"], "ann");
  EXPECT_FALSE(j[0]["text"].get<std::string>().empty());
  bool requested = false;
  for (const auto& m : j) requested = requested || m.contains("custom");
  EXPECT_TRUE(requested) << r.body;  // a stop is a request to the robot
  // Without a sender, Rasa's default one.
  const Json d =
      Json::parse(Api().Handle("POST", "/webhooks/rest/webhook", R"({"message": "hello"})").body);
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0]["recipient_id"], "default");
}

struct Hostile {
  const char* name;
  const char* method;
  std::string path;
  std::string body;
  int status;
};

class HostileRequests : public ::testing::TestWithParam<Hostile> {};

TEST_P(HostileRequests, GetARasaErrorObject) {
  const Hostile& h = GetParam();
  const ApiResponse r = Api().Handle(h.method, h.path, h.body);
  EXPECT_EQ(r.status, h.status) << r.body;
  const Json j = Json::parse(r.body);  // always valid JSON, even quoting invalid bytes
  EXPECT_EQ(j["status"], "failure");
  EXPECT_EQ(j["code"], h.status);
  EXPECT_FALSE(j["message"].get<std::string>().empty());
}

INSTANTIATE_TEST_SUITE_P(
    RasaApi, HostileRequests,
    ::testing::Values(
        Hostile{"Empty", "POST", "/model/parse", "", 400},
        Hostile{"Truncated", "POST", "/model/parse", "{\"text\": ", 400},
        Hostile{"NotUtf8String", "POST", "/model/parse", "{\"text\": \"\xff\xfe\"}", 400},
        Hostile{"NotUtf8Body", "POST", "/model/parse", "\xc3\x28", 400},
        Hostile{"NotAnObject", "POST", "/model/parse", "[1, 2]", 400},
        Hostile{"TextNotAString", "POST", "/model/parse", "{\"text\": 5}", 400},
        Hostile{"NoText", "POST", "/model/parse", "{\"message\": \"hi\"}", 400},
        Hostile{"TextTooLong", "POST", "/model/parse",
                "{\"text\": \"" + std::string(5000, 'a') + "\"}", 400},
        Hostile{"NoMessage", "POST", "/webhooks/rest/webhook", "{\"sender\": \"x\"}", 400},
        Hostile{"SenderNotAString", "POST", "/webhooks/rest/webhook",
                "{\"sender\": 7, \"message\": \"hi\"}", 400},
        Hostile{"SenderTooLong", "POST", "/webhooks/rest/webhook",
                "{\"sender\": \"" + std::string(300, 's') + "\", \"message\": \"hi\"}", 400},
        Hostile{"ParseByGet", "GET", "/model/parse", "", 405},
        Hostile{"DeleteStatus", "DELETE", "/status", "", 405},
        Hostile{"PostRoot", "POST", "/", "", 405},
        Hostile{"UnknownPath", "GET", "/model/train", "", 404},
        Hostile{"PathNotUtf8", "GET", "/\xff", "", 404}),
    [](const ::testing::TestParamInfo<Hostile>& p) { return std::string(p.param.name); });

TEST(RasaApi, ConversationsAreKeptPerSenderAndBounded) {
  RasaApiOptions options;
  options.max_conversations = 3;
  RasaApi api(testing::ShippedData(), "m", options);
  for (int i = 0; i < 10; ++i) {
    const std::string body = R"({"sender": "p)" + std::to_string(i) + R"(", "message": "hello"})";
    ASSERT_EQ(api.Handle("POST", "/webhooks/rest/webhook", body).status, 200);
  }
  EXPECT_EQ(api.conversations(), 3u);
}

TEST(RasaApi, ManyCallersAtOnceAllGetAnswers) {
  std::atomic<int> ok{0};
  std::vector<std::thread> threads;
  threads.reserve(8);
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([t, &ok] {
      for (int i = 0; i < 40; ++i) {
        const std::string sender = "s" + std::to_string(t % 3);  // senders shared across threads
        const ApiResponse a =
            Api().Handle("POST", "/webhooks/rest/webhook",
                         R"({"sender": ")" + sender + R"(", "message": "a bit slower please"})");
        const ApiResponse b =
            Api().Handle("POST", "/model/parse", R"({"text": "a bit slower please"})");
        ok += (a.status == 200 && b.status == 200) ? 1 : 0;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(ok.load(), 8 * 40);
}

}  // namespace
}  // namespace rad::dialogue
