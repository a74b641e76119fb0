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
  };
  double time_s = 0.0;  // when it happens (a message: when it is sent, typing done) [s]
  Kind kind = Kind::kSay;
  std::string situation;  // phrase key for kSay (start, snag_assist, ...)
  std::string text;       // what is typed, typos included
  int snag = -1;          // scheduled snag index for kFreeSnag, -1 otherwise
};

// Deterministic for a given trial (its seed) and input sequence.
class SimulatedParticipant {
 public:
  // A pain report typed in advance is sent this long after its trigger [s].
  static constexpr double kPainSendDelayS = 0.1;

  explicit SimulatedParticipant(const TrialSpec& trial);

  // Asks for dressing at `time_s` (after the reaction delay and typing).
  void Start(double time_s);
  // One controller event, in time order.
  void OnEvent(const Event& e);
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
  void Say(double at_s, const std::string& situation, bool after_reaction);
  void DropReplies();
  int SnagForPrompt();
  void OnPrompt(double t, PromptKind kind);
  void ReplyToPainPrompt(double t);
  double Uniform();  // [0, 1), from the trial's seed

  TrialSpec trial_;
  std::uint64_t rng_state_;
  std::vector<ParticipantAction> pending_;
  std::vector<bool> snag_handled_;
  std::vector<bool> handed_over_;  // snags the participant has handed over to the robot
  std::vector<bool> pain_done_;
  int holding_snag_ = -1;
  int last_holding_snag_ = -1;  // the last snag reported holding, -1 none yet
  int current_snag_ = -1;       // scheduled snag being dealt with
  int current_pain_ = -1;       // pain report whose replies are running
  int gentler_left_ = 0;
  bool finished_ = false;
  bool estop_pressed_ = false;
  double above_since_s_ = -1.0;
  double last_progress_ = 0.0;
  std::array<double, 3> segment_lengths_m_{1.0, 1.0, 1.0};
};

}  // namespace rad::scenarios
