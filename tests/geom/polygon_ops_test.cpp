#include "mog/geom/polygon_ops.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mog::geom {
namespace {

ConvexPolygon rect(double x0, double y0, double x1, double y1) {
  return ConvexPolygon::make_or_throw(std::vector<Vec2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

TEST(PolygonOps, SquareAreasAndIntersections) {
  const ConvexPolygon a = rect(0, 0, 2, 2);
  const ConvexPolygon b = rect(1, 1, 3, 4);
  EXPECT_DOUBLE_EQ(a.area(), 4.0);
  EXPECT_DOUBLE_EQ(b.area(), 6.0);
  EXPECT_DOUBLE_EQ(intersection_area(a.vertices(), b.vertices()), 1.0);
  EXPECT_TRUE(intersects(a.vertices(), b.vertices()));
  EXPECT_TRUE(overlaps(a.vertices(), b.vertices()));
  EXPECT_DOUBLE_EQ(distance(a.vertices(), b.vertices()), 0.0);
  const std::vector<Vec2> ring = intersection(a, b);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_area(ring), 1.0);
}

TEST(PolygonOps, TriangleInSquare) {
  const ConvexPolygon sq = rect(0, 0, 1, 1);
  // right triangle with legs 1 and 2 from the origin: the part inside the unit square
  // is the trapezoid below y = 1 - x/2... area 1 - 1/4 = 0.75.
  const ConvexPolygon tri = ConvexPolygon::make_or_throw(std::vector<Vec2>{{0, 0}, {2, 0}, {0, 1}});
  EXPECT_DOUBLE_EQ(tri.area(), 1.0);
  EXPECT_NEAR(intersection_area(sq.vertices(), tri.vertices()), 0.75, 1e-15);
  EXPECT_NEAR(intersection_area(tri.vertices(), sq.vertices()), 0.75, 1e-15);
  const Vec2 c = tri.centroid();
  EXPECT_NEAR(c.x, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(c.y, 1.0 / 3.0, 1e-15);
}

TEST(PolygonOps, ContainedAndDisjoint) {
  const ConvexPolygon big = rect(-1, -1, 1, 1);
  const ConvexPolygon small = rect(-0.25, -0.25, 0.25, 0.25);
  EXPECT_DOUBLE_EQ(intersection_area(big.vertices(), small.vertices()), 0.25);
  const ConvexPolygon far = rect(3, 0, 4, 1);
  EXPECT_FALSE(intersects(big.vertices(), far.vertices()));
  EXPECT_DOUBLE_EQ(intersection_area(big.vertices(), far.vertices()), 0.0);
  EXPECT_DOUBLE_EQ(distance(big.vertices(), far.vertices()), 2.0);
  // corner to corner: distance sqrt(2).
  const ConvexPolygon diag = rect(2, 2, 3, 3);
  EXPECT_NEAR(distance(big.vertices(), diag.vertices()), std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(contains(big.vertices(), {0.5, -1.0}));  // boundary counts
  EXPECT_FALSE(contains(big.vertices(), {1.5, 0.0}));
}

TEST(PolygonOps, TouchingIntersectsButDoesNotOverlap) {
  const ConvexPolygon a = rect(0, 0, 1, 1);
  const ConvexPolygon b = rect(1, 0, 2, 1);
  EXPECT_TRUE(intersects(a.vertices(), b.vertices()));
  EXPECT_FALSE(overlaps(a.vertices(), b.vertices()));
  EXPECT_DOUBLE_EQ(distance(a.vertices(), b.vertices()), 0.0);
  EXPECT_NEAR(intersection_area(a.vertices(), b.vertices()), 0.0, 1e-15);
  EXPECT_NEAR(penetration_depth(a.vertices(), b.vertices()), 0.0, 1e-15);
}

TEST(PolygonOps, HullOfScatteredPoints) {
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {0.5, 0.5}, {1, 1}, {0, 1}, {0.5, 0}, {0.2, 0.7}};
  const std::vector<Vec2> hull = convex_hull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_area(hull), 1.0);
}

TEST(PolygonOps, WidthAlong) {
  const ConvexPolygon a = rect(0, 0, 2, 1);
  EXPECT_DOUBLE_EQ(width_along(a.vertices(), {1, 0}), 2.0);
  EXPECT_DOUBLE_EQ(width_along(a.vertices(), {0, 1}), 1.0);
}

TEST(PolygonOps, NarrowestDirection) {
  // a 2 x 1 rectangle is narrowest along y; turned by 0.3 rad, along 0.3 + pi / 2.
  EXPECT_NEAR(narrowest_direction(rect(0, 0, 2, 1).vertices()), std::numbers::pi / 2, 1e-12);
  std::vector<Vec2> turned;
  const ConvexPolygon flat = rect(-1, -0.5, 1, 0.5);
  for (const Vec2 v : flat.vertices()) {
    turned.push_back({std::cos(0.3) * v.x - std::sin(0.3) * v.y, std::sin(0.3) * v.x + std::cos(0.3) * v.y});
  }
  EXPECT_NEAR(narrowest_direction(turned), 0.3 + std::numbers::pi / 2, 1e-12);
  // a right triangle with legs 3 and 4: narrowest across the hypotenuse (height 2.4).
  const std::vector<Vec2> tri{{0, 0}, {4, 0}, {0, 3}};
  const double t = narrowest_direction(tri);
  EXPECT_NEAR(width_along(tri, {std::cos(t), std::sin(t)}), 2.4, 1e-12);
  EXPECT_EQ(narrowest_direction(std::vector<Vec2>{}), 0.0);
  EXPECT_EQ(narrowest_direction(std::vector<Vec2>{{1, 1}}), 0.0);
}

// the least width over every direction (a fine sweep) is never below the width along
// narrowest_direction, and comes within the sweep's resolution of it.
TEST(PolygonOpsOracle, NarrowestDirectionAgainstASweep) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> coord(-0.03, 0.03);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec2> pts(static_cast<std::size_t>(3 + trial % 8));
    for (Vec2& p : pts) p = {coord(rng), coord(rng)};
    const std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() < 3) continue;
    const double t = narrowest_direction(hull);
    ASSERT_GE(t, 0.0);
    ASSERT_LT(t, std::numbers::pi);
    const double w = width_along(hull, {std::cos(t), std::sin(t)});
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 20000; ++k) {
      const double a = std::numbers::pi * k / 20000.0;
      least = std::min(least, width_along(hull, {std::cos(a), std::sin(a)}));
    }
    EXPECT_LE(w, least + 1e-12) << "trial " << trial;
    EXPECT_GE(w, least - 0.06 * std::numbers::pi / 20000.0) << "trial " << trial;
  }
}

