// The property logic: parsing (errors at file:line:column), the semantics of every operator
// against a direct reading of its definition over random formulas and traces, and the monitor's
// constant memory.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "controller_rig.h"
#include "counting_new.h"
#include "rad/common/config_error.h"
#include "rad/common/yaml_reader.h"
#include "rad/verification/monitor.h"

namespace rad::verification {
namespace {

std::string Shipped() { return std::string(RAD_MODELS_DIR) + "/" + kShippedPropertiesFile; }

PropertySet FromText(const std::string& yaml) {
  return ParsePropertySet(LoadYamlString(yaml, "props.yaml"), "props.yaml");
}

// One property `name: p` holding `formula`, as the file's only entry.
PropertySet One(const std::string& formula, const std::string& constants = "") {
  return FromText((constants.empty() ? "" : "constants: {" + constants + "}\n") +
                  "properties:\n  - name: p\n    holds: \"" + formula + "\"\n");
}

Constants Defaults() { return ConfigConstants(ControllerConfig{}); }

TEST(Properties, TheShippedFileParsesAndEveryPropertySaysWhereItComesFrom) {
  const PropertySet set = LoadPropertySet(Shipped());
  ASSERT_GE(set.properties.size(), 8u);
  for (const Property& p : set.properties) {
    EXPECT_FALSE(p.source.empty()) << p.name;
    EXPECT_FALSE(p.signals.empty() && p.formula.nodes.size() < 2) << p.name;
  }
  const Monitor monitor(set, Defaults());  // and compiles with a configuration's constants
  EXPECT_EQ(monitor.size(), static_cast<int>(set.properties.size()));
}

// Each mistake is reported at its file, line and column, with what is wrong.
struct BadCase {
  const char* yaml;
  int line;
  int column;
  const char* message;
};

class BadProperties : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadProperties, AreRejectedAtFileLineAndColumn) {
  const BadCase& c = GetParam();
  try {
    FromText(c.yaml);
    FAIL() << "accepted: " << c.yaml;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "props.yaml");
    EXPECT_EQ(e.line(), c.line) << e.what();
    if (c.column > 0) {
      EXPECT_EQ(e.column(), c.column) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadProperties,
    ::testing::Values(
        // holds: starts at column 12; the mistake's offset in the formula is added.
        BadCase{"properties:\n  - name: p\n    holds: force_m > 3\n", 3, 12,
                "unknown signal or constant 'force_m'"},
        BadCase{"properties:\n  - name: p\n    holds: force_n > hazardous_n and\n", 3, 37,
                "ends where a signal belongs"},
        BadCase{"properties:\n  - name: p\n    holds: \"state == snag_waiting\"\n", 3, 22,
                "unknown state 'snag_waiting'"},
        BadCase{"properties:\n  - name: p\n    holds: once[2, 1] paused\n", 3, 17,
                "lower bound is above its upper"},
        BadCase{"properties:\n  - name: p\n    holds: once[0, soon] paused\n", 3, 20,
                "unknown constant 'soon'"},
        BadCase{"properties:\n  - name: p\n    holds: force_n\n", 3, 12, "not a true/false signal"},
        BadCase{"properties:\n  - name: p\n    holds: band > hazardous\n", 3, 17,
                "compare with == and != only"},
        BadCase{"properties:\n  - name: p\n    holds: (paused\n", 3, 19, "expected ')'"},
        BadCase{"properties:\n  - name: p\n    holds: paused @ 3\n", 3, 19,
                "unexpected character '@'"},
        BadCase{"properties:\n  - name: p\n    holds: paused\n    when: always\n", 4, 0, "when"},
        BadCase{"properties:\n  - name: p\n    holds: paused\n  - name: p\n    holds: paused\n", 4,
                0, "defined twice"},
        BadCase{"properties:\n  - name: p\n    on_violation: panic\n    holds: paused\n", 3, 0,
                "on_violation"},
        BadCase{"properties:\n  - name: p\n", 2, 0, "holds"},
        BadCase{"constants: {hazardous_n: 3}\nproperties:\n  - name: p\n    holds: paused\n", 1, 0,
                "already defined"},
        BadCase{"constants: {limit: high}\nproperties:\n  - name: p\n    holds: paused\n", 1, 0,
                "limit"},
        BadCase{"properties: []\n", 1, 0, "non-empty list"}));

// A frame at `t` with the given signals, events and requests.
Frame FrameAt(double t, std::initializer_list<std::pair<Signal, double>> values = {},
              std::initializer_list<EventType> events = {}) {
  Frame f;
  f.time_s = t;
  f.value.fill(0.0);
  for (const auto& [s, v] : values) f[s] = v;
  for (EventType e : events) f.AddEvent(e);
  return f;
}

// The verdicts of the property `formula` over `frames`, frame by frame.
std::vector<bool> Verdicts(const std::string& formula, const std::vector<Frame>& frames,
                           const std::string& constants = "") {
  Monitor m(One(formula, constants), Defaults());
  std::vector<bool> out;
  for (const Frame& f : frames) {
    m.Step(f);
    out.push_back(m.holds(0));
  }
  return out;
}

TEST(Semantics, OnceWithABoundLooksBackThatFar) {
  // paused (an event) at 1.0 only; frames every 0.5 s.
  std::vector<Frame> f;
  for (int i = 0; i <= 8; ++i) {
    f.push_back(FrameAt(0.5 * i, {},
                        i == 2 ? std::initializer_list<EventType>{EventType::kPaused}
                               : std::initializer_list<EventType>{}));
  }
  EXPECT_EQ(Verdicts("once[0, 1] paused", f),
            (std::vector<bool>{false, false, true, true, true, false, false, false, false}));
  EXPECT_EQ(Verdicts("once[1, 2] paused", f),
            (std::vector<bool>{false, false, false, false, true, true, true, false, false}));
  EXPECT_EQ(Verdicts("once[1.5, inf] paused", f),
            (std::vector<bool>{false, false, false, false, false, true, true, true, true}));
}

TEST(Semantics, HistoricallySinceAndPreviously) {
  std::vector<Frame> f;
  f.reserve(6);
  const double force[] = {10, 40, 40, 40, 10, 40};
  for (int i = 0; i < 6; ++i) f.push_back(FrameAt(0.1 * i, {{Signal::kForce, force[i]}}));
  EXPECT_EQ(Verdicts("historically[0, 0.2] force_n > 35", f),
            (std::vector<bool>{false, false, false, true, false, false}));
  EXPECT_EQ(Verdicts("previously force_n > 35", f),
            (std::vector<bool>{false, false, true, true, true, false}));
  EXPECT_EQ(Verdicts("force_n > prev(force_n)", f),
            (std::vector<bool>{false, true, false, false, false, true}));
  // force above 35 ever since it was 10
  EXPECT_EQ(Verdicts("force_n > 35 since force_n < 20", f),
            (std::vector<bool>{true, true, true, true, true, true}));
  EXPECT_EQ(Verdicts("force_n > 35 since[0.2, inf] force_n < 20", f),
            (std::vector<bool>{false, false, true, true, false, false}));
}

TEST(Semantics, UnknownValuesSatisfyNoComparisonAndSetsNameStates) {
  std::vector<Frame> f = {
      FrameAt(0.0, {{Signal::kPersonHand, std::nan("")},
                    {Signal::kState, static_cast<double>(ControllerState::kSnagHold)}})};
  EXPECT_EQ(Verdicts("person_hand_force_n > 1", f), std::vector<bool>{false});
  EXPECT_EQ(Verdicts("person_hand_force_n != 1", f), std::vector<bool>{false});
  EXPECT_EQ(Verdicts("state in {snag_hold, snag_prompt}", f), std::vector<bool>{true});
  EXPECT_EQ(Verdicts("state not in {snag_hold}", f), std::vector<bool>{false});
  // The strategy is a constant of the trial: the comparison is decided when compiling.
  EXPECT_EQ(Verdicts("strategy == human", f), std::vector<bool>{true});
  EXPECT_EQ(Verdicts("strategy in {none, autonomous}", f), std::vector<bool>{false});
  // File constants and sums of constants in bounds.
  EXPECT_EQ(Verdicts("once[0, wait_s + control_period_s] true", f, "wait_s: 1"),
            std::vector<bool>{true});
}

// --- Random formulas against the definitions ---------------------------------------------

// A random formula over three boolean atoms (x, y, z = the signals compliant, recovering and
// force_n > 20) and every operator, with bounds on a 0.1 s grid (the frames' grid below).
std::string RandomFormula(std::mt19937& rng, int depth) {
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 2 : 11);
  auto bound = [&] {
    std::uniform_int_distribution<int> a(0, 5);
    std::uniform_int_distribution<int> b(0, 6);
    const int lo = a(rng);
    const int hi = lo + b(rng);
    const bool inf = b(rng) == 0;
    return "[" + std::to_string(lo / 10.0) + ", " +
           (inf ? std::string("inf") : std::to_string(hi / 10.0)) + "]";
  };
  switch (pick(rng)) {
    case 0:
      return "compliant";
    case 1:
      return "recovering";
    case 2:
      return "force_n > 20";
    case 3:
      return "not (" + RandomFormula(rng, depth - 1) + ")";
    case 4:
      return "(" + RandomFormula(rng, depth - 1) + ") and (" + RandomFormula(rng, depth - 1) + ")";
    case 5:
      return "(" + RandomFormula(rng, depth - 1) + ") or (" + RandomFormula(rng, depth - 1) + ")";
    case 6:
      return "(" + RandomFormula(rng, depth - 1) + ") implies (" + RandomFormula(rng, depth - 1) +
             ")";
    case 7:
      return "previously (" + RandomFormula(rng, depth - 1) + ")";
    case 8:
      return "once" + bound() + " (" + RandomFormula(rng, depth - 1) + ")";
    case 9:
      return "historically" + bound() + " (" + RandomFormula(rng, depth - 1) + ")";
    case 10:
      return "(" + RandomFormula(rng, depth - 1) + ") since" + bound() + " (" +
             RandomFormula(rng, depth - 1) + ")";
    default:
      return "(" + RandomFormula(rng, depth - 1) + ") since (" + RandomFormula(rng, depth - 1) +
             ")";
  }
}

// The definitions, evaluated from scratch at frame i over the whole trace (point semantics).
class Reference {
 public:
  explicit Reference(const std::vector<Frame>& frames) : f_(frames) {}
  bool Eval(const Formula& formula, int node, int i) const {
    const Node& n = formula.nodes[node];
    auto sub = [&](int child, int j) { return Eval(formula, child, j); };
    auto in = [&](int j) {
      const double d = f_[i].time_s - f_[j].time_s;
      const double lo = n.lo.number;
      const double hi = n.hi.infinite ? 1e300 : n.hi.number;
      return d >= lo - 1e-9 && d <= hi + 1e-9;
    };
    switch (n.op) {
      case Node::Op::kTrue:
        return true;
      case Node::Op::kFalse:
        return false;
      case Node::Op::kBoolSignal:
        return f_[i][n.signal] > 0.5;
      case Node::Op::kCompare:
        return f_[i][n.lhs.signal] > n.rhs.number;
      case Node::Op::kNot:
        return !sub(n.a, i);
      case Node::Op::kAnd:
        return sub(n.a, i) && sub(n.b, i);
      case Node::Op::kOr:
        return sub(n.a, i) || sub(n.b, i);
      case Node::Op::kImplies:
        return !sub(n.a, i) || sub(n.b, i);
      case Node::Op::kPreviously:
        return i > 0 && sub(n.a, i - 1);
      case Node::Op::kOnce:
        for (int j = i; j >= 0; --j) {
          if (in(j) && sub(n.a, j)) return true;
        }
        return false;
      case Node::Op::kHistorically:
        for (int j = i; j >= 0; --j) {
          if (in(j) && !sub(n.a, j)) return false;
        }
        return true;
      case Node::Op::kSince:
        for (int j = i; j >= 0; --j) {
          if (in(j) && sub(n.b, j)) {
            bool held = true;
            for (int k = j + 1; k <= i && held; ++k) held = sub(n.a, k);
            if (held) return true;
          }
        }
        return false;
      default:
        ADD_FAILURE() << "operator not in the random formulas";
        return false;
    }
  }

