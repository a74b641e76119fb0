#include "rad/common/field_table.h"

#include <gtest/gtest.h>

#include "rad/controller/controller_config.h"

namespace rad {
namespace {

enum class Colour : std::uint8_t { kRed, kBlue };

struct Inner {
  double gain = 2.0;
  int count = 3;
};

struct Item {
  double at_s = 0.0;
};

struct Outer {
  double speed_mps = 0.5;
  std::uint64_t seed = 7;
  bool on = true;
  std::string name = "x";
  std::string mode = "fast";
  Colour colour = Colour::kRed;
  std::array<double, 3> offset_m{0.0, 0.5, 0.25};
  Inner inner;
  Inner flat;
  std::vector<Item> items;
};

FieldTable<Inner> InnerFields() {
  FieldTable<Inner> t;
  t.Double("gain", &Inner::gain, 0.0, 10.0, "", "a gain")
      .Int("count", &Inner::count, 0, 9, "", "n");
  return t;
}

FieldTable<Outer> OuterFields() {
  FieldTable<Item> item;
  item.Double("at_s", &Item::at_s, 0.0, 100.0, "s", "when");
  FieldTable<Inner> flat;
  flat.Double("flat_gain", &Inner::gain, 0.0, 10.0, "", "inlined gain");
  FieldTable<Outer> t;
  t.Double("speed_mps", &Outer::speed_mps, 0.0, 1.0, "m/s", "how fast")
      .Int("seed", &Outer::seed, 0, 1000, "", "seed")
      .Bool("on", &Outer::on, "switch")
      .String("name", &Outer::name, "label")
      .Choice("mode", &Outer::mode, {"fast", "slow"}, "pace")
      .Choice("colour", &Outer::colour, {{"red", Colour::kRed}, {"blue", Colour::kBlue}}, "hue")
      .Doubles("offset_m", &Outer::offset_m, -1.0, 1.0, "m", "shift")
      .Section("inner", &Outer::inner, InnerFields())
      .Inline(&Outer::flat, flat)
      .List("items", &Outer::items, item, "events")
      .Check([](const Outer& o, const YamlMap& m) {
        if (o.mode == "slow" && o.speed_mps > 0.1) throw m.ErrorAt(m.node(), "too fast for slow");
      });
  return t;
}

Outer ParseOuter(const std::string& text) {
  YamlMap m(LoadYamlString(text, "t.yaml"), "t.yaml");
  Outer o;
  OuterFields().Read(m, &o);
  return o;
}

std::string OuterErrorOf(const std::string& text) {
  try {
    ParseOuter(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string Emit(const YAML::Node& n) {
  YAML::Emitter out;
  out << n;
  return out.c_str();
}

TEST(FieldTable, ReadsEveryKindAndKeepsDefaults) {
  const Outer o = ParseOuter(
      "speed_mps: 0.05\nseed: 9\non: false\nname: y\nmode: slow\ncolour: blue\n"
      "offset_m: [1, 0, -1]\ninner: {count: 5}\nflat_gain: 4\nitems: [{at_s: 1}, {}]\n");
  EXPECT_EQ(o.seed, 9u);
  EXPECT_FALSE(o.on);
  EXPECT_EQ(o.name, "y");
  EXPECT_EQ(o.colour, Colour::kBlue);
  EXPECT_EQ(o.offset_m[2], -1.0);
  EXPECT_EQ(o.inner.count, 5);
  EXPECT_EQ(o.inner.gain, 2.0);
  EXPECT_EQ(o.flat.gain, 4.0);
  ASSERT_EQ(o.items.size(), 2u);
  EXPECT_EQ(o.items[0].at_s, 1.0);
  EXPECT_EQ(ParseOuter("{}").speed_mps, 0.5);
}

TEST(FieldTable, ARangeErrorNamesFileLineAndColumn) {
  EXPECT_EQ(OuterErrorOf("on: true\nspeed_mps: 3\n"),
            "t.yaml:2:12: 'speed_mps' = 3 is out of range [0, 1]");
  EXPECT_EQ(OuterErrorOf("inner:\n  count: 10\n"),
            "t.yaml:2:10: 'inner.count' = 10 is out of range [0, 9]");
  EXPECT_EQ(OuterErrorOf("items:\n  - at_s: -1\n"),
            "t.yaml:2:11: 'items[0].at_s' = -1 is out of range [0, 100]");
  EXPECT_EQ(OuterErrorOf("colour: green\n"),
            "t.yaml:1:9: 'colour' = 'green' is not one of: red, blue");
  EXPECT_EQ(OuterErrorOf("mode: slow\n"), "t.yaml:1:1: too fast for slow");
}

TEST(FieldTable, AnUnknownKeyListsTheKnownOnes) {
  EXPECT_EQ(OuterErrorOf("sped_mps: 1\n"),
            "t.yaml:1:1: unknown key 'sped_mps' (known keys here: colour, flat_gain, inner, items, "
            "mode, name, offset_m, on, seed, speed_mps)");
  EXPECT_EQ(OuterErrorOf("inner:\n  gian: 1\n"),
            "t.yaml:2:3: unknown key 'inner.gian' (known keys here: count, gain)");
  EXPECT_EQ(OuterErrorOf("items: [{at: 1}]\n"),
            "t.yaml:1:10: unknown key 'items[0].at' (known keys here: at_s)");
}

TEST(FieldTable, ToYamlReadsBackEqualInDeclarationOrder) {
  Outer o;
  o.speed_mps = 0.125;
  o.colour = Colour::kBlue;
  o.items = {{2.5}, {3.0}};
  o.inner.count = 8;
  o.flat.gain = 1.5;
  const std::string text = Emit(OuterFields().ToYaml(o));
  EXPECT_EQ(text.find("speed_mps"), 0u);
  EXPECT_LT(text.find("offset_m"), text.find("inner"));
  const Outer back = ParseOuter(text);
  EXPECT_EQ(Emit(OuterFields().ToYaml(back)), text);
  EXPECT_EQ(back.items[1].at_s, 3.0);
  EXPECT_EQ(back.flat.gain, 1.5);
  EXPECT_NE(Emit(OuterFields().ToYaml(o, SeqStyle::kFlow)).find("offset_m: [0, 0.5, 0.25]"),
            std::string::npos);
}

TEST(FieldTable, DocumentsEveryKeyWithUnitRangeAndDefault) {
  const std::string md = OuterFields().Markdown();
  EXPECT_NE(md.find("| `speed_mps` | m/s | [0, 1] | 0.5 | how fast |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `inner.count` |  | [0, 9] | 3 | n |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `colour` |  | red, blue | red | hue |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `offset_m` | m | 3 x [-1, 1] | [0, 0.5, 0.25] | shift |"),
            std::string::npos);
  EXPECT_NE(md.find("| `items[].at_s` | s | [0, 100] | 0 | when |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `flat_gain` |"), std::string::npos);
  EXPECT_EQ(ShortestNumber(0.06), "0.06");
  EXPECT_EQ(ShortestNumber(1e-8), "1e-08");
  EXPECT_EQ(ShortestNumber(10.0), "10");
  EXPECT_EQ(ShortestNumber(86400.0), "86400");
  EXPECT_EQ(RangeText(-std::numeric_limits<double>::max(), 2.0), "[any, 2]");
}

// Each section of the controller configuration: every key written by ToYaml reads back to the
// same configuration, section by section.
TEST(FieldTable, ControllerSectionsRoundTrip) {
  ControllerConfig c;
  c.force.hysteresis_n = 0.75;
  c.force.max_frozen_samples = 0;
  c.impedance.compliance.rotational_nm_per_rad = 12.5;
  c.impedance.blend_time_s = 0.3;
  c.motion.q_home[6] = 0.5;
  c.motion.safe_retreat_m = {-0.1, 0.05, 0.25};
  c.snag.strategy = "autonomous";
  c.snag.hybrid_max_attempts = 4;
  c.pain.speed_step = 0.2;
  c.gripper.open_time_s = 0.75;
  const YAML::Node written = ToYaml(c);
  YamlMap map(LoadYamlString(Emit(written), "c.yaml"), "c.yaml");
  const YAML::Node again = ToYaml(ParseControllerConfig(map));
  for (const char* section : {"force", "impedance", "motion", "snag", "pain", "gripper"}) {
    ASSERT_TRUE(written[section].IsMap()) << section;
    EXPECT_EQ(Emit(again[section]), Emit(written[section])) << section;
  }
  EXPECT_EQ(written.size(), 6u);
}

}  // namespace
}  // namespace rad
