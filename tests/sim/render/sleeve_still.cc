// A still of the dressing scene at a snag shows the sleeve: the tube's blue covers the forearm as
// the side camera sees it (the first sleeve sat in a hidden geom group and no render showed it).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "../plant/dressing_util.h"
#include "rad/render/camera_preset.h"
#include "rad/render/offscreen_renderer.h"

namespace rad::sim::testing {
namespace {

// Pixel (column, row from the top) of a world point seen by a free camera preset, as MuJoCo's
// free camera places itself (mjv_updateCamera) with the model's vertical field of view.
Eigen::Vector2d Project(const render::CameraPreset& c, const mjModel& m, const Eigen::Vector3d& p,
                        int width, int height) {
  const double az = c.azimuth_deg * M_PI / 180.0;
  const double el = c.elevation_deg * M_PI / 180.0;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az),
                           std::cos(el));
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d eye =
      Eigen::Vector3d(c.lookat[0], c.lookat[1], c.lookat[2]) - c.distance_m * forward;
  const Eigen::Vector3d v = p - eye;
  const double f = 0.5 * height / std::tan(0.5 * m.vis.global.fovy * M_PI / 180.0);
  return {0.5 * width + f * v.dot(right) / v.dot(forward),
          0.5 * height - f * v.dot(up) / v.dot(forward)};
}

// The sleeve's denim blue under any shading: blue well above red and green.
bool SleeveColoured(const unsigned char* rgb) {
  return rgb[2] > rgb[0] + 40 && rgb[2] > rgb[1] + 15;
}

class SleeveStill : public MujocoTest {};

TEST_F(SleeveStill, StillAtASnagShowsTheSleeveOverTheForearm) {
  SimConfig c = DefaultConfig();
  c.sleeve.model = "tube";
  c.snags = {CaughtOnForearm(1500.0, 0.02, SnagRelease::kNever)};
  SimBackend sim(c);
  sim.Configure();
  sim.Start();
  PathDriver drv = MakeDressingDriver(sim, kSpeed);
  ArmState s;
  double caught_s = -1.0;
  for (int k = 0; k < 8000; ++k) {
    sim.Read(&s);
    ASSERT_EQ(sim.Write(drv.Command(s)), BackendStatus::kOk) << sim.LastError();
    if (caught_s < 0.0 && sim.Snag(0).active) caught_s = sim.time_s();
    if (caught_s >= 0.0 && sim.time_s() > caught_s + 0.5) break;
  }
  ASSERT_GE(caught_s, 0.0) << "the snag never caught";

  const auto presets = render::LoadCameraPresets(render::DefaultCameraFile());
  const render::CameraPreset camera = render::FindCamera(presets, "side");
  ASSERT_LT(render::ModelCameraId(camera, *sim.model()), 0);  // the projection assumes a free one
  render::RenderOptions ro;
  ro.log = [](const std::string&) {};
  render::OffscreenRenderer renderer(*sim.model(), ro);
  const render::Image& image = renderer.Render(*sim.data(), camera, nullptr);

  // Middle of the forearm, and a window a few centimetres across around it.
  const mjModel* m = sim.model();
  const int forearm = mj_name2id(m, mjOBJ_BODY, "person_forearm");
  const Eigen::Map<const Eigen::Vector3d> x(sim.data()->xpos + 3 * forearm);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(sim.data()->xmat +
                                                                         9 * forearm);
  const Eigen::Vector3d mid = x + r.col(0) * (0.5 * c.person.forearm_length_m);
  const Eigen::Vector2d px = Project(camera, *m, mid, image.width, image.height);
  constexpr int kHalf = 12;  // pixels
  int blue = 0;
  int total = 0;
  for (int row = static_cast<int>(px.y()) - kHalf; row <= static_cast<int>(px.y()) + kHalf; ++row) {
    for (int col = static_cast<int>(px.x()) - kHalf; col <= static_cast<int>(px.x()) + kHalf;
         ++col) {
      if (row < 0 || col < 0 || row >= image.height || col >= image.width) continue;
      ++total;
      blue += SleeveColoured(image.Pixel(col, row));
    }
  }
  std::printf("forearm at pixel (%.0f, %.0f): %d of %d pixels sleeve-blue\n", px.x(), px.y(), blue,
              total);
  ASSERT_GT(total, 0) << "the forearm is outside the image";
  EXPECT_GT(blue, total / 3);
}

}  // namespace
}  // namespace rad::sim::testing
