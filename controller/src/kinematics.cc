#include "rad/controller/kinematics.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "rad/common/config_error.h"

namespace rad {
namespace {

// Collects urdfdom's error messages (it reports through console_bridge, not through exceptions)
// so that they end up in the ConfigError instead of on stderr.
class UrdfMessageCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages_.empty()) messages_ += "; ";
    messages_ += text;
  }
  [[nodiscard]] const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

// The console_bridge handler is process-wide: one parse at a time.
std::mutex& ParseMutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr ParseCollectingErrors(const std::string& urdf, std::string* errors) {
  std::lock_guard<std::mutex> lock(ParseMutex());
  UrdfMessageCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(urdf);
  } catch (const std::exception& e) {
    // Some urdfdom paths throw (e.g. malformed numbers in a version attribute).
    collector.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, nullptr, 0);
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  *errors = collector.messages();
  return model;
}

// 1-based line of the first occurrence of `needle` in `text`, 0 if absent; urdfdom reports no
// lines itself, so errors about a named element point at its declaration.
int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') ++line;
  }
  return line;
}

int LineOfElement(const std::string& text, const std::string& element, const std::string& name) {
  const std::string quoted = "<" + element + " name=\"" + name + "\"";
  const int line = LineOf(text, quoted);
  return line > 0 ? line : LineOf(text, "\"" + name + "\"");
}

// urdfdom names the offending element in brackets ("Joint [panda_joint2] ..."): find its line.
int LineOfBracketedName(const std::string& text, const std::string& errors) {
  const std::size_t open = errors.find('[');
  const std::size_t close = errors.find(']', open);
  if (open == std::string::npos || close == std::string::npos || close == open + 1) return 0;
  return LineOf(text, "name=\"" + errors.substr(open + 1, close - open - 1) + "\"");
}

Eigen::Isometry3d PoseToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                    pose.rotation.z);
  out.linear() = rotation.normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

const char* JointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// Rotation of `angle` [rad] about the unit `axis`, applied after the joint's fixed origin.
inline Eigen::Isometry3d JointMotion(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return out;
}

}  // namespace

PandaKinematics PandaKinematics::FromUrdfFile(const std::string& path, const std::string& base_link,
                                              const std::string& tip_link) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(path, 0, 0, "cannot open the URDF file (does it exist and is it readable?)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, 0, 0, "cannot read the URDF file");
  return FromUrdfString(text.str(), path, base_link, tip_link);
}

