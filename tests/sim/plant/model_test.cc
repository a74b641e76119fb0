#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "rad/controller/kinematics.h"
#include "rad/sim/rng.h"
#include "rad/sim/scene_builder.h"
#include "sim_test_util.h"

namespace rad::sim::testing {
namespace {

const std::string kModels = RAD_MODELS_DIR;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class PandaModel : public MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    model_ = LoadModelFromXml(Read(kModels + "/panda/panda.xml"), "panda.xml");
    data_.reset(mj_makeData(model_.get()));
  }
  // Random joint vector inside the limits of the loaded model.
  std::array<double, 7> RandomQ(Rng* rng) const {
    std::array<double, 7> q{};
    for (int j = 0; j < 7; ++j) {
      const double lo = model_->jnt_range[2 * j], hi = model_->jnt_range[2 * j + 1];
      q[j] = lo + (hi - lo) * rng->Uniform();
    }
    return q;
  }
  Eigen::Isometry3d MujocoTcp(const std::array<double, 7>& q) {
    for (int j = 0; j < 7; ++j) data_->qpos[j] = q[j];
    mj_kinematics(model_.get(), data_.get());
    const int site = mj_name2id(model_.get(), mjOBJ_SITE, kTcpSite);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site);
    t.linear() =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * site);
    return t;
  }
  ModelPtr model_;
  DataPtr data_;
};

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST_F(PandaModel, LimitsMassesAndActuatorsMatchTheDataSheet) {
  ASSERT_EQ(model_->nu, 8);
  const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const double mass[7] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522};
  for (int j = 0; j < 7; ++j) {
    EXPECT_DOUBLE_EQ(model_->jnt_range[2 * j], lo[j]);
    EXPECT_DOUBLE_EQ(model_->jnt_range[2 * j + 1], hi[j]);
    EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * j + 1], j < 4 ? 87.0 : 12.0);
    EXPECT_DOUBLE_EQ(model_->body_mass[model_->jnt_bodyid[j]], mass[j]);
  }
  const int hand = mj_name2id(model_.get(), mjOBJ_BODY, kHandBody);
  EXPECT_NEAR(model_->body_subtreemass[hand], 0.73, 1e-9);
}

TEST_F(PandaModel, ForwardKinematicsMatchesTheDhTable) {
  Rng rng(42);
  for (int i = 0; i < 200; ++i) {
    const auto q = RandomQ(&rng);
    const Eigen::Isometry3d a = MujocoTcp(q);
    const Eigen::Isometry3d b = DhTcp(q);
    ASSERT_LT((a.translation() - b.translation()).norm(), 1e-6) << "sample " << i;
    ASSERT_LT(AngleBetween(a.linear(), b.linear()), 1e-6) << "sample " << i;
  }
}

TEST_F(PandaModel, ForwardKinematicsMatchesTheUrdf) {
  const PandaKinematics kin = PandaKinematics::FromUrdfFile(kModels + "/panda.urdf");
  Rng rng(43);
  for (int i = 0; i < 200; ++i) {
    const auto q = RandomQ(&rng);
    const Eigen::Isometry3d a = MujocoTcp(q);
    const Eigen::Isometry3d b = kin.Forward(ToVector(q));
    ASSERT_LT((a.translation() - b.translation()).norm(), 1e-6) << "sample " << i;
    ASSERT_LT(AngleBetween(a.linear(), b.linear()), 1e-6) << "sample " << i;
  }
}

class Scene : public MujocoTest {};

