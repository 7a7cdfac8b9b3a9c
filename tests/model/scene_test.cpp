#include "mog/model/scene.hpp"

#include <limits>
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::model {
namespace {

using ::testing::HasSubstr;

ObjectShape box(double sx, double sy) {
  return ObjectShape{.name = "box", .object_class = {}, .footprint = geom::ConvexPolygon::rectangle(sx, sy),
                     .height_m = 0.02, .color_name = {}, .color = kDefaultObjectColor, .spacing_width_m = 0.0};
}

TEST(Scene, WorldFootprintFollowsPose) {
  const SceneObject o("a", box(0.02, 0.01), {0.1, 0.2, std::numbers::pi / 2});
  const auto v = o.footprint().vertices();
  double xmin = 1, xmax = -1;
  for (const auto& p : v) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
  }
  EXPECT_NEAR(xmax - xmin, 0.01, 1e-15);  // rotated by 90 degrees
  EXPECT_NEAR(o.footprint().centroid().x, 0.1, 1e-15);
  EXPECT_NEAR(o.footprint().centroid().y, 0.2, 1e-15);
}

TEST(Scene, FindsById) {
  const Scene s = Scene::make({SceneObject("a", box(0.02, 0.02), {}), SceneObject("b", box(0.02, 0.02), {0.05, 0, 0})});
  EXPECT_EQ(s.find("b"), 1u);
  EXPECT_FALSE(s.find("c").has_value());
}

TEST(Scene, RejectsOverlapNamingBoth) {
  try {
    (void)Scene::make({SceneObject("a", box(0.02, 0.02), {}), SceneObject("b", box(0.02, 0.02), {0.01, 0.0, 0.3})});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("\"b\" overlaps object \"a\""));
    EXPECT_EQ(e.path(), "objects[1]");
  }
}

TEST(Scene, RejectsBadPoseAndGripper) {
  EXPECT_THROW(SceneObject("a", box(0.02, 0.02), {std::numeric_limits<double>::quiet_NaN(), 0, 0}), std::invalid_argument);
  EXPECT_THROW(SceneObject("a", box(0.02, 0.02), {0, 0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  try {
    (void)Scene::make({SceneObject("a", box(0.02, 0.02), {0, 200.0, 0})});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "objects[0].pose[1]");
  }
  Gripper g;
  g.plate_length_m = 0.0;
  try {
    (void)Scene::make({SceneObject("a", box(0.02, 0.02), {})}, g);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "gripper.plate_length");
  }
}

TEST(Scene, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5), 0.5, 0.0);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * std::numbers::pi, 1e-12);
}

TEST(Gripper, PresetIsThePapersRobotiq) {
  const auto g = gripper_preset("robotiq-2f85");
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(*g, Gripper{});
  EXPECT_DOUBLE_EQ(g->opening_m + g->plate_thickness_m, 0.085);  // plate centres 85 mm apart
  EXPECT_FALSE(gripper_preset("none").has_value());
}

}  // namespace
}  // namespace mog::model