// randomised cross-checks against Boost.Geometry: intersection area, distance and the
// intersection test on thousands of random convex pairs, some far, some touching-close.
TEST(PolygonOpsOracle, AgreesWithBoostGeometryOnRandomPairs) {
  std::mt19937_64 rng(20221014);
  std::uniform_real_distribution<double> offset(-0.06, 0.06);
  int overlapping = 0;
  int disjoint = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const ConvexPolygon a = test::random_convex(rng, {0, 0});
    const ConvexPolygon b = test::random_convex(rng, {offset(rng), offset(rng)});
    const test::BPolygon ba = test::to_boost(a.vertices());
    const test::BPolygon bb = test::to_boost(b.vertices());
    ASSERT_TRUE(test::bg::is_valid(ba)) << trial;
    test::BMulti inter;
    test::bg::intersection(ba, bb, inter);
    const double boost_area = test::bg::area(inter);
    const double boost_dist = test::bg::distance(ba, bb);
    const bool boost_hit = test::bg::intersects(ba, bb);
    const double scale = std::max(a.area(), b.area());
    ASSERT_NEAR(intersection_area(a.vertices(), b.vertices()), boost_area, 1e-9 * scale + 1e-15) << "trial " << trial;
    ASSERT_NEAR(intersection_area(b.vertices(), a.vertices()), boost_area, 1e-9 * scale + 1e-15) << "trial " << trial;
    ASSERT_NEAR(distance(a.vertices(), b.vertices()), boost_dist, 1e-12) << "trial " << trial;
    if (boost_dist > 1e-9 || boost_area > 1e-12) {
      ASSERT_EQ(intersects(a.vertices(), b.vertices()), boost_hit) << "trial " << trial;
    }
    (boost_hit ? overlapping : disjoint)++;
  }
  // both outcomes must be well represented for the check to mean anything.
  EXPECT_GT(overlapping, 1000);
  EXPECT_GT(disjoint, 1000);
}

