#include "rad/scenarios/writers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "event_script.h"
#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"
#include "rad/scenarios/event_json.h"
#include "rad/scenarios/verify.h"

namespace rad::scenarios {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool Contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(WritersTest, AtomicWriteReplacesWholeFilesAndLeavesNoTemporary) {
  const fs::path dir = fs::path(RAD_BINARY_DIR) / "tests" / "writers_atomic";
  fs::remove_all(dir);
  const fs::path file = dir / "a" / "b.txt";
  WriteFileAtomic(file, "first\n");
  EXPECT_EQ(Slurp(file), "first\n");
  WriteFileAtomic(file, "second\n");
  EXPECT_EQ(Slurp(file), "second\n");
  // Only the file itself is left in its folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator()), 1);
  // Two threads writing the same file at once: each write lands whole, neither fails.
  std::thread other([&] {
    for (int i = 0; i < 200; ++i) WriteFileAtomic(file, "other\n");
  });
  for (int i = 0; i < 200; ++i) WriteFileAtomic(file, "mine\n");
  other.join();
  const std::string last = Slurp(file);
  EXPECT_TRUE(last == "mine\n" || last == "other\n") << last;
  EXPECT_EQ(std::distance(fs::directory_iterator(file.parent_path()), fs::directory_iterator()), 1);
  // A folder where the file should go: the write fails and the folder is left as it was.
  fs::create_directories(dir / "taken");
  EXPECT_THROW(WriteFileAtomic(dir / "taken", "x"), std::exception);
  EXPECT_TRUE(fs::is_directory(dir / "taken"));
  fs::remove_all(dir);
}

TEST(WritersTest, EventsLogReadsLikeTheTrial) {
  const Log l = HumanTrial();
  const std::vector<ChatLine> chat{{12.4, "robot", "A snag: will you help, or shall I abort?"},
                                   {15.0, "participant", "yes, I'll sort the sleeve out"}};
  const std::string log = FormatEventsLog(l.events, chat, {15.0, 35.0, {}});
  EXPECT_TRUE(Contains(log, "potential snag 1 detected (15 N) | force 15.1000 N")) << log;
  EXPECT_TRUE(Contains(log, "35 N crossed | force 35.2000 N"));
  EXPECT_TRUE(Contains(log, "robot paused (was dressing)") || Contains(log, "robot paused (was "))
      << log;
  EXPECT_TRUE(Contains(log, "switched to compliance mode"));
  EXPECT_TRUE(Contains(log, "switched back to trajectory mode"));
  EXPECT_TRUE(Contains(log, "snag 1 resolved | force 2.0000 N | recovery duration 6.500 s"));
  EXPECT_TRUE(Contains(log, "gripper opened"));
  EXPECT_TRUE(Contains(log, "safe pose reached"));
  EXPECT_TRUE(Contains(log, "home reached"));
  EXPECT_TRUE(Contains(log, "participant types: \"yes, I'll sort the sleeve out\""));
  // The reply sits after the prompt event at 12.4 s and before the 18.5 s resolution.
  const auto prompt = log.find("prompt: ");
  const auto reply = log.find("participant types");
  const auto resolved = log.find("snag 1 resolved");
  EXPECT_LT(prompt, reply);
  EXPECT_LT(reply, resolved);
  // One line per event and chat line.
  EXPECT_EQ(static_cast<std::size_t>(std::count(log.begin(), log.end(), '\n')),
            l.events.size() + chat.size());
}

TEST(WritersTest, EventsJsonlIsOneObjectPerLine) {
  const Log l = HumanTrial();
  const std::vector<ChatLine> chat{{15.0, "participant", "yes \"quoted\""}};
  std::istringstream in(FormatEventsJsonl(l.events, chat));
  std::string line;
  std::size_t n = 0, chats = 0;
  std::vector<Event> back;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("time_s"));
    ASSERT_TRUE(j.contains("type"));
    if (j["type"] == "chat") {
      ++chats;
      EXPECT_EQ(j["text"], "yes \"quoted\"");
    } else {
      EXPECT_FALSE(j["text"].get<std::string>().empty()) << line;
      back.push_back(EventFromJson(j));  // the events, field for field
    }
    ++n;
  }
  EXPECT_EQ(n, l.events.size() + 1);
  EXPECT_EQ(chats, 1u);
  EXPECT_EQ(back, l.events);
}

