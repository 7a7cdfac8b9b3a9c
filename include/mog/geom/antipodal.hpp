#pragma once
// Frictionless stable parallel-jaw configurations of a convex polygon (paper, sec. 4
// and Fig. 2) and its minimum final diameter (eq. 6).
//
// With flat jaws, a configuration is stable when one jaw lies flush on an edge e and the
// other touches the polygon's support in the opposite direction:
//  - edge_edge: that support is an edge parallel to e and the two overlap when
//    projected on e (Fig. 2a);
//  - vertex_edge: that support is a single vertex whose perpendicular projection falls
//    on e (Fig. 2b; a projection exactly on an end point counts).
// These are the local minima of the width (diameter) function; vertex-vertex contacts
// are its maxima, unstable without friction, and not listed.

#include <vector>

#include "mog/geom/convex_polygon.hpp"

namespace mog::geom {

/// One stable configuration, in the polygon's own frame.
struct AntipodalConfig {
  enum class Kind { edge_edge, vertex_edge };
  Kind kind = Kind::vertex_edge;
  /// The edge the first jaw lies on: from vertex `edge` to vertex `edge + 1` (mod n).
  std::size_t edge = 0;
  /// vertex_edge: the opposing vertex; edge_edge: the start vertex of the parallel edge.
  std::size_t opposite = 0;
  /// Outward unit normal of `edge`; the closing axis is parallel to it.
  Vec2 normal;
  /// Distance between the jaws in this configuration (m): the final diameter d_f.
  double diameter = 0.0;
};

/// Every stable configuration, each once (an edge_edge pair is listed from its
/// lower-indexed edge), in order of `edge`. Never empty for a valid polygon.
std::vector<AntipodalConfig> antipodal_configurations(const ConvexPolygon& polygon);

/// The smallest final diameter d_f,min (m), which is the polygon's minimum width.
double min_final_diameter(const ConvexPolygon& polygon);

/// Width (m) of the polygon between two parallel jaws whose closing axis has angle
/// `theta_rad` from the polygon's x axis: the diameter function d(theta).
double width_at(const ConvexPolygon& polygon, double theta_rad);

}  // namespace mog::geom
