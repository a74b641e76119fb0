// The snag-strategy registry: the built-in strategies' decisions, name validation, and a strategy
// added by one registry line (the worked example of controller/README.md).
#include "rad/controller/snag_strategy.h"

#include <gtest/gtest.h>

#include "controller_rig.h"

namespace rad::testing {
namespace {

Snag WithAttempts(int attempts, bool human_asked = false) {
  Snag s;
  s.active = true;
  s.escalated = true;
  s.attempts = attempts;
  s.human_asked = human_asked;
  return s;
}

std::unique_ptr<SnagStrategy> Make(const std::string& name) {
  SnagConfig c;
  c.strategy = name;
  c.hybrid_max_attempts = 2;
  return MakeSnagStrategy(c, "test");
}

TEST(SnagStrategy, TheBuiltInOnesComeFirstInRegistryOrder) {
  const std::vector<std::string> names = SnagStrategyNames();
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(names[0], "human");
  EXPECT_EQ(names[1], "autonomous");
  EXPECT_EQ(names[2], "hybrid");
  EXPECT_EQ(names[3], "none");
  EXPECT_TRUE(FindSnagStrategy("human")->asks_person);
  EXPECT_FALSE(FindSnagStrategy("autonomous")->asks_person);
  EXPECT_TRUE(FindSnagStrategy("hybrid")->asks_person);
  EXPECT_FALSE(FindSnagStrategy("none")->asks_person);
  EXPECT_EQ(FindSnagStrategy("brave"), nullptr);
}

TEST(SnagStrategy, Decisions) {
  const auto human = Make("human");
  const auto autonomous = Make("autonomous");
  const auto hybrid = Make("hybrid");
  const auto none = Make("none");
  EXPECT_TRUE(human->StopsForHazards());
  EXPECT_TRUE(autonomous->StopsForHazards());
  EXPECT_TRUE(hybrid->StopsForHazards());
  EXPECT_FALSE(none->StopsForHazards());
  EXPECT_EQ(human->AfterHold(WithAttempts(0)), SnagResponder::kPerson);
  EXPECT_EQ(autonomous->AfterHold(WithAttempts(5)), SnagResponder::kRobot);
  EXPECT_EQ(hybrid->AfterHold(WithAttempts(1)), SnagResponder::kRobot);
  EXPECT_EQ(hybrid->AfterHold(WithAttempts(2)), SnagResponder::kPerson);
  EXPECT_EQ(hybrid->AfterHold(WithAttempts(0, true)), SnagResponder::kPerson);
  EXPECT_FALSE(autonomous->AsksPersonOnTimeout(WithAttempts(3)));
  EXPECT_TRUE(hybrid->AsksPersonOnTimeout(WithAttempts(1)));
  EXPECT_FALSE(hybrid->AsksPersonOnTimeout(WithAttempts(1, true)));
}

TEST(SnagStrategy, AnUnknownNameIsAConfigErrorListingTheRegisteredOnes) {
  ControllerConfig c;
  c.snag.strategy = "brave";
  try {
    DressingController controller(c, TestKinematics());
    FAIL() << "no error for an unknown strategy";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("snag.strategy 'brave' is not one of: human, autonomous, "
                                         "hybrid, none"),
              std::string::npos)
        << e.what();
  }
  // From a file: the key's line and column, and the names.
  YAML::Node root = LoadYamlString("snag:\n  strategy: brave\n", "ctl.yaml");
  YamlMap map(root, "ctl.yaml");
  try {
    ParseControllerConfig(map);
    FAIL() << "no error for an unknown strategy";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 13);
    EXPECT_NE(std::string(e.what()).find("human, autonomous, hybrid, none"), std::string::npos);
  }
}

// The worked example: robot first, and when its recovery runs out of time it asks the person
// instead of aborting. One class, one registry line; the controller needs nothing else.
class RobotThenPerson final : public SnagStrategy {
 public:
  [[nodiscard]] SnagResponder AfterHold(const Snag& snag) const override {
    return snag.human_asked ? SnagResponder::kPerson : SnagResponder::kRobot;
  }
  [[nodiscard]] bool AsksPersonOnTimeout(const Snag& snag) const override {
    return !snag.human_asked;
  }
};

TEST(SnagStrategy, OneRegistryLineAddsAStrategy) {
  if (FindSnagStrategy("robot_then_person") == nullptr) {
    RegisterSnagStrategy({"robot_then_person",
                          [](const SnagConfig&) -> std::unique_ptr<SnagStrategy> {
                            return std::make_unique<RobotThenPerson>();
                          },
                          true});
  }
  EXPECT_THROW(RegisterSnagStrategy({"human", nullptr, true}), std::invalid_argument);
  // Its name is valid in a configuration file now.
  YAML::Node root = LoadYamlString("snag:\n  strategy: robot_then_person\n", "ctl.yaml");
  YamlMap map(root, "ctl.yaml");
  ControllerConfig cfg = ParseControllerConfig(map);
  EXPECT_EQ(cfg.snag.strategy, "robot_then_person");

  cfg = FastConfig("robot_then_person");
  cfg.snag.recovery_timeout_s = 3.0;
  Rig rig(cfg);
  SpringSnag snag;  // never released: the robot cannot free it
  snag.arm_at = TestPose(0).wrist + Eigen::Vector3d(0, 0, 0.075);
  rig.arm().SetForce([&](double, const Eigen::Vector3d& ee) { return snag.Force(ee); });
  rig.Begin();
  ASSERT_TRUE(rig.RunUntilState(ControllerState::kSnagPrompt, 60.0));
  EXPECT_GE(rig.Count(EventType::kRecoveryAttempt), 1);
  ASSERT_NE(rig.First(EventType::kRecoveryTimeout), nullptr);
  EXPECT_EQ(rig.Count(EventType::kAbortStarted), 0);
  rig.Send(Request::kAbort);
  ASSERT_TRUE(rig.RunToEnd(60.0));
  EXPECT_EQ(rig.First(EventType::kAbortStarted)->a, uint8_t(AbortReason::kUserRequest));
}

}  // namespace
}  // namespace rad::testing
