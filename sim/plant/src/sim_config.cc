#include "rad/sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <utility>

namespace rad::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::max();

const std::vector<std::string> kKinds{"fabric_caught", "direct_force"};
const std::vector<std::string> kAnchors{"upper_arm", "forearm", "hand", "robot", "world", "limb"};
const std::vector<std::string> kReleases{"person_help", "retraction", "never"};

template <typename E>
std::vector<std::pair<std::string, E>> Named(const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, E>> out;
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], static_cast<E>(i));
  return out;
}

FieldTable<PhysicsConfig> PhysicsFields() {
  using P = PhysicsConfig;
  FieldTable<P> t;
  t.Double("timestep_s", &P::timestep_s, 1e-5, 0.01, "s", "MuJoCo step")
      .Int("solver_iterations", &P::solver_iterations, 1, 1000, "", "Newton iterations cap")
      .Double("control_period_s", &P::control_period_s, 1e-4, 0.1, "s",
              "ArmBackend period (the Panda's 1 kHz); a whole multiple of timestep_s")
      .Choice("solver", &P::solver, {"Newton", "CG", "PGS"}, "MuJoCo solver")
      .Double("tolerance", &P::tolerance, 0.0, 1.0, "",
              "solver stop criterion (relative cost improvement)")
      .Choice("jacobian", &P::jacobian, {"dense", "sparse"}, "constraint Jacobian")
      .Check([](const P& c, const YamlMap& m) {
        const double ratio = c.control_period_s / c.timestep_s;
        if (std::abs(ratio - std::round(ratio)) > 1e-9) {
          throw m.ErrorAt(m.node(),
                          "'physics.control_period_s' must be a whole multiple of "
                          "'physics.timestep_s'");
        }
      });
  return t;
}

FieldTable<RobotConfig> RobotFields() {
  using R = RobotConfig;
  FieldTable<R> t;
  t.String("model_file", &R::model_file, "the arm's MJCF, relative to the models folder")
      .Doubles("seed_q_rad", &R::seed_q_rad, -4.0, 4.0, "rad",
               "start-pose IK seed, and the pose when the hand is unreachable")
      .Bool("start_at_hand", &R::start_at_hand,
            "place the TCP on the hand (plus cuff offset) at start")
      .Bool("gravity_compensation", &R::gravity_compensation,
            "add the arm's gravity torques, as the real robot does")
      .Double("brake_stiffness_nm_per_rad", &R::brake_stiffness_nm_per_rad, 0.0, 1e5, "N m/rad",
              "joint hold while the user stop is pressed")
      .Double("brake_damping_nms_per_rad", &R::brake_damping_nms_per_rad, 0.0, 1e4, "N m s/rad",
              "joint damping of that hold");
  return t;
}

FieldTable<GripperConfig> GripperFields() {
  using G = GripperConfig;
  FieldTable<G> t;
  t.Double("open_width_m", &G::open_width_m, 0.0, 0.08, "m", "both fingers fully open")
      .Double("closed_width_m", &G::closed_width_m, 0.0, 0.08, "m", "fingers on the fabric")
      .Double("capture_radius_m", &G::capture_radius_m, 0.0, 0.5, "m",
              "the cuff must be this close to the TCP to be grasped")
      .Bool("start_grasped", &G::start_grasped, "the participant put the garment in the gripper");
  return t;
}

FieldTable<ForceSensorConfig> ForceFields() {
  using F = ForceSensorConfig;
  FieldTable<F> t;
  t.Doubles("bias_n", &F::bias_n, -100.0, 100.0, "N", "constant force bias")
      .Doubles("bias_nm", &F::bias_nm, -10.0, 10.0, "N m", "constant torque bias")
      .Double("noise_std_n", &F::noise_std_n, 0.0, 100.0, "N", "white noise per force axis")
      .Double("noise_std_nm", &F::noise_std_nm, 0.0, 10.0, "N m", "white noise per torque axis")
      .Double("cutoff_hz", &F::cutoff_hz, -1.0, 1e4, "Hz", "first-order low-pass; <= 0 disables it")
      .Bool("reflex_enabled", &F::reflex_enabled,
            "the robot's collision reflex, applied by the runner's robot model in front of the "
            "simulator (off: the strategy acts)")
      .Double("reflex_threshold_n", &F::reflex_threshold_n, 0.0, 1e4, "N",
              "|F| above this stops the robot");
  return t;
}

