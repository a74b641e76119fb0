// Safety properties as data: named formulas of a small past-time temporal logic with time bounds,
// over the signals and events of signals.h, read from YAML (models/verification/properties.yaml).
// The grammar, its semantics at the sampling period and how to add a property are in
// controller/verification.md.
//
//   formula  := implies
//   implies  := or ['implies' implies]                       (right-associative)
//   or       := and {'or' and}
//   and      := since {'and' since}
//   since    := unary ['since' [interval] unary]
//   unary    := 'not' unary | 'previously' unary
//             | 'once' [interval] unary | 'historically' [interval] unary
//             | '(' formula ')' | 'true' | 'false' | atom
//   atom     := operand cmp operand | operand ['not'] 'in' '{' name {',' name} '}'
//             | bool-signal | event-name | 'heard_'request | 'acted_'request
//   operand  := signal | 'prev' '(' signal ')' | number | constant | state/band/strategy name
//   interval := '[' bound ',' bound ']'     bound := term {('+'|'-') term}, term := number |
//               constant | 'inf' (upper bound only); times in seconds
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "rad/verification/signals.h"

namespace rad::verification {

enum class Cmp : std::uint8_t { kLt = 0, kLe, kGt, kGe, kEq, kNe };

// One side of a comparison as written.
struct Operand {
  enum class Kind : std::uint8_t { kSignal, kPrevSignal, kNumber, kName };
  Kind kind = Kind::kNumber;
  Signal signal = Signal::kForce;
  double number = 0.0;
  std::string name;  // kName: a constant, or a state, band or strategy name
  int offset = 0;    // where it starts in the formula text [characters]
};

// A time bound: number + the sum of named constants with their signs, or infinity.
struct Bound {
  double number = 0.0;
  std::vector<std::pair<int, std::string>> names;  // (+1 or -1, constant)
  bool infinite = false;
  int offset = 0;
};

// A formula node; children are indices into Formula::nodes, which lists every node after its
// children (post-order), so a single forward pass evaluates it.
struct Node {
  enum class Op : std::uint8_t {
    kTrue,
    kFalse,
    kBoolSignal,  // signal
    kEvent,       // event
    kRequest,     // request received
    kActed,       // request acted on
    kCompare,     // lhs cmp rhs
    kIn,          // lhs (not) in names
    kNot,
    kAnd,
    kOr,
    kImplies,
    kPreviously,
    kOnce,          // once[lo, hi] a
    kHistorically,  // historically[lo, hi] a
    kSince,         // a since[lo, hi] b
  };
  Op op = Op::kTrue;
  int a = -1;
  int b = -1;
  Signal signal = Signal::kForce;
  EventType event = EventType::kStateChanged;
  Request request = Request::kStartDressing;
  Cmp cmp = Cmp::kEq;
  Operand lhs;
  Operand rhs;
  std::vector<std::string> names;  // kIn
  bool negated = false;            // kIn: 'not in'
  Bound lo;                        // interval (a missing interval is [0, inf])
  Bound hi{0.0, {}, true, 0};
  int offset = 0;
};

struct Formula {
  std::vector<Node> nodes;  // post-order; the root is last
  [[nodiscard]] int root() const { return static_cast<int>(nodes.size()) - 1; }
};

enum class OnViolation : std::uint8_t {
  kRecord = 0,  // a typed event and the verdict
  kStop,        // ... and the safe stop (the abort sequence)
};
std::string_view ToString(OnViolation v);

struct Property {
  std::string name;
  std::string source;  // the sentence of the paper or the clause of ISO/TS 15066 it encodes
  std::string holds;   // the formula as written
  OnViolation on_violation = OnViolation::kRecord;
  Formula formula;
  std::vector<Signal> signals;  // every signal the formula reads, for traces
  std::string file;             // where it was read, for messages
  int line = 0;                 // of the formula text (1-based)
  int column = 0;
};

// A named constant: a number, or a word (the snag strategy's name).
using ConstantValue = std::variant<double, std::string>;
using Constants = std::map<std::string, ConstantValue>;

struct PropertySet {
  std::string file;
  Constants constants;  // the file's own `constants:`
  std::vector<Property> properties;
};

// The names of the constants every trial provides (ConfigConstants in monitor.h), so a file
// that uses one parses before a configuration is known.
const std::vector<std::string>& BuiltInConstantNames();

// Parses one formula. `known_constants` lists the constant names it may use.
// @throws ConfigError at file:line:column (line and column of the formula text plus the offset
// of the mistake) for a syntax error, an unknown signal, event or name, or a misused operand.
Formula ParseFormula(const std::string& text, const std::vector<std::string>& known_constants,
                     const std::string& file, int line, int column);

// Reads `{constants: {...}, properties: [{name, source, on_violation, holds}, ...]}`.
// @throws ConfigError (unknown keys, duplicate names, formulas as above).
PropertySet ParsePropertySet(const YAML::Node& root, const std::string& file);
PropertySet LoadPropertySet(const std::string& path);

// The shipped file, relative to the models folder.
inline constexpr const char* kShippedPropertiesFile = "verification/properties.yaml";

}  // namespace rad::verification
