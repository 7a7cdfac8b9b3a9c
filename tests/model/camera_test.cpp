#include "mog/model/camera.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::model {
namespace {

using ::testing::HasSubstr;

Vec3 camera_point(const CameraModel& c, const Vec3& p_T) { return transform_point(inverse_rigid(c.table_from_camera), p_T); }

TEST(Camera, OverheadCameraSeesTheTablePointBelowItAtThePrincipalPoint) {
  const CameraModel c = overhead_camera(0.85, 0.1, -0.05);
  validate_camera(c, "cam");
  const Vec3 p = camera_point(c, {0.1, -0.05, 0.0});
  EXPECT_NEAR(p.z, 0.85, 1e-12);
  const auto uv = project(c, p);
  EXPECT_NEAR(uv[0], 319.5, 1e-9);
  EXPECT_NEAR(uv[1], 239.5, 1e-9);
  // the table's +x is the image's +u, the table's +y the image's -v
  const auto right = project(c, camera_point(c, {0.2, -0.05, 0.0}));
  const auto up = project(c, camera_point(c, {0.1, 0.05, 0.0}));
  EXPECT_GT(right[0], 319.5 + 60.0);
  EXPECT_LT(up[1], 239.5 - 60.0);
}

TEST(Camera, FieldOfViewIsAstraLike) {
  const CameraModel c = overhead_camera();
  const double hfov = 2.0 * std::atan(320.0 / c.fx()) * 180.0 / std::numbers::pi;
  const double vfov = 2.0 * std::atan(240.0 / c.fy()) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(hfov, 58.0, 1.5);
  EXPECT_NEAR(vfov, 45.0, 1.5);
}

TEST(Camera, BackProjectInvertsProjectWithDistortion) {
  CameraModel c = overhead_camera();
  c.D = {0.12, -0.25, 0.001, -0.0015, 0.09};
  for (const Vec3 p : {Vec3{0.0, 0.0, 0.8}, Vec3{0.25, -0.18, 0.85}, Vec3{-0.3, 0.2, 0.9}}) {
    const auto uv = project(c, p);
    const Vec3 q = back_project(c, uv[0], uv[1], p.z);
    EXPECT_NEAR(q.x, p.x, 1e-9);
    EXPECT_NEAR(q.y, p.y, 1e-9);
    EXPECT_DOUBLE_EQ(q.z, p.z);
  }
}

TEST(Camera, TiltedKeepsTheTargetAndTheDistance) {
  const CameraModel c = overhead_camera(0.85, 0.02, 0.03);
  const CameraModel t = tilted(c, 8.0 * std::numbers::pi / 180.0, 0.7);
  validate_camera(t, "tilted");
  const Vec3 p = camera_point(t, {0.02, 0.03, 0.0});
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.z, 0.85, 1e-12);
  // the optical axis is 8 degrees from the vertical
  const Vec3 axis = rotate_vector(t.table_from_camera, {0.0, 0.0, 1.0});
  EXPECT_NEAR(std::acos(-axis.z) * 180.0 / std::numbers::pi, 8.0, 1e-9);
}

TEST(Camera, ComposeWithInverseIsIdentity) {
  const CameraModel t = tilted(overhead_camera(0.9, 0.1, 0.2), 0.1, -0.4);
  const Transform3 i = compose(t.table_from_camera, inverse_rigid(t.table_from_camera));
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(i[static_cast<std::size_t>(4 * r + k)], r == k ? 1.0 : 0.0, 1e-12);
  }
}

void expect_rejected(const CameraModel& c, const std::string& field, const std::string& value) {
  try {
    validate_camera(c, "cam.json");
    FAIL() << "accepted a camera with a bad " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "cam.json");
    EXPECT_THAT(e.path(), HasSubstr(field));
    EXPECT_THAT(e.what(), HasSubstr(value));
  }
}

TEST(Camera, RejectsHostileCameras) {
  CameraModel c = overhead_camera();
  c.K[0] = std::nan("");
  expect_rejected(c, "K[0]", "nan");
  c = overhead_camera();
  c.K[4] = -570.0;
  expect_rejected(c, "K", "-570");
  c = overhead_camera();
  c.K[1] = 2.0;
  expect_rejected(c, "K", "pinhole");
  c = overhead_camera();
  c.width = 0;
  expect_rejected(c, "width", "0");
  c = overhead_camera();
  c.depth_scale = 0.0;
  expect_rejected(c, "depth_scale", "0");
  c = overhead_camera();
  c.table_from_camera[0] = 2.0;  // a scaled rotation
  expect_rejected(c, "table_from_camera", "dot product");
  c = overhead_camera();
  c.table_from_camera[14] = 0.5;  // last row
  expect_rejected(c, "table_from_camera[3][2]", "0 0 0 1");
  c = overhead_camera();
  c.table_from_camera[5] = 1.0;  // y axis flipped: a reflection
  expect_rejected(c, "table_from_camera", "reflection");
  c = overhead_camera();
  c.table_from_camera[11] = std::numeric_limits<double>::infinity();
  expect_rejected(c, "table_from_camera[2][3]", "inf");
}

}  // namespace
}  // namespace mog::model
