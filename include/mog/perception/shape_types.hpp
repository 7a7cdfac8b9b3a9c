#pragma once
// Shape types: library shapes a camera cannot tell apart (model::same_type: the same
// footprint, height and colour; gr_1 to gr_4 are one green bar). Perception finds types
// and names them after their members.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "mog/geom/convex_polygon.hpp"
#include "mog/geom/pose2.hpp"
#include "mog/model/color.hpp"
#include "mog/model/object_shape.hpp"

namespace mog::perception {

/// Footprints that a rotation maps onto themselves to within this (m) look the same to
/// an overhead camera of 1.5 mm pixels: their yaw is perceived modulo that rotation.
inline constexpr double kPerceivedSymmetryTolerance = 6e-4;

/// One type of indistinguishable shapes.
struct ShapeType {
  /// The member shapes (library order). Each is a copy of the library's shape.
  std::vector<model::ObjectShape> members;
  /// X_TS per member: its object frame in the type's frame, whose origin is the
  /// footprint's centroid and whose axes are the members' own.
  std::vector<geom::Pose2> type_from_member;
  /// The footprint in the type frame (centroid at the origin).
  geom::ConvexPolygon footprint;
  double height_m = 0.0;
  model::Rgb color;
  /// Rotations about the centroid that map the footprint onto itself to within
  /// kPerceivedSymmetryTolerance (1: none, 2: a rectangle, 4: a square, 6: the paper's
  /// hexagons, 0.2-0.3 mm from regular); the camera sees the yaw modulo 2 pi / symmetry.
  int symmetry = 1;
  /// Largest distance of a vertex from the centroid (m).
  double radius_m = 0.0;

  [[nodiscard]] const std::string& name() const { return members.front().name; }
  /// 2 pi / symmetry (rad).
  [[nodiscard]] double period_rad() const;
  /// The pose of member `m`'s object frame for the type frame's pose X_WT.
  [[nodiscard]] geom::Pose2 member_pose(std::size_t m, const geom::Pose2& X_WT) const;
};

/// The shapes grouped into types (model::same_type), in the order of their first members.
std::vector<ShapeType> shape_types(std::span<const model::ObjectShape> shapes);

/// Adds `shape` to the type it belongs to, or as a new type at the end; returns the
/// type's index.
std::size_t add_to_types(std::vector<ShapeType>& types, const model::ObjectShape& shape);

/// Index of the type holding the shape named `name`, or types.size().
std::size_t find_type(std::span<const ShapeType> types, const std::string& name);

}  // namespace mog::perception
