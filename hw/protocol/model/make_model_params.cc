// Build-time tool: reads the project's Panda URDF and writes the chain the model library needs
// (each joint's fixed origin and axis, each link's mass, centre of mass and inertia, the flange
// and the hand) as a C++ header, so the library carries the URDF's numbers without reading files
// on the client's machine. Usage: make_model_params PANDA_URDF OUT_HEADER
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

void Put(std::ostream& o, const urdf::Vector3& v) {
  o << "{" << v.x << ", " << v.y << ", " << v.z << "}";
}
void PutQuat(std::ostream& o, const urdf::Rotation& r) {
  o << "{" << r.w << ", " << r.x << ", " << r.y << ", " << r.z << "}";  // w, x, y, z
}
void PutInertial(std::ostream& o, const urdf::InertialSharedPtr& in) {
  if (!in) {
    o << "{0.0, {0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0, 0, 0}}";
    return;
  }
  o << "{" << in->mass << ", ";
  Put(o, in->origin.position);
  o << ", ";
  PutQuat(o, in->origin.rotation);
  o << ", {" << in->ixx << ", " << in->ixy << ", " << in->ixz << ", " << in->iyy << ", " << in->iyz
    << ", " << in->izz << "}}";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_model_params PANDA_URDF OUT_HEADER\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) {
    std::cerr << "make_model_params: cannot parse " << argv[1] << "\n";
    return 2;
  }
  std::ostringstream o;
  o.precision(17);
  o << "// Generated from " << argv[1] << " by make_model_params; do not edit.\n#pragma once\n\n"
    << "namespace rad::model {\n\nstruct Inertial {\n  double mass;\n  double com[3];\n"
    << "  double quat[4];\n  double inertia[6];  // ixx ixy ixz iyy iyz izz\n};\n"
    << "struct Joint {\n  double xyz[3];\n  double quat[4];\n  double axis[3];\n"
    << "  Inertial link;\n};\n\n";
  o << "inline constexpr Joint kJoints[7] = {\n";
  for (int j = 1; j <= 7; ++j) {
    const urdf::JointConstSharedPtr joint = model->getJoint("panda_joint" + std::to_string(j));
    const urdf::LinkConstSharedPtr link = model->getLink("panda_link" + std::to_string(j));
    if (!joint || !link) {
      std::cerr << "make_model_params: " << argv[1] << " lacks panda_joint" << j << "\n";
      return 2;
    }
    const urdf::Pose& p = joint->parent_to_joint_origin_transform;
    o << "    {";
    Put(o, p.position);
    o << ", ";
    PutQuat(o, p.rotation);
    o << ", ";
    Put(o, joint->axis);
    o << ", ";
    PutInertial(o, link->inertial);
    o << "},\n";
  }
  o << "};\n";
  const urdf::JointConstSharedPtr flange = model->getJoint("panda_joint8");
  const urdf::JointConstSharedPtr hand_joint = model->getJoint("panda_hand_joint");
  const urdf::LinkConstSharedPtr hand = model->getLink("panda_hand");
  if (!flange || !hand_joint || !hand) {
    std::cerr << "make_model_params: " << argv[1] << " lacks the flange or the hand\n";
    return 2;
  }
  o << "// Link 7 to the flange (link 8).\ninline constexpr double kFlangeXyz[3] = ";
  Put(o, flange->parent_to_joint_origin_transform.position);
  o << ";\n// The Franka Hand, in the flange frame: its mount and its inertial.\n"
    << "inline constexpr double kHandXyz[3] = ";
  Put(o, hand_joint->parent_to_joint_origin_transform.position);
  o << ";\ninline constexpr double kHandQuat[4] = ";
  PutQuat(o, hand_joint->parent_to_joint_origin_transform.rotation);
  o << ";\ninline constexpr Inertial kHand = ";
  PutInertial(o, hand->inertial);
  o << ";\n\n}  // namespace rad::model\n";
  std::ofstream out(argv[2]);
  out << o.str();
  return out ? 0 : 2;
}
