#include "rad/verification/property.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

#include "rad/common/yaml_reader.h"
#include "rad/controller/snag_strategy.h"

namespace rad::verification {
namespace {

struct Token {
  enum class Kind : std::uint8_t { kWord, kNumber, kSymbol, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;
  double number = 0.0;
  int offset = 0;
};

bool IsWordStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

template <class Enum, int kCount>
std::vector<std::string> EnumNames() {
  std::vector<std::string> out;
  out.reserve(kCount);
  for (int i = 0; i < kCount; ++i) out.emplace_back(ToString(static_cast<Enum>(i)));
  return out;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& constants, std::string file,
         int line, int column)
      : text_(text), constants_(constants), file_(std::move(file)), line_(line), column_(column) {
    Tokenize();
  }

  Formula Parse() {
    ParseImplies();
    if (Peek().kind != Token::Kind::kEnd) Fail(Peek().offset, "unexpected '" + Peek().text + "'");
    return std::move(formula_);
  }

 private:
  [[noreturn]] void Fail(int offset, const std::string& what) const {
    // The formula text sits on one line of the file unless it is a block scalar: count its
    // newlines so a multi-line formula still points at the right line.
    int line = line_;
    int column = column_ + offset;
    for (int i = 0; i < offset && i < static_cast<int>(text_.size()); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1 + offset - i - 1;
      }
    }
    throw ConfigError(file_, line, column, what + " in '" + text_ + "'");
  }

