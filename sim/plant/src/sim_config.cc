#include "rad/sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace rad::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::max();

template <std::size_t N>
std::array<double, N> Array(YamlMap& map, const std::string& key, const std::array<double, N>& def,
                            double lo = -kInf, double hi = kInf) {
  const std::vector<double> v =
      map.Doubles(key, std::vector<double>(def.begin(), def.end()), N, lo, hi);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

const std::vector<std::string> kKinds{"fabric_caught", "direct_force"};
const std::vector<std::string> kAnchors{"upper_arm", "forearm", "hand", "robot", "world"};
const std::vector<std::string> kReleases{"person_help", "retraction", "never"};

int IndexOf(const std::vector<std::string>& list, const std::string& v) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] == v) return static_cast<int>(i);
  }
  return 0;
}

void ReadPhysics(YamlMap m, PhysicsConfig* c) {
  c->timestep_s = m.Double("timestep_s", c->timestep_s, 1e-5, 0.01);
  c->solver_iterations = m.Int("solver_iterations", c->solver_iterations, 1, 1000);
  c->control_period_s = m.Double("control_period_s", c->control_period_s, 1e-4, 0.1);
  c->solver = m.Choice("solver", c->solver, {"Newton", "CG", "PGS"});
  c->tolerance = m.Double("tolerance", c->tolerance, 0.0, 1.0);
  c->jacobian = m.Choice("jacobian", c->jacobian, {"dense", "sparse"});
  const double ratio = c->control_period_s / c->timestep_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) {
    throw m.ErrorAt(m.node(),
                    "'physics.control_period_s' must be a whole multiple of "
                    "'physics.timestep_s'");
  }
  m.Finish();
}

void ReadRobot(YamlMap m, RobotConfig* c) {
  c->model_file = m.String("model_file", c->model_file);
  c->seed_q_rad = Array(m, "seed_q_rad", c->seed_q_rad, -4.0, 4.0);
  c->start_at_hand = m.Bool("start_at_hand", c->start_at_hand);
  c->gravity_compensation = m.Bool("gravity_compensation", c->gravity_compensation);
  c->brake_stiffness_nm_per_rad =
      m.Double("brake_stiffness_nm_per_rad", c->brake_stiffness_nm_per_rad, 0.0, 1e5);
  c->brake_damping_nms_per_rad =
      m.Double("brake_damping_nms_per_rad", c->brake_damping_nms_per_rad, 0.0, 1e4);
  m.Finish();
}

void ReadGripper(YamlMap m, GripperConfig* c) {
  c->open_width_m = m.Double("open_width_m", c->open_width_m, 0.0, 0.08);
  c->closed_width_m = m.Double("closed_width_m", c->closed_width_m, 0.0, 0.08);
  c->capture_radius_m = m.Double("capture_radius_m", c->capture_radius_m, 0.0, 0.5);
  c->start_grasped = m.Bool("start_grasped", c->start_grasped);
  m.Finish();
}

void ReadForce(YamlMap m, ForceSensorConfig* c) {
  c->bias_n = Array(m, "bias_n", c->bias_n, -100.0, 100.0);
  c->bias_nm = Array(m, "bias_nm", c->bias_nm, -10.0, 10.0);
  c->noise_std_n = m.Double("noise_std_n", c->noise_std_n, 0.0, 100.0);
  c->noise_std_nm = m.Double("noise_std_nm", c->noise_std_nm, 0.0, 10.0);
  c->cutoff_hz = m.Double("cutoff_hz", c->cutoff_hz, -1.0, 1e4);
  c->reflex_enabled = m.Bool("reflex_enabled", c->reflex_enabled);
  c->reflex_threshold_n = m.Double("reflex_threshold_n", c->reflex_threshold_n, 0.0, 1e4);
  m.Finish();
}

void ReadPose(YamlMap m, PoseSensorConfig* c) {
  c->rate_hz = m.Double("rate_hz", c->rate_hz, 0.1, 1000.0);
  c->latency_s = m.Double("latency_s", c->latency_s, 0.0, 5.0);
  c->noise_std_m = m.Double("noise_std_m", c->noise_std_m, 0.0, 1.0);
  c->dropout_probability = m.Double("dropout_probability", c->dropout_probability, 0.0, 1.0);
  m.Finish();
}

