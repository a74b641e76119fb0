// events.jsonl objects: every event type written and read back unchanged, with named fields,
// enums by name and times to the 1 ms tick.
#include "rad/scenarios/event_json.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <type_traits>

namespace rad::scenarios {
namespace {

// An event of type `t` whose every field differs from its default; times whole milliseconds.
Event Filled(EventType t) {
  Event e{22.258, 12.345678901234, MakeEventData(t)};
  std::visit(
      [](auto& p) {
        p.Fields(p, [](const char* /*name*/, auto& v) {
          using T = std::remove_reference_t<decltype(v)>;
          if constexpr (std::is_enum_v<T>) {
            v = static_cast<T>(2);
          } else if constexpr (std::is_same_v<T, bool>) {
            v = !v;
          } else if constexpr (std::is_floating_point_v<T>) {
            v = v + 4.125;
          } else {
            v = v + 3;
          }
        });
      },
      e.data);
  return e;
}

TEST(EventJson, EveryTypeRoundTrips) {
  for (int i = 0; i < kNumEventTypes; ++i) {
    const Event e = Filled(static_cast<EventType>(i));
    const std::string line = EventToJson(e).dump();
    const Event back = EventFromJson(nlohmann::json::parse(line));
    EXPECT_EQ(back, e) << line;
  }
}

TEST(EventJson, NamedFieldsInOrder) {
  const Event e{22.258, 12.3, ev::SnagResolved{0, 4.1, 0, 37.2, true}};
  EXPECT_EQ(EventToJson(e).dump(),
            R"({"time_s":22.258,"type":"snag_resolved","force_n":12.3,"snag":0,"duration_s":4.1,)"
            R"("attempts":0,"peak_force_n":37.2,"escalated":true})");
  const Event s{1.0, 0.0, ev::StateChanged{ControllerState::kDressing, ControllerState::kAligning}};
  EXPECT_EQ(EventToJson(s).dump(),
            R"({"time_s":1.0,"type":"state_changed","force_n":0.0,"state":"dressing",)"
            R"("previous":"aligning"})");
}

TEST(EventJson, TimesAreRoundedToTheTick) {
  const Event e{3.4169999999996903, 1.0, ev::RecoveryTimeout{1, 40.000999999999}};
  const nlohmann::ordered_json j = EventToJson(e);
  EXPECT_EQ(j["time_s"].dump(), "3.417");
  EXPECT_EQ(j["since_escalation_s"].dump(), "40.001");
}

TEST(EventJson, MalformedObjectsNameTheField) {
  auto error = [](const char* text) {
    try {
      EventFromJson(nlohmann::json::parse(text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(R"({"time_s":1,"force_n":0})").find("'type'"), std::string::npos);
  EXPECT_NE(error(R"({"time_s":1,"force_n":0,"type":"nonsense"})").find("nonsense"),
            std::string::npos);
  EXPECT_NE(error(R"({"time_s":1,"force_n":0,"type":"snag_started"})").find("'snag'"),
            std::string::npos);
  EXPECT_NE(error(R"({"time_s":1,"force_n":0,"type":"paused","cause":"flying"})").find("flying"),
            std::string::npos);
  EXPECT_NE(error(R"({"time_s":1,"force_n":0,"type":"snag_started","snag":"x"})").find("'snag'"),
            std::string::npos);
}

}  // namespace
}  // namespace rad::scenarios
