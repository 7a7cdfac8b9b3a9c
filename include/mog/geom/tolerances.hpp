#pragma once
// Named tolerances of the geometry core. All lengths in metres, areas in m^2.

#include <cstddef>

namespace mog::geom {

/// Points closer than this (m) are the same point; a vertex closer than this to the line
/// through its neighbours is collinear with them. 1e-9 m is far below camera accuracy
/// and far above double rounding for coordinates of a few metres.
inline constexpr double kLengthTolerance = 1e-9;

/// A point at most this far (m) inside the convex hull of the others counts as lying on
/// its boundary; a corner this close to the line through its neighbours is dropped as
/// collinear. 0.1 um absorbs the rounding of coordinates written with 7-8 digits.
inline constexpr double kConvexityTolerance = 1e-7;

/// A convex polygon must have an area above this (m^2): 1e-10 m^2 = 100 um^2.
inline constexpr double kMinPolygonArea = 1e-10;

/// Largest vertex count of a ConvexPolygon. It bounds the fixed-size scratch buffers of
/// clipping, so the hot loops never allocate.
inline constexpr std::size_t kMaxPolygonVertices = 64;

/// Capacity of a clipping buffer: clipping two convex polygons of at most
/// kMaxPolygonVertices each yields at most their sum.
inline constexpr std::size_t kMaxClipVertices = 2 * kMaxPolygonVertices;

}  // namespace mog::geom
