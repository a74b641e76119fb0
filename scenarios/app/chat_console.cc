#include "chat_console.h"

#include <cstdio>
#include <iostream>

#include "rad/controller/event_text.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/sim/sim_backend.h"

namespace rad::app {

// The session used without --scenario: a light snag on the forearm that slips free, and one at
// the elbow that the person frees by hand when asked.
const char* const kChatSession = R"(set: chat
description: "An interactive session: a light snag on the forearm, a severe one near the elbow"
defaults:
  mode: human
  time_limit_s: 1800
  phrases:
    start: "could you help me with my jacket"
    garment_ready: "it's in"
    snag_assist: "I'll free it"
    snag_fixed: "done, carry on"
trials:
  - id: session
    seed: 1
    snags:
      - {at: {path_fraction: 0.2}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 350, slack_m: 0.01, breakaway_n: 20.0}
      - {at: {path_fraction: 0.52}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 4}
)";

// True while the robot waits for the person (a script's next line goes in then).
scenarios::TrialSet SessionSet(const std::string& file, const std::string& builtin_name) {
  return file.empty() ? scenarios::ParseTrialSet(kChatSession, builtin_name)
                      : scenarios::LoadTrialSet(file);
}

std::optional<scenarios::TrialSpec> PickTrial(const scenarios::TrialSet& set, const std::string& id,
                                              const std::string& posture) {
  const scenarios::TrialSpec* chosen = set.trials.empty() ? nullptr : &set.trials.front();
  if (!id.empty()) {
    chosen = nullptr;
    for (const auto& t : set.trials) {
      if (t.id == id) chosen = &t;
    }
  }
  if (chosen == nullptr) {
    std::cerr << "rad: no trial '" << id << "' in " << set.source_file << "\n";
    return std::nullopt;
  }
  scenarios::TrialSpec trial = *chosen;
  if (!posture.empty()) trial.participant.posture = posture;
  return trial;
}

bool WaitsForPerson(ControllerState s) {
  switch (s) {
    case ControllerState::kIdle:
    case ControllerState::kAwaitGarment:
    case ControllerState::kUserPaused:
    case ControllerState::kSnagPrompt:
    case ControllerState::kSnagAssisting:
    case ControllerState::kSnagFollowUp:
    case ControllerState::kPainPrompt:
    case ControllerState::kSpeedCheck:
      return true;
    default:
      return false;
  }
}

void ConsoleHooks::OnEvent(const Event& e) {
  PrintEvent(*out_, e, session_->controller().telemetry(), session_->trial());
}

void ConsoleHooks::AfterEvent(const Event& e) {
  if (const auto* p = e.As<ev::PromptRequested>()) {
    out_->Line(e.time_s, Console::Style::kNote, "",
               std::string("(you could say: ") + Hint(p->prompt) + ")");
  }
}

void ConsoleHooks::OnChat(const scenarios::ChatLine& line) {
  if (line.speaker == "robot") {
    out_->Line(line.time_s, Console::Style::kRobot, "robot:", line.text);
  } else if (echo_person_) {
    out_->Line(line.time_s, Console::Style::kPerson, "you:", line.text);
  }
}

void ConsoleHooks::OnTurn(const dialogue::Turn& turn) {
  char understood[160];
  std::snprintf(understood, sizeof understood, "(understood: %s, %.2f%s%s)", turn.intent.c_str(),
                turn.confidence, turn.request ? " -> " : "",
                turn.request ? std::string(dialogue::RequestName(*turn.request)).c_str() : "");
  out_->Line(turn.time_s, Console::Style::kNote, "", understood);
}

void ConsoleHooks::OnTimeLimit(double time_s) {
  out_->Line(time_s, Console::Style::kWarn, "", "the session's time limit is reached");
}

void ConsoleHooks::OnUnheard(double time_s, const std::string& text, double silent_until_s) {
  const std::string until = silent_until_s < 0.0 ? "for the rest of the session"
                                                 : "until t = " + FormatTime(silent_until_s) + " s";
  out_->Line(time_s, Console::Style::kWarn, "",
             "not heard: \"" + text + "\" was lost (a chat_silence fault cuts the link " + until +
                 "); say it again after that");
}

