// Studies: many randomized trials comparing arms (snag strategies, controller settings) on the
// same sampled participants and hazards. A study file (scenarios/studies/*.yaml, schema in
// scenarios/README.md "Studies") is read strictly; each arm becomes a trial set whose trial i
// meets the participant and snags sampled from (study seed, i), identical in every arm (common
// random numbers), so arms are compared trial by trial.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "rad/scenarios/scenario.h"

namespace rad::scenarios {

// How one factor of a trial is drawn.
struct Distribution {
  enum class Kind : std::uint8_t {
    kFixed,       // a number: always it
    kUniform,     // {uniform: [lo, hi]}
    kNormal,      // {normal: {mean, sd, min, max}}: clamped to [min, max]
    kUniformInt,  // {uniform_int: [lo, hi]}: an integer, both ends included
    kChoice,      // {choice: {name: weight, ...}} or a word: one of the names
  };
  Kind kind = Kind::kFixed;
  double a = 0.0;  // fixed value, lo, or mean
  double b = 0.0;  // hi or sd
  double min = -1e300;
  double max = 1e300;
  std::vector<std::pair<std::string, double>> choices;  // weights summing to 1
  // A number (kChoice: its name read as a number). Draws the same count of variates per call for
  // every kind, so one factor never shifts the stream of the next.
  [[nodiscard]] double Sample(std::mt19937_64& rng) const;
  // A name (kChoice), or the sampled number written shortest.
  [[nodiscard]] std::string SampleName(std::mt19937_64& rng) const;
};

struct StudyArm {
  std::string name;  // [A-Za-z0-9_-]: the arm's folder and set name
  StrategyMode mode = StrategyMode::kHuman;
  YAML::Node controller;  // overrides over the study's controller
};

struct StudySpec {
  std::string name;
  std::string description;
  std::string file;
  std::uint64_t seed = 1;
  int trials_per_arm = 10;
  double time_limit_s = 200.0;                      // [s]
  YAML::Node controller;                            // for every arm
  YAML::Node sim;                                   // simulator overrides for every arm
  std::map<std::string, Distribution> participant;  // participant keys
  Distribution snags_per_trial;                     // count of snags
  std::map<std::string, Distribution> snag;         // snag keys, and path_fraction
  std::vector<StudyArm> arms;
};

// @throws ConfigError at file:line:column for a malformed study (unknown keys, bad
// distributions, weights that do not sum to a positive number, unknown arms' modes).
StudySpec LoadStudy(const std::string& path);
StudySpec ParseStudy(const YAML::Node& root, const std::string& file);

// One trial set per arm, in the study's order; trial i of every arm has the same id, seed,
// participant and snags. Only trials [first, first + count) (count < 0: to the last), so a long
// study plans and runs a chunk at a time in flat memory; trial i is the same in any chunk.
// @throws ConfigError (an arm's controller override rejected).
std::vector<TrialSet> StudySets(const StudySpec& spec, int first = 0, int count = -1);

// The id of trial `index` (0-based) in every arm's folder: t0001, t0002, ...
std::string StudyTrialId(int index);

// What the participant and hazards of trial `index` are (the factors drawn), for the
// sensitivity view: factor name -> value (numbers; names as their index in the choice list).
std::map<std::string, double> StudyFactors(const StudySpec& spec, int index);

// Whether the trial folder DIR/ARM/TRIAL holds a finished trial (its last file is written).
bool TrialFinished(const std::filesystem::path& trial_dir);

// --- The answer -------------------------------------------------------------------------

struct Interval {
  double estimate = 0.0;
  double lo = 0.0;  // 95 % percentile bootstrap interval
  double hi = 0.0;
};

// The mean of `x` and its 95 % percentile bootstrap interval over `resamples` resamples drawn
// with `seed`. Paired differences: pass the per-trial differences. @pre `x` not empty.
Interval BootstrapMean(const std::vector<double>& x, int resamples, std::uint64_t seed);

// study.json and report.md from the finished trials under `dir` (every arm's trials in order):
// per arm completion and abort rates, emergency stops, the force on the person (median, p95,
// max), time above the region limits, snags, resolution time, prompts, task time, property
// violations; paired differences with the first arm with bootstrap intervals; the Pareto front;
// the factors' rank correlations with the outcome. @throws std::runtime_error naming a trial
// whose summary is missing or unreadable.
nlohmann::ordered_json StudyResults(const StudySpec& spec, const std::filesystem::path& dir);
std::string FormatStudyReport(const StudySpec& spec, const nlohmann::ordered_json& results);

}  // namespace rad::scenarios