FieldTable<PoseSensorConfig> PoseFields() {
  using P = PoseSensorConfig;
  FieldTable<P> t;
  t.Double("rate_hz", &P::rate_hz, 0.1, 1000.0, "Hz", "frames per second")
      .Double("latency_s", &P::latency_s, 0.0, 5.0, "s", "capture-to-delivery delay")
      .Double("noise_std_m", &P::noise_std_m, 0.0, 1.0, "m", "per-axis Gaussian noise per keypoint")
      .Double("dropout_probability", &P::dropout_probability, 0.0, 1.0, "",
              "probability that a frame loses the person");
  return t;
}

FieldTable<PersonConfig> PersonFields() {
  using P = PersonConfig;
  FieldTable<P> t;
  t.String("posture", &P::posture, "a posture of the posture library")
      .String("postures_file", &P::postures_file,
              "the posture library, relative to the models folder")
      .Doubles("shoulder_in_base_m", &P::shoulder_in_base_m, -3.0, 3.0, "m",
               "the seat is placed so that the left shoulder joint lands here (base frame)")
      .Double("facing_yaw_rad", &P::facing_yaw_rad, -7.0, 7.0, "rad",
              "torso forward axis yaw; pi: facing the robot")
      .Double("upper_arm_length_m", &P::upper_arm_length_m, 0.1, 0.6, "m", "shoulder to elbow")
      .Double("forearm_length_m", &P::forearm_length_m, 0.1, 0.5, "m", "elbow to wrist")
      .Double("hand_length_m", &P::hand_length_m, 0.05, 0.4, "m", "wrist to fingertips")
      .Double("upper_arm_radius_m", &P::upper_arm_radius_m, 0.01, 0.1, "m", "0.30 m circumference")
      .Double("elbow_radius_m", &P::elbow_radius_m, 0.01, 0.1, "m", "0.27 m circumference")
      .Double("wrist_radius_m", &P::wrist_radius_m, 0.01, 0.1, "m", "0.17 m circumference")
      .Double("hand_radius_m", &P::hand_radius_m, 0.01, 0.1, "m",
              "with the hoops: a flat hand as a capsule, fingers together")
      .Double("hand_width_m", &P::hand_width_m, 0.03, 0.15, "m",
              "with the tube: palm breadth across the knuckles")
      .Double("hand_thickness_m", &P::hand_thickness_m, 0.01, 0.08, "m", "palm, back to front")
      .Bool("fist", &P::fist, "fingers clenched: a shorter, thicker hand")
      .Bool("thumb_along_palm", &P::thumb_along_palm,
            "thumb tucked in along the palm (else pointing a little out, where a cuff catches)")
      .Double("upper_arm_mass_kg", &P::upper_arm_mass_kg, 0.1, 10.0, "kg", "upper arm mass")
      .Double("forearm_mass_kg", &P::forearm_mass_kg, 0.1, 10.0, "kg", "forearm mass")
      .Double("hand_mass_kg", &P::hand_mass_kg, 0.05, 5.0, "kg", "hand mass")
      .Double("shoulder_stiffness_nm_per_rad", &P::shoulder_stiffness_nm_per_rad, 1.0, 1e4,
              "N m/rad", "muscle tone holding the posture")
      .Double("elbow_stiffness_nm_per_rad", &P::elbow_stiffness_nm_per_rad, 1.0, 1e4, "N m/rad",
              "elbow muscle tone")
      .Double("wrist_stiffness_nm_per_rad", &P::wrist_stiffness_nm_per_rad, 1.0, 1e4, "N m/rad",
              "wrist muscle tone")
      .Double("skin_friction", &P::skin_friction, 0.0, 3.0, "",
              "sleeve fabric on skin or clothing");
  return t;
}