// What the robot is doing, in the words shown to the person; empty for states not worth a line.
std::string Describe(ControllerState s, int target_waypoint) {
  switch (s) {
    case ControllerState::kIdle:
      return "waiting at home";
    case ControllerState::kAwaitGarment:
      return "gripper open, waiting for the jacket";
    case ControllerState::kGrasping:
      return "closing the gripper on the jacket";
    case ControllerState::kAligning:
      return "moving to your hand";
    case ControllerState::kDressing:
      return std::string("pulling the sleeve toward ") + WaypointForPerson(target_waypoint);
    case ControllerState::kWaypointPause:
      return "";
    case ControllerState::kUserPaused:
      return "paused, holding still";
    case ControllerState::kSnagHold:
      return "stopped: the sleeve is caught";
    case ControllerState::kSnagPrompt:
      return "arm soft (compliant), waiting for your answer";
    case ControllerState::kSnagAssisting:
      return "arm soft while you free the fabric";
    case ControllerState::kSnagFollowUp:
      return "waiting for your choice";
    case ControllerState::kRecoveryCompliance:
      return "easing off the tension";
    case ControllerState::kRetracting:
      return "backing off along your arm";
    case ControllerState::kReapproaching:
      return "trying again on a slightly raised path";
    case ControllerState::kPainPrompt:
      return "stopped because it hurts, waiting for your answer";
    case ControllerState::kSpeedCheck:
      return "checking the new speed with you";
    case ControllerState::kFinishing:
      return "dressing done: letting go of the jacket";
    case ControllerState::kAbortOpening:
      return "aborting: opening the gripper";
    case ControllerState::kAbortSafe:
      return "aborting: moving away to the safe pose";
    case ControllerState::kAbortHome:
      return "going home";
    case ControllerState::kCompleted:
      return "finished: at home";
    case ControllerState::kAborted:
      return "stopped: at home";
    case ControllerState::kEmergencyStopped:
      return "halted by the emergency stop";
  }
  return "";
}

// What the person might type after each question.
const char* Hint(PromptKind p) {
  switch (p) {
    case PromptKind::kPlaceGarment:
      return "\"it's in the gripper\" once the jacket is in";
    case PromptKind::kSnagAssistOrAbort:
      return "\"I'll free it\" to help, or \"abort\"";
    case PromptKind::kSnagFollowUp:
      return "\"abort\", or \"try it yourself\"";
    case PromptKind::kPainGentlerOrAbort:
      return "\"be gentler\", or \"abort\"";
    case PromptKind::kSpeedCheck:
      return "\"that's fine\", \"slower please\", or \"stop\"";
    case PromptKind::kPaused:
      return "\"go on\" when you are ready";
  }
  return "";
}

void PrintHelp(Console& out, const scenarios::TrialSpec& trial) {
  out.Text("  Talk to the robot in plain words; it understands, for example:");
  out.Text("    \"could you help me with my jacket\"   start");
  out.Text("    \"it's in the gripper\"                the jacket is in its gripper");
  out.Text("    \"I'll free it\" / \"it's free now\"     help with a caught sleeve, then say so");
  out.Text("    \"that hurts\", \"be gentler\"           pain: it stops, then slows down");
  out.Text("    \"hold on\" / \"go on\"                  pause and resume");
  out.Text("    \"abort\", \"stop\"                      end the dressing safely");
  out.Text("  Commands: help, status, quit (ends safely with an abort). Ctrl-D: the same as quit;");
  out.Text("  Ctrl-C once: abort, twice: emergency stop.");
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "  A snag or pain question left unanswered for %.0f s makes the robot abort; a "
                "pause nobody ends, after %.0f s.",
                trial.controller.snag.reply_timeout_s, trial.controller.motion.pause_timeout_s);
  out.Text(buf);
}

// What the controller's events look like on the console: state changes described from the
// telemetry, everything else in the one formatter's words for a person; nothing for events not
// worth a line.
void PrintEvent(Console& out, const Event& e, const ControllerTelemetry& tm,
                const scenarios::TrialSpec& trial) {
  if (const auto* p = e.As<ev::StateChanged>()) {
    const std::string what = Describe(p->state, tm.target_waypoint);
    if (!what.empty()) out.Line(e.time_s, Console::Style::kNote, "", "· " + what);
    return;
  }
  const EventTextContext context{
      trial.controller.force.potential_snag_n, trial.controller.force.hazardous_n, {}};
  const std::string line = FormatEventForPerson(e, context);
  if (!line.empty()) {
    out.Line(e.time_s, IsWarning(e) ? Console::Style::kWarn : Console::Style::kNote, "", line);
  }
}

}  // namespace rad::app