TEST(WritersTest, TimesAreWrittenToTheTick) {
  // Backend time for tick 3417 after 3417 additions of 1 ms.
  const double t = 3.4169999999996903;
  Log l;
  l.Add(t, ev::SnagResolved{0, t - 3.0, 0, 20.0, false}, 14.0);
  const std::vector<ChatLine> chat{{t, "robot", "hello"}};
  const std::string jsonl = FormatEventsJsonl(l.events, chat);
  EXPECT_TRUE(Contains(jsonl,
                       R"({"time_s":3.417,"type":"snag_resolved","force_n":14.0,"snag":0,)"
                       R"("duration_s":0.417,"attempts":0,"peak_force_n":20.0,"escalated":false,)"))
      << jsonl;
  EXPECT_TRUE(Contains(jsonl, R"({"time_s":3.417,"type":"chat","speaker":"robot","text":"hello"})"))
      << jsonl;
  const std::string log = FormatEventsLog(l.events, chat);
  EXPECT_TRUE(Contains(log, "     3.417 s  potential snag 0 over after 0.417 s")) << log;
  EXPECT_TRUE(Contains(log, "     3.417 s  robot says: \"hello\"")) << log;
  EXPECT_EQ(FormatTimeseriesCsv({Sample(t, 1.0)}, 0).substr(FormatTimeseriesCsv({}, 0).size(), 6),
            "3.417,");
}

TEST(WritersTest, TimeseriesHeaderHasUnits) {
  TimeSample s = Sample(0.5, 12.25);
  s.force_xyz_n = {1.0, -2.0, 3.0};
  s.ee_speed_mps = 0.05;
  s.speed_factor = 0.75;
  s.state = ControllerState::kDressing;
  s.waypoint = 1;
  s.band = ForceBand::kPotential;
  s.compliant = true;
  s.path_progress_m = 0.125;
  s.reference_speed_mps = 0.06;
  s.command_torque_nm = 2.5;
  s.home_distance_m = 0.25;
  s.snag_tensions_n = {4.5};
  s.person_force_n[RegionIndex(BodyRegion::kForearm)] = 6.125;
  s.caught_region = RegionIndex(BodyRegion::kElbow);
  s.skin_sliding_mps = 0.0375;
  const std::string csv = FormatTimeseriesCsv({s}, 2);
  EXPECT_EQ(csv,
            "time_s,fx_n,fy_n,fz_n,force_n,ee_speed_mps,speed_factor,state,waypoint,band,"
            "compliant,recovering,path_progress_m,reference_speed_mps,command_torque_nm,"
            "home_distance_m,snag_1_tension_n,snag_2_tension_n,person_hand_force_n,"
            "person_forearm_force_n,person_elbow_force_n,person_upper_arm_force_n,"
            "person_shoulder_torso_force_n,caught_on,skin_sliding_speed_mps\n"
            "0.500,1.0000,-2.0000,3.0000,12.2500,0.05000,0.750,dressing,LWRS,potential,1,0,"
            "0.125000,0.06000,2.5000,0.250000,4.5000,0.0000,0.0000,6.1250,0.0000,0.0000,0.0000,"
            "elbow,0.0375\n");
}

// rad verify finds every signal a property can read by its column name, and reads the row back
// as the values written.
TEST(WritersTest, TimeseriesHasAColumnForEverySignalAndReadsBack) {
  TimeSample s = Sample(0.5, 12.25);
  s.state = ControllerState::kSnagHold;
  s.band = ForceBand::kHazardous;
  s.waypoint = 2;
  s.recovering = true;
  s.path_progress_m = 0.3;
  const std::string csv = FormatTimeseriesCsv({s}, 0);
  EXPECT_EQ(LoggedSignals(csv).size(), static_cast<std::size_t>(verification::kNumSignals));
  const auto frames = FramesFromLogs(csv, "t.csv", {});
  ASSERT_EQ(frames.size(), 1u);
  using verification::Signal;
  EXPECT_EQ(frames[0][Signal::kState], static_cast<double>(ControllerState::kSnagHold));
  EXPECT_EQ(frames[0][Signal::kBand], static_cast<double>(ForceBand::kHazardous));
  EXPECT_EQ(frames[0][Signal::kWaypoint], 2.0);
  EXPECT_EQ(frames[0][Signal::kRecovering], 1.0);
  EXPECT_DOUBLE_EQ(frames[0][Signal::kPathProgress], 0.3);
  EXPECT_DOUBLE_EQ(frames[0][Signal::kForce], 12.25);
}