  void Tokenize() {
    std::size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        ++i;
        continue;
      }
      Token t;
      t.offset = static_cast<int>(i);
      if (IsWordStart(c)) {
        std::size_t j = i;
        while (j < text_.size() && IsWordChar(text_[j])) ++j;
        t.kind = Token::Kind::kWord;
        t.text = text_.substr(i, j - i);
        i = j;
      } else if (std::isdigit(static_cast<unsigned char>(c)) != 0 ||
                 (c == '.' && i + 1 < text_.size() &&
                  std::isdigit(static_cast<unsigned char>(text_[i + 1])) != 0)) {
        char* end = nullptr;
        t.kind = Token::Kind::kNumber;
        t.number = std::strtod(text_.c_str() + i, &end);
        const std::size_t j = static_cast<std::size_t>(end - text_.c_str());
        t.text = text_.substr(i, j - i);
        if (j < text_.size() && IsWordChar(text_[j])) {
          Fail(t.offset, "malformed number '" + text_.substr(i, j - i + 1) + "'");
        }
        i = j;
      } else {
        static const char* const kTwo[] = {"<=", ">=", "==", "!="};
        t.kind = Token::Kind::kSymbol;
        for (const char* two : kTwo) {
          if (text_.compare(i, 2, two) == 0) t.text = two;
        }
        if (t.text.empty()) {
          if (std::string("()[]{},+-<>").find(c) == std::string::npos) {
            Fail(t.offset, std::string("unexpected character '") + c + "'");
          }
          t.text = std::string(1, c);
        }
        i += t.text.size();
      }
      tokens_.push_back(t);
    }
    Token end;
    end.offset = static_cast<int>(text_.size());
    tokens_.push_back(end);
  }

  [[nodiscard]] const Token& Peek(int ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  Token Next() {
    Token t = Peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    return t;
  }
  [[nodiscard]] bool IsWord(const char* w, int ahead = 0) const {
    return Peek(ahead).kind == Token::Kind::kWord && Peek(ahead).text == w;
  }
  [[nodiscard]] bool IsSymbol(const char* s, int ahead = 0) const {
    return Peek(ahead).kind == Token::Kind::kSymbol && Peek(ahead).text == s;
  }
  void Expect(const char* symbol) {
    if (!IsSymbol(symbol)) {
      Fail(Peek().offset, std::string("expected '") + symbol + "'" +
                              (Peek().kind == Token::Kind::kEnd ? " at the end"
                                                                : ", found '" + Peek().text + "'"));
    }
    Next();
  }

  int Push(Node n) {
    formula_.nodes.push_back(std::move(n));
    return static_cast<int>(formula_.nodes.size()) - 1;
  }
  int Binary(Node::Op op, int a, int b, int offset) {
    Node n;
    n.op = op;
    n.a = a;
    n.b = b;
    n.offset = offset;
    return Push(std::move(n));
  }

  int ParseImplies() {
    const int a = ParseOr();
    if (!IsWord("implies")) return a;
    const int offset = Next().offset;
    const int b = ParseImplies();
    return Binary(Node::Op::kImplies, a, b, offset);
  }
  int ParseOr() {
    int a = ParseAnd();
    while (IsWord("or")) {
      const int offset = Next().offset;
      a = Binary(Node::Op::kOr, a, ParseAnd(), offset);
    }
    return a;
  }
  int ParseAnd() {
    int a = ParseSince();
    while (IsWord("and")) {
      const int offset = Next().offset;
      a = Binary(Node::Op::kAnd, a, ParseSince(), offset);
    }
    return a;
  }
  int ParseSince() {
    const int a = ParseUnary();
    if (!IsWord("since")) return a;
    Node n;
    n.op = Node::Op::kSince;
    n.offset = Next().offset;
    if (IsSymbol("[")) ParseInterval(&n);
    n.a = a;
    n.b = ParseUnary();
    return Push(std::move(n));
  }

  Bound ParseBound(bool upper) {
    Bound b;
    b.offset = Peek().offset;
    if (IsWord("inf")) {
      if (!upper) Fail(Peek().offset, "a lower bound cannot be 'inf'");
      Next();
      b.infinite = true;
      return b;
    }
    int sign = 1;
    while (true) {
      const Token t = Next();
      if (t.kind == Token::Kind::kNumber) {
        b.number += sign * t.number;
      } else if (t.kind == Token::Kind::kWord && Contains(constants_, t.text)) {
        b.names.emplace_back(sign, t.text);
      } else if (t.kind == Token::Kind::kWord) {
        Fail(t.offset, "unknown constant '" + t.text +
                           "' in a time bound (constants: " + Join(constants_) + ")");
      } else {
        Fail(t.offset, "expected a number or a constant in a time bound");
      }
      if (IsSymbol("+")) {
        sign = 1;
      } else if (IsSymbol("-")) {
        sign = -1;
      } else {
        return b;
      }
      Next();
    }
  }

  void ParseInterval(Node* n) {
    Expect("[");
    n->lo = ParseBound(false);
    Expect(",");
    n->hi = ParseBound(true);
    Expect("]");
    if (n->lo.names.empty() && n->hi.names.empty() && !n->hi.infinite &&
        n->hi.number < n->lo.number) {
      Fail(n->lo.offset, "the interval's lower bound is above its upper bound");
    }
    if (n->lo.names.empty() && n->lo.number < 0.0) {
      Fail(n->lo.offset, "a time bound cannot be negative");
    }
  }

  int ParseUnary() {
    const Token& t = Peek();
    if (IsWord("not")) {
      Next();
      Node n;
      n.op = Node::Op::kNot;
      n.offset = t.offset;
      n.a = ParseUnary();
      return Push(std::move(n));
    }
    if (IsWord("previously")) {
      Node n;
      n.op = Node::Op::kPreviously;
      n.offset = Next().offset;
      n.a = ParseUnary();
      return Push(std::move(n));
    }
    if (IsWord("once") || IsWord("historically")) {
      Node n;
      n.op = IsWord("once") ? Node::Op::kOnce : Node::Op::kHistorically;
      n.offset = Next().offset;
      if (IsSymbol("[")) ParseInterval(&n);
      n.a = ParseUnary();
      return Push(std::move(n));
    }
    if (IsSymbol("(")) {
      Next();
      const int inner = ParseImplies();
      Expect(")");
      return inner;
    }
    if (IsWord("true") || IsWord("false")) {
      Node n;
      n.op = IsWord("true") ? Node::Op::kTrue : Node::Op::kFalse;
      n.offset = Next().offset;
      return Push(std::move(n));
    }
    return ParseAtom();
  }

  Operand ParseOperand() {
    const Token t = Next();
    Operand o;
    o.offset = t.offset;
    if (t.kind == Token::Kind::kNumber) {
      o.kind = Operand::Kind::kNumber;
      o.number = t.number;
      return o;
    }
    if (t.kind == Token::Kind::kSymbol && t.text == "-" && Peek().kind == Token::Kind::kNumber) {
      o.kind = Operand::Kind::kNumber;
      o.number = -Next().number;
      return o;
    }
    if (t.kind != Token::Kind::kWord) {
      Fail(t.offset, t.kind == Token::Kind::kEnd ? "the formula ends where a signal belongs"
                                                 : "expected a signal, found '" + t.text + "'");
    }
    if (t.text == "prev" && IsSymbol("(")) {
      Next();
      const Token s = Next();
      const auto signal = FindSignal(s.text);
      if (s.kind != Token::Kind::kWord || !signal) {
        Fail(s.offset, "prev() takes a signal, found '" + s.text + "'");
      }
      Expect(")");
      o.kind = Operand::Kind::kPrevSignal;
      o.signal = *signal;
      return o;
    }
    if (const auto signal = FindSignal(t.text)) {
      o.kind = Operand::Kind::kSignal;
      o.signal = *signal;
      return o;
    }
    o.kind = Operand::Kind::kName;
    o.name = t.text;
    return o;
  }

  // The kind of value an operand has, for checking a comparison: a signal's kind, or for a name
  // the kind of value it names.
  enum class ValueKind : std::uint8_t { kNumber, kState, kBand, kStrategy, kUnknown };
  ValueKind KindOf(const Operand& o) const {
    switch (o.kind) {
      case Operand::Kind::kNumber:
        return ValueKind::kNumber;
      case Operand::Kind::kSignal:
      case Operand::Kind::kPrevSignal:
        switch (kSignals[static_cast<int>(o.signal)].kind) {
          case SignalKind::kState:
            return ValueKind::kState;
          case SignalKind::kBand:
            return ValueKind::kBand;
          case SignalKind::kNumber:
          case SignalKind::kBool:
            return ValueKind::kNumber;
        }
        return ValueKind::kNumber;
      case Operand::Kind::kName:
        if (o.name == "strategy") return ValueKind::kStrategy;
        if (Contains(constants_, o.name)) return ValueKind::kNumber;
        return ValueKind::kUnknown;
    }
    return ValueKind::kUnknown;
  }

  // A bare word compared with a value of kind `kind`: it must name one of that kind's values.
  void CheckWord(const std::string& word, ValueKind kind, int offset) const {
    static const std::vector<std::string> kStates =
        EnumNames<ControllerState, kNumControllerStates>();
    static const std::vector<std::string> kBands = {"normal", "potential", "hazardous"};
    const std::vector<std::string> strategies = SnagStrategyNames();
    switch (kind) {
      case ValueKind::kState:
        if (!Contains(kStates, word)) {
          Fail(offset, "unknown state '" + word + "' (states: " + Join(kStates) + ")");
        }
        return;
      case ValueKind::kBand:
        if (!Contains(kBands, word)) {
          Fail(offset, "unknown band '" + word + "' (bands: " + Join(kBands) + ")");
        }
        return;
      case ValueKind::kStrategy:
        if (!Contains(strategies, word)) {
          Fail(offset, "unknown strategy '" + word + "' (strategies: " + Join(strategies) + ")");
        }
        return;
      case ValueKind::kNumber:
      case ValueKind::kUnknown:
        Fail(offset, "unknown signal or constant '" + word + "'");
    }
  }

  void CheckComparison(const Node& n) const {
    const ValueKind l = KindOf(n.lhs);
    const ValueKind r = KindOf(n.rhs);
    if (l == ValueKind::kUnknown && r == ValueKind::kUnknown) {
      Fail(n.lhs.offset, "unknown signal or constant '" + n.lhs.name + "'");
    }
    if (l == ValueKind::kUnknown) {
      CheckWord(n.lhs.name, r, n.lhs.offset);
    } else if (r == ValueKind::kUnknown) {
      CheckWord(n.rhs.name, l, n.rhs.offset);
    } else if (l != r) {
      Fail(n.rhs.offset, "these two sides cannot be compared (a number and a name)");
    }
    const ValueKind kind = l == ValueKind::kUnknown ? r : l;
    if (kind != ValueKind::kNumber && n.cmp != Cmp::kEq && n.cmp != Cmp::kNe) {
      Fail(n.offset, "states, bands and strategies compare with == and != only");
    }
  }

  int ParseAtom() {
    const Token first = Peek();
    // A bare word not followed by a comparison: a boolean signal, an event or a request.
    if (first.kind == Token::Kind::kWord && !IsCompareAhead(1)) {
      Next();
      Node n;
      n.offset = first.offset;
      if (const auto signal = FindSignal(first.text)) {
        if (kSignals[static_cast<int>(*signal)].kind != SignalKind::kBool) {
          Fail(first.offset, "'" + first.text + "' is not a true/false signal: compare it (" +
                                 first.text + " > ...)");
        }
        n.op = Node::Op::kBoolSignal;
        n.signal = *signal;
        return Push(std::move(n));
      }
      for (int i = 0; i < kNumEventTypes; ++i) {
        if (first.text == ToString(static_cast<EventType>(i))) {
          n.op = Node::Op::kEvent;
          n.event = static_cast<EventType>(i);
          return Push(std::move(n));
        }
      }
      for (int i = 0; i < kNumRequests; ++i) {
        if (first.text == RequestAtomName(static_cast<Request>(i))) {
          n.op = Node::Op::kRequest;
          n.request = static_cast<Request>(i);
          return Push(std::move(n));
        }
        if (first.text == ActedAtomName(static_cast<Request>(i))) {
          n.op = Node::Op::kActed;
          n.request = static_cast<Request>(i);
          return Push(std::move(n));
        }
      }
      Fail(first.offset, "unknown signal, event or request '" + first.text +
                             "' (signals are listed in controller/verification.md)");
    }
    Node n;
    n.offset = first.offset;
    n.lhs = ParseOperand();
    if (IsWord("in") || (IsWord("not") && IsWord("in", 1))) {
      n.negated = IsWord("not");
      if (n.negated) Next();
      Next();
      n.op = Node::Op::kIn;
      const ValueKind kind = KindOf(n.lhs);
      if (kind != ValueKind::kState && kind != ValueKind::kBand && kind != ValueKind::kStrategy) {
        Fail(n.lhs.offset, "'in' takes a state, band or strategy on its left");
      }
      Expect("{");
      while (true) {
        const Token w = Next();
        if (w.kind != Token::Kind::kWord) Fail(w.offset, "expected a name in the set");
        CheckWord(w.text, kind, w.offset);
        n.names.push_back(w.text);
        if (IsSymbol("}")) break;
        Expect(",");
      }
      Next();
      return Push(std::move(n));
    }
    const Token op = Next();
    static const std::pair<const char*, Cmp> kOps[] = {{"<", Cmp::kLt},  {"<=", Cmp::kLe},
                                                       {">", Cmp::kGt},  {">=", Cmp::kGe},
                                                       {"==", Cmp::kEq}, {"!=", Cmp::kNe}};
    bool found = false;
    for (const auto& [text, cmp] : kOps) {
      if (op.kind == Token::Kind::kSymbol && op.text == text) {
        n.cmp = cmp;
        found = true;
      }
    }
    if (!found) {
      Fail(op.offset,
           op.kind == Token::Kind::kEnd
               ? "the formula ends where a comparison belongs"
               : "expected a comparison (<, <=, >, >=, ==, !=), found '" + op.text + "'");
    }
    n.op = Node::Op::kCompare;
    n.offset = op.offset;
    n.rhs = ParseOperand();
    CheckComparison(n);
    return Push(std::move(n));
  }

  // Whether the token `ahead` starts a comparison or a set membership after an operand.
  [[nodiscard]] bool IsCompareAhead(int ahead) const {
    const Token& t = Peek(ahead);
    if (t.kind == Token::Kind::kSymbol) {
      return t.text == "<" || t.text == "<=" || t.text == ">" || t.text == ">=" || t.text == "==" ||
             t.text == "!=" || t.text == "(";
    }
    return (t.kind == Token::Kind::kWord && t.text == "in") ||
           (t.kind == Token::Kind::kWord && t.text == "not" && IsWord("in", ahead + 1));
  }

  std::string text_;
  const std::vector<std::string>& constants_;
  std::string file_;
  int line_;
  int column_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  Formula formula_;
};

