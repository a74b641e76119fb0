// The built-in snag strategies and the registry (controller/README.md: "Adding a snag strategy").
#include <stdexcept>
#include <string>
#include <utility>

#include "rad/common/config_error.h"
#include "rad/controller/controller_config.h"
#include "rad/controller/snag_strategy.h"

namespace rad {
namespace {

// Stop, hold, then ask the person to assist or abort.
class HumanStrategy final : public SnagStrategy {
 public:
  [[nodiscard]] SnagResponder AfterHold(const Snag& /*snag*/) const override {
    return SnagResponder::kPerson;
  }
};

// Stop, hold, then retract and retry alone; abort `recovery_timeout_s` after the escalation.
class AutonomousStrategy final : public SnagStrategy {
 public:
  [[nodiscard]] SnagResponder AfterHold(const Snag& /*snag*/) const override {
    return SnagResponder::kRobot;
  }
};

// Autonomous attempts first (`hybrid_max_attempts`, or until the timeout), then the person.
class HybridStrategy final : public SnagStrategy {
 public:
  explicit HybridStrategy(int max_attempts) : max_attempts_(max_attempts) {}
  [[nodiscard]] SnagResponder AfterHold(const Snag& snag) const override {
    return snag.attempts >= max_attempts_ || snag.human_asked ? SnagResponder::kPerson
                                                              : SnagResponder::kRobot;
  }
  [[nodiscard]] bool AsksPersonOnTimeout(const Snag& snag) const override {
    return !snag.human_asked;
  }

 private:
  int max_attempts_;
};

// The baseline: no strategy, only the emergency stop halts the robot.
class NoStrategy final : public SnagStrategy {
 public:
  [[nodiscard]] bool StopsForHazards() const override { return false; }
  // Never asked: nothing stops for a hazard, so no snag is ever held.
  [[nodiscard]] SnagResponder AfterHold(const Snag& /*snag*/) const override {
    return SnagResponder::kPerson;
  }
};

template <typename T>
std::unique_ptr<SnagStrategy> Make(const SnagConfig& /*config*/) {
  return std::make_unique<T>();
}

std::unique_ptr<SnagStrategy> MakeHybrid(const SnagConfig& config) {
  return std::make_unique<HybridStrategy>(config.hybrid_max_attempts);
}

std::vector<SnagStrategyEntry>& Registry() {
  // One line per strategy: name, factory, whether it may prompt the person.
  static std::vector<SnagStrategyEntry> registry{
      {"human", &Make<HumanStrategy>, true},
      {"autonomous", &Make<AutonomousStrategy>, false},
      {"hybrid", &MakeHybrid, true},
      {"none", &Make<NoStrategy>, false},
  };
  return registry;
}

}  // namespace

const std::vector<SnagStrategyEntry>& SnagStrategies() { return Registry(); }

void RegisterSnagStrategy(SnagStrategyEntry entry) {
  if (FindSnagStrategy(entry.name) != nullptr) {
    throw std::invalid_argument("snag strategy '" + entry.name + "' is registered already");
  }
  Registry().push_back(std::move(entry));
}

const SnagStrategyEntry* FindSnagStrategy(std::string_view name) {
  for (const SnagStrategyEntry& e : Registry()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::vector<std::string> SnagStrategyNames() {
  std::vector<std::string> names;
  names.reserve(Registry().size());
  for (const SnagStrategyEntry& e : Registry()) names.push_back(e.name);
  return names;
}

const SnagStrategyEntry& RegisteredSnagStrategy(std::string_view name, const std::string& file) {
  const SnagStrategyEntry* entry = FindSnagStrategy(name);
  if (entry != nullptr) return *entry;
  std::string list;
  for (const std::string& n : SnagStrategyNames()) list += (list.empty() ? "" : ", ") + n;
  throw ConfigError(file, 0, 0, "snag.strategy '" + std::string(name) + "' is not one of: " + list);
}

std::unique_ptr<SnagStrategy> MakeSnagStrategy(const SnagConfig& config, const std::string& file) {
  return RegisteredSnagStrategy(config.strategy, file).make(config);
}

}  // namespace rad
