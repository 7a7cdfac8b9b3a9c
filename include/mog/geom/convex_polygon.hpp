#pragma once
// A strictly convex, counter-clockwise polygon. The only way to make one is the
// validating factory, so an invalid ConvexPolygon cannot exist.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/geom/tolerances.hpp"
#include "mog/geom/vec2.hpp"

namespace mog::geom {

/// Why a set of points is not a valid convex polygon.
enum class PolygonError {
  too_few_vertices,   ///< fewer than 3 points, or fewer than 3 after removing duplicates
  too_many_vertices,  ///< more than kMaxPolygonVertices distinct corners
  non_finite,         ///< a coordinate is NaN or infinite
  not_convex,         ///< a point lies strictly inside the convex hull of the others
  degenerate,         ///< all points collinear, or area below the tolerance
};

/// A short lowercase description such as "not convex".
std::string_view describe(PolygonError error);

struct PolygonResult;

/// Vertices counter-clockwise, no three collinear, no duplicates, area above
/// kMinPolygonArea, at most kMaxPolygonVertices. Copyable and movable value type.
class ConvexPolygon {
 public:
  /// Validates points given in any order. The points must be in convex position: every
  /// point is a corner of their convex hull or lies on its boundary (such collinear and
  /// duplicate points are dropped). `min_area` is in m^2.
  static PolygonResult make(std::span<const Vec2> points, double min_area = kMinPolygonArea);

  /// Like make(), but throws std::invalid_argument with the reason. For tests and
  /// literals known to be valid.
  static ConvexPolygon make_or_throw(std::span<const Vec2> points);

  /// Axis-aligned rectangle centred at the origin with the given full sizes (m).
  static ConvexPolygon rectangle(double size_x, double size_y);

  /// Counter-clockwise corners, in the polygon's own frame.
  [[nodiscard]] std::span<const Vec2> vertices() const { return vertices_; }
  [[nodiscard]] std::size_t size() const { return vertices_.size(); }
  [[nodiscard]] Vec2 vertex(std::size_t i) const { return vertices_[i]; }

  [[nodiscard]] double area() const;
  [[nodiscard]] Vec2 centroid() const;

  /// This polygon moved by X_AB: vertices given in frame B come out in frame A.
  /// A rigid motion keeps a polygon valid, so no revalidation.
  [[nodiscard]] ConvexPolygon transformed(const Pose2& X_AB) const;

  friend bool operator==(const ConvexPolygon&, const ConvexPolygon&) = default;

 private:
  explicit ConvexPolygon(std::vector<Vec2> ccw) : vertices_(std::move(ccw)) {}
  std::vector<Vec2> vertices_;
};

/// Either a polygon or the reason there is none, with details (which vertex, which value).
struct PolygonResult {
  std::optional<ConvexPolygon> polygon;
  PolygonError error = PolygonError::degenerate;
  std::string detail;
  [[nodiscard]] bool ok() const { return polygon.has_value(); }
};

}  // namespace mog::geom