 private:
  const std::vector<Frame>& f_;
};

TEST(Semantics, RandomFormulasAgreeWithTheDefinitionsOnEveryFrame) {
  int checked = 0;
  for (int seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const std::string formula = RandomFormula(rng, 3);
    // 60 frames on a 0.1 s grid, atoms flipping at random; the window of a bounded operator
    // holds at most 12 frames, so its ring never fills and the monitor is exact.
    std::vector<Frame> frames;
    std::bernoulli_distribution flip(0.3);
    bool x = false;
    bool y = false;
    bool z = false;
    for (int i = 0; i < 60; ++i) {
      x = flip(rng) ? !x : x;
      y = flip(rng) ? !y : y;
      z = flip(rng) ? !z : z;
      frames.push_back(FrameAt(0.1 * i, {{Signal::kCompliant, x ? 1.0 : 0.0},
                                         {Signal::kRecovering, y ? 1.0 : 0.0},
                                         {Signal::kForce, z ? 30.0 : 10.0}}));
    }
    const PropertySet set = One(formula);
    Monitor m(set, Defaults());
    const Reference ref(frames);
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
      m.Step(frames[i]);
      const bool expected =
          ref.Eval(set.properties[0].formula, set.properties[0].formula.root(), i);
      ASSERT_EQ(m.holds(0), expected) << "seed " << seed << " frame " << i << ": " << formula;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 300 * 60);
}

// Unbounded windows and windows from 0 keep O(1) state, exact on any timing: irregular frames.
TEST(Semantics, OneSidedWindowsAreExactOnIrregularFrames) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dt(0.001, 0.2);
  std::bernoulli_distribution flip(0.2);
  std::vector<Frame> frames;
  double t = 0.0;
  bool x = false;
  bool y = false;
  for (int i = 0; i < 400; ++i) {
    t += dt(rng);
    x = flip(rng) ? !x : x;
    y = flip(rng) ? !y : y;
    frames.push_back(
        FrameAt(t, {{Signal::kCompliant, x ? 1.0 : 0.0}, {Signal::kRecovering, y ? 1.0 : 0.0}}));
  }
  for (const char* formula :
       {"once[0, 0.37] compliant", "once[0.55, inf] compliant", "historically[0, 0.41] recovering",
        "compliant since[0, 0.5] recovering", "compliant since[0.3, inf] recovering",
        "historically[0.2, inf] compliant"}) {
    const PropertySet set = One(formula);
    Monitor m(set, Defaults());
    const Reference ref(frames);
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
      m.Step(frames[i]);
      ASSERT_EQ(m.holds(0),
                ref.Eval(set.properties[0].formula, set.properties[0].formula.root(), i))
          << formula << " at frame " << i;
    }
  }
}

