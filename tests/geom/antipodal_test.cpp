#include "mog/geom/antipodal.hpp"

#include <limits>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mog::geom {
namespace {

using Kind = AntipodalConfig::Kind;
constexpr double kPi = std::numbers::pi;

ConvexPolygon poly(std::vector<Vec2> pts) { return ConvexPolygon::make_or_throw(pts); }

int count(const std::vector<AntipodalConfig>& cs, Kind k) {
  int n = 0;
  for (const auto& c : cs) n += c.kind == k ? 1 : 0;
  return n;
}

TEST(Antipodal, SquareMinimumIsItsSide) {
  const ConvexPolygon sq = ConvexPolygon::rectangle(0.025, 0.025);
  const auto cs = antipodal_configurations(sq);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(count(cs, Kind::edge_edge), 2);
  for (const auto& c : cs) EXPECT_NEAR(c.diameter, 0.025, 1e-15);
  EXPECT_NEAR(min_final_diameter(sq), 0.025, 1e-15);
}

TEST(Antipodal, RectangleHasTwoEdgePairs) {
  const ConvexPolygon r = ConvexPolygon::rectangle(0.05, 0.007);
  const auto cs = antipodal_configurations(r);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_NEAR(std::min(cs[0].diameter, cs[1].diameter), 0.007, 1e-15);
  EXPECT_NEAR(std::max(cs[0].diameter, cs[1].diameter), 0.05, 1e-15);
  EXPECT_NEAR(min_final_diameter(r), 0.007, 1e-15);
}

TEST(Antipodal, PaperRedTriangleHasNoParallelEdgesAndMinimumIsItsHeight) {
  // the paper's red_triangle (data/objects/paper_objects.json): equilateral, side 42 mm.
  const ConvexPolygon tri = poly({{0.0, -0.018186531}, {0.021, 0.018186531}, {-0.021, 0.018186531}});
  const auto cs = antipodal_configurations(tri);
  ASSERT_EQ(cs.size(), 3u);
  EXPECT_EQ(count(cs, Kind::edge_edge), 0);
  const double height = 2 * 0.018186531;
  // not exactly equilateral in the data: the three heights agree to 4e-9 m.
  for (const auto& c : cs) EXPECT_NEAR(c.diameter, height, 1e-8);
  EXPECT_NEAR(min_final_diameter(tri), height, 1e-12);
}

TEST(Antipodal, RegularHexagonMinimumIsWidthAcrossFlats) {
  const double R = 0.02;
  std::vector<Vec2> pts;
  for (int i = 0; i < 6; ++i) pts.push_back({R * std::cos(i * kPi / 3), R * std::sin(i * kPi / 3)});
  const ConvexPolygon hex = poly(pts);
  const auto cs = antipodal_configurations(hex);
  EXPECT_EQ(cs.size(), 3u);
  EXPECT_EQ(count(cs, Kind::edge_edge), 3);
  EXPECT_NEAR(min_final_diameter(hex), std::sqrt(3.0) * R, 1e-15);
}

TEST(Antipodal, ObtuseIsoscelesTriangleHasOneStableGrasp) {
  // like Fig. 5's triangle: only the apex over the base is stable; seen from a leg, the
  // opposite base vertex projects beyond the leg's end.
  const ConvexPolygon tri = poly({{-0.03, 0}, {0.03, 0}, {0, 0.01}});
  const auto cs = antipodal_configurations(tri);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, Kind::vertex_edge);
  EXPECT_EQ(tri.vertex(cs[0].edge).y, 0.0);  // on the base
  EXPECT_EQ(tri.vertex(cs[0].opposite).y, 0.01);  // the apex
  EXPECT_NEAR(cs[0].diameter, 0.01, 1e-15);
}