void CollectSignals(const Formula& f, std::vector<Signal>* out) {
  auto add = [out](Signal s) {
    if (std::find(out->begin(), out->end(), s) == out->end()) out->push_back(s);
  };
  for (const Node& n : f.nodes) {
    if (n.op == Node::Op::kBoolSignal) add(n.signal);
    if (n.op == Node::Op::kCompare || n.op == Node::Op::kIn) {
      for (const Operand* o : {&n.lhs, &n.rhs}) {
        if (o->kind == Operand::Kind::kSignal || o->kind == Operand::Kind::kPrevSignal) {
          add(o->signal);
        }
      }
    }
  }
}

}  // namespace

std::string_view ToString(OnViolation v) { return v == OnViolation::kStop ? "stop" : "record"; }

const std::vector<std::string>& BuiltInConstantNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> n = {"potential_snag_n", "hazardous_n",     "recovery_timeout_s",
                                  "reply_timeout_s",  "pause_timeout_s", "min_speed_factor",
                                  "control_period_s", "pain_enabled",    "strategy"};
    for (const BodyRegionInfo& r : kBodyRegions) n.push_back(std::string(r.name) + "_limit_n");
    return n;
  }();
  return kNames;
}

Formula ParseFormula(const std::string& text, const std::vector<std::string>& known_constants,
                     const std::string& file, int line, int column) {
  return Parser(text, known_constants, file, line, column).Parse();
}

