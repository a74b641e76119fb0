#include "rad/sim/scene_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "rad/common/config_error.h"

namespace rad::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kShoulderHalfWidth = 0.18;    // torso centre line to shoulder joint [m]
constexpr double kShoulderRadiusShare = 1.15;  // deltoid over the joint, per upper-arm radius

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "cannot open the model file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Inner text of the first top-level <tag>...</tag> of a hand-written MJCF file.
std::string Section(const std::string& text, const std::string& tag, const std::string& file,
                    bool required) {
  const std::string open = "<" + tag + ">";
  const std::string close = "</" + tag + ">";
  const std::size_t a = text.find(open);
  const std::size_t b = tag == "default" ? text.rfind(close, text.find("<worldbody>"))
                                         : text.find(close, a == std::string::npos ? 0 : a);
  if (a == std::string::npos || b == std::string::npos || b < a) {
    if (!required) return {};
    throw ConfigError(file, 0, 0, "the model has no <" + tag + "> section");
  }
  return text.substr(a + open.size(), b - a - open.size());
}

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(12) << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}
std::string Quat(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s << std::setprecision(15) << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}
std::string Num(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

// The hand in its own frame (x from the wrist to the fingertips, the palm facing -y, the thumb
// on +z), all capsules (capsule-capsule is the cheapest test MuJoCo has, boxes cost several times
// more against the sleeve's threads): the palm and the fingers each as two at their edges, the
// thumb at the palm's edge pointing a little out (or laid along the palm, tucked in); a fist rolls
// the fingers under the palm, across it.
std::string HandGeoms(const PersonConfig& p, bool detailed) {
  const double lh = p.hand_length_m;
  if (!detailed) {  // a flat hand as one capsule, fingers together
    std::ostringstream c;
    c << "              <geom name=\"person_hand\" class=\"skin\" type=\"capsule\" size=\""
      << p.hand_radius_m << "\" fromto=\"0.02 0 0 " << lh - p.hand_radius_m << " 0 0\"/>\n";
    return c.str();
  }
  const double hw = p.hand_width_m / 2;
  const double ht = p.hand_thickness_m / 2;
  const double palm = 0.53 * lh;  // wrist crease to knuckles [m]
  constexpr double kThumbRadius = 0.011;
  std::ostringstream g;
  auto capsule = [&g](const std::string& name, double radius, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b) {
    g << "              <geom name=\"person_hand_" << name
      << "\" class=\"skin\" type=\"capsule\" size=\"" << Num(radius) << "\" fromto=\"" << Vec(a)
      << " " << Vec(b) << "\"/>\n";
  };
  // Palm: two capsules of the hand's thickness at its edges. A sleeve's thread is a straight
  // segment longer than the gap between them, so it rests on both; a third in the middle doubled
  // the narrow-phase tests against the rings and changed no contact.
  for (int i = 0; i < 2; ++i) {
    const double z = (2 * i - 1) * (hw - ht);
    capsule("palm" + std::to_string(i), ht, {ht, 0, z}, {palm - ht, 0, z});
  }
  const double finger_r = std::min(0.7 * ht, 0.95 * hw / 4);
  if (p.fist) {
    // Curled fingers: two rolls across the hand under the palm's distal half.
    for (int i = 0; i < 2; ++i) {
      const double x = palm - (0.5 + i) * 0.8 * ht;
      capsule("fingers" + std::to_string(i), 0.8 * ht, {x, -1.8 * ht, -0.95 * hw + 0.8 * ht},
              {x, -1.8 * ht, 0.95 * hw - 0.8 * ht});
    }
    capsule("thumb", kThumbRadius, {0.2 * palm, -ht, hw}, {0.85 * palm, -2.4 * ht, 0.3 * hw});
  } else {
    // The four fingers as two capsules at the outer fingers' places and of their length, as
    // the palm: the outline the sleeve meets at half the tests.
    for (int i = 0; i < 2; ++i) {
      const double z = (2 * i - 1) * 3 * finger_r;
      capsule("finger" + std::to_string(i), finger_r, {palm, 0, z}, {lh - finger_r - 0.015, 0, z});
    }
    const ThumbCapsule thumb = HandThumb(p, p.thumb_along_palm);
    capsule("thumb", kThumbRadius, thumb.from, thumb.to);
  }
  return g.str();
}

}  // namespace

