#include "mog/experiments/perception_metrics.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"

namespace mog::experiments {
namespace {

const model::ObjectLibrary& lib() { return io::builtin_library(); }

model::SceneObject object(const std::string& id, const std::string& shape, geom::Pose2 pose) {
  return {id, *lib().find(shape), pose};
}

TEST(PerceptionMetrics, LibraryCopiesAreOneType) {
  EXPECT_TRUE(model::same_type(*lib().find("gr_1"), *lib().find("gr_4")));
  EXPECT_TRUE(model::same_type(*lib().find("blp_1"), *lib().find("blp_3")));
  EXPECT_FALSE(model::same_type(*lib().find("gr_1"), *lib().find("r_1")));     // colour
  EXPECT_FALSE(model::same_type(*lib().find("gr_1"), *lib().find("grp_1")));   // footprint
  EXPECT_FALSE(model::same_type(*lib().find("red_hex_large"), *lib().find("red_hex_small")));
}

TEST(PerceptionMetrics, SymmetryOfLibraryShapes) {
  EXPECT_EQ(rotational_symmetry(lib().find("r_1")->footprint), 2);
  EXPECT_EQ(rotational_symmetry(geom::ConvexPolygon::rectangle(0.02, 0.02)), 4);
  EXPECT_EQ(rotational_symmetry(lib().find("green_triangle_like")->footprint), 1);
  // regular to 0.3 mm: six-fold as a camera sees it, two-fold to 0.1 mm
  EXPECT_EQ(rotational_symmetry(lib().find("pink_hex")->footprint), 6);
  EXPECT_EQ(rotational_symmetry(lib().find("pink_hex")->footprint, 1e-4), 2);
  EXPECT_EQ(rotational_symmetry(lib().find("blue_pentagon")->footprint), 5);
}

TEST(PerceptionMetrics, HausdorffOfAShiftedSquareIsTheShift) {
  const auto a = geom::ConvexPolygon::rectangle(0.02, 0.02);
  const auto b = a.transformed({0.003, 0.0, 0.0});
  EXPECT_NEAR(hausdorff_distance(a, b), 0.003, 1e-12);
  EXPECT_NEAR(hausdorff_distance(a, a), 0.0, 1e-15);
  // a square turned by 90 degrees about its centre is itself
  EXPECT_NEAR(hausdorff_distance(a, a.transformed({0.0, 0.0, std::numbers::pi / 2})), 0.0, 1e-12);
}

TEST(PerceptionMetrics, MatchesCopiesByTypeAndReportsErrors) {
  const model::Scene truth = model::Scene::make(
      {object("gr_1", "gr_1", {0.0, 0.0, 0.1}), object("gr_2", "gr_2", {0.0, 0.03, 0.1}),
       object("r_1", "r_1", {0.1, 0.0, 0.0}), object("blue_quad", "blue_quad", {-0.1, 0.0, 0.0})});
  // the copies swapped ids and shape names, a bar turned by pi (the same grasp), the quad missed, one spurious
  const model::Scene seen = model::Scene::make(
      {object("x", "gr_3", {0.0, 0.0305, 0.1}), object("y", "gr_4", {0.001, 0.0, 0.1 + std::numbers::pi}),
       object("z", "r_1", {0.1, 0.0, 0.02}), object("w", "pink_hex", {0.2, 0.2, 0.0})});
  const SceneMatch m = match_scenes(truth, seen);
  ASSERT_EQ(m.objects.size(), 4u);
  EXPECT_EQ(m.objects[0].estimate, 1u);
  EXPECT_TRUE(m.objects[0].identified);
  EXPECT_NEAR(m.objects[0].centroid_error_m, 0.001, 1e-12);
  EXPECT_NEAR(m.objects[0].yaw_error_rad, 0.0, 1e-12);  // a rectangle turned by pi
  EXPECT_EQ(m.objects[1].estimate, 0u);
  EXPECT_NEAR(m.objects[1].dy_m, 0.0005, 1e-12);
  EXPECT_NEAR(m.objects[2].yaw_error_rad, 0.02, 1e-12);
  EXPECT_FALSE(m.objects[3].estimate.has_value());
  ASSERT_EQ(m.spurious.size(), 1u);
  EXPECT_EQ(m.spurious[0], 3u);
}

TEST(PerceptionMetrics, AnEstimateOfTheWrongTypeIsFoundNotIdentified) {
  const model::Scene truth = model::Scene::make({object("a", "gr_1", {0.0, 0.0, 0.0})});
  const model::Scene seen = model::Scene::make({object("a", "r_1", {0.0005, 0.0, 0.0})});
  const SceneMatch m = match_scenes(truth, seen);
  EXPECT_EQ(m.objects[0].estimate, 0u);
  EXPECT_FALSE(m.objects[0].identified);
  EXPECT_TRUE(m.spurious.empty());
}

}  // namespace
}  // namespace mog::experiments
