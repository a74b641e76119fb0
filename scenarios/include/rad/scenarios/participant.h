// The simulated participant's decisions, without a simulator: given the controller's events, the
// path progress and the measured force, it decides what to type and when (after a reaction delay
// and the typing time, with optional seeded typos), when to free a snag by hand, and, in the
// baseline, when to press the emergency stop. It produces text, never Requests: the chatbot turns
// the text into requests, so language understanding is part of every replay.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rad/controller/events.h"
#include "rad/scenarios/scenario.h"

namespace rad::scenarios {

struct ParticipantAction {
  enum class Kind : std::uint8_t {
    kSay,                 // send `text` to the chatbot
    kFreeSnag,            // the participant's hands free scheduled snag `snag`
    kPressEmergencyStop,  // the participant presses the e-stop
    kMoveArm,             // frees fabric caught on `region` by straightening toward relaxed
  };
  double time_s = 0.0;  // when it happens (a message: when it is sent, typing done) [s]
  Kind kind = Kind::kSay;
  std::string situation;    // phrase key for kSay (start, snag_assist, ...)
  std::string text;         // what is typed, typos included
  std::string cause;        // a pain report the comfort model raised: what hurt, with figures
  int snag = -1;            // scheduled snag index for kFreeSnag, -1 otherwise
  int region = -1;          // kMoveArm: the body region holding the fabric (kBodyRegions' index)
  double fraction = 0.0;    // kMoveArm: of the way from the posture toward the neutral one [0, 1]
  double duration_s = 0.0;  // kMoveArm: how long the move takes [s]
};

// What the participant feels in one control period, for the comfort model (ComfortSpec).
struct Feeling {
  double time_s = 0.0;            // [s]
  RegionForces force_n{};         // on each body region, kBodyRegions' order [N]
  double sleeve_speed_mps = 0.0;  // how fast the sleeve slides over the skin [m/s]
  double push_rad = 0.0;          // how far the arm is pushed from the angles it holds [rad]
};

// Deterministic for a given trial (its seed) and input sequence.
class SimulatedParticipant {
 public:
  // A pain report typed in advance is sent this long after its trigger [s].
  static constexpr double kPainSendDelayS = 0.1;
  // The felt force at which the sleeve touches the arm, for the comfortable speed [N].
  static constexpr double kTouchN = 1.0;
  // Discomfort gaps up to this long do not break a dwell (a contact flickering) [s].
  static constexpr double kFeltGapS = 0.1;
  // Asked about fabric caught with no scheduled snag behind it, the participant tries to free it
  // by moving this many times; asked again after that, they ask to abort.
  static constexpr int kFreeingTries = 2;

  explicit SimulatedParticipant(const TrialSpec& trial);

  // Asks for dressing at `time_s` (after the reaction delay and typing).
  void Start(double time_s);
  // One controller event, in time order.
  void OnEvent(const Event& e);
  // Asked about a snag when no scheduled one holds or held (the fabric caught on the arm by
  // itself), the participant helps by moving: the part that feels the most force is straightened
  // part of the way toward the relaxed posture (participant.freeing_fraction, over
  // fixing_time_s), then they say it is fixed, whether or not it is; after kFreeingTries such
  // tries they ask to abort.
  // The scheduled snag holding the fabric from `time_s` on (from the world), -1 none. Prompts
  // about a snag are answered for this one; when none holds, for the one that held last (it
  // slipped free as the prompt came); before any report, for the next severe snag not yet
  // handled. In modes that never ask (autonomous, baseline) a snag with release: person is
  // freed by the participant's own hands fixing_time_s after it starts holding.
  void SetHoldingSnag(double time_s, int scheduled_index);
  // Lengths of the segments ending at LWRS, LELB and LSHO [m], so that pain reports placed on a
  // segment meet the progress reported below; equal thirds until set.
  void SetSegmentLengths(const std::array<double, 3>& lengths_m) { segment_lengths_m_ = lengths_m; }
  // Path progress as a share of the path length [0, 1] (PathLocation::PathShare's scale).
  void OnProgress(double time_s, double path_share);
  // The force the participant feels: on their arm, summed over the regions, not the robot's
  // estimate (a snag that does not touch the arm is not felt) [N]; drives the baseline emergency
  // stop.
  void OnForce(double time_s, double force_n);
  // The comfort model (participant.comfort, when enabled): discomfort felt for dwell_s, gaps up
  // to kFeltGapS bridged, is typed as a pain report. The person asks for gentler motion when
  // prompted; at the speed check they say it is fine unless it still hurts while the robot holds. A
  // new report needs a new dwell after that exchange. Ignored while a scheduled report's exchange
  // runs.
  void OnFeel(const Feeling& f);
  // What the participant feels as discomfort now: empty when nothing, else the cause in words
  // with figures ("forearm 23.4 N over 20 N").
  [[nodiscard]] std::string Discomfort(const Feeling& f) const;

  // Removes and returns every action due at or before `time_s`, in time order.
  std::vector<ParticipantAction> Poll(double time_s);
  // Everything scheduled and not yet polled (for tests and logs).
  [[nodiscard]] const std::vector<ParticipantAction>& pending() const { return pending_; }
  [[nodiscard]] bool emergency_stop_pressed() const { return estop_pressed_; }

  // The text a phrase becomes when typed: one alternative picked and typos applied.
  std::string Type(const std::string& situation);

 private:
  enum class SnagPlan : std::uint8_t { kNone, kAssisting, kGivingUp };

  void Schedule(ParticipantAction a);
  // Schedules the phrase and returns when it is sent [s].
  double Say(double at_s, const std::string& situation, bool after_reaction);
  void DropReplies();
  int SnagForPrompt();
  void OnPrompt(double t, PromptKind kind);
  void ReplyToPainPrompt(double t, PromptKind kind);
  double Uniform();  // [0, 1), from the trial's seed

  TrialSpec trial_;
  std::uint64_t rng_state_;
  std::vector<ParticipantAction> pending_;
  std::vector<bool> snag_handled_;
  std::vector<bool> handed_over_;  // snags the participant has handed over to the robot
  std::vector<bool> pain_done_;
  int holding_snag_ = -1;
  int last_holding_snag_ = -1;          // the last snag reported holding, -1 none yet
  int current_snag_ = -1;               // scheduled snag being dealt with
  int current_pain_ = -1;               // pain report whose replies are running, kFeltPain, -1 none
  static constexpr int kFeltPain = -2;  // current_pain_: a report the comfort model raised
  double uncomfortable_since_s_ = -1.0;  // start of the discomfort felt now, -1 none [s]
  double last_hurt_s_ = -1.0;            // the last period with discomfort, -1 none [s]
  double felt_quiet_until_s_ = -1.0;     // no felt report before this (a reply is on its way) [s]
  bool hurts_now_ = false;               // discomfort in the last Feeling
  RegionForces last_felt_n_{};           // the last Feeling's forces [N]
  int caught_region_ = -1;  // where the fabric held when last asked (largest felt force), -1
  int freeing_tries_ = 0;   // kMoveArm attempts for fabric no scheduled snag holds
  int gentler_left_ = 0;
  bool finished_ = false;
  bool estop_pressed_ = false;
  double above_since_s_ = -1.0;
  double last_progress_ = 0.0;
  std::array<double, 3> segment_lengths_m_{1.0, 1.0, 1.0};
};

}  // namespace rad::scenarios