TEST_F(Scene, EveryPostureLoadsWithTheDressingPathReachable) {
  SimConfig c = DefaultConfig();
  const PostureLibrary lib = LoadPostureLibrary(kModels + "/" + c.person.postures_file);
  for (const auto& [name, posture] : lib) {
    c.person.posture = name;
    ScenePlacement place;
    ModelPtr m;
    const std::string xml = AssembleScene(c, posture, &place, &m);
    ASSERT_TRUE(place.valid);
    DataPtr d(mj_makeData(m.get()));
    mj_kinematics(m.get(), d.get());
    const Keypoints k = ReadKeypoints(m.get(), d.get());
    const Eigen::Vector3d off(c.cuff_offset_m[0], c.cuff_offset_m[1], c.cuff_offset_m[2]);
    const Eigen::Matrix3d r = GripperDownOrientation((k.shoulder - k.hand).normalized());
    std::array<double, 7> seed = place.robot_q;
    for (const Eigen::Vector3d& p : {k.hand, k.wrist, k.elbow, k.shoulder}) {
      const IkResult ik = SolveTcpIk(m.get(), d.get(), p + off, r, seed);
      EXPECT_LT(ik.position_error_m, 1e-4) << name;
      EXPECT_LT(ik.orientation_error_rad, 1e-3) << name;
      seed = ik.q;
    }
    // Adult left arm: segment lengths from the configuration.
    EXPECT_NEAR((k.elbow - k.shoulder).norm(), c.person.upper_arm_length_m, 1e-9);
    EXPECT_NEAR((k.wrist - k.elbow).norm(), c.person.forearm_length_m, 1e-9);
    EXPECT_NEAR((k.hand - k.wrist).norm(), c.person.hand_length_m / 2, 1e-9);
    EXPECT_NE(xml.find("<body name=\"sleeve0\""), std::string::npos);
  }
}

TEST_F(Scene, UnknownPostureAndBadModelPathAreConfigErrors) {
  SimConfig c = DefaultConfig();
  c.person.posture = "slouch";
  EXPECT_THROW((void)ResolvePosture(c), ConfigError);
  c = DefaultConfig();
  c.robot.model_file = "panda/missing.xml";
  ScenePlacement place;
  EXPECT_THROW((void)BuildSceneXml(c, ResolvePosture(c), place), ConfigError);
  EXPECT_THROW((void)LoadModelFromXml("<mujoco><worldbody><geom/></world></mujoco>", "x.xml"),
               ConfigError);
}

}  // namespace
}  // namespace rad::sim::testing

namespace rad::sim::testing {
namespace {

// models/scene/layout.yaml documents the layout for the controller side: it must match the model.
TEST_F(Scene, LayoutFileMatchesTheAssembledScene) {
  const std::string path = kModels + "/scene/layout.yaml";
  YamlMap root(LoadYamlFile(path), path);
  SimConfig c = DefaultConfig();
  const auto shoulder = root.Doubles("person_shoulder_in_base_m", {}, 3);
  const auto cuff = root.Doubles("cuff_offset_m", {}, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(shoulder[i], c.person.shoulder_in_base_m[i]);
    EXPECT_DOUBLE_EQ(cuff[i], c.cuff_offset_m[i]);
  }
  EXPECT_DOUBLE_EQ(root.Double("person_facing_yaw_rad", 0.0), c.person.facing_yaw_rad);
  (void)root.Double("floor_z_m", 0.0);
  YamlMap postures = root.Map("postures");
  const PostureLibrary lib = LoadPostureLibrary(kModels + "/" + c.person.postures_file);
  for (const auto& [name, posture] : lib) {
    YamlMap p = postures.Map(name);
    c.person.posture = name;
    ScenePlacement place;
    ModelPtr m;
    AssembleScene(c, posture, &place, &m);
    DataPtr d(mj_makeData(m.get()));
    mj_kinematics(m.get(), d.get());
    const Keypoints k = ReadKeypoints(m.get(), d.get());
    const std::pair<const char*, Eigen::Vector3d> points[4] = {
        {"hand_m", k.hand}, {"wrist_m", k.wrist}, {"elbow_m", k.elbow}, {"shoulder_m", k.shoulder}};
    for (const auto& [key, truth] : points) {
      const auto v = p.Doubles(key, {}, 3);
      EXPECT_LT((Eigen::Vector3d(v[0], v[1], v[2]) - truth).norm(), 1e-3) << name << " " << key;
    }
    const auto q = p.Doubles("start_q_rad", {}, 7);
    for (int j = 0; j < 7; ++j) EXPECT_NEAR(q[j], place.robot_q[j], 1e-3) << name;
    p.Finish();
  }
  postures.Finish();
  root.Finish();
}

}  // namespace
}  // namespace rad::sim::testing

