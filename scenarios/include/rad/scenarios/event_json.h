// Events as JSON: the objects of events.jsonl, written and read from each payload's one list of
// fields (rad/controller/events.h), so the file and the C++ types cannot drift apart.
#pragma once

#include <nlohmann/json.hpp>

#include "rad/controller/events.h"

namespace rad::scenarios {

// {"time_s", "type", "force_n", then the payload's fields by name}: enums as their names, times
// and durations (fields ending in _s) rounded to the 1 ms tick, a non-finite number as null.
nlohmann::ordered_json EventToJson(const Event& e);

// The event of one events.jsonl object; extra keys (the log "text") are ignored.
// @throws std::runtime_error naming the type or field that is missing or malformed.
Event EventFromJson(const nlohmann::json& j);

}  // namespace rad::scenarios