void ReadPerson(YamlMap m, PersonConfig* c) {
  c->posture = m.String("posture", c->posture);
  c->postures_file = m.String("postures_file", c->postures_file);
  c->shoulder_in_base_m = Array(m, "shoulder_in_base_m", c->shoulder_in_base_m, -3.0, 3.0);
  c->facing_yaw_rad = m.Double("facing_yaw_rad", c->facing_yaw_rad, -7.0, 7.0);
  c->upper_arm_length_m = m.Double("upper_arm_length_m", c->upper_arm_length_m, 0.1, 0.6);
  c->forearm_length_m = m.Double("forearm_length_m", c->forearm_length_m, 0.1, 0.5);
  c->hand_length_m = m.Double("hand_length_m", c->hand_length_m, 0.05, 0.4);
  c->upper_arm_radius_m = m.Double("upper_arm_radius_m", c->upper_arm_radius_m, 0.01, 0.1);
  c->elbow_radius_m = m.Double("elbow_radius_m", c->elbow_radius_m, 0.01, 0.1);
  c->wrist_radius_m = m.Double("wrist_radius_m", c->wrist_radius_m, 0.01, 0.1);
  c->hand_radius_m = m.Double("hand_radius_m", c->hand_radius_m, 0.01, 0.1);
  c->upper_arm_mass_kg = m.Double("upper_arm_mass_kg", c->upper_arm_mass_kg, 0.1, 10.0);
  c->forearm_mass_kg = m.Double("forearm_mass_kg", c->forearm_mass_kg, 0.1, 10.0);
  c->hand_mass_kg = m.Double("hand_mass_kg", c->hand_mass_kg, 0.05, 5.0);
  c->shoulder_stiffness_nm_per_rad =
      m.Double("shoulder_stiffness_nm_per_rad", c->shoulder_stiffness_nm_per_rad, 1.0, 1e4);
  c->elbow_stiffness_nm_per_rad =
      m.Double("elbow_stiffness_nm_per_rad", c->elbow_stiffness_nm_per_rad, 1.0, 1e4);
  c->wrist_stiffness_nm_per_rad =
      m.Double("wrist_stiffness_nm_per_rad", c->wrist_stiffness_nm_per_rad, 1.0, 1e4);
  c->skin_friction = m.Double("skin_friction", c->skin_friction, 0.0, 3.0);
  m.Finish();
}

void ReadSleeve(YamlMap m, SleeveConfig* c) {
  c->rings = m.Int("rings", c->rings, 2, 40);
  c->ring_sides = m.Int("ring_sides", c->ring_sides, 4, 24);
  c->ring_radius_m = m.Double("ring_radius_m", c->ring_radius_m, 0.03, 0.2);
  c->thread_radius_m = m.Double("thread_radius_m", c->thread_radius_m, 0.001, 0.02);
  c->ring_mass_kg = m.Double("ring_mass_kg", c->ring_mass_kg, 0.001, 1.0);
  c->bunched_spacing_m = m.Double("bunched_spacing_m", c->bunched_spacing_m, 0.0, 0.2);
  c->min_spacing_m = m.Double("min_spacing_m", c->min_spacing_m, 0.0, 0.2);
  c->max_spacing_m = m.Double("max_spacing_m", c->max_spacing_m, 0.005, 0.3);
  c->bend_stiffness_nm_per_rad =
      m.Double("bend_stiffness_nm_per_rad", c->bend_stiffness_nm_per_rad, 0.0, 100.0);
  c->bend_damping_nms_per_rad =
      m.Double("bend_damping_nms_per_rad", c->bend_damping_nms_per_rad, 0.0, 10.0);
  c->slide_stiffness_n_per_m =
      m.Double("slide_stiffness_n_per_m", c->slide_stiffness_n_per_m, 0.0, 1000.0);
  c->slide_damping_ns_per_m =
      m.Double("slide_damping_ns_per_m", c->slide_damping_ns_per_m, 0.0, 100.0);
  c->joint_armature = m.Double("joint_armature", c->joint_armature, 0.0, 1.0);
  if (!(c->min_spacing_m <= c->bunched_spacing_m && c->bunched_spacing_m < c->max_spacing_m)) {
    throw m.ErrorAt(m.node(), "'sleeve' needs min_spacing_m <= bunched_spacing_m < max_spacing_m");
  }
  m.Finish();
}

