// The one event formatter: every event type has its own, non-empty log line, and the payload
// fields of events.h are all declared.
#include "rad/controller/event_text.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

namespace rad {
namespace {

// An event of type `t` whose every field differs from its default.
Event Filled(EventType t) {
  Event e{12.5, 20.25, MakeEventData(t)};
  std::visit(
      [](auto& p) {
        p.Fields(p, [](const char* /*name*/, auto& v) {
          using T = std::remove_reference_t<decltype(v)>;
          if constexpr (std::is_enum_v<T>) {
            v = static_cast<T>(1);
          } else if constexpr (std::is_same_v<T, bool>) {
            v = !v;
          } else {
            v = v + 2;
          }
        });
      },
      e.data);
  return e;
}

TEST(EventText, EveryTypeHasItsOwnLine) {
  std::set<std::string> lines;
  for (int i = 0; i < kNumEventTypes; ++i) {
    const Event e = Filled(static_cast<EventType>(i));
    ASSERT_EQ(e.type(), static_cast<EventType>(i));
    const std::string line = FormatEvent(e);
    EXPECT_FALSE(line.empty()) << ToString(e.type());
    EXPECT_EQ(line.find("unknown"), std::string::npos) << line;
    EXPECT_TRUE(lines.insert(line).second) << ToString(e.type()) << ": " << line << " repeats";
  }
}

TEST(EventText, LinesQuoteTheFields) {
  const EventTextContext c{15.0, 35.0, {}};
  Event e{22.258, 12.3, ev::SnagResolved{2, 4.1, 3, 37.2, true}};
  EXPECT_EQ(FormatEvent(e, c),
            "snag 2 resolved | force 12.3000 N | recovery duration 4.100 s (3 attempts)");
  e.data = ev::SnagResolved{0, 1.5, 0, 21.3, false};
  EXPECT_EQ(FormatEvent(e, c),
            "potential snag 0 over after 1.500 s, peak 21.3000 N | force 12.3000 N");
  e.data = ev::BandCrossed{ForceBand::kHazardous, ForceBand::kPotential};
  EXPECT_EQ(FormatEvent(e, c), "35 N crossed | force 12.3000 N");
  e.data = ev::SensorFault{SensorFaultKind::kPoseLost};
  EXPECT_EQ(FormatEvent(e, c), "sensor fault: person pose lost");
  e.data = ev::SpeedChanged{0.75, 1.0};
  EXPECT_EQ(FormatEvent(e, c), "speed factor 1.00 -> 0.75");
  EXPECT_EQ(FormatEventForPerson(e, c), "· speed 100% -> 75% of the dressing speed");
  e.data = ev::ComplianceOn{};
  EXPECT_EQ(FormatEventForPerson(e, c), "");  // not for the person's console
}

TEST(EventText, TimesAreWrittenToTheTick) {
  EXPECT_EQ(FormatTime(3.4169999999996903), "3.417");
  EXPECT_EQ(FormatTime(22.2580000001), "22.258");
  EXPECT_EQ(FormatTime(-0.0001), "0.000");
  EXPECT_EQ(RoundToTick(3.4169999999996903), 3.417);
}

TEST(EventData, IsTriviallyCopyableAndTypedByIndex) {
  static_assert(std::is_trivially_copyable_v<Event>);
  const Event e{1.0, 2.0, ev::WaypointReached{3}};
  EXPECT_EQ(e.type(), EventType::kWaypointReached);
  ASSERT_NE(e.As<ev::WaypointReached>(), nullptr);
  EXPECT_EQ(e.As<ev::WaypointReached>()->waypoint, 3);
  EXPECT_EQ(e.As<ev::SnagStarted>(), nullptr);
}

}  // namespace
}  // namespace rad
