// The dressing dialogue: reads the person's messages in the context of the controller's last
// prompt, turns them into controller requests, and turns controller events into replies.
//
// It runs beside the control tick, never inside it: requests leave through the lock-free
// RequestQueue (a full queue is reported, never waited on) and events come in as copies drained
// from the tick's EventBuffer. One thread calls OnEvent and OnUserText.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rad/controller/events.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

// One line of the conversation, from the person or from the robot.
// A message that was spoken: the recording, what the recognizer heard, and the safety words its
// spotter caught (rad::speech). The turn's text is what the chatbot was given.
struct Heard {
  std::string audio;        // the WAV file
  std::string transcript;   // the recognizer's best hypothesis
  double confidence = 0.0;  // its posterior probability [0, 1]
  std::vector<std::string> safety_words;
};

struct Turn {
  enum class Speaker : std::uint8_t { kPerson, kRobot };
  Speaker speaker = Speaker::kPerson;
  double time_s = 0.0;      // time of the message or of the event [s]
  std::string text;         // the person's message (empty for the robot)
  std::string intent;       // classified intent, or nlu_fallback (empty for the robot)
  double confidence = 0.0;  // of `intent`
  std::vector<ExtractedEntity> entities;  // found in `text` (a pain report's body_part...)
  std::string context;             // the prompt being answered ("none" when no prompt is open)
  std::string response;            // the utter_* response used
  std::string reply;               // what the robot says
  std::optional<Request> request;  // the request sent to the controller, if any
  bool queued = false;             // the request entered the queue (false: none, or queue full)
  std::optional<Heard> heard;      // a spoken message: how it was heard
};

// How a classified message is read in context; see README.md for the table.
struct Interpretation {
  std::optional<Request> request;
  std::string response;  // utter_* to answer with
};

class DialogueManager {
 public:
  // @pre `queue` outlives the manager; `domain` passed CheckConsistency().
  DialogueManager(IntentClassifier model, Domain domain, RequestQueue* queue);
  // One trained model shared by many conversations (a server's), read-only.
  DialogueManager(std::shared_ptr<const IntentClassifier> model, Domain domain,
                  RequestQueue* queue);

  // Feeds one controller event; returns the replies it deserves (often none).
  std::vector<std::string> OnEvent(const Event& event);

  // Classifies and interprets one message, sends the request it implies, logs and returns the turn.
  Turn OnUserText(double time_s, std::string_view text);
  // The same for a spoken message, `text` being what the recognizer hands on; the turn keeps how
  // it was heard. A safety word in `heard` counts as a stop or pain cue even when `text` carries
  // none (the keyword spotter heard what the transcript missed): the guard halts as for typed
  // text, the intent stays the text's.
  Turn OnUserSpeech(double time_s, std::string_view text, Heard heard);

  // The reading of `parsed` in the current context, without side effects.
  [[nodiscard]] Interpretation Interpret(const ParseResult& parsed) const;

  // The open prompt: the last one requested, while the controller stays in a state that waits for
  // its answer; otherwise the one implied by the state itself.
  [[nodiscard]] std::optional<PromptKind> context() const;
  [[nodiscard]] ControllerState state() const { return state_; }
  [[nodiscard]] double speed_factor() const { return speed_factor_; }
  [[nodiscard]] const std::vector<Turn>& log() const { return log_; }
  [[nodiscard]] const IntentClassifier& model() const { return *model_; }
  [[nodiscard]] const Domain& domain() const { return domain_; }

  // True in the states where the arm is moving toward or along the person.
  static bool IsMoving(ControllerState s);

 private:
  std::string Say(const std::string& response, const std::map<std::string, std::string>& vars = {});
  Turn Respond(double time_s, std::string_view text, const ParseResult& parsed,
               std::optional<Heard> heard);
  void RobotTurn(double time_s, const std::string& response, const std::string& reply);

  std::shared_ptr<const IntentClassifier> model_;
  Domain domain_;
  RequestQueue* queue_;
  ControllerState state_ = ControllerState::kIdle;
  std::optional<PromptKind> prompt_;
  double speed_factor_ = 1.0;
  bool snag_escalated_ = false;                 // an escalated snag is open
  std::map<std::string, std::size_t> variant_;  // next variant per response, for variety
  std::vector<Turn> log_;
};

// Names for logs ("snag_assist_or_abort", "kPause" is printed as "pause").
std::string_view ContextName(std::optional<PromptKind> p);
std::string_view RequestName(Request r);

}  // namespace rad::dialogue