PersonMotionConfig MotionFromYaml(YamlMap m) {
  PersonMotionConfig c;
  c.joint = m.Choice("joint", c.joint, {kPersonJoints.begin(), kPersonJoints.end()});
  c.start_s = m.Double("start_s", c.start_s, 0.0, 1e6);
  c.duration_s = m.Double("duration_s", c.duration_s, 1e-3, 1e6);
  c.amplitude_rad = m.Double("amplitude_rad", c.amplitude_rad, -3.2, 3.2);
  m.Finish();
  return c;
}

void ReadDocument(YamlMap& root, SimConfig* c) {
  const int seed = root.Int("seed", static_cast<int>(c->seed), 0);
  c->seed = static_cast<std::uint64_t>(seed);
  ReadPhysics(root.Map("physics"), &c->physics);
  ReadRobot(root.Map("robot"), &c->robot);
  ReadGripper(root.Map("gripper"), &c->gripper);
  ReadForce(root.Map("force_sensor"), &c->force_sensor);
  ReadPose(root.Map("pose_sensor"), &c->pose_sensor);
  ReadPerson(root.Map("person"), &c->person);
  ReadSleeve(root.Map("sleeve"), &c->sleeve);
  c->cuff_offset_m = Array(root, "cuff_offset_m", c->cuff_offset_m, -0.5, 0.5);
  const YAML::Node snags = root.Node("snags");
  if (snags && !snags.IsNull()) {
    if (!snags.IsSequence()) throw root.ErrorAt(snags, "'snags' must be a list of mappings");
    for (std::size_t i = 0; i < snags.size(); ++i) {
      YamlMap m(snags[i], root.file(), "snags[" + std::to_string(i) + "]");
      c->snags.push_back(SnagFromYaml(m));
      if (c->snags.back().ring >= c->sleeve.rings) {
        throw m.ErrorAt(snags[i], "'snags[" + std::to_string(i) +
                                      "].ring' must be below "
                                      "sleeve.rings = " +
                                      std::to_string(c->sleeve.rings));
      }
    }
  }
  const YAML::Node motions = root.Node("motions");
  if (motions && !motions.IsNull()) {
    if (!motions.IsSequence()) throw root.ErrorAt(motions, "'motions' must be a list of mappings");
    for (std::size_t i = 0; i < motions.size(); ++i) {
      c->motions.push_back(
          MotionFromYaml(YamlMap(motions[i], root.file(), "motions[" + std::to_string(i) + "]")));
    }
  }
  root.Finish();
}

template <std::size_t N>
void EmitArray(YAML::Emitter& out, const char* key, const std::array<double, N>& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double x : v) out << x;
  out << YAML::EndSeq;
}

PostureLibrary ReadPostures(const YAML::Node& doc, const std::string& file) {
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
    p.description = m.String("description", "");
    p.shoulder_abduction_deg = m.Double("shoulder_abduction_deg", 0.0, -30.0, 180.0);
    p.shoulder_horizontal_flexion_deg =
        m.Double("shoulder_horizontal_flexion_deg", 0.0, -60.0, 140.0);
    p.shoulder_internal_rotation_deg = m.Double("shoulder_internal_rotation_deg", 0.0, -90.0, 90.0);
    p.elbow_flexion_deg = m.Double("elbow_flexion_deg", 0.0, 0.0, 150.0);
    p.forearm_pronation_deg = m.Double("forearm_pronation_deg", 0.0, -90.0, 90.0);
    p.wrist_flexion_deg = m.Double("wrist_flexion_deg", 0.0, -70.0, 80.0);
    m.Finish();
    lib[name] = p;
  }
  root.Finish();
  if (lib.find("neutral") == lib.end()) {
    throw ConfigError(file, 0, 0, "the posture library must define 'neutral'");
  }
  return lib;
}

}  // namespace

