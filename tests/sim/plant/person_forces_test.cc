#include "rad/sim/person_forces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "rad/sim/scene_builder.h"
#include "sim_test_util.h"

namespace rad::sim::testing {
namespace {

constexpr double kG = 9.81;           // [m/s^2]
constexpr double kRingMassKg = 0.05;  // each ring [kg]
constexpr double kForearmRadiusM = 0.03;
constexpr double kRingRadiusM = 0.06;
constexpr double kThreadRadiusM = 0.005;

// An octagonal ring of capsules in the plane x = `x`, hanging by its top edge from a horizontal
// forearm along x (axis at z = 0), the elbow at x = -0.2.
std::string Ring(const std::string& name, double x) {
  const double top = kRingRadiusM * std::sin(3 * M_PI / 8);  // top edge above the ring centre
  const double z = kForearmRadiusM + kThreadRadiusM - top + 0.001;  // 1 mm above resting
  std::ostringstream b;
  b << "<body name=\"" << name << "\" pos=\"" << x << " 0 " << z << "\">"
    << "<joint type=\"free\" damping=\"0.02\"/>";
  for (int k = 0; k < 8; ++k) {
    const double a0 = M_PI / 8 + k * M_PI / 4;
    const double a1 = a0 + M_PI / 4;
    b << "<geom type=\"capsule\" size=\"" << kThreadRadiusM << "\" mass=\"" << kRingMassKg / 8
      << "\" fromto=\"0 " << kRingRadiusM * std::cos(a0) << " " << kRingRadiusM * std::sin(a0)
      << " 0 " << kRingRadiusM * std::cos(a1) << " " << kRingRadiusM * std::sin(a1) << "\"/>";
  }
  b << "</body>";
  return b.str();
}

class PersonForces : public MujocoTest {};

// The sleeve's weight resting on a horizontal forearm: each ring hangs from one contact, so the
// force on the person is m g straight down per ring, summed in the ring's region.
TEST_F(PersonForces, SleeveWeightOnAHorizontalForearmIsItsMassTimesG) {
  const std::string xml =
      "<mujoco><option timestep=\"0.001\" cone=\"pyramidal\"/><worldbody>"
      "<body name=\"person_forearm\"><geom type=\"capsule\" size=\"" +
      std::to_string(kForearmRadiusM) +
      "\" fromto=\"-0.2 0 0 0.25 0 0\" friction=\"0.8\"/>"
      "<site name=\"elbow\" pos=\"-0.2 0 0\"/></body>" +
      Ring("sleeve0", 0.0) + Ring("sleeve1", 0.12) + Ring("sleeve2", -0.18) +
      "</worldbody></mujoco>";
  ModelPtr model = LoadModelFromXml(xml, "person_forces_test");
  mjModel* m = model.get();
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  for (int k = 0; k < 3000; ++k) mj_step(m, d);  // settle
  mj_forward(m, d);

  PersonForceMeter meter;
  meter.Configure(m, mj_name2id(m, mjOBJ_SITE, "elbow"));
  meter.Clear();
  meter.AddContacts(m, d);
  meter.Finish();

  const int forearm = RegionIndex(BodyRegion::kForearm);
  const int elbow = RegionIndex(BodyRegion::kElbow);
  // Two rings on the forearm, the one 2 cm from the elbow joint on the elbow.
  EXPECT_EQ(meter.contacts()[forearm], 2);
  EXPECT_EQ(meter.contacts()[elbow], 1);
  const double w = kRingMassKg * kG;
  EXPECT_NEAR(meter.vectors()[forearm].z(), -2 * w, 0.01 * 2 * w);
  EXPECT_NEAR(meter.vectors()[forearm].head<2>().norm(), 0.0, 0.01 * w);
  EXPECT_NEAR(meter.magnitudes()[forearm], 2 * w, 0.01 * 2 * w);
  EXPECT_NEAR(meter.vectors()[elbow].z(), -w, 0.01 * w);
  for (int r : {RegionIndex(BodyRegion::kHand), RegionIndex(BodyRegion::kUpperArm),
                RegionIndex(BodyRegion::kShoulderTorso)}) {
    EXPECT_EQ(meter.magnitudes()[r], 0.0) << r;
  }

  // A snag's reaction on the forearm adds to its region; on a body not the person's, nothing.
  meter.AddForce(d, mj_name2id(m, mjOBJ_BODY, "person_forearm"), Eigen::Vector3d(0, 0, -3.0),
                 Eigen::Vector3d(0.1, 0, 0.03));
  meter.AddForce(d, mj_name2id(m, mjOBJ_BODY, "sleeve0"), Eigen::Vector3d(0, 0, -50.0),
                 Eigen::Vector3d(0, 0, 0));
  meter.Finish();
  EXPECT_NEAR(meter.magnitudes()[forearm], 2 * w + 3.0, 0.01 * (2 * w + 3.0));
}

}  // namespace
}  // namespace rad::sim::testing