// Sutherland-Hodgman written out: the subject cut by each clip edge in turn, every edge
// a full pass (also those that keep every vertex), wrapping around by the remainder.
std::vector<Vec2> clipped_by_each_edge(std::vector<Vec2> ring, std::span<const Vec2> clip) {
  for (std::size_t j = 0; j < clip.size() && ring.size() >= 3; ++j) {
    const Vec2 c0 = clip[j];
    const Vec2 e = clip[(j + 1) % clip.size()] - c0;
    std::vector<Vec2> next;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 p = ring[i];
      const Vec2 q = ring[(i + 1) % ring.size()];
      const double dp = cross(e, p - c0);
      const double dq = cross(e, q - c0);
      if (dp >= 0.0) next.push_back(p);
      if ((dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0)) next.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    ring = std::move(next);
  }
  if (ring.size() < 3) ring.clear();
  return ring;
}

// intersect_convex against the written-out clip, vertex for vertex and bit for bit, on
// overlapping, nested and disjoint random pairs.
TEST(PolygonOpsOracle, IntersectConvexIsTheEdgeByEdgeClip) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> offset(-0.04, 0.04);
  std::uniform_real_distribution<double> size(0.003, 0.05);
  int nested = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const ConvexPolygon a = test::random_convex(rng, {0, 0}, size(rng));
    const ConvexPolygon b = test::random_convex(rng, {offset(rng), offset(rng)}, size(rng));
    for (const auto& [subject, clip] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
      ClipBuffer out;
      intersect_convex(subject->vertices(), clip->vertices(), out);
      const std::vector<Vec2> expected =
          clipped_by_each_edge({subject->vertices().begin(), subject->vertices().end()}, clip->vertices());
      ASSERT_EQ(out.count, expected.size()) << trial;
      for (std::size_t i = 0; i < expected.size(); ++i) {
        ASSERT_EQ(out.points[i].x, expected[i].x) << trial << "," << i;
        ASSERT_EQ(out.points[i].y, expected[i].y) << trial << "," << i;
      }
      nested += out.count == subject->vertices().size() && intersection_area(subject->vertices(), clip->vertices()) ==
                                                                subject->area() ? 1 : 0;
    }
  }
  EXPECT_GT(nested, 100);
}

TEST(PolygonOpsOracle, AreaAndCentroidAgreeWithBoost) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const ConvexPolygon a = test::random_convex(rng, {0.3, -0.2});
    const test::BPolygon ba = test::to_boost(a.vertices());
    ASSERT_NEAR(a.area(), test::bg::area(ba), 1e-15);
    test::BPoint c;
    test::bg::centroid(ba, c);
    ASSERT_NEAR(a.centroid().x, c.x(), 1e-12);
    ASSERT_NEAR(a.centroid().y, c.y(), 1e-12);
    // hull of the vertices is the polygon itself.
    ASSERT_EQ(convex_hull(a.vertices()).size(), a.size());
  }
}

TEST(PolygonOpsOracle, ContainsAgreesWithBoostWithin) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  int inside = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexPolygon a = test::random_convex(rng, {0, 0});
    const test::BPolygon ba = test::to_boost(a.vertices());
    for (int k = 0; k < 50; ++k) {
      const Vec2 p{u(rng), u(rng)};
      const bool mine = contains(a.vertices(), p);
      const bool theirs = test::bg::covered_by(test::BPoint(p.x, p.y), ba);
      if (test::bg::distance(test::BPoint(p.x, p.y), ba.outer()) > 1e-9) {
        ASSERT_EQ(mine, theirs);
      }
      inside += mine ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 500);
}

TEST(PolygonOps, MinimumTranslationOfContainedSquare) {
  const ConvexPolygon big = rect(-1, -1, 1, 1);
  const ConvexPolygon small = rect(0.25, -0.25, 0.75, 0.25);
  // the projections on x overlap by 0.5 (penetration_depth), but b must move 0.75 to leave.
  const MinimumTranslation m = minimum_translation(big.vertices(), small.vertices());
  EXPECT_DOUBLE_EQ(m.depth_m, 0.75);
  EXPECT_DOUBLE_EQ(m.normal.x, 1.0);
  EXPECT_DOUBLE_EQ(m.normal.y, 0.0);
  EXPECT_DOUBLE_EQ(penetration_depth(big.vertices(), small.vertices()), 0.5);
  // apart: a negative depth, the gap along the normal.
  const MinimumTranslation apart = minimum_translation(big.vertices(), rect(3, 0, 4, 1).vertices());
  EXPECT_DOUBLE_EQ(apart.depth_m, -2.0);
}

