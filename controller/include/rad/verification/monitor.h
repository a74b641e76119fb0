// Properties compiled to monitors: each frame (one control tick online) updates every property
// in one forward pass over its nodes, in constant memory: no allocation, no lock, bounded work
// per frame. A bounded `once`/`historically`/`since` keeps O(1) state, or a fixed ring of
// kRingSegments runs of true frames when its window has both a lower bound above zero and a
// finite upper bound (controller/verification.md: "Memory").
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rad/controller/controller_config.h"
#include "rad/verification/property.h"
#include "rad/verification/signals.h"

namespace rad::verification {

// The constants a trial's configuration gives the properties (BuiltInConstantNames()).
Constants ConfigConstants(const ControllerConfig& config, double control_period_s = 1e-3);

class Monitor {
 public:
  static constexpr int kRingSegments = 16;

  // Compiles every property of `set` with `trial` constants (and the file's own).
  // @throws ConfigError at the property's formula for a bound that resolves to a negative time or
  // an empty interval, or a built-in constant `trial` lacks.
  Monitor(const PropertySet& set, const Constants& trial);

  // Back to before the first frame.
  void Reset();
  // One frame, in time order. Allocation-free. Returns how many properties turned false in it
  // (a new violation each); `new_violations()` lists them.
  int Step(const Frame& frame);

  [[nodiscard]] int size() const { return static_cast<int>(properties_.size()); }
  [[nodiscard]] const Property& property(int i) const { return properties_[i].spec; }
  // Whether property `i` held at the last frame.
  [[nodiscard]] bool holds(int i) const { return properties_[i].holds; }
  // Violations so far (each a run of frames where the property was false).
  [[nodiscard]] int violations(int i) const { return properties_[i].violations; }
  // The properties that turned false at the last frame, `new_count()` of them.
  [[nodiscard]] const int* new_violations() const { return new_violations_.data(); }
  [[nodiscard]] int new_count() const { return new_count_; }
  // Bytes of per-frame state of property `i` (its nodes, values and rings), and of the whole.
  [[nodiscard]] std::size_t StateBytes(int i) const;
  [[nodiscard]] std::size_t StateBytes() const;

 private:
  struct Segment {
    double start = 0.0;
    double end = 0.0;
  };
  struct Ring {
    std::array<Segment, kRingSegments> seg{};
    int size = 0;
  };
  struct Side {
    int signal = -1;  // -1: the constant `value`
    bool prev = false;
    double value = 0.0;
  };
  struct Op {
    Node::Op op = Node::Op::kTrue;
    int a = -1;  // operand nodes, absolute indices
    int b = -1;
    int signal = 0;
    std::uint32_t mask = 0;  // event, request or set bits
    Cmp cmp = Cmp::kEq;
    Side lhs;
    Side rhs;
    bool negated = false;
    double lo = 0.0;  // interval [s]
    double hi = 0.0;
    bool hi_infinite = true;
    int ring = -1;  // index into rings_, -1 none
    // State.
    bool last = false;  // previously: the operand's value at the last frame
    double earliest = 0.0;
    double latest = 0.0;
    bool has_candidate = false;
    bool last_psi = false;
  };
  struct Compiled {
    Property spec;
    int first = 0;  // its nodes are ops_[first, root]
    int root = 0;
    int rings = 0;
    bool holds = true;
    int violations = 0;
  };

  void Compile(const Property& p, const Constants& constants);
  bool Eval(Op& op, const Frame& f);
  bool StepSince(Op& op, double t, bool phi, bool psi);

  std::vector<Compiled> properties_;
  std::vector<Op> ops_;
  std::vector<char> value_;  // each op's value at the current frame
  std::vector<Ring> rings_;
  std::vector<int> new_violations_;
  int new_count_ = 0;
  std::array<double, kNumSignals> prev_{};
  bool has_prev_ = false;
};

}  // namespace rad::verification