namespace rad::sim::testing {
namespace {

// What `rad scene export` writes is a standalone file MuJoCo's own tools can load and run.
TEST_F(Scene, ExportedFileLoadsOnItsOwnAndRunsFromItsKeyframe) {
  SimConfig c = DefaultConfig();
  ScenePlacement place;
  ModelPtr m;
  const std::string xml = AssembleScene(c, ResolvePosture(c), &place, &m);
  const std::string path = std::string(RAD_BINARY_DIR) + "/tests/sim_plant_export_test.xml";
  {
    std::ofstream out(path);
    out << xml;
  }
  char error[1000] = "";
  ModelPtr loaded(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_TRUE(loaded) << error;
  EXPECT_EQ(loaded->nv, m->nv);
  ASSERT_EQ(loaded->nkey, 1);
  DataPtr d(mj_makeData(loaded.get()));
  mj_resetDataKeyframe(loaded.get(), d.get(), 0);
  for (int k = 0; k < 200; ++k) mj_step(loaded.get(), d.get());
  for (int i = 0; i < loaded->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i]));
  int sleeve_bodies = 0;
  for (int b = 0; b < loaded->nbody; ++b) {
    sleeve_bodies += std::string(mj_id2name(loaded.get(), mjOBJ_BODY, b)
                                     ? mj_id2name(loaded.get(), mjOBJ_BODY, b)
                                     : "")
                         .rfind("sleeve", 0) == 0;
  }
  EXPECT_EQ(sleeve_bodies, LayoutSleeve(c.sleeve).rings);
  std::remove(path.c_str());
}

// The tapered tube: armhole to cuff at the configured circumferences, every ring drawn (no hidden
// group) and the cloth skin bound to every ring.
TEST_F(Scene, TubeSleeveTapersFromArmholeToCuffAndCarriesItsSkin) {
  SimConfig c = DefaultConfig();
  c.sleeve.model = "tube";
  ScenePlacement place;
  ModelPtr m;
  AssembleScene(c, ResolvePosture(c), &place, &m);
  const TubeConfig& t = c.sleeve.tube;
  ASSERT_GE(t.segments, 12);
  ASSERT_EQ(m->nskin, 1);
  EXPECT_EQ(m->skin_bonenum[0], t.segments);
  EXPECT_EQ(m->skin_vertnum[0], t.segments * 16);
  EXPECT_LT(m->skin_group[0], 3);
  double mass = 0.0;
  for (int i = 0; i < t.segments; ++i) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, ("sleeve" + std::to_string(i)).c_str());
    ASSERT_GE(b, 0);
    mass += m->body_mass[b];
    // Corner radius of the ring from one capsule's end points (both lie on the corner circle).
    const int g = m->body_geomadr[b];
    ASSERT_EQ(m->body_geomnum[b], t.ring_sides);
    for (int k = 0; k < t.ring_sides; ++k) EXPECT_LT(m->geom_group[g + k], 3);
    const double half_len = m->geom_size[3 * g + 1];
    const Eigen::Map<const Eigen::Vector3d> mid(m->geom_pos + 3 * g);
    const double corner = std::sqrt(mid.squaredNorm() + half_len * half_len);
    const double w = static_cast<double>(i) / (t.segments - 1);
    const double expect = (1 - w) * t.armhole_circumference_m + w * t.cuff_circumference_m;
    EXPECT_NEAR(2 * M_PI * corner, expect, 1e-6) << "ring " << i;
  }
  EXPECT_NEAR(mass, t.mass_kg, 1e-9);
  EXPECT_GE(t.cuff_circumference_m, 0.26);
  EXPECT_LE(t.cuff_circumference_m, 0.30);
  EXPECT_GE(t.armhole_circumference_m, 0.45);
  EXPECT_LE(t.armhole_circumference_m, 0.50);
  EXPECT_GE(t.length_m, 0.55);
  EXPECT_LE(t.length_m, 0.65);
  // The hand has a palm, fingers and a thumb, all capsules, and the person's hand breadth.
  const int hand = mj_name2id(m.get(), mjOBJ_BODY, "person_hand");
  ASSERT_GE(hand, 0);
  double lo = 1.0;
  double hi = -1.0;
  for (const char* g : {"person_hand_palm0", "person_hand_palm1", "person_hand_finger0",
                        "person_hand_finger1", "person_hand_thumb"}) {
    const int id = mj_name2id(m.get(), mjOBJ_GEOM, g);
    ASSERT_GE(id, 0) << g;
    EXPECT_EQ(m->geom_type[id], mjGEOM_CAPSULE) << g;
    EXPECT_EQ(m->geom_bodyid[id], hand) << g;
    if (std::string(g).find("thumb") != std::string::npos) continue;
    // Across the hand (its local z): the capsules' axes run along x.
    lo = std::min(lo, m->geom_pos[3 * id + 2] - m->geom_size[3 * id]);
    hi = std::max(hi, m->geom_pos[3 * id + 2] + m->geom_size[3 * id]);
  }
  EXPECT_NEAR(hi - lo, DefaultConfig().person.hand_width_m, 0.002);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "person_shoulder"), 0);
}

