// What the dressing controller does about an escalated snag once the arm has stopped: one small
// class per strategy, chosen by name (the controller's `snag.strategy`, the scenario's mode) from
// one registry. The controller asks a strategy only at its decision points and carries the
// decision out itself; strategies are made when the controller is built, never in the tick.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rad/controller/snag_tracker.h"

namespace rad {

struct SnagConfig;

// Who answers a snag after the stiff hold.
enum class SnagResponder : std::uint8_t {
  kPerson,  // compliance and the prompt "assist or abort"
  kRobot,   // compliance, retract, re-approach on a raised path
};

class SnagStrategy {
 public:
  SnagStrategy() = default;
  SnagStrategy(const SnagStrategy&) = delete;
  SnagStrategy& operator=(const SnagStrategy&) = delete;
  virtual ~SnagStrategy() = default;

  // False for the baseline: hazards are only logged, the path goes on and an escalated snag ends
  // when the force is back in the normal band.
  [[nodiscard]] virtual bool StopsForHazards() const { return true; }
  // The stiff hold (`hold_before_compliance_s`) after the stop is over.
  [[nodiscard]] virtual SnagResponder AfterHold(const Snag& snag) const = 0;
  // Autonomous recovery ran out of `recovery_timeout_s`: ask the person (true) or abort (false).
  [[nodiscard]] virtual bool AsksPersonOnTimeout(const Snag& /*snag*/) const { return false; }
};

// One registry line: the name used in configuration files and how to make the strategy.
struct SnagStrategyEntry {
  std::string name;
  std::unique_ptr<SnagStrategy> (*make)(const SnagConfig& config);
  bool asks_person;  // it may prompt the person about a snag (the scenarios' participants answer)
};

// Every registered strategy: the built-in ones (human, autonomous, hybrid, none) first.
const std::vector<SnagStrategyEntry>& SnagStrategies();
// Adds a strategy (before any controller uses it; not thread-safe). @throws std::invalid_argument
// when the name is taken.
void RegisterSnagStrategy(SnagStrategyEntry entry);
// The entry called `name`, nullptr when there is none.
const SnagStrategyEntry* FindSnagStrategy(std::string_view name);
// Every registered name, in registry order.
std::vector<std::string> SnagStrategyNames();
// The entry called `name`. @throws ConfigError (at `file`, listing the registered names) when
// there is none.
const SnagStrategyEntry& RegisteredSnagStrategy(std::string_view name, const std::string& file);
// Makes `config.strategy`. @throws ConfigError (at `file`) for a name that is not registered.
std::unique_ptr<SnagStrategy> MakeSnagStrategy(const SnagConfig& config, const std::string& file);

}  // namespace rad
