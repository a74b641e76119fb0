// The runner end to end through the `rad` program: a short set of three trials (human snag,
// autonomous recovery, pain) replayed with the simulator; the figures of the written
// summary.json are recomputed here, independently of the metrics code, from each trial's
// events.jsonl (read back into events by EventFromJson) and timeseries.csv, following the column
// definitions printed under the tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "rad/scenarios/event_json.h"
#include "rad_cli.h"

namespace rad::test {
namespace {

using nlohmann::json;

const std::string kSets = DataFile("e2e_human.yaml") + " " + DataFile("e2e_autonomous.yaml") + " " +
                          DataFile("e2e_pain.yaml");

struct Sample {
  double t, force;
};

// One snag episode as the column notes define it.
struct Episode {
  int index = -1;
  double start = 0, escalation = -1, end = -1;
  bool resolved = false, aborted = false, timed_out = false;
  double timeout_after = 0;
  int attempts = 0;
  double peak = 0;
};

// The figures of one trial, from its files.
struct Recomputed {
  std::vector<Episode> episodes;
  int attempts = 0, waypoints = 0, last_waypoint = -1, pain_prompts = 0, speed_prompts = 0;
  bool aborted = false;
  std::string status = "unfinished";
};

std::vector<Sample> ReadSamples(const fs::path& csv) {
  std::vector<Sample> out;
  std::istringstream in(ReadFile(csv));
  std::string line;
  std::getline(in, line);
  // Columns: time_s, fx_n, fy_n, fz_n, force_n, ...
  EXPECT_EQ(line.rfind("time_s,fx_n,fy_n,fz_n,force_n,", 0), 0u) << line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (cells.size() > 4) out.push_back({std::stod(cells[0]), std::stod(cells[4])});
  }
  return out;
}

Recomputed Recompute(const fs::path& trial_dir) {
  Recomputed r;
  const auto samples = ReadSamples(trial_dir / "timeseries.csv");
  const auto lines = ReadJsonl(trial_dir / "events.jsonl");
  auto open_episode = [&](int index) -> Episode* {
    for (auto& e : r.episodes) {
      if (e.index == index && !e.resolved && !e.aborted) return &e;
    }
    return nullptr;
  };
  for (const json& line : lines) {
    if (line["type"] == "chat") continue;
    const Event e = scenarios::EventFromJson(line);
    const double t = e.time_s;
    for (auto& ep : r.episodes) {  // every event inside an open episode samples its force
      if (!ep.resolved && !ep.aborted) ep.peak = std::max(ep.peak, e.force_n);
    }
    if (const auto* started = e.As<ev::SnagStarted>()) {
      Episode ep;
      ep.index = started->snag;
      ep.start = t;
      ep.peak = e.force_n;
      r.episodes.push_back(ep);
    } else if (const auto* escalated = e.As<ev::SnagEscalated>()) {
      if (Episode* ep = open_episode(escalated->snag)) ep->escalation = t;
    } else if (const auto* resolved = e.As<ev::SnagResolved>()) {
      if (Episode* ep = open_episode(resolved->snag)) {
        ep->resolved = true;
        ep->end = t;
        ep->peak = std::max(ep->peak, resolved->peak_force_n);
      }
    } else if (e.As<ev::RecoveryAttempt>() != nullptr) {
      ++r.attempts;
      for (auto& ep : r.episodes) {
        if (!ep.resolved && !ep.aborted) ++ep.attempts;
      }
    } else if (const auto* timeout = e.As<ev::RecoveryTimeout>()) {
      if (Episode* ep = open_episode(timeout->snag)) {
        ep->timed_out = true;
        ep->timeout_after = t - ep->escalation;
      }
    } else if (e.As<ev::AbortStarted>() != nullptr) {
      r.aborted = true;
      for (auto& ep : r.episodes) {
        if (!ep.resolved && !ep.aborted) {
          ep.aborted = true;
          ep.end = t;
        }
      }
    } else if (const auto* waypoint = e.As<ev::WaypointReached>()) {
      ++r.waypoints;
      r.last_waypoint = std::max(r.last_waypoint, waypoint->waypoint);
    } else if (const auto* prompt = e.As<ev::PromptRequested>()) {
      r.pain_prompts += prompt->prompt == PromptKind::kPainGentlerOrAbort ? 1 : 0;
      r.speed_prompts += prompt->prompt == PromptKind::kSpeedCheck ? 1 : 0;
    } else if (const auto* changed = e.As<ev::StateChanged>()) {
      if (changed->state == ControllerState::kCompleted) r.status = "completed";
      if (changed->state == ControllerState::kAborted) r.status = "aborted";
      if (changed->state == ControllerState::kEmergencyStopped) r.status = "emergency_stop";
    }
  }
  for (auto& ep : r.episodes) {  // the time series sees every logged tick
    const double until = ep.end >= 0 ? ep.end : std::numeric_limits<double>::infinity();
    for (const Sample& s : samples) {
      if (s.t >= ep.start && s.t <= until) ep.peak = std::max(ep.peak, s.force);
    }
  }
  return r;
}

// [min, max] of values, or [null, null].
struct MinMax {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  int n = 0;
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ++n;
  }
};