// Depth of the palm and fingers (the hand's local y) [m]: the extent of their capsules.
double HandDepth(const mjModel* m) {
  const int hand = mj_name2id(m, mjOBJ_BODY, "person_hand");
  double lo = 1.0;
  double hi = -1.0;
  for (int g = m->body_geomadr[hand]; g < m->body_geomadr[hand] + m->body_geomnum[hand]; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name == nullptr || std::string(name).find("thumb") != std::string::npos) continue;
    // A capsule's end points: its centre plus or minus half its length along its local z.
    const Eigen::Map<const Eigen::Vector3d> pos(m->geom_pos + 3 * g);
    const Eigen::Quaterniond q(m->geom_quat[4 * g], m->geom_quat[4 * g + 1],
                               m->geom_quat[4 * g + 2], m->geom_quat[4 * g + 3]);
    const Eigen::Vector3d half = q * Eigen::Vector3d(0, 0, m->geom_size[3 * g + 1]);
    for (const Eigen::Vector3d& end : {Eigen::Vector3d(pos + half), Eigen::Vector3d(pos - half)}) {
      lo = std::min(lo, end.y() - m->geom_size[3 * g]);
      hi = std::max(hi, end.y() + m->geom_size[3 * g]);
    }
  }
  return hi - lo;
}

// A clenched fist is deeper than the flat hand (the curled fingers under the palm) and shorter.
TEST_F(Scene, AFistIsDeeperThanAFlatHand) {
  SimConfig c = DefaultConfig();
  c.sleeve.model = "tube";
  ModelPtr flat;
  AssembleScene(c, ResolvePosture(c), nullptr, &flat);
  c.person.fist = true;
  ModelPtr fist;
  AssembleScene(c, ResolvePosture(c), nullptr, &fist);
  EXPECT_GT(HandDepth(fist.get()), 1.6 * HandDepth(flat.get()));
  EXPECT_LT(mj_name2id(fist.get(), mjOBJ_GEOM, "person_hand_finger0"), 0);
  EXPECT_GE(mj_name2id(fist.get(), mjOBJ_GEOM, "person_hand_fingers0"), 0);
}

}  // namespace
}  // namespace rad::sim::testing