TEST(WritersTest, TablesCarryComputedFiguresAndDefineEveryColumn) {
  const Log l = HumanTrial();
  const TrialSummary t = SummarizeTrial("t1", StrategyMode::kHuman, l.events, HumanSamples());
  const SetSummary set = AggregateSet("human_intervention", TableKind::kHumanIntervention, {t});
  const FirstSnagEvents first = FindFirstAssistedSnag("t1", l.events);
  const std::vector<Table> tables = BuildTables({set}, first);
  ASSERT_EQ(tables.size(), 2u);  // Table 2 and Table 4
  const std::string md = FormatTablesMarkdown(tables);
  EXPECT_TRUE(Contains(md, "| All | 1 | 3 | 1 | 2 | 1 | - | - |")) << md;
  EXPECT_TRUE(Contains(md, "| Potential Snags | - | - | 1 | - | - | 22.00–22.00 | 1.50–1.50 |"));
  EXPECT_TRUE(Contains(md, "| Esc. Snags (Resolved) | - | - | - | 1 | - | 36.00–36.00 |"));
  EXPECT_TRUE(Contains(md, "| Aborted Tasks | - | - | - | 1 | 1 | 37.50–37.50 | 32.00–32.00 |"));
  EXPECT_TRUE(Contains(md, "| Robot paused | 12.000 | 0.000 |"));
  EXPECT_TRUE(Contains(md, "| Switched to compliance mode | 12.400 | 0.400 |"));
  for (const auto& d : ColumnDefinitions()) {
    if (d.table != TableKind::kHumanIntervention) continue;
    EXPECT_TRUE(Contains(tables[1].note, d.column + ": " + d.definition)) << d.column;
  }
  const std::string csv = FormatTablesCsv(tables);
  EXPECT_TRUE(Contains(csv, "Potential Snags,-,-,1,-,-,22.00-22.00,1.50-1.50,-"));
  const std::string tex = FormatTablesTex(tables);
  EXPECT_TRUE(Contains(tex, "22.00--22.00"));
  EXPECT_TRUE(Contains(tex, "\\begin{tabular}{|c|c|c|c|c|c|c|c|c|}"));
  EXPECT_FALSE(Contains(tex, "\x1f"));
  EXPECT_FALSE(Contains(md, "\x1f"));
}

TEST(WritersTest, ComparisonAgainstThePaperReference) {
  // A pain set whose first trial matches the paper's Table 6 row 1; trials 2 and 3 missing.
  Log l;
  for (int w = 0; w <= 2; ++w) l.Add(5.0 * (w + 1), ev::WaypointReached{w});
  l.Prompt(15.5, PromptKind::kPainGentlerOrAbort)
      .Prompt(19.0, PromptKind::kSpeedCheck)
      .Prompt(23.0, PromptKind::kSpeedCheck)
      .State(40.0, CS::kAborted, CS::kAbortHome);
  const TrialSummary p = SummarizeTrial("p1", StrategyMode::kPain, l.events, {});
  const SetSummary pain = AggregateSet("pain", TableKind::kPain, {p});
  const nlohmann::json figures = FiguresJson({pain}, FirstSnagEvents{});
  const std::string ref_file = std::string(RAD_SOURCE_DIR) + "/results/reference/paper.yaml";
  const std::vector<ComparisonRow> rows = Compare(figures, LoadYamlFile(ref_file), ref_file);
  ASSERT_EQ(rows.size(), 15u);  // 3 trials x 5 figures; other tables were not run
  for (std::size_t i = 0; i < 5; ++i) EXPECT_TRUE(rows[i].pass) << rows[i].figure;
  for (std::size_t i = 5; i < 15; ++i) {
    EXPECT_FALSE(rows[i].pass) << rows[i].figure;
    EXPECT_EQ(rows[i].ours, "missing");
  }
  EXPECT_EQ(rows[3].figure, "pain.trials[0].waypoint_reached");
  EXPECT_FALSE(AllPass(rows));
  const std::string md = FormatComparison(rows);
  EXPECT_TRUE(
      Contains(md, "| pain.trials[0].status | aborted | aborted | exact | protocol | pass |"))
      << md;
  EXPECT_TRUE(Contains(md, "5 of 15 figures"));
  for (const auto& r : rows) EXPECT_EQ(r.origin, "protocol") << r.figure;  // Table 6 is scheduled
}