TEST(Antipodal, AcuteTriangleHasAVertexEdgeGraspPerEdge) {
  const ConvexPolygon tri = poly({{-0.01, 0}, {0.01, 0}, {0, 0.05}});
  const auto cs = antipodal_configurations(tri);
  ASSERT_EQ(cs.size(), 3u);
  EXPECT_EQ(count(cs, Kind::vertex_edge), 3);
  // the smallest is across a leg: twice the area over the leg length.
  EXPECT_NEAR(min_final_diameter(tri), 2 * 0.0005 / std::hypot(0.01, 0.05), 1e-15);
}

TEST(Antipodal, SlantedParallelogramSkipsNonOverlappingEdgePair) {
  // bottom and top edges are parallel but their projections do not overlap.
  const ConvexPolygon p = poly({{0, 0}, {1, 0}, {3, 1}, {2, 1}});
  const auto cs = antipodal_configurations(p);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].kind, Kind::edge_edge);
  EXPECT_NEAR(cs[0].diameter, 1 / std::sqrt(5.0), 1e-15);
}

TEST(Antipodal, PaperObjectsMinimumDiameters) {
  // blue_quad: a parallelogram; its minimum width is the distance between its long
  // horizontal edges (29.58 mm), as the sampled width function confirms.
  const ConvexPolygon quad = poly({{-0.01250663, -0.01479132}, {0.01749337, -0.01479132},
                                   {0.01250663, 0.01479132}, {-0.01749337, 0.01479132}});
  EXPECT_NEAR(min_final_diameter(quad), 0.02958264, 1e-8);
}

// brute force over rotations: the sampled width never goes below the exact minimum and
// comes within the sampling error of it; every configuration is a local minimum of the
// width function; every sampled local minimum has a configuration.
TEST(AntipodalOracle, AgreesWithSampledWidthFunction) {
  std::mt19937_64 rng(4242);
  constexpr int kSamples = 20000;
  const double step = kPi / kSamples;
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexPolygon p = test::random_convex(rng, {0, 0});
    const double exact = min_final_diameter(p);
    std::vector<double> w(kSamples);
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kSamples; ++i) {
      w[static_cast<std::size_t>(i)] = width_at(p, i * step);
      sampled = std::min(sampled, w[static_cast<std::size_t>(i)]);
    }
    double size = 0;
    for (const Vec2& v : p.vertices()) size = std::max(size, norm(v));
    ASSERT_GE(sampled, exact - 1e-12) << trial;
    ASSERT_LE(sampled, exact + 2 * size * step) << trial;

    const auto cs = antipodal_configurations(p);
    ASSERT_FALSE(cs.empty());
    // a configuration is a kink of the width function with a minimum there: the
    // one-sided slopes point up on both sides (m/rad, up to rounding).
    for (const auto& c : cs) {
      const double th = std::atan2(c.normal.y, c.normal.x);
      ASSERT_NEAR(width_at(p, th), c.diameter, 1e-12) << trial;
      constexpr double h = 1e-7;
      ASSERT_GE((width_at(p, th + h) - c.diameter) / h, -1e-6) << trial;
      ASSERT_GE((width_at(p, th - h) - c.diameter) / h, -1e-6) << trial;
    }
    for (int i = 0; i < kSamples; ++i) {
      const double prev = w[static_cast<std::size_t>((i + kSamples - 1) % kSamples)];
      const double next = w[static_cast<std::size_t>((i + 1) % kSamples)];
      const double here = w[static_cast<std::size_t>(i)];
      if (!(here < prev && here <= next)) continue;
      bool matched = false;
      for (const auto& c : cs) {
        double diff = std::remainder(std::atan2(c.normal.y, c.normal.x) - i * step, kPi);
        matched = matched || (std::abs(diff) <= 2 * step && std::abs(c.diameter - here) <= 2 * size * step);
      }
      ASSERT_TRUE(matched) << "trial " << trial << ": sampled local minimum at " << i * step << " rad";
    }
  }
}

}  // namespace
}  // namespace mog::geom