FieldTable<TubeConfig> TubeFields() {
  using T = TubeConfig;
  FieldTable<T> t;
  t.Int("segments", &T::segments, 12, 40, "", "rings from the armhole (0, held) to the cuff")
      .Int("ring_sides", &T::ring_sides, 4, 24, "", "capsules per ring")
      .Double("length_m", &T::length_m, 0.2, 1.2, "m", "armhole to cuff, laid flat")
      .Double("armhole_circumference_m", &T::armhole_circumference_m, 0.2, 1.0, "m",
              "the held opening")
      .Double("cuff_circumference_m", &T::cuff_circumference_m, 0.15, 1.0, "m",
              "a flat hand only just passes through")
      .Double("thread_radius_m", &T::thread_radius_m, 0.001, 0.02, "m", "capsule radius")
      .Double("mass_kg", &T::mass_kg, 0.01, 2.0, "kg", "the whole sleeve (a jacket's: 0.1-0.2)")
      .Double("start_spacing_m", &T::start_spacing_m, 0.0, 0.2, "m",
              "ring spacing at start (gathered on the hand); 0: laid out at length_m")
      .Double("min_spacing_m", &T::min_spacing_m, 0.0, 0.2, "m",
              "closest ring spacing (the fabric bunched up)")
      .Double("stretch", &T::stretch, 0.0, 1.0, "",
              "extra length the fabric gives when pulled taut, share of length_m")
      .Double("bend_stiffness_nm_per_rad", &T::bend_stiffness_nm_per_rad, 0.0, 100.0, "N m/rad",
              "hinges between rings")
      .Double("bend_damping_nms_per_rad", &T::bend_damping_nms_per_rad, 0.0, 10.0, "N m s/rad",
              "hinges between rings")
      .Double("slide_stiffness_n_per_m", &T::slide_stiffness_n_per_m, 0.0, 1000.0, "N/m",
              "back toward the start spacing")
      .Double("slide_damping_ns_per_m", &T::slide_damping_ns_per_m, 0.0, 100.0, "N s/m",
              "slide joints between rings")
      .Double("joint_armature", &T::joint_armature, 0.0, 1.0, "kg m^2, kg",
              "bend and slide armature; steadies the light rings")
      .Int("hinges_per_ring", &T::hinges_per_ring, 1, 2, "",
           "1: one bend hinge per ring, axes alternating; 2: both axes at every ring")
      .Double("slide_friction_n", &T::slide_friction_n, 0.0, 50.0, "N",
              "dry friction in the slides: gathered fabric stays gathered")
      .Double("bend_friction_nm", &T::bend_friction_nm, 0.0, 10.0, "N m",
              "dry friction in the bend hinges: a draped sleeve keeps its shape")
      .Check([](const T& c, const YamlMap& m) {
        const double natural = c.length_m / (c.segments - 1);
        const double start = c.start_spacing_m > 0.0 ? c.start_spacing_m : natural;
        if (!(c.min_spacing_m <= start && start <= natural)) {
          throw m.ErrorAt(m.node(),
                          "'sleeve.tube' needs min_spacing_m <= start_spacing_m <= "
                          "length_m / (segments - 1)");
        }
      });
  return t;
}

