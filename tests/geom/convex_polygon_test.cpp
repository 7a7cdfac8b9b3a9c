#include "mog/geom/convex_polygon.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"

namespace mog::geom {
namespace {

std::vector<Vec2> square(double side) {
  const double h = side / 2;
  return {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
}

TEST(ConvexPolygon, AcceptsCounterClockwiseSquare) {
  const auto pts = square(0.025);
  const PolygonResult r = ConvexPolygon::make(pts);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.polygon->size(), 4u);
  EXPECT_NEAR(r.polygon->area(), 0.025 * 0.025, 1e-15);
  EXPECT_NEAR(r.polygon->centroid().x, 0.0, 1e-15);
  EXPECT_NEAR(r.polygon->centroid().y, 0.0, 1e-15);
}

TEST(ConvexPolygon, ClockwiseAndShuffledInputComesOutCounterClockwise) {
  const std::vector<Vec2> cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const std::vector<Vec2> bowtie_order{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  for (const auto& pts : {cw, bowtie_order}) {
    const PolygonResult r = ConvexPolygon::make(pts);
    ASSERT_TRUE(r.ok()) << r.detail;
    EXPECT_GT(signed_area(r.polygon->vertices()), 0.0);
    EXPECT_DOUBLE_EQ(r.polygon->area(), 1.0);
  }
}

TEST(ConvexPolygon, DropsCollinearAndDuplicatePoints) {
  const std::vector<Vec2> pts{{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 1}, {0, 0.5}};
  const PolygonResult r = ConvexPolygon::make(pts);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.polygon->size(), 4u);
}

TEST(ConvexPolygon, RejectsTooFewVertices) {
  const std::vector<Vec2> two{{0, 0}, {1, 0}};
  const PolygonResult r = ConvexPolygon::make(two);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error, PolygonError::too_few_vertices);
  EXPECT_NE(r.detail.find("got 2"), std::string::npos);
  // three points of which two coincide are a segment.
  const std::vector<Vec2> dup{{0, 0}, {1, 0}, {1, 0}};
  EXPECT_EQ(ConvexPolygon::make(dup).error, PolygonError::degenerate);
}

TEST(ConvexPolygon, RejectsNonFinite) {
  std::vector<Vec2> pts = square(1.0);
  pts[2].y = std::numeric_limits<double>::quiet_NaN();
  PolygonResult r = ConvexPolygon::make(pts);
  EXPECT_EQ(r.error, PolygonError::non_finite);
  EXPECT_NE(r.detail.find("vertex 2"), std::string::npos);
  pts[2].y = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ConvexPolygon::make(pts).error, PolygonError::non_finite);
}

TEST(ConvexPolygon, RejectsReflexVertexAndNamesIt) {
  // an arrow head: vertex 3 at (0.5, 0.3) is a reflex corner.
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0.5, 0.3}, {0, 1}};
  const PolygonResult r = ConvexPolygon::make(pts);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error, PolygonError::not_convex);
  EXPECT_NE(r.detail.find("vertex 3"), std::string::npos) << r.detail;
}

TEST(ConvexPolygon, RejectsCollinearAndTinyPolygons) {
  const std::vector<Vec2> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  EXPECT_EQ(ConvexPolygon::make(line).error, PolygonError::degenerate);
  const auto tiny = square(1e-6);  // 1e-12 m^2
  const PolygonResult r = ConvexPolygon::make(tiny);
  EXPECT_EQ(r.error, PolygonError::degenerate);
  EXPECT_NE(r.detail.find("area"), std::string::npos);
}

TEST(ConvexPolygon, RejectsMoreCornersThanSupported) {
  std::vector<Vec2> circle;
  for (std::size_t i = 0; i < kMaxPolygonVertices + 1; ++i) {
    const double t = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(kMaxPolygonVertices + 1);
    circle.push_back({std::cos(t), std::sin(t)});
  }
  EXPECT_EQ(ConvexPolygon::make(circle).error, PolygonError::too_many_vertices);
  circle.pop_back();
  EXPECT_TRUE(ConvexPolygon::make(circle).ok());
}

TEST(ConvexPolygon, ToleratesRoundingNearCollinearPoint) {
  // a midpoint 1e-9 m inside the edge, as coordinates rounded to 9 digits give.
  const std::vector<Vec2> pts{{0, 0}, {0.01, 1e-9}, {0.02, 0}, {0.02, 0.02}, {0, 0.02}};
  const PolygonResult r = ConvexPolygon::make(pts);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.polygon->size(), 4u);
}

TEST(ConvexPolygon, TransformKeepsAreaAndMovesCentroid) {
  const ConvexPolygon p = ConvexPolygon::make_or_throw(std::vector<Vec2>{{0, 0}, {0.03, 0}, {0, 0.02}});
  const Pose2 X_WO{0.5, -0.25, 1.1};
  const ConvexPolygon q = p.transformed(X_WO);
  EXPECT_NEAR(q.area(), p.area(), 1e-16);
  const Vec2 c = X_WO.apply(p.centroid());
  EXPECT_NEAR(q.centroid().x, c.x, 1e-15);
  EXPECT_NEAR(q.centroid().y, c.y, 1e-15);
  EXPECT_GT(signed_area(q.vertices()), 0.0);
}

TEST(ConvexPolygon, MakeOrThrowThrowsWithReason) {
  const std::vector<Vec2> two{{0, 0}, {1, 0}};
  EXPECT_THROW(
      {
        try {
          (void)ConvexPolygon::make_or_throw(two);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("too few vertices"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

TEST(Pose2, InverseAndCompose) {
  const Pose2 X_AB{0.3, -0.2, 0.7};
  const Pose2 X_BA = X_AB.inverse();
  const Vec2 p{0.11, 0.05};
  const Vec2 back = X_BA.apply(X_AB.apply(p));
  EXPECT_NEAR(back.x, p.x, 1e-15);
  EXPECT_NEAR(back.y, p.y, 1e-15);
  const Pose2 id = compose(X_AB, X_BA);
  EXPECT_NEAR(id.x, 0.0, 1e-15);
  EXPECT_NEAR(id.y, 0.0, 1e-15);
  EXPECT_NEAR(id.theta, 0.0, 1e-15);
}

}  // namespace
}  // namespace mog::geom