ThumbCapsule HandThumb(const PersonConfig& p, bool tucked) {
  const double hw = p.hand_width_m / 2;
  const double ht = p.hand_thickness_m / 2;
  const double palm = 0.53 * p.hand_length_m;  // wrist crease to knuckles [m]
  if (tucked) return {{0.2 * palm, -ht, 0.75 * hw}, {0.95 * palm, -1.3 * ht, 0.85 * hw}};
  return {{0.2 * palm, -0.5 * ht, hw}, {0.9 * palm, -ht, hw + 0.012}};  // 12 mm past the edge
}

namespace {

// The person: torso frame x forward, y to the person's left, z up; every arm segment's local x
// runs along the limb, proximal to distal. See sim/README.md for the angle conventions.
// `detailed`: the shaped hand and the shoulder's contact (for the tube); else the first version's
// capsule hand and no shoulder contact, the world the hoops were calibrated in.
void EmitPerson(std::ostringstream& x, const PersonConfig& p, const Posture& post, bool detailed) {
  const Eigen::Matrix3d r_torso = Rz(p.facing_yaw_rad);
  const Eigen::Vector3d shoulder(p.shoulder_in_base_m[0], p.shoulder_in_base_m[1],
                                 p.shoulder_in_base_m[2]);
  const Eigen::Vector3d torso_pos = shoulder - r_torso * Eigen::Vector3d(0, kShoulderHalfWidth, 0);
  const double a = post.shoulder_abduction_deg * kDeg;
  const double f = post.shoulder_horizontal_flexion_deg * kDeg;
  const double r = post.shoulder_internal_rotation_deg * kDeg;
  const Eigen::Matrix3d r_upper = Rz(-f) * Rx(a) * Ry(M_PI / 2) * Rx(r);
  // Joint axes in the upper arm's frame: abduction about the (flexed) forward axis, horizontal
  // flexion about -z of the torso, internal rotation about the humerus.
  const Eigen::Vector3d ax_abd = r_upper.transpose() * (Rz(-f) * Eigen::Vector3d::UnitX());
  const Eigen::Vector3d ax_flex = r_upper.transpose() * Eigen::Vector3d(0, 0, -1);
  const double e = post.elbow_flexion_deg * kDeg;
  const double pr = post.forearm_pronation_deg * kDeg;
  const double w = post.wrist_flexion_deg * kDeg;

  x << "    <body name=\"person_torso\" pos=\"" << Vec(torso_pos) << "\" quat=\""
    << Quat(Eigen::Quaterniond(r_torso)) << "\" childclass=\"person\">\n";
  if (detailed) {
    x << "      <geom name=\"person_shoulder\" class=\"skin\" type=\"sphere\" size=\""
      << Num(kShoulderRadiusShare * p.upper_arm_radius_m) << "\" pos=\"0 " << kShoulderHalfWidth
      << " 0\"/>\n";
  }
  const double lu = p.upper_arm_length_m;
  const double lf = p.forearm_length_m;
  const double lh = p.hand_length_m;
  x << "      <body name=\"person_upper_arm\" pos=\"0 " << kShoulderHalfWidth << " 0\" quat=\""
    << Quat(Eigen::Quaterniond(r_upper)) << "\">\n"
    << "        <inertial pos=\"" << lu / 2 << " 0 0\" mass=\"" << p.upper_arm_mass_kg
    << "\" diaginertia=\"" << Num(p.upper_arm_mass_kg * 0.0012) << " "
    << Num(p.upper_arm_mass_kg * lu * lu / 12) << " " << Num(p.upper_arm_mass_kg * lu * lu / 12)
    << "\"/>\n"
    << "        <joint name=\"person_shoulder_abduction\" class=\"person_shoulder\" axis=\""
    << Vec(ax_abd) << "\"/>\n"
    << "        <joint name=\"person_shoulder_horizontal_flexion\" class=\"person_shoulder\" "
       "axis=\""
    << Vec(ax_flex) << "\"/>\n"
    << "        <joint name=\"person_shoulder_internal_rotation\" class=\"person_shoulder\" "
       "axis=\"1 0 0\"/>\n"
    << "        <geom name=\"person_upper_arm\" class=\"skin\" type=\"capsule\" size=\""
    << p.upper_arm_radius_m << "\" fromto=\"0 0 0 " << lu << " 0 0\"/>\n"
    << "        <site name=\"person_lsho\" size=\"0.012\"/>\n";
  x << "        <body name=\"person_forearm\" pos=\"" << lu << " 0 0\" quat=\""
    << Quat(Eigen::Quaterniond(Ry(-e))) << "\">\n"
    << "          <inertial pos=\"" << lf * 0.45 << " 0 0\" mass=\"" << p.forearm_mass_kg
    << "\" diaginertia=\"" << Num(p.forearm_mass_kg * 0.0008) << " "
    << Num(p.forearm_mass_kg * lf * lf / 12) << " " << Num(p.forearm_mass_kg * lf * lf / 12)
    << "\"/>\n"
    << "          <joint name=\"person_elbow_flexion\" class=\"person_elbow\" axis=\"0 -1 0\"/>\n"
    << "          <geom name=\"person_elbow\" class=\"skin\" type=\"sphere\" size=\""
    << p.elbow_radius_m << "\"/>\n"
    << "          <geom name=\"person_forearm_proximal\" class=\"skin\" type=\"capsule\" size=\""
    << Num(0.5 * (p.elbow_radius_m + p.wrist_radius_m) +
           0.25 * (p.elbow_radius_m - p.wrist_radius_m))
    << "\" fromto=\"0 0 0 " << lf / 2 << " 0 0\"/>\n"
    << "          <geom name=\"person_forearm_distal\" class=\"skin\" type=\"capsule\" size=\""
    << Num(p.wrist_radius_m + 0.25 * (p.elbow_radius_m - p.wrist_radius_m)) << "\" fromto=\""
    << lf / 2 << " 0 0 " << lf << " 0 0\"/>\n"
    << "          <site name=\"person_lelb\" size=\"0.012\"/>\n";
  x << "          <body name=\"person_wrist\" pos=\"" << lf << " 0 0\" quat=\""
    << Quat(Eigen::Quaterniond(Rx(pr))) << "\">\n"
    << "            <inertial pos=\"0 0 0\" mass=\"0.02\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n"
    << "            <joint name=\"person_forearm_pronation\" class=\"person_wrist\" axis=\"1 0 "
       "0\"/>\n"
    << "            <site name=\"person_lwrs\" size=\"0.012\"/>\n"
    << "            <body name=\"person_hand\" quat=\"" << Quat(Eigen::Quaterniond(Rz(-w)))
    << "\">\n"
    << "              <inertial pos=\"" << lh * 0.4 << " 0 0\" mass=\"" << p.hand_mass_kg
    << "\" diaginertia=\"" << Num(p.hand_mass_kg * 0.0005) << " "
    << Num(p.hand_mass_kg * lh * lh / 12) << " " << Num(p.hand_mass_kg * lh * lh / 12) << "\"/>\n"
    << "              <joint name=\"person_wrist_flexion\" class=\"person_wrist\" axis=\"0 0 "
       "-1\"/>\n"
    << HandGeoms(p, detailed) << "              <site name=\"person_lhand\" pos=\"" << lh / 2
    << " 0 0\" size=\"0.012\"/>\n"
    << "            </body>\n          </body>\n        </body>\n      </body>\n    </body>\n";
  // Trunk, head, right arm, legs and chair: static and visual only, in a body of their own so
  // that the collision broadphase never pairs them with the sleeve's rings.
  x << "    <body name=\"figure\" pos=\"" << Vec(torso_pos) << "\" quat=\""
    << Quat(Eigen::Quaterniond(r_torso)) << "\" childclass=\"person\">\n";
  x << "      <geom name=\"person_trunk\" type=\"box\" size=\"0.11 0.16 0.26\" pos=\"-0.02 0 "
       "-0.27\"/>\n"
    << "      <geom name=\"person_neck\" type=\"capsule\" size=\"0.05\" fromto=\"0 0 0 0 0 "
       "0.1\"/>\n"
    << "      <geom name=\"person_head\" type=\"sphere\" size=\"0.1\" pos=\"0 0 0.22\"/>\n";
  x << "      <geom name=\"person_right_upper_arm\" type=\"capsule\" size=\"0.048\" "
       "fromto=\"0 -0.18 0 0.02 -0.2 -0.29\"/>\n"
    << "      <geom name=\"person_right_forearm\" type=\"capsule\" size=\"0.036\" "
       "fromto=\"0.02 -0.2 -0.29 0.27 -0.16 -0.33\"/>\n"
    << "      <geom name=\"person_thigh_left\" type=\"capsule\" size=\"0.07\" "
       "fromto=\"0 0.09 -0.55 0.42 0.09 -0.55\"/>\n"
    << "      <geom name=\"person_thigh_right\" type=\"capsule\" size=\"0.07\" "
       "fromto=\"0 -0.09 -0.55 0.42 -0.09 -0.55\"/>\n"
    << "      <geom name=\"person_shin_left\" type=\"capsule\" size=\"0.05\" "
       "fromto=\"0.42 0.09 -0.55 0.44 0.09 -1.0\"/>\n"
    << "      <geom name=\"person_shin_right\" type=\"capsule\" size=\"0.05\" "
       "fromto=\"0.42 -0.09 -0.55 0.44 -0.09 -1.0\"/>\n";
  // Chair: seat under the thighs, backrest behind the trunk.
  x << "      <geom name=\"chair_seat\" class=\"chair\" type=\"box\" size=\"0.22 0.22 0.025\" "
       "pos=\"0.15 0 -0.645\"/>\n"
    << "      <geom name=\"chair_back\" class=\"chair\" type=\"box\" size=\"0.02 0.22 0.25\" "
       "pos=\"-0.16 0 -0.4\"/>\n"
    << "      <geom name=\"chair_leg\" class=\"chair\" type=\"cylinder\" size=\"0.03 0.2\" "
       "pos=\"0.15 0 -0.87\"/>\n";

  x << "    </body>\n";
}

// World pose of every ring at qpos0 (bunched along -x of ring 0): the skin's bind pose.
struct RingPoses {
  std::vector<Eigen::Vector3d> pos;
  Eigen::Quaterniond quat;
};

RingPoses SleeveRestPoses(const SleeveLayout& l, const ScenePlacement& place) {
  RingPoses r;
  const Eigen::Vector3d p0 =
      place.valid ? Eigen::Vector3d(place.sleeve_pos[0], place.sleeve_pos[1], place.sleeve_pos[2])
                  : Eigen::Vector3d(0.4, 0.0, 0.3);
  r.quat = place.valid ? Eigen::Quaterniond(place.sleeve_quat[0], place.sleeve_quat[1],
                                            place.sleeve_quat[2], place.sleeve_quat[3])
                       : Eigen::Quaterniond::Identity();
  for (int i = 0; i < l.rings; ++i) {
    r.pos.push_back(p0 + r.quat * Eigen::Vector3d(-i * l.bunched_spacing_m, 0, 0));
  }
  return r;
}

void EmitSleeve(std::ostringstream& x, const SleeveLayout& l, const RingPoses& rest) {
  const double half = M_PI / l.sides;
  auto ring_geoms = [&](int ring) {
    const double rr = l.radius_m[ring];
    for (int k = 0; k < l.sides; ++k) {
      const double t0 = M_PI / 2 + half + 2 * half * k;
      const double t1 = t0 + 2 * half;
      x << "<geom name=\"sleeve" << ring << "_thread" << k << "\" class=\"sleeve\" fromto=\"0 "
        << Num(rr * std::cos(t0)) << " " << Num(rr * std::sin(t0)) << " 0 "
        << Num(rr * std::cos(t1)) << " " << Num(rr * std::sin(t1)) << "\"/>";
    }
    // A thin ring: I_axis = m r^2, the two others half of it; a hair more when the 12 printed
    // digits would break MuJoCo's A + B >= C check.
    const double ixx = l.ring_mass_kg * rr * rr;
    double iyy = 0.5 * ixx;
    if (2.0 * std::stod(Num(iyy)) < std::stod(Num(ixx))) iyy *= 1.0 + 1e-6;
    x << "<inertial pos=\"0 0 0\" mass=\"" << Num(l.ring_mass_kg) << "\" diaginertia=\"" << Num(ixx)
      << " " << Num(iyy) << " " << Num(iyy) << "\"/>\n";
  };
  // Ring 0 is free (held by the weld); each later ring hangs from the previous one by one or two
  // hinges (bending; twist about the sleeve axis does not matter and would cost a degree of
  // freedom) then a slide along the sleeve axis (bunching, stretch limited).
  x << "    <body name=\"sleeve0\" pos=\"" << Vec(rest.pos[0]) << "\" quat=\"" << Quat(rest.quat)
    << "\">\n"
    << "      <freejoint name=\"sleeve_root\"/>\n      ";
  ring_geoms(0);
  x << "      <site name=\"" << kCuffSite << "\" pos=\"0 0 " << Num(l.EdgeRadius(0))
    << "\" size=\"0.008\"/>\n";
  for (int i = 1; i < l.rings; ++i) {
    x << std::string(4 + 2 * i, ' ') << "<body name=\"sleeve" << i << "\" pos=\""
      << -l.bunched_spacing_m << " 0 0\">";
    if (l.hinges_per_ring == 2 || i % 2 == 1) {
      x << "<joint name=\"sleeve_bend" << i << "_y\" class=\"sleeve_bend\" axis=\"0 1 0\"/>";
    }
    if (l.hinges_per_ring == 2 || i % 2 == 0) {
      x << "<joint name=\"sleeve_bend" << i << "_z\" class=\"sleeve_bend\" axis=\"0 0 1\"/>";
    }
    x << "<joint name=\"sleeve_slide" << i << "\" class=\"sleeve_slide\" range=\""
      << Num(l.min_spacing_m - l.bunched_spacing_m) << " "
      << Num(l.max_spacing_m - l.bunched_spacing_m) << "\"/>";
    x << "<site name=\"sleeve" << i << "_top\" pos=\"0 0 " << Num(l.EdgeRadius(i))
      << "\" size=\"0.005\"/>";
    ring_geoms(i);
  }
  for (int i = l.rings - 1; i >= 0; --i) x << std::string(4 + 2 * i, ' ') << "</body>\n";
}

// The cloth drawn over the rings: kSkinVerts vertices round each ring on its corner radius, each
// bound rigidly to its ring, and two triangles per quad between neighbouring rings.
constexpr int kSkinVerts = 16;

void EmitSleeveSkin(std::ostringstream& x, const SleeveLayout& l, const RingPoses& rest) {
  x << "    <skin name=\"" << kSleeveSkin << "\" rgba=\"" << kSleeveRgba << "\" vertex=\"";
  for (int i = 0; i < l.rings; ++i) {
    for (int k = 0; k < kSkinVerts; ++k) {
      const double t = 2 * M_PI * k / kSkinVerts;
      const Eigen::Vector3d local(0, l.radius_m[i] * std::cos(t), l.radius_m[i] * std::sin(t));
      x << (i + k ? " " : "") << Vec(rest.pos[i] + rest.quat * local);
    }
  }
  x << "\" face=\"";
  for (int i = 0; i + 1 < l.rings; ++i) {
    for (int k = 0; k < kSkinVerts; ++k) {
      const int a = i * kSkinVerts + k;
      const int b = i * kSkinVerts + (k + 1) % kSkinVerts;
      const int c = a + kSkinVerts;
      const int d = b + kSkinVerts;
      x << (i + k ? " " : "") << a << " " << c << " " << d << " " << a << " " << d << " " << b;
    }
  }
  x << "\">\n";
  for (int i = 0; i < l.rings; ++i) {
    x << "      <bone body=\"sleeve" << i << "\" bindpos=\"" << Vec(rest.pos[i]) << "\" bindquat=\""
      << Quat(rest.quat) << "\" vertid=\"";
    for (int k = 0; k < kSkinVerts; ++k) x << (k ? " " : "") << i * kSkinVerts + k;
    x << "\" vertweight=\"";
    for (int k = 0; k < kSkinVerts; ++k) x << (k ? " " : "") << 1;
    x << "\"/>\n";
  }
  x << "    </skin>\n";
}

}  // namespace

