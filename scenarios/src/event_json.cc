#include "rad/scenarios/event_json.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace rad::scenarios {
namespace {

// A name ending in _s is a time or a duration [s] (see events.h).
bool IsTime(std::string_view name) { return name.size() > 2 && name.ends_with("_s"); }

nlohmann::ordered_json Number(double v, bool time) {
  if (!std::isfinite(v)) return nullptr;
  return time ? RoundToTick(v) : v;
}

// Every enum of the events names its values with ToString and answers "unknown" past the last.
template <class E>
E EnumFromName(const std::string& name, const char* field) {
  for (int i = 0; i < 256; ++i) {
    const auto v = static_cast<E>(i);
    const std::string_view s = ToString(v);
    if (s == "unknown") break;
    if (s == name) return v;
  }
  throw std::runtime_error(std::string("event field '") + field + "': unknown value '" + name +
                           "'");
}

struct Writer {
  nlohmann::ordered_json* j;
  template <class T>
  void operator()(const char* name, const T& v) const {
    if constexpr (std::is_enum_v<T>) {
      (*j)[name] = std::string(ToString(v));
    } else if constexpr (std::is_floating_point_v<T>) {
      (*j)[name] = Number(v, IsTime(name));
    } else {
      (*j)[name] = v;
    }
  }
};

struct Reader {
  const nlohmann::json* j;
  template <class T>
  void operator()(const char* name, T& v) const {
    if (!j->contains(name)) throw std::runtime_error(std::string("event has no '") + name + "'");
    const nlohmann::json& x = (*j)[name];
    try {
      if constexpr (std::is_enum_v<T>) {
        v = EnumFromName<T>(x.get<std::string>(), name);
      } else if constexpr (std::is_floating_point_v<T>) {
        v = x.is_null() ? std::numeric_limits<T>::quiet_NaN() : x.get<T>();
      } else if constexpr (std::is_same_v<T, bool>) {
        if (!x.is_boolean()) throw std::runtime_error("not true or false");
        v = x.get<bool>();
      } else {
        if (!x.is_number_integer()) throw std::runtime_error("not an integer");
        v = x.get<T>();
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(std::string("event field '") + name + "': " + e.what());
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (what.rfind("event field", 0) == 0) throw;
      throw std::runtime_error(std::string("event field '") + name + "': " + what);
    }
  }
};

}  // namespace

nlohmann::ordered_json EventToJson(const Event& e) {
  nlohmann::ordered_json j;
  j["time_s"] = Number(e.time_s, true);
  j["type"] = std::string(ToString(e.type()));
  j["force_n"] = Number(e.force_n, false);
  std::visit([&](const auto& p) { p.Fields(p, Writer{&j}); }, e.data);
  return j;
}

Event EventFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw std::runtime_error("an event must be a JSON object");
  Event e;
  Reader read{&j};
  read("time_s", e.time_s);
  read("force_n", e.force_n);
  if (!j.contains("type") || !j["type"].is_string()) {
    throw std::runtime_error("event has no 'type'");
  }
  e.data = MakeEventData(EnumFromName<EventType>(j["type"].get<std::string>(), "type"));
  std::visit([&](auto& p) { p.Fields(p, read); }, e.data);
  return e;
}

}  // namespace rad::scenarios
