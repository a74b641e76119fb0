#include "rad/dialogue/rasa_api.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "rad/dialogue/rasa_json.h"

namespace rad::dialogue {

struct RasaApi::Conversation {
  Conversation(std::shared_ptr<const IntentClassifier> model, const Domain& domain)
      : manager(std::move(model), domain, &queue) {}
  std::mutex mutex;  // one message of a sender at a time
  RequestQueue queue;
  DialogueManager manager;
};

namespace {

using Json = nlohmann::ordered_json;

ApiResponse Ok(const Json& j) {
  return {200, j.dump(-1, ' ', false, Json::error_handler_t::replace)};
}

// FNV-1a over the model's weights: the same training data and config give the same id.
std::string Fingerprint(const IntentClassifier& model) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto* bytes = reinterpret_cast<const unsigned char*>(model.weights().data());
  for (std::size_t i = 0; i < model.weights().size() * sizeof(float); ++i) {
    h = (h ^ bytes[i]) * 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// The body as a JSON object, or the 400 that says why not. nlohmann's parser also rejects
// strings that are not UTF-8.
bool ParseObject(std::string_view body, Json* out, ApiResponse* error, const std::string& version) {
  if (body.empty()) {
    *error = RasaError(400, "BadRequest", "the request has no body: send a JSON object", version);
    return false;
  }
  try {
    *out = Json::parse(body.begin(), body.end());
  } catch (const Json::exception& e) {
    *error = RasaError(400, "BadRequest", std::string("malformed JSON: ") + e.what(), version);
    return false;
  }
  if (!out->is_object()) {
    *error = RasaError(400, "BadRequest", "the body must be a JSON object", version);
    return false;
  }
  return true;
}

// out[key] as a string of at most max_bytes, or the 400 that says why not.
bool StringField(const Json& j, const char* key, std::size_t max_bytes, std::string* out,
                 ApiResponse* error, const std::string& version) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_string()) {
    *error = RasaError(400, "BadRequest", std::string("the body needs \"") + key + "\" as a string",
                       version);
    return false;
  }
  *out = it->get<std::string>();
  if (out->size() > max_bytes) {
    *error = RasaError(
        400, "BadRequest",
        std::string("\"") + key + "\" is longer than " + std::to_string(max_bytes) + " bytes",
        version);
    return false;
  }
  return true;
}

}  // namespace

ApiResponse RasaError(int code, const std::string& reason, const std::string& message,
                      const std::string& version) {
  Json j;
  j["version"] = version;
  j["status"] = "failure";
  j["message"] = message;
  j["reason"] = reason;
  j["details"] = Json::object();
  j["help"] = nullptr;
  j["code"] = code;
  // The message may quote the client's bytes: never let them break the answer.
  return {code, j.dump(-1, ' ', false, Json::error_handler_t::replace)};
}

RasaApi::RasaApi(const DialogueData& data, std::string model_file, RasaApiOptions options)
    : options_(std::move(options)),
      model_(
          std::make_shared<const IntentClassifier>(IntentClassifier::Train(data.nlu, data.config))),
      domain_(data.domain),
      model_file_(std::move(model_file)),
      model_id_(Fingerprint(*model_)) {}

std::size_t RasaApi::conversations() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return conversations_.size();
}