Posture ResolvePosture(const SimConfig& config) {
  const std::string path = config.models_dir + "/" + config.person.postures_file;
  const PostureLibrary lib = LoadPostureLibrary(path);
  const auto it = lib.find(config.person.posture);
  if (it == lib.end()) {
    std::string names;
    for (const auto& kv : lib) names += (names.empty() ? "" : ", ") + kv.first;
    throw ConfigError(path, 0, 0,
                      "no posture named '" + config.person.posture + "' (known: " + names + ")");
  }
  return it->second;
}

std::string BuildSceneXml(const SimConfig& config, const Posture& posture,
                          const ScenePlacement& placement) {
  const std::string panda_path = config.models_dir + "/" + config.robot.model_file;
  const std::string panda = ReadFile(panda_path);
  const PersonConfig& p = config.person;
  const SleeveLayout s = LayoutSleeve(config.sleeve);
  const RingPoses rest = SleeveRestPoses(s, placement);
  std::ostringstream x;
  x << std::setprecision(12);
  x << "<!-- rad dressing scene, generated from the sim configuration (posture '" << posture.name
    << "').\n     Base frame = world frame; load keyframe 'start' for the start pose. -->\n";
  x << "<mujoco model=\"rad_dressing_scene\">\n";
  x << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  // Euler integrates joint damping implicitly; pyramidal cones and the Newton solver converge in
  // a few iterations for the few sleeve contacts (see sim/README.md for the timestep choice).
  x << "  <option timestep=\"" << config.physics.timestep_s
    << "\" integrator=\"Euler\" cone=\"pyramidal\" solver=\"" << config.physics.solver
    << "\" iterations=\"" << config.physics.solver_iterations << "\" tolerance=\""
    << config.physics.tolerance << "\" jacobian=\"" << config.physics.jacobian << "\"/>\n";
  x << "  <size njmax=\"800\" nconmax=\"300\"/>\n";
  x << "  <visual><global offwidth=\"1920\" offheight=\"1080\"/></visual>\n";
  x << "  <default>\n" << Section(panda, "default", panda_path, true);
  x << "    <default class=\"person\">\n"
       "      <geom contype=\"0\" conaffinity=\"0\" group=\"2\" rgba=\"0.85 0.7 0.6 1\"/>\n"
       "      <default class=\"skin\"><geom contype=\"2\" conaffinity=\"5\" condim=\"3\" "
       "friction=\""
    << p.skin_friction << " 0.005 0.0001\" solref=\"0.01 1\"/></default>\n"
    << "      <default class=\"chair\"><geom rgba=\"0.35 0.3 0.25 1\"/></default>\n"
    << "      <default class=\"person_shoulder\"><joint damping=\"25\" "
       "armature=\"0.02\"/></default>\n"
    << "      <default class=\"person_elbow\"><joint damping=\"8\" armature=\"0.01\"/></default>\n"
    << "      <default class=\"person_wrist\"><joint damping=\"1\" armature=\"0.005\"/></default>\n"
    << "    </default>\n";
  // The joints' dry friction is stiffer than MuJoCo's default (5 ms, impedance 0.999): at the
  // default the gathered rings creep under their own weight (4 mm in 4 s) and slide off.
  constexpr const char* kClothFriction =
      "\" solreffriction=\"0.005 1\" solimpfriction=\"0.999 0.999 0.001";
  x << "    <default class=\"sleeve\">\n"
    << "      <geom type=\"capsule\" size=\"" << s.thread_radius_m
    << "\" contype=\"4\" conaffinity=\"2\" condim=\"3\" friction=\"" << p.skin_friction
    << " 0.005 0.0001\" rgba=\"" << kSleeveRgba << "\"/>\n"
    << "      <default class=\"sleeve_bend\"><joint type=\"hinge\" stiffness=\""
    << s.bend_stiffness_nm_per_rad << "\" damping=\"" << s.bend_damping_nms_per_rad
    << "\" frictionloss=\"" << s.bend_friction_nm << kClothFriction << "\" armature=\""
    << s.joint_armature << "\"/></default>\n"
    << "      <default class=\"sleeve_slide\"><joint type=\"slide\" axis=\"-1 0 0\" "
       "limited=\"true\" stiffness=\""
    << s.slide_stiffness_n_per_m << "\" damping=\"" << s.slide_damping_ns_per_m
    << "\" frictionloss=\"" << s.slide_friction_n << kClothFriction << "\" armature=\""
    << s.joint_armature << "\" solreflimit=\"0.01 1\"/></default>\n"
    << "    </default>\n";
  x << "  </default>\n";
  x << "  <asset>\n"
       "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.55 0.55 0.55\" "
       "rgb2=\"0.45 0.45 0.45\" width=\"256\" height=\"256\"/>\n"
       "    <material name=\"floor\" texture=\"grid\" texrepeat=\"8 8\"/>\n";
  EmitSleeveSkin(x, s, rest);
  x << "  </asset>\n";
  x << "  <worldbody>\n";
  x << "    <light name=\"key\" pos=\"0.5 -1.5 2.5\" dir=\"0 0.5 -1\" directional=\"true\"/>\n";
  x << "    <geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" pos=\"0 0 -0.75\" "
       "material=\"floor\" contype=\"0\" conaffinity=\"0\"/>\n";
  x << "    <geom name=\"robot_stand\" type=\"box\" size=\"0.2 0.2 0.375\" pos=\"0 0 -0.375\" "
       "rgba=\"0.3 0.3 0.35 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  x << "    <camera name=\"side\" pos=\"0.45 -1.6 0.55\" xyaxes=\"1 0 0 0 0.3 1\"/>\n";
  x << "    <camera name=\"front\" pos=\"-0.9 0.0 0.9\" xyaxes=\"0 -1 0 0.6 0 1\"/>\n";
  x << Section(panda, "worldbody", panda_path, true);
  EmitPerson(x, p, posture, config.sleeve.model == "tube");
  EmitSleeve(x, s, rest);
  // One site per snag: its anchor, moved to where the fabric is caught when the snag starts.
  for (std::size_t i = 0; i < config.snags.size(); ++i) {
    x << "    <site name=\"snag" << i << "_anchor\" size=\"0.01\" rgba=\"1 0.5 0 1\"/>\n";
  }
  x << "  </worldbody>\n";
  x << "  <contact>\n" << Section(panda, "contact", panda_path, false);
  // Rings never touch each other (contype/conaffinity); excluding their body pairs skips the
  // geom-by-geom filter MuJoCo would otherwise run over every pair of overlapping rings (about
  // half the tube's collision time).
  for (int i = 0; i < s.rings; ++i) {
    for (int j = i + 1; j < s.rings; ++j) {
      x << "    <exclude body1=\"sleeve" << i << "\" body2=\"sleeve" << j << "\"/>\n";
    }
  }
  x << "  </contact>\n";
  x << "  <equality>\n" << Section(panda, "equality", panda_path, false);
  x << "    <weld name=\"" << kGraspWeld << "\" body1=\"" << kHandBody
    << "\" body2=\"sleeve0\" solref=\"0.005 1\" relpose=\"";
  for (int i = 0; i < 7; ++i) x << (i ? " " : "") << Num(placement.weld_relpose[i]);
  x << "\" active=\"" << (config.gripper.start_grasped ? "true" : "false") << "\"/>\n";
  x << "  </equality>\n";
  x << "  <actuator>\n" << Section(panda, "actuator", panda_path, true);
  const double kp[6] = {p.shoulder_stiffness_nm_per_rad, p.shoulder_stiffness_nm_per_rad,
                        p.shoulder_stiffness_nm_per_rad, p.elbow_stiffness_nm_per_rad,
                        p.wrist_stiffness_nm_per_rad,    p.wrist_stiffness_nm_per_rad};
  x << "    <!-- the person's muscle tone around the posture; ctrl = angle offset [rad] -->\n";
  for (int i = 0; i < 6; ++i) {
    x << "    <position name=\"person_" << kPersonJoints[i] << "\" joint=\"person_"
      << kPersonJoints[i] << "\" kp=\"" << kp[i] << "\"/>\n";
  }
  x << "  </actuator>\n";
  if (placement.valid) {
    // Keyframe: robot at its start pose, everything else at qpos0.
    x << "  <keyframe>\n    <key name=\"start\" qpos=\"";
    for (int i = 0; i < 7; ++i) x << Num(placement.robot_q[i]) << " ";
    x << Num(config.gripper.start_grasped ? config.gripper.closed_width_m / 2
                                          : config.gripper.open_width_m / 2)
      << " "
      << Num(config.gripper.start_grasped ? config.gripper.closed_width_m / 2
                                          : config.gripper.open_width_m / 2);
    x << " 0 0 0 0 0 0 "
      << Vec(Eigen::Vector3d(placement.sleeve_pos[0], placement.sleeve_pos[1],
                             placement.sleeve_pos[2]))
      << " " << placement.sleeve_quat[0] << " " << placement.sleeve_quat[1] << " "
      << placement.sleeve_quat[2] << " " << placement.sleeve_quat[3];
    // Every later ring's hinges and slide at zero.
    for (int i = 0; i < (s.rings - 1) * (s.hinges_per_ring + 1); ++i) x << " 0";
    x << "\"/>\n  </keyframe>\n";
  }
  x << "</mujoco>\n";
  return x.str();
}

ModelPtr LoadModelFromXml(const std::string& xml, const std::string& source_name) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  constexpr const char* kName = "rad_scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, kName, static_cast<int>(xml.size())) != 0) {
    throw ConfigError(source_name, 0, 0, "cannot allocate MuJoCo's virtual file");
  }
  const int idx = mj_findFileVFS(&vfs, kName);
  std::memcpy(vfs.filedata[idx], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kName, &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (m == nullptr) throw ConfigError(source_name, 0, 0, std::string("MuJoCo: ") + error);
  return ModelPtr(m);
}

}  // namespace rad::sim