const char* ToString(SnagKind kind) { return kKinds[static_cast<int>(kind)].c_str(); }
const char* ToString(SnagAnchor anchor) { return kAnchors[static_cast<int>(anchor)].c_str(); }
const char* ToString(SnagRelease release) { return kReleases[static_cast<int>(release)].c_str(); }

SnagConfig SnagFromYaml(YamlMap& m) {
  SnagConfig c;
  c.name = m.String("name", c.name);
  c.kind = static_cast<SnagKind>(IndexOf(kKinds, m.Choice("kind", "fabric_caught", kKinds)));
  c.ring = m.Int("ring", c.ring, 1, 40);
  c.trigger_time_s = m.Double("trigger_time_s", c.trigger_time_s, -1.0, 1e6);
  c.trigger_progress = m.Double("trigger_progress", c.trigger_progress, -1.0, 1.0);
  c.anchor =
      static_cast<SnagAnchor>(IndexOf(kAnchors, m.Choice("anchor", ToString(c.anchor), kAnchors)));
  c.stiffness_n_per_m = m.Double("stiffness_n_per_m", c.stiffness_n_per_m, 0.0, 1e6);
  c.damping_ns_per_m = m.Double("damping_ns_per_m", c.damping_ns_per_m, 0.0, 1e4);
  c.slack_m = m.Double("slack_m", c.slack_m, 0.0, 2.0);
  c.release = static_cast<SnagRelease>(
      IndexOf(kReleases, m.Choice("release", ToString(c.release), kReleases)));
  c.fixing_time_s = m.Double("fixing_time_s", c.fixing_time_s, 0.0, 1e4);
  c.retract_distance_m = m.Double("retract_distance_m", c.retract_distance_m, 0.0, 2.0);
  c.release_probability = m.Double("release_probability", c.release_probability, 0.0, 1.0);
  c.breakaway_n = m.Double("breakaway_n", c.breakaway_n, 0.0, 1e4);
  const YAML::Node profile = m.Node("profile_s_n");
  if (profile && !profile.IsNull()) {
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
  c.direction = Array(m, "direction", c.direction, -1e3, 1e3);
  const double n = std::sqrt(c.direction[0] * c.direction[0] + c.direction[1] * c.direction[1] +
                             c.direction[2] * c.direction[2]);
  if (n < 1e-6) throw m.ErrorAt(m.Node("direction"), "'direction' must not be zero");
  // Already unit (as written back by SimConfigToYaml): kept as is, so a round trip is exact.
  if (std::abs(n - 1.0) > 1e-12) {
    for (double& x : c.direction) x /= n;
  }
  if (c.kind == SnagKind::kDirectForce && c.profile_s_n.empty()) {
    throw m.ErrorAt(m.node(), "a direct_force snag needs 'profile_s_n'");
  }
  m.Finish();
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
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::Key << "physics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "timestep_s" << YAML::Value << c.physics.timestep_s;
  out << YAML::Key << "solver_iterations" << YAML::Value << c.physics.solver_iterations;
  out << YAML::Key << "control_period_s" << YAML::Value << c.physics.control_period_s;
  out << YAML::Key << "solver" << YAML::Value << c.physics.solver;
  out << YAML::Key << "tolerance" << YAML::Value << c.physics.tolerance;
  out << YAML::Key << "jacobian" << YAML::Value << c.physics.jacobian;
  out << YAML::EndMap;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "model_file" << YAML::Value << c.robot.model_file;
  EmitArray(out, "seed_q_rad", c.robot.seed_q_rad);
  out << YAML::Key << "start_at_hand" << YAML::Value << c.robot.start_at_hand;
  out << YAML::Key << "gravity_compensation" << YAML::Value << c.robot.gravity_compensation;
  out << YAML::Key << "brake_stiffness_nm_per_rad" << YAML::Value
      << c.robot.brake_stiffness_nm_per_rad;
  out << YAML::Key << "brake_damping_nms_per_rad" << YAML::Value
      << c.robot.brake_damping_nms_per_rad;
  out << YAML::EndMap;
  out << YAML::Key << "gripper" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "open_width_m" << YAML::Value << c.gripper.open_width_m;
  out << YAML::Key << "closed_width_m" << YAML::Value << c.gripper.closed_width_m;
  out << YAML::Key << "capture_radius_m" << YAML::Value << c.gripper.capture_radius_m;
  out << YAML::Key << "start_grasped" << YAML::Value << c.gripper.start_grasped;
  out << YAML::EndMap;
  const ForceSensorConfig& f = c.force_sensor;
  out << YAML::Key << "force_sensor" << YAML::Value << YAML::BeginMap;
  EmitArray(out, "bias_n", f.bias_n);
  EmitArray(out, "bias_nm", f.bias_nm);
  out << YAML::Key << "noise_std_n" << YAML::Value << f.noise_std_n;
  out << YAML::Key << "noise_std_nm" << YAML::Value << f.noise_std_nm;
  out << YAML::Key << "cutoff_hz" << YAML::Value << f.cutoff_hz;
  out << YAML::Key << "reflex_enabled" << YAML::Value << f.reflex_enabled;
  out << YAML::Key << "reflex_threshold_n" << YAML::Value << f.reflex_threshold_n;
  out << YAML::EndMap;
  const PoseSensorConfig& ps = c.pose_sensor;
  out << YAML::Key << "pose_sensor" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << ps.rate_hz;
  out << YAML::Key << "latency_s" << YAML::Value << ps.latency_s;
  out << YAML::Key << "noise_std_m" << YAML::Value << ps.noise_std_m;
  out << YAML::Key << "dropout_probability" << YAML::Value << ps.dropout_probability;
  out << YAML::EndMap;
  const PersonConfig& p = c.person;
  out << YAML::Key << "person" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "posture" << YAML::Value << p.posture;
  out << YAML::Key << "postures_file" << YAML::Value << p.postures_file;
  EmitArray(out, "shoulder_in_base_m", p.shoulder_in_base_m);
  out << YAML::Key << "facing_yaw_rad" << YAML::Value << p.facing_yaw_rad;
  out << YAML::Key << "upper_arm_length_m" << YAML::Value << p.upper_arm_length_m;
  out << YAML::Key << "forearm_length_m" << YAML::Value << p.forearm_length_m;
  out << YAML::Key << "hand_length_m" << YAML::Value << p.hand_length_m;
  out << YAML::Key << "upper_arm_radius_m" << YAML::Value << p.upper_arm_radius_m;
  out << YAML::Key << "elbow_radius_m" << YAML::Value << p.elbow_radius_m;
  out << YAML::Key << "wrist_radius_m" << YAML::Value << p.wrist_radius_m;
  out << YAML::Key << "hand_radius_m" << YAML::Value << p.hand_radius_m;
  out << YAML::Key << "upper_arm_mass_kg" << YAML::Value << p.upper_arm_mass_kg;
  out << YAML::Key << "forearm_mass_kg" << YAML::Value << p.forearm_mass_kg;
  out << YAML::Key << "hand_mass_kg" << YAML::Value << p.hand_mass_kg;
  out << YAML::Key << "shoulder_stiffness_nm_per_rad" << YAML::Value
      << p.shoulder_stiffness_nm_per_rad;
  out << YAML::Key << "elbow_stiffness_nm_per_rad" << YAML::Value << p.elbow_stiffness_nm_per_rad;
  out << YAML::Key << "wrist_stiffness_nm_per_rad" << YAML::Value << p.wrist_stiffness_nm_per_rad;
  out << YAML::Key << "skin_friction" << YAML::Value << p.skin_friction;
  out << YAML::EndMap;
  const SleeveConfig& s = c.sleeve;
  out << YAML::Key << "sleeve" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rings" << YAML::Value << s.rings;
  out << YAML::Key << "ring_sides" << YAML::Value << s.ring_sides;
  out << YAML::Key << "ring_radius_m" << YAML::Value << s.ring_radius_m;
  out << YAML::Key << "thread_radius_m" << YAML::Value << s.thread_radius_m;
  out << YAML::Key << "ring_mass_kg" << YAML::Value << s.ring_mass_kg;
  out << YAML::Key << "bunched_spacing_m" << YAML::Value << s.bunched_spacing_m;
  out << YAML::Key << "min_spacing_m" << YAML::Value << s.min_spacing_m;
  out << YAML::Key << "max_spacing_m" << YAML::Value << s.max_spacing_m;
  out << YAML::Key << "bend_stiffness_nm_per_rad" << YAML::Value << s.bend_stiffness_nm_per_rad;
  out << YAML::Key << "bend_damping_nms_per_rad" << YAML::Value << s.bend_damping_nms_per_rad;
  out << YAML::Key << "slide_stiffness_n_per_m" << YAML::Value << s.slide_stiffness_n_per_m;
  out << YAML::Key << "slide_damping_ns_per_m" << YAML::Value << s.slide_damping_ns_per_m;
  out << YAML::Key << "joint_armature" << YAML::Value << s.joint_armature;
  out << YAML::EndMap;
  EmitArray(out, "cuff_offset_m", c.cuff_offset_m);
  out << YAML::Key << "snags" << YAML::Value << YAML::BeginSeq;
  for (const SnagConfig& n : c.snags) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << n.name;
    out << YAML::Key << "kind" << YAML::Value << ToString(n.kind);
    out << YAML::Key << "ring" << YAML::Value << n.ring;
    out << YAML::Key << "trigger_time_s" << YAML::Value << n.trigger_time_s;
    out << YAML::Key << "trigger_progress" << YAML::Value << n.trigger_progress;
    out << YAML::Key << "anchor" << YAML::Value << ToString(n.anchor);
    out << YAML::Key << "stiffness_n_per_m" << YAML::Value << n.stiffness_n_per_m;
    out << YAML::Key << "damping_ns_per_m" << YAML::Value << n.damping_ns_per_m;
    out << YAML::Key << "slack_m" << YAML::Value << n.slack_m;
    out << YAML::Key << "release" << YAML::Value << ToString(n.release);
    out << YAML::Key << "fixing_time_s" << YAML::Value << n.fixing_time_s;
    out << YAML::Key << "retract_distance_m" << YAML::Value << n.retract_distance_m;
    out << YAML::Key << "release_probability" << YAML::Value << n.release_probability;
    out << YAML::Key << "breakaway_n" << YAML::Value << n.breakaway_n;
    out << YAML::Key << "profile_s_n" << YAML::Value << YAML::BeginSeq;
    for (const auto& pt : n.profile_s_n) {
      out << YAML::Flow << YAML::BeginSeq << pt[0] << pt[1] << YAML::EndSeq;
    }
    out << YAML::EndSeq;
    EmitArray(out, "direction", n.direction);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "motions" << YAML::Value << YAML::BeginSeq;
  for (const PersonMotionConfig& m : c.motions) {
    out << YAML::BeginMap;
    out << YAML::Key << "joint" << YAML::Value << m.joint;
    out << YAML::Key << "start_s" << YAML::Value << m.start_s;
    out << YAML::Key << "duration_s" << YAML::Value << m.duration_s;
    out << YAML::Key << "amplitude_rad" << YAML::Value << m.amplitude_rad;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string PostureLibraryToYaml(const PostureLibrary& library) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "postures" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, p] : library) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "description" << YAML::Value << p.description;
    out << YAML::Key << "shoulder_abduction_deg" << YAML::Value << p.shoulder_abduction_deg;
    out << YAML::Key << "shoulder_horizontal_flexion_deg" << YAML::Value
        << p.shoulder_horizontal_flexion_deg;
    out << YAML::Key << "shoulder_internal_rotation_deg" << YAML::Value
        << p.shoulder_internal_rotation_deg;
    out << YAML::Key << "elbow_flexion_deg" << YAML::Value << p.elbow_flexion_deg;
    out << YAML::Key << "forearm_pronation_deg" << YAML::Value << p.forearm_pronation_deg;
    out << YAML::Key << "wrist_flexion_deg" << YAML::Value << p.wrist_flexion_deg;
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rad::sim
