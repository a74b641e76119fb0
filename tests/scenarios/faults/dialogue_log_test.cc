// The conversation log written beside every trial: one JSON object per turn, every field there.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "rad/runner/trial_runner.h"

namespace rad::runner {
namespace {

TEST(DialogueLog, OneObjectPerTurnWithIntentConfidenceReplyAndRequest) {
  dialogue::Turn person;
  person.speaker = dialogue::Turn::Speaker::kPerson;
  person.time_s = 1.5;
  person.text = "ow, that \"hurts\"";
  person.intent = "report_pain";
  person.confidence = 0.93;
  person.context = "none";
  person.response = "utter_ack_report_pain";
  person.reply = "I'm sorry to hear that.";
  person.request = Request::kReportPain;
  person.queued = true;
  dialogue::Turn robot;
  robot.speaker = dialogue::Turn::Speaker::kRobot;
  robot.time_s = 1.501;
  robot.reply = "Shall I go gentler, or stop?";
  std::istringstream lines(FormatDialogueJsonl({person, robot}));
  std::string line;
  std::vector<nlohmann::json> objects;
  while (std::getline(lines, line)) objects.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0]["speaker"], "participant");
  EXPECT_EQ(objects[0]["text"], "ow, that \"hurts\"");
  EXPECT_EQ(objects[0]["intent"], "report_pain");
  EXPECT_DOUBLE_EQ(objects[0]["confidence"].get<double>(), 0.93);
  EXPECT_EQ(objects[0]["request"], "report_pain");
  EXPECT_EQ(objects[0]["queued"], true);
  EXPECT_EQ(objects[1]["speaker"], "robot");
  EXPECT_EQ(objects[1]["request"], "");
  EXPECT_EQ(objects[1]["reply"], "Shall I go gentler, or stop?");
}

}  // namespace
}  // namespace rad::runner