void ExpectRange(const json& j, const MinMax& m, double tol, const std::string& what) {
  ASSERT_TRUE(j.is_array() && j.size() == 2) << what << ": " << j.dump();
  if (m.n == 0) {
    EXPECT_TRUE(j[0].is_null() && j[1].is_null()) << what << ": " << j.dump();
    return;
  }
  ASSERT_TRUE(j[0].is_number() && j[1].is_number()) << what << ": " << j.dump();
  EXPECT_NEAR(j[0].get<double>(), m.lo, tol) << what;
  EXPECT_NEAR(j[1].get<double>(), m.hi, tol) << what;
}

constexpr double kForceTol = 2e-3;  // summary.json rounds to 1e-4 N
constexpr double kTimeTol = 1e-2;   // controller-reported durations vs. event-time differences [s]

void CheckFiles(const fs::path& out) {
  for (const char* f : {"tables.md", "tables.csv", "tables.tex", "summary.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  for (const char* t :
       {"e2e_human/human_snag", "e2e_autonomous/autonomous_snag", "e2e_pain/pain_abort"}) {
    for (const char* f : {"events.log", "events.jsonl", "timeseries.csv", "scenario.resolved.yaml",
                          "summary.json"}) {
      EXPECT_GT(fs::file_size(out / t / f), 0u) << t << "/" << f;
    }
  }
}

void CheckHuman(const fs::path& out) {
  const json s = ReadJson(out / "summary.json").at("e2e_human");
  const Recomputed r = Recompute(out / "e2e_human" / "human_snag");
  int potential = 0, escalated = 0, esc_resolved = 0;
  MinMax pot_force, pot_time, res_force, res_time, ab_force, ab_time;
  double recovery_sum = 0;
  for (const Episode& ep : r.episodes) {
    if (ep.escalation < 0) {
      ++potential;
      pot_force.Add(ep.peak);
      if (ep.resolved) pot_time.Add(ep.end - ep.start);
      continue;
    }
    ++escalated;
    if (ep.resolved) {
      ++esc_resolved;
      res_force.Add(ep.peak);
      res_time.Add(ep.end - ep.escalation);
      recovery_sum += ep.end - ep.escalation;
    } else if (ep.aborted) {
      ab_force.Add(ep.peak);
      ab_time.Add(ep.end - ep.escalation);
    }
  }
  EXPECT_EQ(s["trials"], 1);
  EXPECT_EQ(s["snags"], static_cast<int>(r.episodes.size()));
  EXPECT_EQ(s["potential_snags"], potential);
  EXPECT_EQ(s["escalated_snags"], escalated);
  EXPECT_EQ(s["escalated_resolved"], esc_resolved);
  EXPECT_EQ(s["aborts"], r.aborted ? 1 : 0);
  ExpectRange(s["potential_force_n"], pot_force, kForceTol, "potential_force_n");
  ExpectRange(s["potential_time_s"], pot_time, kTimeTol, "potential_time_s");
  ExpectRange(s["resolved_force_n"], res_force, kForceTol, "resolved_force_n");
  ExpectRange(s["resolved_time_s"], res_time, kTimeTol, "resolved_time_s");
  ExpectRange(s["aborted_force_n"], ab_force, kForceTol, "aborted_force_n");
  ExpectRange(s["aborted_time_s"], ab_time, kTimeTol, "aborted_time_s");
  if (esc_resolved > 0) {
    EXPECT_NEAR(s["mean_recovery_s"].get<double>(), recovery_sum / esc_resolved, kTimeTol);
  } else {
    EXPECT_TRUE(s["mean_recovery_s"].is_null());
  }
  // The protocol: a severe snag that the participant frees when asked, so the table is not empty.
  EXPECT_GE(escalated, 1) << "data/e2e_human.yaml schedules a severe snag";
  EXPECT_EQ(r.status, "completed");
}

void CheckAutonomous(const fs::path& out) {
  const json s = ReadJson(out / "summary.json").at("e2e_autonomous");
  const Recomputed r = Recompute(out / "e2e_autonomous" / "autonomous_snag");
  int pot_resolved = 0, escalated = 0, esc_resolved = 0, res_attempts = 0, timeouts = 0,
      to_attempts = 0;
  MinMax pot_force, pot_time, res_force, res_time, to_force, to_time;
  for (const Episode& ep : r.episodes) {
    if (ep.escalation < 0) {
      pot_force.Add(ep.peak);
      if (ep.resolved) {
        ++pot_resolved;
        pot_time.Add(ep.end - ep.start);
      }
      continue;
    }
    ++escalated;
    if (ep.resolved) {
      ++esc_resolved;
      res_attempts += ep.attempts;
      res_force.Add(ep.peak);
      res_time.Add(ep.end - ep.escalation);
    }
    if (ep.timed_out) {
      ++timeouts;
      to_attempts += ep.attempts;
      to_force.Add(ep.peak);
      to_time.Add(ep.timeout_after);
    }
  }
  EXPECT_EQ(s["trials"], 1);
  EXPECT_EQ(s["snags"], static_cast<int>(r.episodes.size()));
  EXPECT_EQ(s["potential_resolved"], pot_resolved);
  EXPECT_EQ(s["escalated_snags"], escalated);
  EXPECT_EQ(s["attempts"], r.attempts);
  EXPECT_EQ(s["escalated_resolved"], esc_resolved);
  EXPECT_EQ(s["resolved_attempts"], res_attempts);
  EXPECT_EQ(s["timeouts"], timeouts);
  EXPECT_EQ(s["timeout_attempts"], to_attempts);
  ExpectRange(s["potential_force_n"], pot_force, kForceTol, "potential_force_n");
  ExpectRange(s["potential_time_s"], pot_time, kTimeTol, "potential_time_s");
  ExpectRange(s["resolved_force_n"], res_force, kForceTol, "resolved_force_n");
  ExpectRange(s["resolved_time_s"], res_time, kTimeTol, "resolved_time_s");
  ExpectRange(s["timeout_force_n"], to_force, kForceTol, "timeout_force_n");
  ExpectRange(s["timeout_time_s"], to_time, kTimeTol, "timeout_time_s");
  EXPECT_GE(r.attempts, 1) << "data/e2e_autonomous.yaml schedules a snag a retraction frees";
}

void CheckPain(const fs::path& out) {
  const json s = ReadJson(out / "summary.json").at("e2e_pain");
  const Recomputed r = Recompute(out / "e2e_pain" / "pain_abort");
  ASSERT_EQ(s["trials"].size(), 1u) << s.dump();
  const json& t = s["trials"][0];
  static const char* const kNames[] = {"HAND", "LWRS", "LELB", "LSHO"};
  EXPECT_EQ(t["trajectory_hri_pauses"], r.waypoints);
  EXPECT_EQ(t["pain_hri_pauses"], r.pain_prompts);
  EXPECT_EQ(t["speed_check_hri_pauses"], r.speed_prompts);
  EXPECT_EQ(t["waypoint_reached"], r.last_waypoint >= 0 ? kNames[r.last_waypoint] : "none");
  EXPECT_EQ(t["status"], r.status);
  // The protocol: pain on the forearm, one gentler step, then the participant aborts.
  EXPECT_GE(r.pain_prompts, 1);
  EXPECT_GE(r.speed_prompts, 1);
  EXPECT_EQ(r.status, "aborted");
}

void CheckTables(const fs::path& out) {
  const std::string md = ReadFile(out / "tables.md");
  const json s = ReadJson(out / "summary.json");
  // Table 4's "All" row: trials, snags, potential, escalated, aborts of the human set.
  const json& h = s["e2e_human"];
  std::string row = "| All |";
  for (const char* k : {"trials", "snags", "potential_snags", "escalated_snags", "aborts"}) {
    row.append(" ").append(std::to_string(h[k].get<int>())).append(" |");
  }
  EXPECT_NE(md.find(row), std::string::npos) << "no row starting " << row << " in\n" << md;
}

// One replay (two threads) checked every way: each ctest process would otherwise replay again.
TEST(EndToEnd, TableFiguresAreTheLoggedOnes) {
  const fs::path out = Scratch("e2e_run");
  const CommandResult r = RunRad("run " + kSets + " --out '" + out.string() + "' --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("e2e_human: 1 trials"), std::string::npos) << r.output;
  {
    SCOPED_TRACE("files");
    CheckFiles(out);
  }
  {
    SCOPED_TRACE("human intervention table");
    CheckHuman(out);
  }
  {
    SCOPED_TRACE("autonomous recovery table");
    CheckAutonomous(out);
  }
  {
    SCOPED_TRACE("pain table");
    CheckPain(out);
  }
  {
    SCOPED_TRACE("tables.md");
    CheckTables(out);
  }
}

}  // namespace
}  // namespace rad::test