FieldTable<SleeveConfig> SleeveFields() {
  using S = SleeveConfig;
  FieldTable<S> t;
  t.Choice("model", &S::model, {"tube", "hoops"},
           "the tapered tube (sleeve.tube), or six equal rigid hoops (the keys below)")
      .Section("tube", &S::tube, TubeFields())
      .Int("rings", &S::rings, 2, 40, "", "ring 0 is the one the gripper holds")
      .Int("ring_sides", &S::ring_sides, 4, 24, "", "capsules per ring")
      .Double("ring_radius_m", &S::ring_radius_m, 0.03, 0.2, "m",
              "opening of ~0.47 m circumference")
      .Double("thread_radius_m", &S::thread_radius_m, 0.001, 0.02, "m", "capsule radius")
      .Double("ring_mass_kg", &S::ring_mass_kg, 0.001, 1.0, "kg", "mass of one ring")
      .Double("bunched_spacing_m", &S::bunched_spacing_m, 0.0, 0.2, "m",
              "spacing at start (gathered on the hand)")
      .Double("min_spacing_m", &S::min_spacing_m, 0.0, 0.2, "m", "closest ring spacing")
      .Double("max_spacing_m", &S::max_spacing_m, 0.005, 0.3, "m",
              "fabric length between rings when pulled taut")
      .Double("bend_stiffness_nm_per_rad", &S::bend_stiffness_nm_per_rad, 0.0, 100.0, "N m/rad",
              "ball joints between rings")
      .Double("bend_damping_nms_per_rad", &S::bend_damping_nms_per_rad, 0.0, 10.0, "N m s/rad",
              "ball joints between rings")
      .Double("slide_stiffness_n_per_m", &S::slide_stiffness_n_per_m, 0.0, 1000.0, "N/m",
              "gathers the fabric back toward the bunched spacing")
      .Double("slide_damping_ns_per_m", &S::slide_damping_ns_per_m, 0.0, 100.0, "N s/m",
              "slide joints between rings")
      .Double("joint_armature", &S::joint_armature, 0.0, 1.0, "kg m^2, kg",
              "bend and slide armature; steadies the light rings")
      .Check([](const S& c, const YamlMap& m) {
        if (!(c.min_spacing_m <= c.bunched_spacing_m && c.bunched_spacing_m < c.max_spacing_m)) {
          throw m.ErrorAt(m.node(),
                          "'sleeve' needs min_spacing_m <= bunched_spacing_m < max_spacing_m");
        }
      });
  return t;
}

// [s since trigger, N] pairs: times increasing, forces within +-1000 N.
void ReadProfile(YamlMap& m, SnagConfig& c) {
  const YAML::Node profile = m.Node("profile_s_n");
  if (!profile || profile.IsNull()) return;
  if (!profile.IsSequence()) throw m.ErrorAt(profile, "'profile_s_n' must be a list of [s, N]");
  double last_t = -1.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const YAML::Node p = profile[i];
    double t = 0.0;
    double f = 0.0;
    try {
      if (!p.IsSequence() || p.size() != 2) throw YAML::Exception(p.Mark(), "");
      t = p[0].as<double>();
      f = p[1].as<double>();
    } catch (const YAML::Exception&) {
      throw m.ErrorAt(p, "'profile_s_n[" + std::to_string(i) + "]' must be [time_s, force_n]");
    }
    if (t <= last_t || !std::isfinite(t) || !std::isfinite(f) || std::abs(f) > 1000.0) {
      throw m.ErrorAt(p, "'profile_s_n' times must increase and forces lie in [-1000, 1000] N");
    }
    last_t = t;
    c.profile_s_n.push_back({t, f});
  }
}

YAML::Node ProfileYaml(const SnagConfig& c) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& pt : c.profile_s_n) {
    YAML::Node p;
    p.push_back(pt[0]);
    p.push_back(pt[1]);
    p.SetStyle(YAML::EmitterStyle::Flow);
    list.push_back(p);
  }
  return list;
}

