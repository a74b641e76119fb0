// Rasa's HTTP API (rad nlu serve) on arbitrary requests: the first line is the method and path,
// the rest the body. Every request must get a status the API documents and, for JSON, a body
// that parses; nothing may throw.
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "fuzz_target.h"
#include "rad/dialogue/rasa_api.h"
#include "rad/dialogue/training_data.h"

namespace rad::fuzz {
namespace {

dialogue::RasaApi& Api() {
  static dialogue::RasaApi api = [] {
    dialogue::RasaApiOptions options;
    options.max_conversations = 8;  // the fuzzer's senders exercise eviction
    options.max_turns = 16;
    return dialogue::RasaApi(dialogue::LoadDialogueData(RAD_MODELS_DIR "/dialogue"), "fuzz",
                             options);
  }();
  return api;
}

}  // namespace

RAD_FUZZ_TARGET(FuzzRasaApi) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto line_end = input.find('\n');
  const std::string_view line = input.substr(0, line_end);
  const std::string_view body =
      line_end == std::string_view::npos ? std::string_view() : input.substr(line_end + 1);
  const auto space = line.find(' ');
  const std::string_view method = line.substr(0, space);
  const std::string_view path =
      space == std::string_view::npos ? std::string_view("/") : line.substr(space + 1);
  const dialogue::ApiResponse r = Api().Handle(method, path, body);
  if (r.status != 200 && r.status != 400 && r.status != 404 && r.status != 405) std::abort();
  if (r.content_type == "application/json") {
    const auto j = nlohmann::json::parse(r.body, nullptr, false);
    if (j.is_discarded()) std::abort();
    if (r.status != 200 && (!j.is_object() || j.value("code", 0) != r.status)) std::abort();
  }
  return 0;
}

}  // namespace rad::fuzz
