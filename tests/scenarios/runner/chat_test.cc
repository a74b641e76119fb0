// `rad chat` with a conversation piped on stdin (script mode: each line is sent when the robot
// next waits for an answer; not paced by the clock): the transcript shows the person's lines,
// the robot's replies and what it does, and the logged session agrees with it.
#include <gtest/gtest.h>

#include "rad_cli.h"

namespace rad::test {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Chat, ScriptedConversationDressesTheArm) {
  const fs::path out = Scratch("chat_complete");
  const auto r = RunRad("chat --out '" + out.string() + "'",
                        "could you help me with my jacket\n"
                        "it's in the gripper\n"
                        "I'll free it\n"
                        "it's free now, carry on\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string& t = r.output;
  EXPECT_NE(t.find("rad chat"), std::string::npos) << "no banner:\n" << t;
  EXPECT_NE(t.find("you: could you help me with my jacket"), std::string::npos) << t;
  EXPECT_NE(t.find("(understood: start_dressing"), std::string::npos) << t;
  EXPECT_NE(t.find("(understood: garment_ready"), std::string::npos) << t;
  EXPECT_NE(t.find("robot:"), std::string::npos) << t;
  EXPECT_NE(t.find("reached your wrist"), std::string::npos) << t;
  // The built-in session's severe snag: prompt, help, the fabric freed, dressing goes on.
  EXPECT_NE(t.find("hazardous: stopping"), std::string::npos) << t;
  EXPECT_NE(t.find("(understood: snag_assist"), std::string::npos) << t;
  EXPECT_NE(t.find("(the fabric is free now"), std::string::npos) << t;
  EXPECT_LT(t.find("(the fabric is free now"), t.find("you: it's free now, carry on")) << t;
  EXPECT_NE(t.find("session over: completed"), std::string::npos) << t;

  // The logged session: the same lines, and a completed trial.
  const fs::path dir = out / "chat" / "session";
  const auto events = ReadJsonl(dir / "events.jsonl");
  int typed = 0, robot = 0;
  for (const auto& e : events) {
    if (e["type"] != "chat") continue;
    if (e["speaker"] == "participant") {
      ++typed;
      EXPECT_NE(t.find("you: " + e["text"].get<std::string>()), std::string::npos);
    } else {
      ++robot;
    }
  }
  EXPECT_EQ(typed, 4);
  EXPECT_EQ(static_cast<std::size_t>(robot), Count(t, "robot: "));
  EXPECT_EQ(ReadJson(dir / "summary.json")["outcome"], "completed");
}

TEST(Chat, BadLinesAreRefusedOneByOneAndTheSessionGoesOn) {
  const auto r =
      RunRad("chat", std::string("let's get dressed\n") + "\xff\xfe not utf-8\n" + "\x1b[2J\n" +
                         std::string(3000, 'a') + "\n" + "it's in the gripper\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string& t = r.output;
  EXPECT_EQ(Count(t, "that line was not sent to the robot"), 3u) << t;
  EXPECT_EQ(t.find("\x1b[2J"), std::string::npos);  // never echoed raw to the terminal
  EXPECT_NE(t.find("(understood: garment_ready"), std::string::npos) << t;
}

TEST(Chat, EndOfInputAbortsSafely) {
  const auto r = RunRad("chat", "let's get dressed\nhelp\nit's in\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string& t = r.output;
  EXPECT_NE(t.find("Commands: help, status, quit"), std::string::npos) << t;
  EXPECT_EQ(t.find("you: help"), std::string::npos) << "help is a command, not a message";
  // The first question after the last line: the session ends with a safe abort.
  EXPECT_NE(t.find("end of input: asking the robot to abort safely"), std::string::npos) << t;
  EXPECT_NE(t.find("at the safe pose"), std::string::npos) << t;
  EXPECT_NE(t.find("session over: aborted"), std::string::npos) << t;
}

TEST(Chat, SilentPersonGetsTheControllersReplyTimeout) {
  // The last line is due long after the snag prompt: the controller gives up on the reply first.
  const auto r = RunRad("chat", "let's get dressed\nit's in\n@900 I'll free it\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("aborting (no_reply)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hazardous: stopping"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("you: I'll free it"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("session over: aborted"), std::string::npos) << r.output;
}

TEST(Chat, TextTypedDuringAChatSilenceIsSaidToBeUnheard) {
  // The scenario cuts the link for its first 5 s: the first line is lost, and the console says
  // so and why; the same words at 6 s are understood.
  const auto r = RunRad("chat --scenario " + DataFile("chat_silence.yaml"),
                        "let's get dressed\n@6 let's get dressed\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string& t = r.output;
  EXPECT_EQ(Count(t, "not heard: \"let's get dressed\""), 1u) << t;
  EXPECT_NE(t.find("chat_silence fault cuts the link until t = 5.000 s"), std::string::npos) << t;
  EXPECT_EQ(Count(t, "(understood: start_dressing"), 1u) << t;
  EXPECT_LT(t.find("not heard:"), t.find("(understood: start_dressing")) << t;
}

TEST(Chat, QuitAbortsAndUnknownTrialIsAnError) {
  const auto quit = RunRad("chat --posture elbow_flexion", "let's get dressed\nquit\n");
  ASSERT_EQ(quit.exit_code, 0) << quit.output;
  EXPECT_NE(quit.output.find("posture elbow_flexion"), std::string::npos) << quit.output;
  EXPECT_NE(quit.output.find("quit: asking the robot to abort safely"), std::string::npos)
      << quit.output;
  EXPECT_NE(quit.output.find("session over: aborted"), std::string::npos) << quit.output;

  const auto bad = RunRad("chat --scenario " + DataFile("e2e_pain.yaml") + " --trial nope", "");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  const auto posture = RunRad("chat --posture no_such_posture", "");
  EXPECT_EQ(posture.exit_code, 2) << posture.output;
}

}  // namespace
}  // namespace rad::test