TEST(WritersTest, ComparisonBandsAndRanges) {
  const YAML::Node ref = LoadYamlString(
      "human_intervention:\n"
      "  snags: {paper: 75, rule: exact, origin: protocol}\n"
      "  potential_force_n: {paper: [15.01, 25.77], rule: band, band: [15, 35], origin: measured}\n"
      "  mean_recovery_s: {paper: 6.98, rule: band, band: [2, 15], origin: measured}\n",
      "ref.yaml");
  nlohmann::json figures;
  figures["human_intervention"] = {
      {"snags", 75}, {"potential_force_n", {15.2, 36.0}}, {"mean_recovery_s", 7.5}};
  const auto rows = Compare(figures, ref, "ref.yaml");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].pass);
  EXPECT_FALSE(rows[1].pass);  // 36 N lies outside [15, 35]
  EXPECT_EQ(rows[1].ours, "15.2-36");
  EXPECT_TRUE(rows[2].pass);
  EXPECT_EQ(ComparisonTally(rows),
            "2 of 3 figures within the rule (protocol 1 of 1, measured 1 of 2)");
  figures["human_intervention"]["potential_force_n"] = {15.2, 30.0};
  EXPECT_TRUE(Compare(figures, ref, "ref.yaml")[1].pass);
  // Every figure says where it comes from.
  const YAML::Node unlabelled =
      LoadYamlString("human_intervention:\n  snags: {paper: 75, rule: exact}\n", "unl.yaml");
  try {
    Compare(figures, unlabelled, "unl.yaml");
    FAIL() << "a figure without an origin must be rejected";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("unl.yaml:2:", 0), 0u) << e.what();
  }
  const YAML::Node bad = LoadYamlString(
      "human_intervention:\n  snags: {paper: 75, rul: exact, origin: protocol}\n", "bad.yaml");
  try {
    Compare(figures, bad, "bad.yaml");
    FAIL() << "a misspelt key must be rejected";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:2:", 0), 0u) << e.what();
  }
  // A word where ours is a number is an error at its line, not an uncaught conversion.
  const YAML::Node word = LoadYamlString(
      "human_intervention:\n  snags: {paper: many, origin: protocol}\n", "word.yaml");
  try {
    Compare(figures, word, "word.yaml");
    FAIL() << "a non-numeric paper figure must be rejected";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("word.yaml:2:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace rad::scenarios

namespace rad::scenarios {
namespace {

std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WritersTest, TrialAndRunOutputsAreCompleteAndRepeatable) {
  const TrialSet set = ParseTrialSet(
      "set: human_intervention\n"
      "trials:\n"
      "  - id: t1\n"
      "    seed: 1\n"
      "    snags: [{at: {path_fraction: 0.3}, breakaway_n: 20}, {at: {path_fraction: 0.5}}]\n",
      "h.yaml");
  TrialRecord record;
  record.events = HumanTrial().events;
  record.samples = HumanSamples();
  record.chat = {{12.4, "robot", "will you help?"}};
  const std::string ref = std::string(RAD_SOURCE_DIR) + "/results/reference/paper.yaml";
  std::vector<std::string> contents[2];
  for (int run = 0; run < 2; ++run) {
    const std::filesystem::path dir =
        std::filesystem::path(RAD_BINARY_DIR) / "tests" / ("writers_run_" + std::to_string(run));
    std::filesystem::remove_all(dir);
    const TrialSummary t = WriteTrialOutputs(dir, set, set.trials[0], record);
    EXPECT_EQ(t.snags, 3);
    const SetSummary s = AggregateSet(set.name, TableKind::kHumanIntervention, {t});
    const auto rows = WriteRunOutputs(dir, {s}, FindFirstAssistedSnag("t1", record.events), ref);
    EXPECT_FALSE(rows.empty());
    EXPECT_FALSE(AllPass(rows));  // one trial is not the paper's twelve
    const std::filesystem::path trial_dir = dir / "human_intervention" / "t1";
    for (const char* f : {"events.log", "events.jsonl", "timeseries.csv", "scenario.resolved.yaml",
                          "summary.json"}) {
      EXPECT_TRUE(std::filesystem::exists(trial_dir / f)) << f;
      contents[run].push_back(ReadAll(trial_dir / f));
    }
    for (const char* f :
         {"tables.md", "tables.csv", "tables.tex", "summary.json", "comparison.md"}) {
      EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
      contents[run].push_back(ReadAll(dir / f));
    }
    // The resolved scenario loads again; the summaries carry the computed figures.
    EXPECT_EQ(LoadTrialSet((trial_dir / "scenario.resolved.yaml").string()).trials[0].snags.size(),
              2u);
    const auto trial_json = nlohmann::json::parse(ReadAll(trial_dir / "summary.json"));
    EXPECT_EQ(trial_json["escalated_snags"], 2);
    const auto run_json = nlohmann::json::parse(ReadAll(dir / "summary.json"));
    EXPECT_EQ(run_json["human_intervention"]["snags"], 3);
    EXPECT_TRUE(ReadAll(dir / "comparison.md")
                    .find("| human_intervention.snags | 3 | 75 | "
                          "exact | protocol | FAIL |") != std::string::npos);
    std::filesystem::remove_all(dir);
  }
  EXPECT_EQ(contents[0], contents[1]);
}

}  // namespace
}  // namespace rad::scenarios
