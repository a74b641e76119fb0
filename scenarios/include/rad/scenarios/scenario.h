// Scenario files: a trial set (shared settings + trials) read strictly from YAML, validated, and
// written back resolved (every default filled in) next to every result. The schema is documented
// in scenarios/README.md.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "rad/common/body_regions.h"
#include "rad/common/field_table.h"
#include "rad/controller/controller_config.h"
#include "rad/controller/waypoints.h"

namespace rad::scenarios {

// Which strategy a trial runs. One table (scenario.cc) maps each mode onto the controller's
// `snag.strategy` (a name from the snag-strategy registry) and `pain.enabled`.
enum class StrategyMode : std::uint8_t { kHuman, kAutonomous, kHybrid, kPain, kBaseline };
std::string_view ToString(StrategyMode m);
const char* SnagStrategyFor(StrategyMode m);
bool PainEnabledFor(StrategyMode m);
// The mode's snag strategy may prompt the person (the registry's `asks_person`).
bool AsksAboutSnags(StrategyMode m);

enum class SnagKind : std::uint8_t {
  kFabricCaught,  // the sleeve is caught on something: a spring between the fabric and an anchor
  kDirectForce,   // a force applied straight to the end effector (a push or a pull)
};
// What the fabric is caught on: a robot link (link 4; its pull shows in the robot's wrench
// estimate), the person's limb under that part of the path, or something fixed beside the
// person (the chair, the robot's stand), so that the tension builds with the gripper's travel.
enum class SnagAnchor : std::uint8_t { kRobot, kLimb, kWorld };
enum class ReleaseRule : std::uint8_t {
  kPerson,   // the participant frees it (after answering "assist", or on their own without prompts)
  kRetract,  // a retraction frees it (distance or probability per attempt)
  kNever,    // nothing frees it
};
// What the participant chooses when the robot asks about this snag.
enum class SnagResponse : std::uint8_t {
  kAssist,                // help, free the fabric after the fixing time, say it is fixed
  kAbort,                 // ask to abort straight away
  kAssistThenAbort,       // help, fail for give_up_after_s, say so, then ask to abort
  kAssistThenAutonomous,  // help, fail for give_up_after_s, say so, then hand over to the robot
};
std::string_view ToString(SnagKind k);
std::string_view ToString(SnagAnchor a);
std::string_view ToString(ReleaseRule r);
std::string_view ToString(SnagResponse r);

// Waypoint names (HAND, LWRS, LELB, LSHO) and WaypointIndex: rad/controller/waypoints.h.

// Where along the dressing path something happens: either a fraction of the whole path from the
// hand alignment point (0) to the shoulder (1), or a fraction of the segment ending at a waypoint,
// or (snags only) a distance of travel after the snag before it let go.
struct PathLocation {
  double path_fraction = -1.0;     // [0, 1], or -1 when `segment` is used
  int segment = -1;                // 1 LWRS, 2 LELB, 3 LSHO (segment ending there), or -1
  double segment_fraction = 0.5;   // [0, 1] along that segment
  double after_previous_m = -1.0;  // >= 0: forward travel after the previous snag let go [m]
  [[nodiscard]] bool Relative() const { return after_previous_m >= 0.0; }
  // A single number in [0, 1] for ordering: segments count as thirds of the path (a relative
  // location has none: -1).
  [[nodiscard]] double Ordinal() const;
  // Share of the path length [0, 1] given the lengths of the segments ending at LWRS, LELB and
  // LSHO [m] (a simulator's hand-to-shoulder progress is measured this way).
  // @pre the lengths are >= 0 and not all zero.
  [[nodiscard]] double PathShare(const std::array<double, 3>& segment_lengths_m) const;
};

struct SnagSpec {
  PathLocation where;
  SnagKind kind = SnagKind::kFabricCaught;
  SnagAnchor anchor = SnagAnchor::kWorld;
  double stiffness_n_per_m = 400.0;  // fabric_caught: spring once the slack is taken up [N/m]
  double slack_m = 0.01;             // fabric_caught: free travel before it pulls [m]
  double breakaway_n = 0.0;          // the fabric slips free at this tension; 0 never [N]
  double force_n = 0.0;              // direct_force: peak force [N]
  double duration_s = 0.0;           // direct_force: how long it is applied [s]
  ReleaseRule release = ReleaseRule::kPerson;
  double retract_distance_m = 0.0;   // retract: freed by a retraction at least this long [m]
  double release_probability = 0.0;  // retract: chance each attempt frees it [0, 1]
  SnagResponse response = SnagResponse::kAssist;
  double fixing_time_s = -1.0;    // freeing takes this long; -1 the participant's [s]
  double give_up_after_s = 30.0;  // assist_then_*: tries this long before giving up [s]
};

// A pain report: the participant says it hurts, then asks for gentler motion some number of times.
enum class PainFinally : std::uint8_t {
  kSpeedOk,      // after the gentler requests, confirm the speed is fine
  kAbort,        // after them, ask to abort
  kUntilMinimum  // keep asking for gentler motion until the robot cannot go slower
};
std::string_view ToString(PainFinally f);
struct PainSpec {
  PathLocation where;        // reported when the path reaches this point...
  int at_waypoint = -1;      // ...or during the pause at this waypoint (1..3), -1 when unused
  int gentler_requests = 1;  // "more gentle" replies after the report [count]
  PainFinally finally = PainFinally::kSpeedOk;
};

// How much the participant tolerates on each body region before it hurts [N]. The defaults are
// ISO/TS 15066's quasi-static limits (rad/common/body_regions.h), which come from pain-onset
// studies; a sensitive person's profile sets lower ones.
struct RegionTolerances {
  double hand = 140.0;
  double forearm = 160.0;
  double elbow = 150.0;
  double upper_arm = 150.0;
  double shoulder_torso = 140.0;
  // In kBodyRegions' order [N].
  [[nodiscard]] RegionForces AsArray() const {
    return {hand, forearm, elbow, upper_arm, shoulder_torso};
  }
};

// The comfort model: pain reports that arise from what the participant feels rather than from
// a schedule. Discomfort is any of: a region's force above its tolerance, the sleeve sliding
// along the arm faster than the comfortable speed while it touches the arm, a joint of the arm
// pushed further than max_push_rad from the angle the person holds (their posture). Felt
// for dwell_s (gaps up to 0.1 s bridged), it is typed as a pain report through the chatbot.
struct ComfortSpec {
  bool enabled = false;
  RegionTolerances tolerance_n;
  double dwell_s = 0.5;                // discomfort this long before it is reported [s]
  double comfortable_speed_mps = 0.0;  // the sleeve sliding faster hurts; 0 any speed [m/s]
  double max_push_rad = 0.0;           // a joint pushed further hurts; 0 no limit [rad]
};

struct ParticipantSpec {
  std::string posture = "neutral";      // a posture name known to the person model
  std::string arm_motion = "still";     // still | sway | drift (the sim interprets it)
  double arm_motion_amplitude_m = 0.0;  // [m]
  double force_tolerance_n = 40.0;      // baseline: the force above which it becomes too much [N]
  double tolerance_time_s = 1.0;        // ...for this long before pressing the e-stop [s]
  double reaction_delay_s = 2.0;        // from a prompt to starting to type [s]
  double typing_speed_cps = 6.0;        // characters per second [1/s]
  double typo_probability = 0.0;        // per word, a letter swapped [0, 1]
  double fixing_time_s = 3.0;           // freeing a snag by hand [s]
  // Freeing fabric the arm itself holds: how far the caught part is straightened from the
  // posture toward the relaxed (neutral) one [fraction, 0-1].
  double freeing_fraction = 0.5;
  double pose_error_m = 0.0;  // the pose camera's constant error for this person, any direction [m]
  std::string pose_error_toward = "random";  // its direction: random (from the seed) | thumb
  ComfortSpec comfort;  // pain reports from what is felt (off: only scheduled ones)
};

// Situation keys for phrases; each has one or more alternatives.
const std::vector<std::string>& PhraseKeys();
using Phrases = std::map<std::string, std::vector<std::string>>;

// A phrase alternative "audio:FILE" is a recording (a 16 kHz mono WAV, FILE relative to the
// scenario file) the participant says instead of typing: after the reaction delay, with no
// typing time and no typos; the replay transcribes it (runner::RunOptions::listen) and hands
// the chatbot what was heard.
inline constexpr std::string_view kAudioPhrasePrefix = "audio:";
[[nodiscard]] bool IsAudioPhrase(std::string_view phrase);
// The recording's path: FILE as given when absolute, else beside `scenario_file`.
[[nodiscard]] std::string AudioPhrasePath(std::string_view phrase,
                                          const std::string& scenario_file);

// A fault injected into a trial, for robustness checks (not part of the paper's protocol).
enum class FaultKind : std::uint8_t {
  kForceNan,       // the force reading is NaN
  kForceInf,       // the force reading is +Inf
  kForceStuck,     // the force reading freezes at its value when the fault starts
  kForceDropout,   // the force reading is zero
  kForceBiasStep,  // `value` N added to the force reading along z
  kPoseLoss,       // the camera loses the person
  kPoseJump,       // every keypoint jumps by `value` m along y
  kChatSilence,    // the participant says nothing
  kEmergencyStop,  // the participant presses the emergency stop at `at_s`
};
std::string_view ToString(FaultKind k);

struct FaultSpec {
  FaultKind kind = FaultKind::kForceNan;
  double at_s = 0.0;        // trial time when it starts [s]
  double duration_s = 1.0;  // how long it lasts; <= 0: to the end of the trial [s]
  double value = 0.0;       // kForceBiasStep [N], kPoseJump [m]
  [[nodiscard]] bool ActiveAt(double t) const {
    return t >= at_s && (duration_s <= 0.0 || t < at_s + duration_s);
  }
};

// The keys of each section: parsing, the resolved YAML and scenarios/README.md's key tables.
const FieldTable<PathLocation>& LocationFields();        // a snag's or pain report's `at`
const FieldTable<ParticipantSpec>& ParticipantFields();  // `participant`
const FieldTable<ComfortSpec>& ComfortFields();          // `participant.comfort`
const FieldTable<SnagSpec>& SnagFields();                // a snag, besides `at`
const FieldTable<PainSpec>& PainFields();                // a pain report
const FieldTable<FaultSpec>& FaultFields();              // a fault
const FieldTable<Phrases>& PhraseFields();               // `phrases`
// The phrases of a set without `defaults.phrases`: one alternative per key.
Phrases DefaultPhrases();

struct TrialSpec {
  std::string id;  // [A-Za-z0-9_-], unique within the set (used as a folder name)
  StrategyMode mode = StrategyMode::kHuman;
  std::uint64_t seed = 0;
  double time_limit_s = 600.0;  // the trial is cut off after this much simulated time [s]
  ParticipantSpec participant;
  std::vector<SnagSpec> snags;  // ordered along the path
  std::vector<PainSpec> pain;
  std::vector<FaultSpec> faults;  // injected faults (robustness runs only)
  Phrases phrases;                // every key, defaults folded in
  ControllerConfig controller;    // the set's controller with this mode's strategy applied
  std::string source_file;        // where the trial was read from
  int source_line = 0;            // 1-based line of the trial entry
};

// A trial's own keys (its snags from the built-in snag defaults; a set's `defaults.snag` applies
// when a file is parsed).
const FieldTable<TrialSpec>& TrialFields();

struct TrialSet {
  std::string name;  // e.g. human_intervention
  std::string description;
  YAML::Node controller_yaml;  // as written in the file (for the record)
  YAML::Node sim;              // simulator settings, kept opaque for the simulator
  std::vector<TrialSpec> trials;
  std::string source_file;
};

// Loads and validates a trial set. @throws ConfigError naming file:line:column.
TrialSet LoadTrialSet(const std::string& path);
// Same, from text; `source_name` stands for the file in messages. @throws ConfigError.
TrialSet ParseTrialSet(const std::string& text, const std::string& source_name);
TrialSet ParseTrialSet(const YAML::Node& root, const std::string& source_name);

// The resolved form of a set (every default filled in, one entry per trial), loadable again.
YAML::Node ToYaml(const TrialSet& set);
// One trial as a set of its own: what goes into scenario.resolved.yaml.
YAML::Node ResolvedTrialYaml(const TrialSet& set, const TrialSpec& trial);
std::string EmitYaml(const YAML::Node& node);

}  // namespace rad::scenarios