FieldTable<SnagConfig> BuildSnagFields() {
  using N = SnagConfig;
  FieldTable<N> t;
  t.String("name", &N::name, "label in logs")
      .Choice("kind", &N::kind, Named<SnagKind>(kKinds), "fabric caught on a body, or a force")
      .Int("ring", &N::ring, 1, 40, "", "sleeve ring the snag acts on (below sleeve.rings)")
      .Double("trigger_time_s", &N::trigger_time_s, -1.0, 1e6, "s", "start at this time; < 0 off")
      .Double("trigger_progress", &N::trigger_progress, -1.0, 1.0, "",
              "start at this arc-length share of the path; < 0 off")
      .Double("trigger_after_previous_m", &N::trigger_after_previous_m, -1.0, 100.0, "m",
              "instead: start after this much forward travel along the path since the snag "
              "before it let go (the first: since the start); < 0 off")
      .Choice("anchor", &N::anchor, Named<SnagAnchor>(kAnchors),
              "fabric_caught: what the fabric is caught on")
      .Double("stiffness_n_per_m", &N::stiffness_n_per_m, 0.0, 1e6, "N/m", "tension per stretch")
      .Double("damping_ns_per_m", &N::damping_ns_per_m, 0.0, 1e4, "N s/m", "tension damping")
      .Double("slack_m", &N::slack_m, 0.0, 2.0, "m", "free play before tension builds")
      .Choice("release", &N::release, Named<SnagRelease>(kReleases), "what frees it")
      .Double("fixing_time_s", &N::fixing_time_s, 0.0, 1e4, "s",
              "person helping this long frees it")
      .Double("retract_distance_m", &N::retract_distance_m, 0.0, 2.0, "m",
              "retraction this far frees a simple snag ...")
      .Double("release_probability", &N::release_probability, 0.0, 1.0, "",
              "... with this probability per retraction")
      .Double("breakaway_n", &N::breakaway_n, 0.0, 1e4, "N",
              "slips free by itself at this tension; 0 never")
      .Custom(
          "profile_s_n", "s, N", "list of [s, N]",
          "direct_force: magnitude profile since the trigger, along direction", ReadProfile,
          [](const N& c, SeqStyle) { return ProfileYaml(c); },
          [](const N& c) { return std::to_string(c.profile_s_n.size()) + " points"; })
      .Doubles("direction", &N::direction, -1e3, 1e3, "", "direct_force: base frame; normalised")
      .Check([](N& c, YamlMap& m) {
        const double n =
            std::sqrt(c.direction[0] * c.direction[0] + c.direction[1] * c.direction[1] +
                      c.direction[2] * c.direction[2]);
        if (n < 1e-6) throw m.ErrorAt(m.Node("direction"), "'direction' must not be zero");
        // Already unit (as written back by SimConfigToYaml): kept as is, so a round trip is exact.
        if (std::abs(n - 1.0) > 1e-12) {
          for (double& x : c.direction) x /= n;
        }
        if (c.kind == SnagKind::kDirectForce && c.profile_s_n.empty()) {
          throw m.ErrorAt(m.node(), "a direct_force snag needs 'profile_s_n'");
        }
      });
  return t;
}

const FieldTable<SnagConfig>& SnagFields() {
  static const FieldTable<SnagConfig> kFields = BuildSnagFields();
  return kFields;
}

FieldTable<PersonMotionConfig> MotionFields() {
  using M = PersonMotionConfig;
  FieldTable<M> t;
  t.Choice("joint", &M::joint, {kPersonJoints.begin(), kPersonJoints.end()}, "the person's joint")
      .Double("start_s", &M::start_s, 0.0, 1e6, "s", "when the ramp starts")
      .Double("duration_s", &M::duration_s, 1e-3, 1e6, "s",
              "ramp length; short: a sudden flexion, long: a drift")
      .Double("amplitude_rad", &M::amplitude_rad, -3.2, 3.2, "rad",
              "added to the posture's angle at the end of the ramp");
  return t;
}

