#pragma once
// Shared test helpers: seeded random convex polygons and Boost.Geometry conversions.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

// exact double arithmetic in the oracle: no rescaling to integers, which costs ~1e-8
// relative accuracy in intersection areas.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "mog/geom/convex_polygon.hpp"
#include "mog/geom/polygon_ops.hpp"

namespace mog::test {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false /*counter-clockwise*/, true /*closed*/>;
using BMulti = bg::model::multi_polygon<BPolygon>;

inline BPolygon to_boost(std::span<const geom::Vec2> ring) {
  BPolygon p;
  for (const geom::Vec2& v : ring) bg::append(p.outer(), BPoint(v.x, v.y));
  if (!ring.empty()) bg::append(p.outer(), BPoint(ring[0].x, ring[0].y));
  return p;
}

/// A random convex polygon of a few centimetres, near `center`: either points on an
/// ellipse at random angles (3-12 corners), or the hull of random points in a disc.
inline geom::ConvexPolygon random_convex(std::mt19937_64& rng, geom::Vec2 center, double size = 0.03) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (;;) {
    std::vector<geom::Vec2> pts;
    if (u01(rng) < 0.5) {
      const int n = 3 + static_cast<int>(u01(rng) * 10.0);
      const double ax = size * (0.2 + u01(rng));
      const double ay = size * (0.2 + u01(rng));
      const double rot = 2.0 * std::numbers::pi * u01(rng);
      for (int i = 0; i < n; ++i) {
        const double t = 2.0 * std::numbers::pi * u01(rng);
        const double x = ax * std::cos(t);
        const double y = ay * std::sin(t);
        pts.push_back({center.x + std::cos(rot) * x - std::sin(rot) * y, center.y + std::sin(rot) * x + std::cos(rot) * y});
      }
    } else {
      const int n = 3 + static_cast<int>(u01(rng) * 20.0);
      for (int i = 0; i < n; ++i) {
        const double r = size * std::sqrt(u01(rng));
        const double t = 2.0 * std::numbers::pi * u01(rng);
        pts.push_back({center.x + r * std::cos(t), center.y + r * std::sin(t)});
      }
      pts = geom::convex_hull(pts);
    }
    geom::PolygonResult r = geom::ConvexPolygon::make(pts, 1e-7);
    if (r.ok()) return std::move(*r.polygon);
  }
}

}  // namespace mog::test