TEST(Monitor, CountsEachRunOfFalseFramesAsOneViolation) {
  std::vector<Frame> f;
  const double force[] = {10, 40, 40, 10, 40, 10};
  Monitor m(One("force_n < 35"), Defaults());
  int turned_false = 0;
  for (int i = 0; i < 6; ++i)
    turned_false += m.Step(FrameAt(0.1 * i, {{Signal::kForce, force[i]}}));
  EXPECT_EQ(turned_false, 2);
  EXPECT_EQ(m.violations(0), 2);
  m.Reset();
  EXPECT_EQ(m.violations(0), 0);
  EXPECT_TRUE(m.holds(0));
}

TEST(Monitor, StepsInConstantMemoryWithoutAllocating) {
  Monitor m(LoadPropertySet(Shipped()), Defaults());
  const std::size_t bytes = m.StateBytes();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 60.0);
  const long before = testing::AllocationCount();
  for (int i = 0; i < 20000; ++i) {
    Frame f = FrameAt(0.001 * i, {{Signal::kForce, u(rng)}, {Signal::kPersonHand, u(rng) * 3.0}});
    if (i % 97 == 0) f.AddEvent(EventType::kSnagEscalated);
    m.Step(f);
  }
  EXPECT_EQ(testing::AllocationCount() - before, 0);
  EXPECT_EQ(m.StateBytes(), bytes);
  EXPECT_LT(bytes, 64u * 1024u);  // every shipped property's state together
}

