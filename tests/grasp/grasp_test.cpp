#include "mog/grasp/grasp.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"

namespace mog::grasp {
namespace {

TEST(GraspGeometry, JawsAndRegionAtThetaZero) {
  const GraspGeometry g = grasp_geometry({0.0, 0.0, 0.0}, model::Gripper{});
  // left jaw on the +x side, centred at 0.0375 + 0.005.
  const geom::Vec2 lc = geom::centroid(ring(g.left_jaw));
  const geom::Vec2 rc = geom::centroid(ring(g.right_jaw));
  EXPECT_NEAR(lc.x, 0.0425, 1e-15);
  EXPECT_NEAR(rc.x, -0.0425, 1e-15);
  EXPECT_NEAR(lc.y, 0.0, 1e-15);
  EXPECT_NEAR(geom::signed_area(ring(g.left_jaw)), 0.010 * 0.020, 1e-15);
  EXPECT_NEAR(geom::signed_area(ring(g.region)), 0.075 * 0.020, 1e-15);
  EXPECT_NEAR(geom::width_along(ring(g.region), {1, 0}), 0.075, 1e-15);
  // S touches both jaws along their inner faces and overlaps neither.
  EXPECT_NEAR(geom::distance(ring(g.region), ring(g.left_jaw)), 0.0, 1e-15);
  EXPECT_FALSE(geom::overlaps(ring(g.region), ring(g.left_jaw)));
}

TEST(GraspGeometry, LeftJawIsOnThePlusThetaSide) {
  const GraspGeometry g = grasp_geometry({0.1, 0.2, std::numbers::pi / 2}, model::Gripper{});
  const geom::Vec2 lc = geom::centroid(ring(g.left_jaw));
  EXPECT_NEAR(lc.x, 0.1, 1e-15);
  EXPECT_NEAR(lc.y, 0.2 + 0.0425, 1e-15);
  EXPECT_NEAR(g.axis.y, 1.0, 1e-15);
  EXPECT_GT(geom::signed_area(ring(g.right_jaw)), 0.0);  // counter-clockwise
}

}  // namespace
}  // namespace mog::grasp
