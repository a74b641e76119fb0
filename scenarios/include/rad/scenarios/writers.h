// Result files of a run: per trial events.log, events.jsonl, timeseries.csv, summary.json; per
// run tables.md/.csv/.tex, summary.json and comparison.md. Formatting is separate from writing,
// so tests check the text; every file is written whole to a temporary name, then renamed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rad/controller/event_text.h"
#include "rad/controller/events.h"
#include "rad/scenarios/metrics.h"
#include "rad/scenarios/scenario.h"
#include "rad/scenarios/verify.h"

namespace rad::scenarios {

// Writes `content` to `path` through `path`.tmp and a rename, creating parent folders; readers
// never see half a file. @throws std::runtime_error naming the path.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& content);
// The whole file at `path`. @throws std::runtime_error naming the path when it cannot be read.
std::string ReadFileText(const std::filesystem::path& path);

// `v` with `decimals` digits after the point, as every table prints figures; "-" when not finite.
std::string FormatFixed(double v, int decimals);

// A line of the conversation, for the logs.
struct ChatLine {
  double time_s = 0.0;  // [s]
  std::string speaker;  // "robot" or "participant"
  std::string text;
  std::string felt =
      {};  // a report the comfort model raised: what hurt ("forearm 23.4 N over 20 N")
};

// One readable line per event (and per chat line), in time order.
std::string FormatEventsLog(const std::vector<Event>& events, const std::vector<ChatLine>& chat,
                            const EventTextContext& context = {});
// One JSON object per line: events decoded, chat lines as type "chat".
std::string FormatEventsJsonl(const std::vector<Event>& events, const std::vector<ChatLine>& chat,
                              const EventTextContext& context = {});
// Header with units; one snag tension column per scheduled snag (`num_snags`).
std::string FormatTimeseriesCsv(const std::vector<TimeSample>& samples, int num_snags);

// A table with the paper's rows and columns and a note defining every column.
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string note;
};
// Tables 2 (when `first_snag.found`), 4, 5, 6 and 7 for the sets present in `sets`.
std::vector<Table> BuildTables(const std::vector<SetSummary>& sets,
                               const FirstSnagEvents& first_snag);
std::string FormatTablesMarkdown(const std::vector<Table>& tables);
std::string FormatTablesCsv(const std::vector<Table>& tables);
std::string FormatTablesTex(const std::vector<Table>& tables);

// summary.json of a run: one key per set (its name), laid out as its table kind.
nlohmann::json RunSummaryJson(const std::vector<SetSummary>& sets);
// Everything compared with the reference: the run summary plus `first_snag` (Table 2 intervals).
nlohmann::json FiguresJson(const std::vector<SetSummary>& sets, const FirstSnagEvents& first_snag);

// One figure beside the paper's.
struct ComparisonRow {
  std::string figure;  // e.g. human_intervention.snags, pain.trials[2].status
  std::string ours;
  std::string paper;
  std::string rule;    // "exact" or "band [lo, hi]"
  std::string origin;  // "protocol" (the scenario fixes it) or "measured" (the simulation does)
  bool pass = false;
};
// Compares every figure of `reference` (results/reference/paper.yaml) whose top-level table is
// present in `figures`; a figure missing from `figures` fails. @throws ConfigError for a
// malformed reference, naming `reference_file`.
std::vector<ComparisonRow> Compare(const nlohmann::json& figures, const YAML::Node& reference,
                                   const std::string& reference_file);
std::string FormatComparison(const std::vector<ComparisonRow>& rows);
// "51 of 59 figures within the rule (protocol 30 of 33, measured 21 of 26)".
std::string ComparisonTally(const std::vector<ComparisonRow>& rows);
bool AllPass(const std::vector<ComparisonRow>& rows);

// What a replay of one trial logged, as the runner hands it over.
struct TrialRecord {
  std::vector<Event> events;        // in time order
  std::vector<ChatLine> chat;       // in time order
  std::vector<TimeSample> samples;  // in time order
};

// Writes DIR/SET/TRIAL/{events.log, events.jsonl, timeseries.csv, scenario.resolved.yaml,
// summary.json} and returns the trial's figures. With `properties`, also checks the logs just
// written against them (rad/scenarios/verify.h), writes verification.json, adds each property's
// violations to summary.json (`property_violations`) and fills `verdict`; `online` says the
// trial ran with the same properties monitored in its tick.
TrialSummary WriteTrialOutputs(const std::filesystem::path& dir, const TrialSet& set,
                               const TrialSpec& trial, const TrialRecord& record,
                               const verification::PropertySet* properties = nullptr,
                               bool online = false, TrialVerdict* verdict = nullptr);

// Writes DIR/{tables.md, tables.csv, tables.tex, summary.json} and, when `reference_path` is not
// empty, DIR/comparison.md. Returns the comparison rows (empty without a reference). Figures of
// the tables named in `unscripted` (sets with no injected snag and no scheduled pain report,
// and `first_snag` for Table 2 when its set is one) are all `measured`: nothing in the protocol
// fixes them. @throws ConfigError for a malformed reference.
std::vector<ComparisonRow> WriteRunOutputs(const std::filesystem::path& dir,
                                           const std::vector<SetSummary>& sets,
                                           const FirstSnagEvents& first_snag,
                                           const std::string& reference_path,
                                           const std::vector<std::string>& unscripted = {});

}  // namespace rad::scenarios
