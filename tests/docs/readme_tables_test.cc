// Every README key table is generated from the field table that parses the keys: this test
// regenerates each table between its "<!-- fields: NAME -->" and "<!-- /fields -->" markers and
// fails when the README differs. RAD_UPDATE_READMES=1 writes the regenerated READMEs instead.
// Each table also reads back what it writes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "rad/common/field_table.h"
#include "rad/controller/controller_config.h"
#include "rad/hw/franka_config.h"
#include "rad/hw/hil.h"
#include "rad/scenarios/metrics.h"
#include "rad/scenarios/scenario.h"
#include "rad/sim/sim_config.h"

namespace rad {
namespace {

using Blocks = std::map<std::string, std::string>;

// The rows under `prefix` ("" for the rows without a dot: the top-level keys).
std::string Under(const std::vector<FieldDoc>& rows, const std::string& prefix) {
  std::vector<FieldDoc> out;
  for (const FieldDoc& r : rows) {
    const bool top = r.key.find('.') == std::string::npos;
    if (prefix.empty() ? top : r.key.rfind(prefix, 0) == 0) out.push_back(r);
  }
  return FieldsMarkdown(out);
}

template <typename S>
std::vector<FieldDoc> Rows(const FieldTable<S>& table, const S& defaults = S{}) {
  std::vector<FieldDoc> rows;
  table.Document(defaults, "", &rows);
  return rows;
}

Blocks ControllerBlocks() {
  const auto rows = Rows(ControllerConfigFields());
  Blocks b;
  for (const char* s : {"force", "impedance", "motion", "snag", "pain", "gripper"}) {
    b[std::string("controller.") + s] = Under(rows, std::string(s) + ".");
  }
  return b;
}

Blocks SimBlocks() {
  const auto rows = Rows(sim::SimConfigFields());
  Blocks b{{"sim.top", Under(rows, "")}};
  for (const char* s :
       {"physics", "robot", "gripper", "force_sensor", "pose_sensor", "person", "sleeve"}) {
    b[std::string("sim.") + s] = Under(rows, std::string(s) + ".");
  }
  b["sim.snags"] = Under(rows, "snags[].");
  b["sim.motions"] = Under(rows, "motions[].");
  return b;
}

Blocks HwBlocks() {
  return {{"hw.robot", FieldsMarkdown(Rows(hw::FrankaOptionsFields()))},
          {"hw.realtime", FieldsMarkdown(Rows(hw::HilOptionsFields()))}};
}

// summary.json's figures of one trial: key, unit, meaning.
std::string FiguresMarkdown() {
  std::string out = "| key | unit | meaning |\n|---|---|---|\n";
  for (const auto& f : scenarios::TrialFigures()) {
    out += "| `" + f.key + "` | " + f.unit + " | " + f.definition + " |\n";
  }
  return out;
}

Blocks ScenarioBlocks() {
  // The trial's own keys: its top-level rows (the pain and fault items have tables of their own).
  const std::string trial_keys = Under(Rows(scenarios::TrialFields()), "");
  return {{"scenario.trial", trial_keys},
          {"scenario.location", FieldsMarkdown(Rows(scenarios::LocationFields()))},
          {"scenario.pain", FieldsMarkdown(Rows(scenarios::PainFields()))},
          {"scenario.phrases",
           FieldsMarkdown(Rows(scenarios::PhraseFields(), scenarios::DefaultPhrases()))},
          {"scenario.participant", FieldsMarkdown(Rows(scenarios::ParticipantFields()))},
          {"scenario.snag", FieldsMarkdown(Rows(scenarios::SnagFields()))},
          {"scenario.fault", FieldsMarkdown(Rows(scenarios::FaultFields()))},
          {"scenario.figures", FiguresMarkdown()}};
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Check(const std::string& readme, const Blocks& blocks) {
  const std::string path = std::string(RAD_SOURCE_DIR) + "/" + readme;
  const std::string text = Read(path);
  ASSERT_FALSE(text.empty()) << path;
  for (const auto& [name, table] : blocks) {
    EXPECT_NE(text.find("<!-- fields: " + name + " -->"), std::string::npos)
        << readme << " has no table for " << name;
  }
  std::vector<std::string> unknown;
  const std::string expected = ReplaceFieldBlocks(text, blocks, &unknown);
  EXPECT_TRUE(unknown.empty()) << readme << " names an unknown table: " << unknown.front();
  if (std::getenv("RAD_UPDATE_READMES") != nullptr && expected != text) {
    std::ofstream(path, std::ios::binary) << expected;
    return;
  }
  EXPECT_EQ(text, expected) << readme
                            << " differs from its field tables; RAD_UPDATE_READMES=1 "
                               "build/tests/readme_tables_test rewrites it";
}

TEST(ReadmeTables, ControllerMatchesTheFieldTables) {
  Check("controller/README.md", ControllerBlocks());
}
TEST(ReadmeTables, SimMatchesTheFieldTables) { Check("sim/README.md", SimBlocks()); }
TEST(ReadmeTables, ScenariosMatchTheFieldAndFigureTables) {
  Check("scenarios/README.md", ScenarioBlocks());
}
TEST(ReadmeTables, HwMatchesTheFieldTables) { Check("hw/README.md", HwBlocks()); }

std::string Emit(const YAML::Node& n) {
  YAML::Emitter out;
  out << n;
  return out.c_str();
}

// Written by a table, read back by the same table, written again: the same text.
template <typename S>
void ExpectRoundTrip(const FieldTable<S>& table, const S& value, SeqStyle style) {
  const std::string text = Emit(table.ToYaml(value, style));
  YamlMap map(LoadYamlString(text, "round.yaml"), "round.yaml");
  S back{};
  table.Read(map, &back);
  EXPECT_EQ(Emit(table.ToYaml(back, style)), text);
}

TEST(FieldTables, EverySectionReadsBackWhatItWrites) {
  hw::FrankaOptions robot;
  robot.robot_ip = "172.16.0.2";
  robot.collision.upper_force[2] = 55.5;
  robot.gripper.grasp_force_n = 30.0;
  ExpectRoundTrip(hw::FrankaOptionsFields(), robot, SeqStyle::kBlock);
  hw::HilOptions hil;
  hil.loop.overrun_limit = 12;
  hil.faults.seed = 99;
  hil.faults.bursts = {{1.5, 20}, {3.0, 2}};
  ExpectRoundTrip(hw::HilOptionsFields(), hil, SeqStyle::kBlock);
  sim::SimConfig world;
  world.person.posture = "spastic_elbow";
  world.snags.push_back({});
  world.snags.back().profile_s_n = {{0.0, 1.0}, {0.5, 20.0}};
  world.motions.push_back({});
  ExpectRoundTrip(sim::SimConfigFields(), world, SeqStyle::kFlow);
  scenarios::ParticipantSpec participant;
  participant.arm_motion = "sway";
  participant.arm_motion_amplitude_m = 0.02;
  ExpectRoundTrip(scenarios::ParticipantFields(), participant, SeqStyle::kBlock);
  scenarios::SnagSpec snag;
  snag.release = scenarios::ReleaseRule::kRetract;
  snag.retract_distance_m = 0.04;
  snag.response = scenarios::SnagResponse::kAssistThenAbort;
  ExpectRoundTrip(scenarios::SnagFields(), snag, SeqStyle::kBlock);
  // The retraction keys are written only for a snag that a retraction frees.
  EXPECT_TRUE(scenarios::SnagFields().ToYaml(snag)["retract_distance_m"].IsDefined());
  EXPECT_FALSE(scenarios::SnagFields().ToYaml({})["retract_distance_m"].IsDefined());
  scenarios::FaultSpec fault;
  fault.kind = scenarios::FaultKind::kPoseJump;
  fault.at_s = 4.25;
  ExpectRoundTrip(scenarios::FaultFields(), fault, SeqStyle::kBlock);
  scenarios::PathLocation along;
  along.path_fraction = 0.35;
  ExpectRoundTrip(scenarios::LocationFields(), along, SeqStyle::kBlock);
  scenarios::PainSpec pain;
  pain.where.segment = 2;
  pain.where.segment_fraction = 0.6;
  pain.finally = scenarios::PainFinally::kUntilMinimum;
  ExpectRoundTrip(scenarios::PainFields(), pain, SeqStyle::kBlock);
  EXPECT_FALSE(scenarios::PainFields().ToYaml(pain)["at_waypoint"].IsDefined());
  pain.at_waypoint = 3;  // at the pause instead: `at` is not written
  ExpectRoundTrip(scenarios::PainFields(), pain, SeqStyle::kBlock);
  EXPECT_FALSE(scenarios::PainFields().ToYaml(pain)["at"].IsDefined());
  scenarios::Phrases phrases = scenarios::DefaultPhrases();
  phrases["pain"] = {"ouch", "that hurts"};
  ExpectRoundTrip(scenarios::PhraseFields(), phrases, SeqStyle::kBlock);
  scenarios::TrialSpec trial;
  trial.id = "t1";
  trial.seed = 42;
  trial.phrases = phrases;
  trial.snags.push_back({});
  trial.snags.back().where = along;
  trial.pain.push_back(pain);
  trial.faults.push_back(fault);
  ExpectRoundTrip(scenarios::TrialFields(), trial, SeqStyle::kBlock);
}

// The check itself: a table edited by hand is caught, and the markers must name a table.
TEST(ReadmeTables, ADriftedTableIsCaught) {
  const Blocks blocks{{"x", "| key |\n"}};
  const std::string good = "a\n<!-- fields: x -->\n| key |\n<!-- /fields -->\nb\n";
  EXPECT_EQ(ReplaceFieldBlocks(good, blocks, nullptr), good);
  const std::string drifted = "a\n<!-- fields: x -->\n| kee |\n<!-- /fields -->\nb\n";
  EXPECT_EQ(ReplaceFieldBlocks(drifted, blocks, nullptr), good);
  std::vector<std::string> unknown;
  (void)ReplaceFieldBlocks("<!-- fields: y -->\n<!-- /fields -->\n", blocks, &unknown);
  EXPECT_EQ(unknown, std::vector<std::string>{"y"});
}

}  // namespace
}  // namespace rad
