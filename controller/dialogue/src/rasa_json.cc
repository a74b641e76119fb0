#include "rad/dialogue/rasa_json.h"

#include "rad/dialogue/text.h"

namespace rad::dialogue {

nlohmann::json ToRasaJson(const ParseResult& result) {
  nlohmann::json ranking = nlohmann::json::array();
  for (const IntentScore& s : result.ranking) {
    ranking.push_back({{"name", s.name}, {"confidence", s.confidence}});
  }
  return {{"text", result.text},
          {"intent", {{"name", result.intent}, {"confidence", result.confidence}}},
          {"entities", nlohmann::json::array()},
          {"intent_ranking", std::move(ranking)}};
}

nlohmann::json ParseLine(const IntentClassifier& model, std::string_view line,
                         std::size_t line_number, std::size_t max_bytes) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const std::string why = CheckUserText(line, max_bytes);
  if (!why.empty()) return {{"error", why}, {"line", line_number}};
  return ToRasaJson(model.Parse(line));
}

}  // namespace rad::dialogue
