#include "rad/verification/monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rad/common/config_error.h"

namespace rad::verification {
namespace {

// Times are compared with this slack: frame times accumulate floating-point error [s].
constexpr double kTimeSlackS = 1e-9;

[[noreturn]] void Fail(const Property& p, int offset, const std::string& what) {
  throw ConfigError(p.file, p.line, p.column + offset,
                    "property '" + p.name + "': " + what + " in '" + p.holds + "'");
}

double Resolve(const Property& p, const Bound& b, const Constants& constants) {
  if (b.infinite) return std::numeric_limits<double>::infinity();
  double v = b.number;
  for (const auto& [sign, name] : b.names) {
    const auto it = constants.find(name);
    if (it == constants.end() || !std::holds_alternative<double>(it->second)) {
      Fail(p, b.offset, "the constant '" + name + "' has no numeric value here");
    }
    v += sign * std::get<double>(it->second);
  }
  if (!(v >= 0.0)) Fail(p, b.offset, "the time bound comes to " + std::to_string(v) + " s");
  return v;
}

bool CompareValues(double l, Cmp cmp, double r) {
  if (std::isnan(l) || std::isnan(r)) return false;  // an unknown value satisfies no comparison
  switch (cmp) {
    case Cmp::kLt:
      return l < r;
    case Cmp::kLe:
      return l <= r;
    case Cmp::kGt:
      return l > r;
    case Cmp::kGe:
      return l >= r;
    case Cmp::kEq:
      return l == r;
    case Cmp::kNe:
      return l != r;
  }
  return false;
}

}  // namespace

Constants ConfigConstants(const ControllerConfig& config, double control_period_s) {
  Constants c;
  c["potential_snag_n"] = config.force.potential_snag_n;
  c["hazardous_n"] = config.force.hazardous_n;
  c["recovery_timeout_s"] = config.snag.recovery_timeout_s;
  c["reply_timeout_s"] = config.snag.reply_timeout_s;
  c["pause_timeout_s"] = config.motion.pause_timeout_s;
  c["min_speed_factor"] = config.pain.min_speed_factor;
  c["control_period_s"] = control_period_s;
  c["pain_enabled"] = config.pain.enabled ? 1.0 : 0.0;
  c["strategy"] = config.snag.strategy;
  for (const BodyRegionInfo& r : kBodyRegions) {
    c[std::string(r.name) + "_limit_n"] = r.quasi_static_limit_n;
  }
  return c;
}

Monitor::Monitor(const PropertySet& set, const Constants& trial) {
  Constants constants = trial;
  for (const auto& [name, value] : set.constants) constants[name] = value;
  for (const std::string& name : BuiltInConstantNames()) {
    if (!constants.contains(name)) {
      throw ConfigError(set.file, 0, 0, "the trial gives no value for the constant '" + name + "'");
    }
  }
  for (const Property& p : set.properties) Compile(p, constants);
  value_.assign(ops_.size(), 0);
  new_violations_.assign(properties_.size(), -1);
  Reset();
}

void Monitor::Compile(const Property& p, const Constants& constants) {
  Compiled c;
  c.spec = p;
  c.first = static_cast<int>(ops_.size());
  const Formula& f = p.formula;
  // A word on one side of a comparison with a constant `strategy` on the other folds to a truth
  // value now; every other name becomes a number.
  auto side = [&](const Operand& o, const Operand& other, Side* s) -> bool {
    switch (o.kind) {
      case Operand::Kind::kNumber:
        s->value = o.number;
        return true;
      case Operand::Kind::kSignal:
      case Operand::Kind::kPrevSignal:
        s->signal = static_cast<int>(o.signal);
        s->prev = o.kind == Operand::Kind::kPrevSignal;
        return true;
      case Operand::Kind::kName:
        break;
    }
    if (const auto it = constants.find(o.name); it != constants.end()) {
      if (std::holds_alternative<double>(it->second)) {
        s->value = std::get<double>(it->second);
        return true;
      }
      return false;  // a word constant: folded by the caller
    }
    if (other.kind == Operand::Kind::kSignal || other.kind == Operand::Kind::kPrevSignal) {
      const int index = EnumValue(kSignals[static_cast<int>(other.signal)].kind, o.name);
      if (index < 0) {
        Fail(p, o.offset,
             "'" + o.name + "' is not a value of " +
                 std::string(kSignals[static_cast<int>(other.signal)].name));
      }
      s->value = index;
      return true;
    }
    return false;
  };
  auto word_of = [&](const Operand& o) -> std::string {
    if (const auto it = constants.find(o.name);
        it != constants.end() && std::holds_alternative<std::string>(it->second)) {
      return std::get<std::string>(it->second);
    }
    return o.name;
  };
  for (const Node& n : f.nodes) {
    Op op;
    op.op = n.op;
    op.a = n.a < 0 ? -1 : c.first + n.a;
    op.b = n.b < 0 ? -1 : c.first + n.b;
    switch (n.op) {
      case Node::Op::kBoolSignal:
        op.signal = static_cast<int>(n.signal);
        break;
      case Node::Op::kEvent:
        op.mask = 1U << static_cast<unsigned>(n.event);
        break;
      case Node::Op::kRequest:
      case Node::Op::kActed:
        op.mask = 1U << static_cast<unsigned>(n.request);
        break;
      case Node::Op::kCompare: {
        op.cmp = n.cmp;
        const bool l = side(n.lhs, n.rhs, &op.lhs);
        const bool r = side(n.rhs, n.lhs, &op.rhs);
        if (!l || !r) {
          // Two words (the strategy and a strategy's name): true or false for the whole run.
          const bool equal = word_of(n.lhs) == word_of(n.rhs);
          op.op = (equal == (n.cmp == Cmp::kEq)) ? Node::Op::kTrue : Node::Op::kFalse;
        }
        break;
      }
      case Node::Op::kIn: {
        op.negated = n.negated;
        if (n.lhs.kind == Operand::Kind::kName) {
          const std::string w = word_of(n.lhs);
          const bool member = std::find(n.names.begin(), n.names.end(), w) != n.names.end();
          op.op = member != n.negated ? Node::Op::kTrue : Node::Op::kFalse;
          break;
        }
        op.lhs.signal = static_cast<int>(n.lhs.signal);
        op.lhs.prev = n.lhs.kind == Operand::Kind::kPrevSignal;
        for (const std::string& w : n.names) {
          op.mask |= 1U << static_cast<unsigned>(EnumValue(kSignals[op.lhs.signal].kind, w));
        }
        break;
      }
      case Node::Op::kOnce:
      case Node::Op::kHistorically:
      case Node::Op::kSince: {
        op.lo = Resolve(p, n.lo, constants);
        op.hi = Resolve(p, n.hi, constants);
        op.hi_infinite = n.hi.infinite;
        if (op.hi < op.lo)
          Fail(p, n.lo.offset, "the interval is empty (its lower bound is above its upper)");
        if (op.lo > 0.0 && !op.hi_infinite) {
          op.ring = static_cast<int>(rings_.size());
          rings_.emplace_back();
          ++c.rings;
        }
        break;
      }
      default:
        break;
    }
    ops_.push_back(op);
  }
  c.root = static_cast<int>(ops_.size()) - 1;
  properties_.push_back(std::move(c));
}

void Monitor::Reset() {
  for (Op& op : ops_) {
    op.last = false;
    op.has_candidate = false;
    op.last_psi = false;
    op.earliest = op.latest = 0.0;
  }
  for (Ring& r : rings_) r.size = 0;
  for (Compiled& c : properties_) {
    c.holds = true;
    c.violations = 0;
  }
  new_count_ = 0;
  has_prev_ = false;
}

// `phi since[lo, hi] psi` at time t: some frame t' <= t with psi and t - t' in [lo, hi], and phi
// at every frame after t' up to t. Candidates are the psi frames since phi last failed.
bool Monitor::StepSince(Op& op, double t, bool phi, bool psi) {
  Ring* ring = op.ring >= 0 ? &rings_[op.ring] : nullptr;
  bool extend = op.last_psi;
  if (!phi) {
    op.has_candidate = false;
    if (ring != nullptr) ring->size = 0;
    extend = false;
  }
  if (psi) {
    if (!op.has_candidate) op.earliest = t;
    op.has_candidate = true;
    op.latest = t;
    if (ring != nullptr) {
      if (extend && ring->size > 0) {
        ring->seg[ring->size - 1].end = t;
      } else {
        if (ring->size == kRingSegments) {
          // Full: the two oldest runs merge (the gap between them then counts as true).
          ring->seg[1].start = ring->seg[0].start;
          std::copy(ring->seg.begin() + 1, ring->seg.begin() + ring->size, ring->seg.begin());
          --ring->size;
        }
        ring->seg[ring->size++] = {t, t};
      }
    }
  }
  op.last_psi = psi;
  if (!op.has_candidate) return false;
  if (ring == nullptr) {
    if (op.hi_infinite) return t - op.earliest >= op.lo - kTimeSlackS;
    return t - op.latest <= op.hi + kTimeSlackS;  // lo is 0
  }
  // Runs that ended before the window are gone for good.
  int drop = 0;
  while (drop < ring->size && ring->seg[drop].end < t - op.hi - kTimeSlackS) ++drop;
  if (drop > 0) {
    std::copy(ring->seg.begin() + drop, ring->seg.begin() + ring->size, ring->seg.begin());
    ring->size -= drop;
  }
  if (ring->size == 0) op.has_candidate = false;
  return ring->size > 0 && ring->seg[0].start <= t - op.lo + kTimeSlackS;
}

bool Monitor::Eval(Op& op, const Frame& f) {
  auto read = [&](const Side& s) {
    if (s.signal < 0) return s.value;
    if (s.prev) return has_prev_ ? prev_[s.signal] : std::numeric_limits<double>::quiet_NaN();
    return f.value[s.signal];
  };
  switch (op.op) {
    case Node::Op::kTrue:
      return true;
    case Node::Op::kFalse:
      return false;
    case Node::Op::kBoolSignal:
      return f.value[op.signal] > 0.5;
    case Node::Op::kEvent:
      return (f.events & op.mask) != 0;
    case Node::Op::kRequest:
      return (f.requests & op.mask) != 0;
    case Node::Op::kActed:
      return (f.acted & op.mask) != 0;
    case Node::Op::kCompare:
      return CompareValues(read(op.lhs), op.cmp, read(op.rhs));
    case Node::Op::kIn: {
      const double v = read(op.lhs);
      if (std::isnan(v)) return false;
      const bool member = (op.mask & (1U << static_cast<unsigned>(v))) != 0;
      return member != op.negated;
    }
    case Node::Op::kNot:
      return value_[op.a] == 0;
    case Node::Op::kAnd:
      return value_[op.a] != 0 && value_[op.b] != 0;
    case Node::Op::kOr:
      return value_[op.a] != 0 || value_[op.b] != 0;
    case Node::Op::kImplies:
      return value_[op.a] == 0 || value_[op.b] != 0;
    case Node::Op::kPreviously: {
      const bool out = op.last;
      op.last = value_[op.a] != 0;
      return out;
    }
    case Node::Op::kOnce:
      return StepSince(op, f.time_s, true, value_[op.a] != 0);
    case Node::Op::kHistorically:
      // historically[lo, hi] a == not once[lo, hi] not a
      return !StepSince(op, f.time_s, true, value_[op.a] == 0);
    case Node::Op::kSince:
      return StepSince(op, f.time_s, value_[op.a] != 0, value_[op.b] != 0);
  }
  return false;
}

int Monitor::Step(const Frame& frame) {
  new_count_ = 0;
  const int n = static_cast<int>(ops_.size());
  for (int i = 0; i < n; ++i) value_[i] = Eval(ops_[i], frame) ? 1 : 0;
  for (int i = 0; i < size(); ++i) {
    Compiled& c = properties_[i];
    const bool holds = value_[c.root] != 0;
    if (!holds && c.holds) {
      ++c.violations;
      new_violations_[new_count_++] = i;
    }
    c.holds = holds;
  }
  prev_ = frame.value;
  has_prev_ = true;
  return new_count_;
}

std::size_t Monitor::StateBytes(int i) const {
  const Compiled& c = properties_[i];
  const std::size_t nodes =
      static_cast<std::size_t>(c.root) - static_cast<std::size_t>(c.first) + 1;
  return nodes * (sizeof(Op) + sizeof(char)) + static_cast<std::size_t>(c.rings) * sizeof(Ring);
}

std::size_t Monitor::StateBytes() const {
  std::size_t total = sizeof(*this) + sizeof(int) * new_violations_.size();
  for (int i = 0; i < size(); ++i) total += StateBytes(i);
  return total;
}

}  // namespace rad::verification