ApiResponse RasaApi::Handle(std::string_view method, std::string_view path, std::string_view body) {
  try {
    const auto query = path.find('?');  // Rasa's ?emulation_mode= and tokens are not needed here
    if (query != std::string_view::npos) path = path.substr(0, query);
    const bool get = method == "GET" || method == "HEAD";
    const bool post = method == "POST";
    if (path == "/") {
      if (!get) return RasaError(405, "MethodNotAllowed", "GET / only", options_.version);
      return {200, "Hello from rad " + options_.version + " (a Rasa-compatible NLU server)\n",
              "text/plain"};
    }
    if (path == "/version") {
      if (!get) return RasaError(405, "MethodNotAllowed", "GET /version only", options_.version);
      Json j;
      j["version"] = options_.version;
      j["minimum_compatible_version"] = options_.version;
      return Ok(j);
    }
    if (path == "/status") {
      if (!get) return RasaError(405, "MethodNotAllowed", "GET /status only", options_.version);
      Json j;
      j["model_file"] = model_file_;
      j["model_id"] = model_id_;
      j["num_active_training_jobs"] = 0;
      j["fingerprint"]["nlu"] = model_id_;
      return Ok(j);
    }
    if (path == "/model/parse") {
      if (!post)
        return RasaError(405, "MethodNotAllowed", "POST /model/parse only", options_.version);
      return Parse(body);
    }
    if (path == "/webhooks/rest/webhook") {
      if (!post) {
        return RasaError(405, "MethodNotAllowed", "POST /webhooks/rest/webhook only",
                         options_.version);
      }
      return Webhook(body);
    }
    return RasaError(404, "NotFound",
                     "no such endpoint; this server answers GET /, /version, /status and POST "
                     "/model/parse, /webhooks/rest/webhook",
                     options_.version);
  } catch (const std::exception& e) {  // a bug, not the client's: still an answer
    return RasaError(500, "InternalError", e.what(), options_.version);
  }
}

ApiResponse RasaApi::Parse(std::string_view body) const {
  Json request;
  ApiResponse error;
  std::string text;
  if (!ParseObject(body, &request, &error, options_.version) ||
      !StringField(request, "text", options_.max_text_bytes, &text, &error, options_.version)) {
    return error;
  }
  Json j = ToRasaJson(model_->Parse(text));
  if (const auto id = request.find("message_id"); id != request.end() && id->is_string()) {
    j["message_id"] = *id;
  }
  return Ok(j);
}

std::shared_ptr<RasaApi::Conversation> RasaApi::ConversationOf(const std::string& sender) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = conversations_.find(sender);
  if (it != conversations_.end()) {
    recent_.splice(recent_.begin(), recent_, it->second.second);
    if (it->second.first->manager.log().size() < options_.max_turns) return it->second.first;
    it->second.first = std::make_shared<Conversation>(model_, domain_);  // afresh: memory bound
    return it->second.first;
  }
  while (!conversations_.empty() && conversations_.size() >= options_.max_conversations) {
    conversations_.erase(recent_.back());  // a sender still talking keeps its shared copy
    recent_.pop_back();
  }
  recent_.push_front(sender);
  auto conversation = std::make_shared<Conversation>(model_, domain_);
  conversations_.emplace(sender, std::make_pair(conversation, recent_.begin()));
  return conversation;
}

ApiResponse RasaApi::Webhook(std::string_view body) {
  Json request;
  ApiResponse error;
  std::string message;
  if (!ParseObject(body, &request, &error, options_.version) ||
      !StringField(request, "message", options_.max_text_bytes, &message, &error,
                   options_.version)) {
    return error;
  }
  std::string sender = "default";  // Rasa's REST channel's default sender
  if (request.contains("sender") && !StringField(request, "sender", options_.max_sender_bytes,
                                                 &sender, &error, options_.version)) {
    return error;
  }
  const std::shared_ptr<Conversation> c = ConversationOf(sender);
  const std::lock_guard<std::mutex> lock(c->mutex);
  const Turn turn = c->manager.OnUserText(0.0, message);
  Request drained;
  while (c->queue.Pop(&drained)) {
  }  // no robot behind this server: the request is reported, not executed
  Json out = Json::array();
  if (!turn.reply.empty()) out.push_back(Json{{"recipient_id", sender}, {"text", turn.reply}});
  if (turn.request) {
    Json custom;
    custom["request"] = std::string(RequestName(*turn.request));
    custom["intent"] = turn.intent;
    custom["confidence"] = turn.confidence;
    out.push_back(Json{{"recipient_id", sender}, {"custom", custom}});
  }
  return Ok(out);
}

}  // namespace rad::dialogue
