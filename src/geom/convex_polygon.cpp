#include "mog/geom/convex_polygon.hpp"

#include <limits>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mog/geom/polygon_ops.hpp"
#include "mog/geom/tolerances.hpp"

namespace mog::geom {

std::string_view describe(PolygonError error) {
  switch (error) {
    case PolygonError::too_few_vertices: return "too few vertices";
    case PolygonError::too_many_vertices: return "too many vertices";
    case PolygonError::non_finite: return "non-finite coordinate";
    case PolygonError::not_convex: return "not convex";
    case PolygonError::degenerate: return "degenerate";
  }
  return "invalid polygon";
}

namespace {

PolygonResult failure(PolygonError error, std::string detail) {
  PolygonResult r;
  r.error = error;
  r.detail = std::move(detail);
  return r;
}

// signed distance (m) of p from the line a->b, positive on the left (inside for ccw).
double left_distance(Vec2 a, Vec2 b, Vec2 p) { return cross(b - a, p - a) / norm(b - a); }

}  // namespace

PolygonResult ConvexPolygon::make(std::span<const Vec2> points, double min_area) {
  if (points.size() < 3) {
    return failure(PolygonError::too_few_vertices,
                   "needs at least 3 vertices, got " + std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!is_finite(points[i])) {
      return failure(PolygonError::non_finite, "vertex " + std::to_string(i) + " is not finite");
    }
  }
  std::vector<Vec2> hull = convex_hull(points);
  if (hull.size() < 3) {
    return failure(PolygonError::degenerate, "all vertices are collinear or coincide");
  }
  // every input point must be a corner or lie on the boundary: a point strictly inside
  // the hull is a reflex corner (or a stray point) of a non-convex polygon.
  for (std::size_t i = 0; i < points.size(); ++i) {
    double inside = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < hull.size(); ++k) {
      inside = std::min(inside, left_distance(hull[k], hull[(k + 1) % hull.size()], points[i]));
    }
    if (inside > kConvexityTolerance) {
      std::ostringstream os;
      os.precision(9);
      os << "vertex " << i << " (" << points[i].x << ", " << points[i].y << ") lies " << inside
         << " m inside the convex hull of the others";
      return failure(PolygonError::not_convex, os.str());
    }
  }
  if (hull.size() > kMaxPolygonVertices) {
    return failure(PolygonError::too_many_vertices,
                   std::to_string(hull.size()) + " corners, at most " +
                       std::to_string(kMaxPolygonVertices) + " are supported");
  }
  const double a = signed_area(hull);
  if (!(a > min_area)) {
    std::ostringstream os;
    os << "area " << a << " m^2 is below the minimum " << min_area << " m^2";
    return failure(PolygonError::degenerate, os.str());
  }
  PolygonResult r;
  r.polygon = ConvexPolygon(std::move(hull));
  return r;
}

ConvexPolygon ConvexPolygon::make_or_throw(std::span<const Vec2> points) {
  PolygonResult r = make(points);
  if (!r.ok()) {
    throw std::invalid_argument(std::string(describe(r.error)) + ": " + r.detail);
  }
  return std::move(*r.polygon);
}

ConvexPolygon ConvexPolygon::rectangle(double size_x, double size_y) {
  const double hx = 0.5 * size_x;
  const double hy = 0.5 * size_y;
  const std::array<Vec2, 4> corners{{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}};
  return make_or_throw(corners);
}

double ConvexPolygon::area() const { return signed_area(vertices_); }

Vec2 ConvexPolygon::centroid() const { return geom::centroid(vertices_); }

ConvexPolygon ConvexPolygon::transformed(const Pose2& X_AB) const {
  std::vector<Vec2> out;
  out.reserve(vertices_.size());
  for (const Vec2& p_B : vertices_) out.push_back(X_AB.apply(p_B));
  return ConvexPolygon(std::move(out));
}

}  // namespace mog::geom