double boost_overlap_area(const test::BPolygon& a, const std::vector<Vec2>& b) {
  test::BMulti inter;
  test::bg::intersection(a, test::to_boost(b), inter);
  return test::bg::area(inter);
}

std::vector<Vec2> moved(const ConvexPolygon& p, Vec2 t) {
  std::vector<Vec2> v(p.vertices().begin(), p.vertices().end());
  for (Vec2& q : v) q += t;
  return v;
}

// against Boost.Geometry: moved by the depth along the normal the two touch; moved a
// little less along any direction they still overlap, so no shorter translation exists.
TEST(PolygonOps, MinimumTranslationIsTheShortestSeparatingMove) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  int overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexPolygon a = test::random_convex(rng, {0, 0});
    const ConvexPolygon b = test::random_convex(rng, {u(rng), u(rng)});
    const MinimumTranslation m = minimum_translation(a.vertices(), b.vertices());
    if (m.depth_m <= 1e-6) continue;
    ++overlapping;
    EXPECT_NEAR(norm(m.normal), 1.0, 1e-12);
    const test::BPolygon ba = test::to_boost(a.vertices());
    const auto after = moved(b, m.depth_m * m.normal);
    EXPECT_LT(boost_overlap_area(ba, after), 1e-12);
    EXPECT_NEAR(penetration_depth(a.vertices(), after), 0.0, 1e-12);
    for (int k = 0; k < 36; ++k) {
      const Vec2 dir = unit_from_angle(2.0 * std::numbers::pi * k / 36.0);
      const auto short_move = moved(b, (m.depth_m - 1e-6) * dir);
      EXPECT_GT(boost_overlap_area(ba, short_move), 0.0);
    }
  }
  EXPECT_GT(overlapping, 100);
}

// the merge of edges against the hull of every pairwise sum, and Boost.Geometry's area.
TEST(PolygonOps, MinkowskiSumIsTheHullOfThePairwiseSums) {
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int trial = 0; trial < 300; ++trial) {
    const ConvexPolygon a = test::random_convex(rng, {u(rng), u(rng)});
    const ConvexPolygon b = test::random_convex(rng, {u(rng), u(rng)}, 0.01);
    ClipBuffer sum;
    minkowski_sum(a.vertices(), b.vertices(), sum);
    ASSERT_LE(sum.count, a.vertices().size() + b.vertices().size());
    std::vector<Vec2> pairs;
    for (const Vec2& p : a.vertices()) {
      for (const Vec2& q : b.vertices()) pairs.push_back(p + q);
    }
    // convex_hull drops corners within kConvexityTolerance of their neighbours' line.
    const std::vector<Vec2> hull = convex_hull(pairs);
    EXPECT_NEAR(signed_area(sum.ring()), signed_area(hull), 1e-9);  // m^2: 0.1 um along a perimeter of cm
    for (const Vec2& p : sum.ring()) EXPECT_LE(distance(hull, p), kConvexityTolerance);  // on the hull
    for (const Vec2& p : hull) {                                        // every hull corner in the sum
      const bool found = std::any_of(sum.ring().begin(), sum.ring().end(), [&](Vec2 q) { return norm(q - p) < 1e-15; });
      EXPECT_TRUE(found);
    }
    for (std::size_t i = 0; i < sum.count; ++i) {  // convex, counter-clockwise
      const Vec2 p = sum.points[i], q = sum.points[(i + 1) % sum.count], r = sum.points[(i + 2) % sum.count];
      EXPECT_GE(cross(q - p, r - q), -1e-18);
    }
  }
}

TEST(PolygonOps, MinkowskiSumOfTwoSquaresMergesParallelEdges) {
  const ConvexPolygon a = rect(0, 0, 2, 2);
  const ConvexPolygon b = rect(-1, -1, 1, 1);
  ClipBuffer sum;
  minkowski_sum(a.vertices(), b.vertices(), sum);
  ASSERT_EQ(sum.count, 4u);
  EXPECT_DOUBLE_EQ(signed_area(sum.ring()), 16.0);
  minkowski_sum(a.vertices(), std::span<const Vec2>(a.vertices().data(), 2), sum);
  EXPECT_EQ(sum.count, 0u);
}

}  // namespace
}  // namespace mog::geom
