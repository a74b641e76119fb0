// Rasa's HTTP API (GET /, /version, /status; POST /model/parse, /webhooks/rest/webhook) over the
// dressing chatbot, without the HTTP itself: a request's method, path and body in, a status and a
// body out, so tools written for a Rasa server work unchanged. `rad nlu serve` puts it behind
// cpp-httplib; tests and the fuzz target call it directly. Every method is thread-safe.
#pragma once

#include <cstddef>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "rad/dialogue/dialogue_manager.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

struct ApiResponse {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
};

// Rasa's error object (status "failure", message, reason, details, help, code) with `code` as
// the HTTP status; the message may quote a client's invalid bytes (they are replaced).
ApiResponse RasaError(int code, const std::string& reason, const std::string& message,
                      const std::string& version);

struct RasaApiOptions {
  std::string version = "0.1.0";        // rad's, in GET / and /version
  std::size_t max_text_bytes = 2000;    // a longer message is refused (400)
  std::size_t max_sender_bytes = 256;   // a longer webhook sender id is refused (400)
  std::size_t max_conversations = 256;  // webhook senders remembered; the least recent goes
  std::size_t max_turns = 1000;         // a conversation this long starts afresh
};

class RasaApi {
 public:
  // @param model_file what GET /status names as the model (the training data's folder).
  RasaApi(const DialogueData& data, std::string model_file, RasaApiOptions options = {});

  // Any bytes in `body` get an answer: 200 with Rasa's JSON, or Rasa's error object with 400
  // (malformed JSON, missing or wrong fields, text too long), 404 (no such path) or 405 (a known
  // path with another method). Never throws.
  ApiResponse Handle(std::string_view method, std::string_view path, std::string_view body);

  [[nodiscard]] std::size_t conversations() const;
  [[nodiscard]] const std::string& model_id() const { return model_id_; }
  [[nodiscard]] const std::string& version() const { return options_.version; }

 private:
  struct Conversation;
  ApiResponse Parse(std::string_view body) const;
  ApiResponse Webhook(std::string_view body);
  std::shared_ptr<Conversation> ConversationOf(const std::string& sender);

  RasaApiOptions options_;
  std::shared_ptr<const IntentClassifier> model_;
  Domain domain_;
  std::string model_file_;
  std::string model_id_;  // a fingerprint of the training data and config
  mutable std::mutex mutex_;
  std::list<std::string> recent_;  // senders, most recent first
  std::map<std::string, std::pair<std::shared_ptr<Conversation>, std::list<std::string>::iterator>>
      conversations_;
};

}  // namespace rad::dialogue
