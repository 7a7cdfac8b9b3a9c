#include "mog/perception/table_plane.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/model/camera.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/scene.hpp"
#include "mog/perception/perceive.hpp"
#include "synthetic_frames.hpp"

namespace mog::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

model::Scene a_few_objects() {
  const model::ObjectLibrary& lib = io::builtin_library();
  return model::Scene::make({model::SceneObject("a", *lib.find("blue_quad"), {0.02, 0.01, 0.3}),
                             model::SceneObject("b", *lib.find("red_hex_small"), {-0.12, 0.05, 1.0}),
                             model::SceneObject("c", *lib.find("gr_1"), {0.1, -0.08, -0.4})});
}

// The camera moved by (dx, dy, dz) and turned by `tilt` about its own optical centre.
model::CameraModel moved(const model::CameraModel& c, double dz, double tilt_x, double tilt_y) {
  model::Transform3 rot{};
  const double cx = std::cos(tilt_x), sx = std::sin(tilt_x), cy = std::cos(tilt_y), sy = std::sin(tilt_y);
  // R = Ry * Rx, in the camera's own frame
  rot = {cy, sy * sx, sy * cx, 0.0, 0.0, cx, -sx, 0.0, -sy, cy * sx, cy * cx, 0.0, 0.0, 0.0, 0.0, 1.0};
  model::CameraModel out = c;
  out.table_from_camera = model::compose(c.table_from_camera, rot);
  out.table_from_camera[11] += dz;
  return out;
}

PerceptionResult run(const model::RgbdFrame& f) {
  return perceive(f, io::builtin_library());
}

TEST(TablePlane, FoundExactlyOnAClearFrame) {
  const model::CameraModel cam = model::overhead_camera(0.85);
  const model::RgbdFrame f = testing::render_synthetic(a_few_objects(), cam);
  const TablePlane p = run(f).perception.plane;
  EXPECT_NEAR(p.tilt_rad, 0.0, 1e-6);
  EXPECT_NEAR(p.height_m, 0.0, 6e-4);  // 1 mm quantisation of the depth
  // the table fills about half the view; the floor around it is no inlier
  EXPECT_GT(static_cast<double>(p.inliers), 0.5 * static_cast<double>(p.samples));
}

TEST(TablePlane, CorrectsACameraOneCentimetreAndOneDegreeOff) {
  const model::CameraModel nominal = model::overhead_camera(0.85);
  const model::CameraModel truth = moved(nominal, 0.01, 1.0 * kDeg, -0.6 * kDeg);
  testing::SyntheticOptions o;
  o.noise = true;
  model::RgbdFrame f = testing::render_synthetic(a_few_objects(), truth, o);
  f.camera = nominal;
  const PerceptionResult r = run(f);
  const TablePlane& p = r.perception.plane;
  EXPECT_NEAR(p.tilt_rad, std::hypot(1.0, 0.6) * kDeg, 0.05 * kDeg);
  EXPECT_NEAR(p.height_m, -0.01, 5e-4);  // the table seems 1 cm lower under a higher camera
  // the corrected pose is the true one (the tilt is about the optical centre)
  for (std::size_t k = 0; k < 12; ++k) {
    const double tol = (k % 4 == 3) ? 1e-3 : 1e-3;
    EXPECT_NEAR(p.table_from_camera[k], truth.table_from_camera[k], tol) << k;
  }
  // and the objects are where they are
  ASSERT_EQ(r.perception.scene.size(), 3u);
  const model::Scene truth_scene = a_few_objects();
  for (const model::SceneObject& o2 : r.perception.scene.objects()) {
    double best = 1.0;
    for (const model::SceneObject& t : truth_scene.objects()) {
      best = std::min(best, geom::norm(o2.footprint().centroid() - t.footprint().centroid()));
    }
    EXPECT_LT(best, 0.0015) << o2.id();
  }
}

TEST(TablePlane, RobustToHolesAndObjects) {
  const model::CameraModel cam = model::tilted(model::overhead_camera(0.9), 6.0 * kDeg, 0.4);
  testing::SyntheticOptions o;
  o.noise = true;
  o.hole_share = 0.3;
  model::RgbdFrame f = testing::render_synthetic(a_few_objects(), cam, o);
  // a large dropout region
  for (int v = 100; v < 300; ++v) {
    for (int u = 50; u < 400; ++u) f.depth[static_cast<std::size_t>(v * cam.width + u)] = 0;
  }
  const TablePlane p = run(f).perception.plane;
  EXPECT_NEAR(p.tilt_rad, 0.0, 0.1 * kDeg);
  EXPECT_NEAR(p.height_m, 0.0, 5e-4);
}

TEST(TablePlane, NoTableInViewIsAnInputErrorNamingTheDepth) {
  // a camera 0.4 m above its nominal pose: the table is far from the nominal plane
  const model::CameraModel nominal = model::overhead_camera(0.85);
  model::RgbdFrame f = testing::render_synthetic(a_few_objects(), moved(nominal, 0.4, 0.0, 0.0));
  f.camera = nominal;
  try {
    (void)perceive(f, io::builtin_library(), {}, nullptr, {.color = "c.png", .depth = "d.png", .camera = "cam.json"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "d.png");
    EXPECT_EQ(e.path(), "pixels");
  }
}

TEST(TablePlane, SameSeedSameFit) {
  testing::SyntheticOptions o;
  o.noise = true;
  const model::RgbdFrame f = testing::render_synthetic(a_few_objects(), model::overhead_camera(0.8), o);
  PerceptionOptions po;
  const TablePlane a = perceive(f, io::builtin_library(), po).perception.plane;
  const TablePlane b = perceive(f, io::builtin_library(), po).perception.plane;
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace mog::perception
