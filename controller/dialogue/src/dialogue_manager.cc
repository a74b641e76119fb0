#include "rad/dialogue/dialogue_manager.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/text.h"

namespace rad::dialogue {
namespace {

constexpr std::array<std::string_view, 48> kResponses = {
    // Acknowledgements of a request sent.
    "utter_ack_start", "utter_ack_garment_ready", "utter_ack_snag_assist", "utter_ack_snag_fixed",
    "utter_ack_cannot_resolve", "utter_ack_try_autonomous", "utter_ack_abort",
    "utter_ack_more_gentle", "utter_ack_report_pain", "utter_ack_pause", "utter_ack_resume",
    "utter_ack_speed_ok",
    // Answers that send nothing.
    "utter_ask_rephrase", "utter_paused_unclear", "utter_take_your_time",
    "utter_ask_follow_up_again", "utter_ask_pain_choice_again", "utter_nothing_to_confirm",
    "utter_still_paused", "utter_queue_full", "utter_guarded", "utter_out_of_scope",
    // Prompts.
    "utter_prompt_place_garment", "utter_prompt_snag", "utter_prompt_snag_follow_up",
    "utter_prompt_pain", "utter_prompt_speed_check", "utter_prompt_paused",
    // Controller events.
    "utter_compliance_on", "utter_recovery_compliance", "utter_recovery_attempt",
    "utter_recovery_done", "utter_resumed", "utter_speed_changed", "utter_abort_minimum_speed",
    "utter_abort_user", "utter_abort_recovery_timeout", "utter_abort_no_reply",
    "utter_abort_sensor_fault", "utter_abort_pose_lost", "utter_abort_other", "utter_home_reached",
    "utter_completed", "utter_emergency_stop", "utter_request_not_now", "utter_grasping",
    "utter_snag_cleared", "utter_assist_go_ahead"};

constexpr std::array<std::string_view, kNumRequests> kAckResponses = {
    "utter_ack_start",      "utter_ack_garment_ready",  "utter_ack_snag_assist",
    "utter_ack_snag_fixed", "utter_ack_cannot_resolve", "utter_ack_try_autonomous",
    "utter_ack_abort",      "utter_ack_more_gentle",    "utter_ack_report_pain",
    "utter_ack_pause",      "utter_ack_resume",         "utter_ack_speed_ok",
    "utter_ack_abort"};

// The request an intent asks for when no prompt changes its meaning.
std::optional<Request> NaturalRequest(std::string_view intent) {
  static constexpr std::pair<std::string_view, Request> kMap[] = {
      {"start_dressing", Request::kStartDressing},
      {"garment_ready", Request::kGarmentReady},
      {"snag_assist", Request::kSnagAssist},
      {"snag_fixed", Request::kSnagFixed},
      {"cannot_resolve", Request::kCannotResolve},
      {"try_autonomous", Request::kTryAutonomous},
      {"abort_task", Request::kAbort},
      {"more_gentle", Request::kMoreGentle},
      {"report_pain", Request::kReportPain},
      {"pause_dressing", Request::kPause},
      {"resume_dressing", Request::kResume},
      {"speed_ok", Request::kSpeedOk}};
  for (const auto& [name, request] : kMap) {
    if (intent == name) return request;
  }
  return std::nullopt;
}

// One of the fourteen intents the dialogue acts on.
bool IsDialogueIntent(std::string_view intent) {
  return std::any_of(std::begin(kIntentNames), std::end(kIntentNames),
                     [intent](const char* k) { return intent == k; });
}

bool IsContinueRequest(Request r) {
  return r == Request::kResume || r == Request::kSpeedOk || r == Request::kSnagFixed ||
         r == Request::kGarmentReady || r == Request::kStartDressing;
}

// States in which an answer to `p` is still awaited.
bool Awaits(PromptKind p, ControllerState s) {
  using S = ControllerState;
  switch (p) {
    case PromptKind::kPlaceGarment:
      return s == S::kIdle || s == S::kAwaitGarment;
    case PromptKind::kSnagAssistOrAbort:
      return s == S::kSnagHold || s == S::kSnagPrompt;
    case PromptKind::kSnagFollowUp:
      return s == S::kSnagFollowUp || s == S::kSnagPrompt || s == S::kSnagAssisting;
    case PromptKind::kPainGentlerOrAbort:
      return s == S::kPainPrompt;
    case PromptKind::kSpeedCheck:
      return s == S::kSpeedCheck;
    case PromptKind::kPaused:
      return s == S::kUserPaused;
  }
  return false;
}

std::optional<PromptKind> PromptOfState(ControllerState s) {
  using S = ControllerState;
  switch (s) {
    case S::kAwaitGarment:
      return PromptKind::kPlaceGarment;
    case S::kSnagPrompt:
      return PromptKind::kSnagAssistOrAbort;
    case S::kSnagFollowUp:
      return PromptKind::kSnagFollowUp;
    case S::kPainPrompt:
      return PromptKind::kPainGentlerOrAbort;
    case S::kSpeedCheck:
      return PromptKind::kSpeedCheck;
    case S::kUserPaused:
      return PromptKind::kPaused;
    default:
      return std::nullopt;
  }
}

std::string Replace(std::string text, const std::map<std::string, std::string>& vars) {
  for (const auto& [key, value] : vars) {
    const std::string slot = "{" + key + "}";
    for (std::size_t at = text.find(slot); at != std::string::npos; at = text.find(slot, at)) {
      text.replace(at, slot.size(), value);
      at += value.size();
    }
  }
  return text;
}

}  // namespace

std::span<const std::string_view> RequiredResponses() { return kResponses; }

std::string_view RequestName(Request r) { return rad::ToString(r); }

std::string_view ContextName(std::optional<PromptKind> p) {
  return p ? rad::ToString(*p) : std::string_view("none");
}

bool DialogueManager::IsMoving(ControllerState s) {
  return s == ControllerState::kAligning || s == ControllerState::kDressing ||
         s == ControllerState::kRetracting || s == ControllerState::kReapproaching;
}

DialogueManager::DialogueManager(IntentClassifier model, Domain domain, RequestQueue* queue)
    : DialogueManager(std::make_shared<const IntentClassifier>(std::move(model)), std::move(domain),
                      queue) {}

DialogueManager::DialogueManager(std::shared_ptr<const IntentClassifier> model, Domain domain,
                                 RequestQueue* queue)
    : model_(std::move(model)), domain_(std::move(domain)), queue_(queue) {}

std::optional<PromptKind> DialogueManager::context() const {
  return prompt_ ? prompt_ : PromptOfState(state_);
}

std::string DialogueManager::Say(const std::string& response,
                                 const std::map<std::string, std::string>& vars) {
  const auto it = domain_.responses.find(response);
  if (it == domain_.responses.end() || it->second.empty()) return {};
  std::size_t& next = variant_[response];
  const std::string& text = it->second[next % it->second.size()];
  ++next;
  return Replace(text, vars);
}

void DialogueManager::RobotTurn(double time_s, const std::string& response,
                                const std::string& reply) {
  Turn t;
  t.speaker = Turn::Speaker::kRobot;
  t.time_s = time_s;
  t.context = std::string(ContextName(context()));
  t.response = response;
  t.reply = reply;
  log_.push_back(std::move(t));
}

Interpretation DialogueManager::Interpret(const ParseResult& parsed) const {
  const std::optional<PromptKind> ctx = context();
  const std::string& intent = parsed.intent;
  Interpretation out;

  if (parsed.is_fallback()) {
    // Unclear: leave the robot as it is, unless it moves and the text carries a stop or pain cue.
    if (parsed.cues.any() && IsMoving(state_)) {
      out.request = Request::kPause;
      out.response = "utter_paused_unclear";
    } else {
      out.response = "utter_ask_rephrase";
    }
    return out;
  }

  // Small talk, or an intent of the project that the dressing dialogue does not act on: a short
  // reply (utter_<intent> when the domain has one) and nothing sent, except that a stop or pain
  // cue still halts a moving robot.
  if (!IsDialogueIntent(intent)) {
    if (parsed.cues.any() && IsMoving(state_)) {
      out.request = Request::kPause;
      out.response = "utter_paused_unclear";
    } else {
      const std::string own = "utter_" + intent;
      out.response = intent != kOutOfScopeIntent && domain_.responses.count(own) != 0
                         ? own
                         : "utter_out_of_scope";
    }
    return out;
  }

  out.request = NaturalRequest(intent);
  if (ctx) {
    switch (*ctx) {
      case PromptKind::kPlaceGarment:
        if (intent == "affirm") out.request = Request::kGarmentReady;
        if (intent == "deny") out.response = "utter_take_your_time";
        break;
      case PromptKind::kSnagAssistOrAbort:
        if (intent == "affirm") out.request = Request::kSnagAssist;
        // "No" to "will you help?" is not yet "abort": the follow-up offers both ways out.
        if (intent == "deny") out.request = Request::kCannotResolve;
        break;
      case PromptKind::kSnagFollowUp:
        // The question ends "shall I try myself?": yes means try.
        if (intent == "affirm") out.request = Request::kTryAutonomous;
        if (intent == "deny") out.response = "utter_ask_follow_up_again";
        break;
      case PromptKind::kPainGentlerOrAbort:
        if (intent == "affirm") out.request = Request::kMoreGentle;
        if (intent == "deny") out.response = "utter_ask_pain_choice_again";
        break;
      case PromptKind::kSpeedCheck:
        // "Is this better?": yes keeps the speed; no, or pain still felt, asks for slower again.
        if (intent == "affirm" || intent == "resume_dressing") out.request = Request::kSpeedOk;
        if (intent == "deny" || intent == "report_pain") out.request = Request::kMoreGentle;
        break;
      case PromptKind::kPaused:
        if (intent == "affirm" || intent == "deny") out.response = "utter_still_paused";
        break;
    }
  } else if (state_ == ControllerState::kSnagAssisting &&
             (intent == "resume_dressing" || intent == "affirm")) {
    // While the person frees the fabric, "carry on" or "ok" means they are done.
    out.request = Request::kSnagFixed;
  } else if (intent == "affirm" || intent == "deny") {
    out.response = "utter_nothing_to_confirm";
  }

  // Second line of the safety guard: no reading in context may turn a cue into "carry on".
  if (out.request && parsed.cues.any() && IsContinueRequest(*out.request)) {
    out.request = IsMoving(state_) ? std::optional<Request>(Request::kPause) : std::nullopt;
    out.response = out.request ? "utter_paused_unclear" : "utter_guarded";
    return out;
  }
  if (out.request && out.response.empty()) {
    out.response = std::string(kAckResponses[static_cast<std::size_t>(*out.request)]);
  }
  if (out.response.empty()) out.response = "utter_ask_rephrase";
  return out;
}

Turn DialogueManager::OnUserText(double time_s, std::string_view text) {
  return Respond(time_s, text, model_->Parse(text), std::nullopt);
}

Turn DialogueManager::OnUserSpeech(double time_s, std::string_view text, Heard heard) {
  ParseResult parsed = model_->Parse(text);
  // A safety word the spotter heard counts as a cue of the text, whatever the transcript made of
  // it: the guard then halts as for a typed "stop", and the intent stays what the words say.
  if (!heard.safety_words.empty() && !parsed.cues.any()) {
    std::string spotted;
    for (const std::string& w : heard.safety_words) spotted += w + " ";
    parsed.cues = FindCues(Normalise(spotted));
    if (!parsed.cues.any()) parsed.cues.stop = true;  // a spotter phrase the guard lacks: a stop
  }
  return Respond(time_s, text, parsed, std::move(heard));
}

Turn DialogueManager::Respond(double time_s, std::string_view text, const ParseResult& parsed,
                              std::optional<Heard> heard) {
  const Interpretation in = Interpret(parsed);
  Turn t;
  t.speaker = Turn::Speaker::kPerson;
  t.time_s = time_s;
  t.text = std::string(text);
  t.intent = parsed.intent;
  t.confidence = parsed.confidence;
  t.entities = parsed.entities;
  t.context = std::string(ContextName(context()));
  t.request = in.request;
  t.response = in.response;
  if (in.request) {
    t.queued = queue_ != nullptr && queue_->Push(*in.request);
    if (!t.queued) t.response = "utter_queue_full";
  }
  t.reply = Say(t.response);
  t.heard = std::move(heard);
  log_.push_back(t);
  return t;
}

std::vector<std::string> DialogueManager::OnEvent(const Event& e) {
  std::vector<std::string> replies;
  auto say = [&](const std::string& response, const std::map<std::string, std::string>& vars = {}) {
    std::string reply = Say(response, vars);
    RobotTurn(e.time_s, response, reply);
    replies.push_back(std::move(reply));
  };
  switch (e.type()) {
    case EventType::kStateChanged: {
      state_ = e.As<ev::StateChanged>()->state;
      if (prompt_ && !Awaits(*prompt_, state_)) prompt_.reset();
      if (state_ == ControllerState::kCompleted) say("utter_completed");
      if (state_ == ControllerState::kGrasping) say("utter_grasping");
      if (state_ == ControllerState::kSnagAssisting) say("utter_assist_go_ahead");
      break;
    }
    case EventType::kPromptRequested: {
      const PromptKind kind = e.As<ev::PromptRequested>()->prompt;
      prompt_ = kind;
      static constexpr const char* kPromptResponses[] = {
          "utter_prompt_place_garment", "utter_prompt_snag",        "utter_prompt_snag_follow_up",
          "utter_prompt_pain",          "utter_prompt_speed_check", "utter_prompt_paused"};
      if (static_cast<std::size_t>(kind) < std::size(kPromptResponses)) {
        say(kPromptResponses[static_cast<std::size_t>(kind)],
            {{"speed_percent",
              std::to_string(static_cast<int>(std::lround(speed_factor_ * 100.0)))}});
      }
      break;
    }
    case EventType::kComplianceOn:
      say(state_ == ControllerState::kRecoveryCompliance ? "utter_recovery_compliance"
                                                         : "utter_compliance_on");
      break;
    case EventType::kRecoveryAttempt:
      say("utter_recovery_attempt",
          {{"attempt", std::to_string(e.As<ev::RecoveryAttempt>()->attempt)}});
      break;
    case EventType::kSnagEscalated:
      snag_escalated_ = true;  // the snag prompt, or the recovery, says what happens next
      break;
    case EventType::kSnagResolved:
      // A potential snag that eased by itself needs no word; an escalated one does.
      if (!snag_escalated_) break;
      snag_escalated_ = false;
      if (state_ == ControllerState::kRecoveryCompliance ||
          state_ == ControllerState::kRetracting || state_ == ControllerState::kReapproaching) {
        say("utter_recovery_done");
      } else {
        say("utter_snag_cleared");
      }
      break;
    case EventType::kResumed:
      say("utter_resumed");
      break;
    case EventType::kSpeedChanged: {
      const auto& p = *e.As<ev::SpeedChanged>();
      speed_factor_ = p.speed_factor;
      const int percent = static_cast<int>(std::lround(p.speed_factor * 100.0));
      const int before = static_cast<int>(std::lround(p.previous_speed_factor * 100.0));
      say("utter_speed_changed", {{"speed_percent", std::to_string(percent)},
                                  {"previous_percent", std::to_string(before)}});
      break;
    }
    case EventType::kAbortStarted: {
      prompt_.reset();
      switch (e.As<ev::AbortStarted>()->reason) {
        case AbortReason::kMinimumSpeed:
          say("utter_abort_minimum_speed");
          break;
        case AbortReason::kUserRequest:
          say("utter_abort_user");
          break;
        case AbortReason::kRecoveryTimeout:
          say("utter_abort_recovery_timeout");
          break;
        case AbortReason::kNoReply:
          say("utter_abort_no_reply");
          break;
        case AbortReason::kSensorFault:
          say("utter_abort_sensor_fault");
          break;
        case AbortReason::kPoseLost:
          say("utter_abort_pose_lost");
          break;
        default:
          say("utter_abort_other");
          break;
      }
      break;
    }
    case EventType::kHomeReached:
      say("utter_home_reached");
      break;
    case EventType::kEmergencyStop:
      prompt_.reset();
      say("utter_emergency_stop");
      break;
    case EventType::kRequestReceived:
      if (!e.As<ev::RequestReceived>()->acted) say("utter_request_not_now");
      break;
    default:
      break;  // force bands, waypoints, gripper, pauses: data for logs, not for chat
  }
  return replies;
}

}  // namespace rad::dialogue
