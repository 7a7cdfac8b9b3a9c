#include "mog/geom/antipodal.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "mog/geom/polygon_ops.hpp"
#include "mog/geom/tolerances.hpp"

namespace mog::geom {

std::vector<AntipodalConfig> antipodal_configurations(const ConvexPolygon& polygon) {
  const std::span<const Vec2> v = polygon.vertices();
  const std::size_t n = v.size();
  std::vector<AntipodalConfig> configs;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i];
    const Vec2 d = v[(i + 1) % n] - a;
    const double len = norm(d);
    const Vec2 along = (1.0 / len) * d;
    const Vec2 normal{along.y, -along.x};  // outward for a ccw ring
    // depth of every vertex behind the edge's line; the deepest is the opposing support.
    double deepest = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) deepest = std::max(deepest, dot(a - v[j], normal));
    std::size_t support[2] = {0, 0};
    std::size_t count = 0;
    for (std::size_t j = 0; j < n && count < 2; ++j) {
      if (dot(a - v[j], normal) >= deepest - kLengthTolerance) support[count++] = j;
    }
    if (count == 2) {
      // two deepest vertices of a strictly convex ring are adjacent: an edge parallel to e.
      // the parallel edge starts at whichever of the two comes first around the ring.
      const std::size_t first = support[1] == (support[0] + 1) % n ? support[0] : support[1];
      assert(first == support[0] || support[0] == (support[1] + 1) % n);
      if (first < i) continue;  // listed already from the lower-indexed edge
      const double t0 = dot(v[first] - a, along);
      const double t1 = dot(v[(first + 1) % n] - a, along);
      const double lo = std::max(0.0, std::min(t0, t1));
      const double hi = std::min(len, std::max(t0, t1));
      if (hi - lo >= -kLengthTolerance) {
        configs.push_back({AntipodalConfig::Kind::edge_edge, i, first, normal, deepest});
      }
    } else {
      const double t = dot(v[support[0]] - a, along);
      if (t >= -kLengthTolerance && t <= len + kLengthTolerance) {
        configs.push_back({AntipodalConfig::Kind::vertex_edge, i, support[0], normal, deepest});
      }
    }
  }
  return configs;
}

double min_final_diameter(const ConvexPolygon& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (const AntipodalConfig& c : antipodal_configurations(polygon)) best = std::min(best, c.diameter);
  return best;
}

double width_at(const ConvexPolygon& polygon, double theta_rad) {
  return width_along(polygon.vertices(), unit_from_angle(theta_rad));
}

}  // namespace mog::geom