PandaKinematics PandaKinematics::FromUrdfString(const std::string& urdf,
                                                const std::string& source_name,
                                                const std::string& base_link,
                                                const std::string& tip_link) {
  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = ParseCollectingErrors(urdf, &errors);
  if (!model) {
    throw ConfigError(source_name, LineOfBracketedName(urdf, errors), 0,
                      "not a valid URDF" + (errors.empty() ? std::string() : ": " + errors));
  }
  if (!model->getLink(base_link)) {
    throw ConfigError(source_name, 0, 0,
                      "base link '" + base_link + "' is not in robot '" + model->getName() + "'");
  }
  const urdf::LinkConstSharedPtr tip = model->getLink(tip_link);
  if (!tip) {
    throw ConfigError(source_name, 0, 0,
                      "tip link '" + tip_link + "' is not in robot '" + model->getName() + "'");
  }

  // Walk up from the tip to the base, then use the joints base-first.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = tip; link->name != base_link;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint) {
      throw ConfigError(source_name, LineOfElement(urdf, "link", tip_link), 0,
                        std::string("tip link '")
                            .append(tip_link)
                            .append("' does not hang below base link '")
                            .append(base_link)
                            .append("'"));
    }
    chain.push_back(joint);
    link = model->getLink(joint->parent_link_name);
    if (!link) {
      throw ConfigError(
          source_name, LineOfElement(urdf, "joint", joint->name), 0,
          "joint '" + joint->name + "' has unknown parent link '" + joint->parent_link_name + "'");
    }
  }

  int revolute = 0;
  for (const auto& joint : chain) {
    if (joint->type == urdf::Joint::REVOLUTE) {
      ++revolute;
    } else if (joint->type != urdf::Joint::FIXED) {
      throw ConfigError(
          source_name, LineOfElement(urdf, "joint", joint->name), 0,
          std::string("joint '")
              .append(joint->name)
              .append("' between '")
              .append(base_link)
              .append("' and '")
              .append(tip_link)
              .append("' is ")
              .append(JointTypeName(joint->type))
              .append("; the arm chain may hold only revolute (with limits) and fixed joints"));
    }
  }
  if (revolute != kNumJoints) {
    throw ConfigError(source_name, 0, 0,
                      "the chain from '" + base_link + "' to '" + tip_link + "' has " +
                          std::to_string(revolute) + " revolute joints; the Panda needs exactly " +
                          std::to_string(kNumJoints));
  }

  PandaKinematics out;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints not yet folded in
  int index = 0;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const urdf::Joint& joint = **it;
    const Eigen::Isometry3d origin = PoseToIsometry(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    const int line = LineOfElement(urdf, "joint", joint.name);
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-9)) {
      throw ConfigError(source_name, line, 0, "joint '" + joint.name + "' has a zero axis");
    }
    if (!joint.limits) {
      throw ConfigError(source_name, line, 0, "joint '" + joint.name + "' has no <limit>");
    }
    const urdf::JointLimits& limits = *joint.limits;
    if (!(limits.lower < limits.upper) || !(limits.velocity > 0.0) || !(limits.effort > 0.0)) {
      throw ConfigError(
          source_name, line, 0,
          "joint '" + joint.name + "' needs lower < upper and positive velocity and effort limits");
    }
    out.joint_origin_[index] = pending * origin;
    out.joint_axis_[index] = axis.normalized();
    out.lower_[index] = limits.lower;
    out.upper_[index] = limits.upper;
    out.velocity_[index] = limits.velocity;
    out.effort_[index] = limits.effort;
    pending = Eigen::Isometry3d::Identity();
    ++index;
  }
  out.tip_offset_ = pending;
  return out;
}

Eigen::Isometry3d PandaKinematics::Forward(const Vector7d& q) const {
  return ForwardTo(q, kNumJoints);
}

// `joint` outside 0..7 is clamped: below 0 acts as 0, above 7 as the tip.
Eigen::Isometry3d PandaKinematics::ForwardTo(const Vector7d& q, int joint) const {
  const int last = joint < 0 ? 0 : (joint > kNumJoints - 1 ? kNumJoints - 1 : joint);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i <= last; ++i) {
    pose = pose * joint_origin_[i] * JointMotion(joint_axis_[i], q[i]);
  }
  if (joint >= kNumJoints) pose = pose * tip_offset_;
  return pose;
}

Matrix67d PandaKinematics::Jacobian(const Vector7d& q) const {
  Eigen::Isometry3d tip;
  Matrix67d jacobian;
  ForwardAndJacobian(q, &tip, &jacobian);
  return jacobian;
}

void PandaKinematics::ForwardAndJacobian(const Vector7d& q, Eigen::Isometry3d* tip,
                                         Matrix67d* jacobian) const {
  // Joint axes and origins in the base frame; the columns need the tip position, so keep them.
  std::array<Eigen::Vector3d, kNumJoints> axis_world;
  std::array<Eigen::Vector3d, kNumJoints> origin_world;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumJoints; ++i) {
    pose = pose * joint_origin_[i];
    axis_world[i] = pose.linear() * joint_axis_[i];
    origin_world[i] = pose.translation();
    pose = pose * JointMotion(joint_axis_[i], q[i]);
  }
  pose = pose * tip_offset_;
  const Eigen::Vector3d p_tip = pose.translation();
  for (int i = 0; i < kNumJoints; ++i) {
    jacobian->col(i).head<3>() = axis_world[i].cross(p_tip - origin_world[i]);
    jacobian->col(i).tail<3>() = axis_world[i];
  }
  *tip = pose;
}

}  // namespace rad