FieldTable<SimConfig> BuildSimFields() {
  using C = SimConfig;
  FieldTable<C> t;
  t.Int("seed", &C::seed, 0, std::numeric_limits<int>::max(), "", "noise and dropout seed")
      .Section("physics", &C::physics, PhysicsFields())
      .Section("robot", &C::robot, RobotFields())
      .Section("gripper", &C::gripper, GripperFields())
      .Section("force_sensor", &C::force_sensor, ForceFields())
      .Section("pose_sensor", &C::pose_sensor, PoseFields())
      .Section("person", &C::person, PersonFields())
      .Section("sleeve", &C::sleeve, SleeveFields())
      .Doubles("cuff_offset_m", &C::cuff_offset_m, -0.5, 0.5, "m",
               "TCP above the arm axis, base frame")
      .List("snags", &C::snags, SnagFields(), "scripted snags",
            [](const C& c, const SnagConfig& s, const YamlMap& m) {
              const int rings = LayoutSleeve(c.sleeve).rings;
              if (s.ring >= rings) {
                throw m.ErrorAt(m.node(), "'" + m.KeyPath("ring") +
                                              "' must be below the sleeve's ring count " +
                                              std::to_string(rings));
              }
            })
      .List("motions", &C::motions, MotionFields(), "changes of the person's joint targets");
  return t;
}

FieldTable<Posture> PostureFields() {
  using P = Posture;
  FieldTable<P> t;
  t.String("description", &P::description, "what the posture is")
      .Double("shoulder_abduction_deg", &P::shoulder_abduction_deg, -30.0, 180.0, "deg", "")
      .Double("shoulder_horizontal_flexion_deg", &P::shoulder_horizontal_flexion_deg, -60.0, 140.0,
              "deg", "")
      .Double("shoulder_internal_rotation_deg", &P::shoulder_internal_rotation_deg, -90.0, 90.0,
              "deg", "")
      .Double("elbow_flexion_deg", &P::elbow_flexion_deg, 0.0, 150.0, "deg", "")
      .Double("forearm_pronation_deg", &P::forearm_pronation_deg, -90.0, 90.0, "deg", "")
      .Double("wrist_flexion_deg", &P::wrist_flexion_deg, -70.0, 80.0, "deg", "");
  return t;
}

void ReadDocument(YamlMap& root, SimConfig* c) { SimConfigFields().Read(root, c); }

PostureLibrary ReadPostures(const YAML::Node& doc, const std::string& file) {
  static const FieldTable<Posture> kPosture = PostureFields();
  YamlMap root(doc, file);
  YAML::Node list = root.Required("postures");
  if (!list.IsMap()) throw root.ErrorAt(list, "'postures' must map names to postures");
  PostureLibrary lib;
  for (const auto& kv : list) {
    if (!kv.first.IsScalar()) throw root.ErrorAt(kv.first, "a posture's name must be a plain word");
    const std::string name = kv.first.Scalar();
    YamlMap m(kv.second, file, "postures." + name);
    Posture p;
    p.name = name;
    kPosture.Read(m, &p);
    lib[name] = p;
  }
  root.Finish();
  if (lib.find("neutral") == lib.end()) {
    throw ConfigError(file, 0, 0, "the posture library must define 'neutral'");
  }
  return lib;
}