PropertySet ParsePropertySet(const YAML::Node& root, const std::string& file) {
  PropertySet set;
  set.file = file;
  YamlMap top(root, file);
  std::vector<std::string> names = BuiltInConstantNames();
  YamlMap constants = top.Map("constants");
  if (const YAML::Node node = top.Node("constants"); node && node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (Contains(names, key)) {
        throw YamlError(
            file, kv.first,
            "constant '" + key + "' is already defined (from the trial's configuration)");
      }
      if (FindSignal(key)) throw YamlError(file, kv.first, "'" + key + "' is a signal's name");
      const double v = constants.Double(key, 0.0);
      if (!std::isfinite(v))
        throw YamlError(file, kv.second, "constant '" + key + "' must be finite");
      set.constants[key] = v;
      names.push_back(key);
    }
  }
  constants.Finish();
  const YAML::Node list = top.Required("properties");
  if (!list.IsSequence() || list.size() == 0) {
    throw YamlError(file, list, "'properties' must be a non-empty list");
  }
  std::set<std::string> seen;
  for (const YAML::Node& item : list) {
    YamlMap m(item, file, "properties[]");
    Property p;
    p.file = file;
    p.name = m.String("name", "");
    if (p.name.empty() || !std::all_of(p.name.begin(), p.name.end(), IsWordChar)) {
      throw YamlError(file, m.Has("name") ? m.Node("name") : item,
                      "every property needs a 'name' of letters, digits and underscores");
    }
    if (!seen.insert(p.name).second) {
      throw YamlError(file, m.Node("name"), "property '" + p.name + "' is defined twice");
    }
    p.source = m.String("source", "");
    p.on_violation = m.Choice("on_violation", "record", {"record", "stop"}) == "stop"
                         ? OnViolation::kStop
                         : OnViolation::kRecord;
    const YAML::Node holds = m.Required("holds");
    if (!holds.IsScalar()) throw YamlError(file, holds, "'holds' must be a formula (a string)");
    p.holds = holds.Scalar();
    p.line = holds.Mark().line + 1;
    // A quoted scalar starts one character after its mark (yaml-cpp tags quoted scalars "!").
    p.column = holds.Mark().column + 1 + (holds.Tag() == "!" ? 1 : 0);
    m.Finish();
    p.formula = ParseFormula(p.holds, names, file, p.line, p.column);
    CollectSignals(p.formula, &p.signals);
    set.properties.push_back(std::move(p));
  }
  top.Finish();
  return set;
}

PropertySet LoadPropertySet(const std::string& path) {
  return ParsePropertySet(LoadYamlFile(path), path);
}

}  // namespace rad::verification
