#include "rad/dialogue/rasa_json.h"

#include "rad/dialogue/text.h"

namespace rad::dialogue {

nlohmann::json ToRasaJson(const ParseResult& result) {
  nlohmann::json ranking = nlohmann::json::array();
  for (const IntentScore& s : result.ranking) {
    ranking.push_back({{"name", s.name}, {"confidence", s.confidence}});
  }
  nlohmann::json entities = nlohmann::json::array();
  for (const ExtractedEntity& e : result.entities) {
    nlohmann::json j = {{"entity", e.entity}, {"start", e.start},
                        {"end", e.end},       {"confidence_entity", e.confidence},
                        {"value", e.value},   {"extractor", e.extractor}};
    if (e.synonym_mapped) j["processors"] = nlohmann::json::array({"EntitySynonymMapper"});
    entities.push_back(std::move(j));
  }
  return {{"text", result.text},
          {"intent", {{"name", result.intent}, {"confidence", result.confidence}}},
          {"entities", std::move(entities)},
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