std::string Emit(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

const char* ToString(SnagKind kind) { return kKinds[static_cast<int>(kind)].c_str(); }
const char* ToString(SnagAnchor anchor) { return kAnchors[static_cast<int>(anchor)].c_str(); }
const char* ToString(SnagRelease release) { return kReleases[static_cast<int>(release)].c_str(); }

const FieldTable<SimConfig>& SimConfigFields() {
  static const FieldTable<SimConfig> kFields = BuildSimFields();
  return kFields;
}

SnagConfig SnagFromYaml(YamlMap& m) {
  SnagConfig c;
  SnagFields().Read(m, &c);
  return c;
}

SimConfig SimConfigFromString(const std::string& yaml, const std::string& source_name,
                              const std::string& models_dir) {
  SimConfig c;
  YamlMap root(LoadYamlString(yaml, source_name), source_name);
  ReadDocument(root, &c);
  c.models_dir = models_dir;
  return c;
}

SimConfig LoadSimConfig(const std::string& path, const std::string& models_dir) {
  SimConfig c;
  YamlMap root(LoadYamlFile(path), path);
  ReadDocument(root, &c);
  c.models_dir = models_dir;
  return c;
}

PostureLibrary LoadPostureLibrary(const std::string& path) {
  return ReadPostures(LoadYamlFile(path), path);
}

PostureLibrary PostureLibraryFromString(const std::string& yaml, const std::string& source_name) {
  return ReadPostures(LoadYamlString(yaml, source_name), source_name);
}

std::string SimConfigToYaml(const SimConfig& c) {
  return Emit(SimConfigFields().ToYaml(c, SeqStyle::kFlow));
}

std::string PostureLibraryToYaml(const PostureLibrary& library) {
  static const FieldTable<Posture> kPosture = PostureFields();
  YAML::Node postures(YAML::NodeType::Map);
  for (const auto& [name, p] : library) postures[name] = kPosture.ToYaml(p);
  YAML::Node doc;
  doc["postures"] = postures;
  return Emit(doc);
}

double SleeveLayout::EdgeRadius(int ring) const {
  return radius_m.at(ring) * std::cos(M_PI / sides);
}

SleeveLayout LayoutSleeve(const SleeveConfig& s) {
  SleeveLayout l;
  if (s.model == "tube") {
    const TubeConfig& t = s.tube;
    l.rings = t.segments;
    l.sides = t.ring_sides;
    for (int i = 0; i < t.segments; ++i) {
      const double w = static_cast<double>(i) / (t.segments - 1);
      const double c = (1.0 - w) * t.armhole_circumference_m + w * t.cuff_circumference_m;
      l.radius_m.push_back(c / (2.0 * M_PI));
    }
    l.thread_radius_m = t.thread_radius_m;
    l.ring_mass_kg = t.mass_kg / t.segments;
    const double natural = t.length_m / (t.segments - 1);
    l.bunched_spacing_m = t.start_spacing_m > 0.0 ? t.start_spacing_m : natural;
    l.min_spacing_m = t.min_spacing_m;
    l.max_spacing_m = (1.0 + t.stretch) * natural;
    l.bend_stiffness_nm_per_rad = t.bend_stiffness_nm_per_rad;
    l.bend_damping_nms_per_rad = t.bend_damping_nms_per_rad;
    l.slide_stiffness_n_per_m = t.slide_stiffness_n_per_m;
    l.slide_damping_ns_per_m = t.slide_damping_ns_per_m;
    l.joint_armature = t.joint_armature;
    l.hinges_per_ring = t.hinges_per_ring;
    l.slide_friction_n = t.slide_friction_n;
    l.bend_friction_nm = t.bend_friction_nm;
    return l;
  }
  l.rings = s.rings;
  l.sides = s.ring_sides;
  l.radius_m.assign(s.rings, s.ring_radius_m);
  l.thread_radius_m = s.thread_radius_m;
  l.ring_mass_kg = s.ring_mass_kg;
  l.bunched_spacing_m = s.bunched_spacing_m;
  l.min_spacing_m = s.min_spacing_m;
  l.max_spacing_m = s.max_spacing_m;
  l.bend_stiffness_nm_per_rad = s.bend_stiffness_nm_per_rad;
  l.bend_damping_nms_per_rad = s.bend_damping_nms_per_rad;
  l.slide_stiffness_n_per_m = s.slide_stiffness_n_per_m;
  l.slide_damping_ns_per_m = s.slide_damping_ns_per_m;
  l.joint_armature = s.joint_armature;
  return l;
}

}  // namespace rad::sim