// A property with a window bounded on both sides (a ring of runs) still answers within its
// bounds when more runs come than the ring holds: the oldest merge (documented over-estimate).
TEST(Monitor, ABoundedWindowWithManyRunsStaysBounded) {
  Monitor m(One("not once[0.5, 1] compliant"), Defaults());
  const std::size_t bytes = m.StateBytes();
  int violations = 0;
  for (int i = 0; i < 2000; ++i) {
    violations += m.Step(FrameAt(0.001 * i, {{Signal::kCompliant, (i / 3) % 2 == 0 ? 1.0 : 0.0}}));
  }
  EXPECT_EQ(m.StateBytes(), bytes);
  EXPECT_EQ(violations, 1);  // true from 0.5 s on, never false again
}

// In the tick: a property marked `stop` that turns false starts the safe abort; one marked
// `record` only logs its event.
TEST(OnlineMonitor, AStopPropertyStartsTheSafeAbortAndARecordOneOnlyLogs) {
  for (const bool stop : {true, false}) {
    const PropertySet set =
        FromText(std::string("properties:\n  - name: short_path\n    on_violation: ") +
                 (stop ? "stop" : "record") + "\n    holds: path_progress_m < 0.05\n");
    const ControllerConfig cfg = testing::FastConfig();
    testing::Rig rig(cfg);
    Monitor monitor(set, ConfigConstants(cfg));
    rig.controller().AttachMonitor(&monitor);
    rig.Begin();
    ASSERT_TRUE(rig.RunToEnd(60.0));
    ASSERT_EQ(rig.Count(EventType::kPropertyViolated), 1);
    const Event* v = rig.First(EventType::kPropertyViolated);
    EXPECT_EQ(v->As<ev::PropertyViolated>()->property, 0);
    EXPECT_EQ(v->As<ev::PropertyViolated>()->stops, stop);
    if (stop) {
      ASSERT_NE(rig.First(EventType::kAbortStarted), nullptr);
      EXPECT_EQ(rig.First(EventType::kAbortStarted)->As<ev::AbortStarted>()->reason,
                AbortReason::kPropertyViolated);
      EXPECT_EQ(rig.controller().state(), ControllerState::kAborted);
    } else {
      EXPECT_EQ(rig.First(EventType::kAbortStarted), nullptr);
      EXPECT_EQ(rig.controller().state(), ControllerState::kCompleted);
    }
  }
}

}  // namespace
}  // namespace rad::verification
