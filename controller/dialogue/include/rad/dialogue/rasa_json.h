// JSON in the shape of Rasa's POST /model/parse answer, and the line protocol of `rad nlu parse`.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "rad/dialogue/intent_classifier.h"

namespace rad::dialogue {

// {"text", "intent": {"name", "confidence"}, "entities": [{"entity", "start", "end",
// "confidence_entity", "value", "extractor", "processors" when a synonym mapped the value}],
// "intent_ranking": [...]}.
nlohmann::json ToRasaJson(const ParseResult& result);

// One input line to one JSON object: the parse, or {"error": why, "line": n} for a line that is
// too long (over `max_bytes`), not UTF-8 or with control characters. A trailing '\r' is dropped.
nlohmann::json ParseLine(const IntentClassifier& model, std::string_view line,
                         std::size_t line_number, std::size_t max_bytes = 2000);

}  // namespace rad::dialogue
