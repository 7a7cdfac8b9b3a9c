#pragma once
// Shape types: library shapes a camera cannot tell apart. Shapes with the same footprint
// (up to a rotation and a translation of their object frames), height and colour are one
// type (gr_1 to gr_4 are one green bar); perception finds types and names them after
// their members.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mog/geom/convex_polygon.hpp"
#include "mog/geom/pose2.hpp"
#include "mog/model/color.hpp"
#include "mog/model/object_shape.hpp"

namespace mog::perception {

/// One type of indistinguishable shapes.
struct ShapeType {
  /// The member shapes (library order). Each is a copy of the library's shape.
  std::vector<model::ObjectShape> members;
  /// X_TS per member: its object frame in the type's frame, whose origin is the
  /// footprint's centroid and whose axes are the first member's.
  std::vector<geom::Pose2> type_from_member;
  /// The footprint in the type frame (centroid at the origin).
  geom::ConvexPolygon footprint;
  double height_m = 0.0;
  model::Rgb color;
  /// Rotations about the centroid that map the footprint onto itself (1: none, 2: a
  /// rectangle, 4: a square, ...); the yaw is defined modulo 2 pi / symmetry.
  int symmetry = 1;
  /// Largest distance of a vertex from the centroid (m).
  double radius_m = 0.0;

  [[nodiscard]] const std::string& name() const { return members.front().name; }
  /// 2 pi / symmetry (rad).
  [[nodiscard]] double period_rad() const;
  /// The pose of member `m`'s object frame for the type frame's pose X_WT.
  [[nodiscard]] geom::Pose2 member_pose(std::size_t m, const geom::Pose2& X_WT) const;
};

/// Lengths (m) within which two footprints or heights are the same.
inline constexpr double kShapeMatchTolerance = 2e-4;

/// The rotation and translation X_AB that puts footprint `b` (its own frame) onto
/// footprint `a` (same vertex set within `tolerance_m`), or false when none does.
bool match_footprints(const geom::ConvexPolygon& a, const geom::ConvexPolygon& b, geom::Pose2& X_AB,
                      double tolerance_m = kShapeMatchTolerance);

/// The library's shapes grouped into types, in the order of their first members.
std::vector<ShapeType> shape_types(std::span<const model::ObjectShape> shapes);

/// Index of the type holding the shape named `name`, or types.size().
std::size_t find_type(std::span<const ShapeType> types, const std::string& name);

}  // namespace mog::perception
