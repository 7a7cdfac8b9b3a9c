#pragma once
// Operations on convex polygons given as counter-clockwise vertex rings.
//
// They take std::span<const Vec2> so they work on ConvexPolygon::vertices() and on
// scratch buffers alike. Preconditions: rings are convex and counter-clockwise; an
// empty ring (or one of 1-2 points) is the empty set. None of them allocates except
// those returning a std::vector.

#include <array>
#include <cstddef>
#include <new>
#include <span>
#include <vector>

#include "mog/geom/convex_polygon.hpp"
#include "mog/geom/tolerances.hpp"
#include "mog/geom/vec2.hpp"

namespace mog::geom {

/// Signed area (m^2) by the shoelace formula: positive for counter-clockwise rings.
double signed_area(std::span<const Vec2> ring);

/// Area centroid of a ring with non-zero area; the vertex mean otherwise.
Vec2 centroid(std::span<const Vec2> ring);

/// Convex hull of any points, counter-clockwise, without collinear or duplicate points
/// (Andrew's monotone chain). Fewer than 3 points come back when all are collinear.
std::vector<Vec2> convex_hull(std::span<const Vec2> points);

/// True when p is inside the closed convex ring (boundary included, within
/// kLengthTolerance).
bool contains(std::span<const Vec2> ring, Vec2 p);

/// True when the two closed convex sets share at least one point (touching counts).
bool intersects(std::span<const Vec2> a, std::span<const Vec2> b);

/// True when the interiors overlap by more than `tolerance_m` along every separating
/// axis candidate (so touching, or overlapping by less than the tolerance, is not an
/// overlap). Used for collision checks, where grazing contact is no collision.
bool overlaps(std::span<const Vec2> a, std::span<const Vec2> b, double tolerance_m = kLengthTolerance);

/// Penetration depth (m) by the separating axis theorem: the smallest overlap of the two
/// projections over all edge normals of both; negative when separated (then its
/// magnitude is a lower bound of the distance).
double penetration_depth(std::span<const Vec2> a, std::span<const Vec2> b);

/// The smallest translation of `b` that leaves it touching `a` without overlap: b moved
/// by depth_m * normal touches a. depth_m <= 0 when they are already apart or touching
/// (then moving b by depth_m * normal brings it into contact along that axis).
struct MinimumTranslation {
  double depth_m = 0.0;  ///< length of the translation (m); the true penetration depth when > 0
  Vec2 normal{};         ///< unit direction to move b
};

/// The minimum translation vector of two convex rings (separating axis theorem over the
/// edge normals of both, with both signs of each axis). Unlike penetration_depth, it
/// accounts for one projection containing the other, so it is the exact penetration
/// depth of convex sets. Both rings need at least 3 points.
MinimumTranslation minimum_translation(std::span<const Vec2> a, std::span<const Vec2> b);

/// Euclidean distance (m) between two convex polygons; 0 when they touch or overlap.
double distance(std::span<const Vec2> a, std::span<const Vec2> b);

/// Euclidean distance (m) from a point to a convex polygon; 0 inside or on it.
double distance(std::span<const Vec2> ring, Vec2 p);

/// Room for N vertices that construction leaves uninitialised (an array of Vec2 would be
/// zeroed each time: 2 KB for a clip's kMaxClipVertices): scratch space of hot loops.
/// Reading a vertex before writing it is an error. Trivially copyable.
template <std::size_t N>
class VertexStorage {
 public:
  VertexStorage() {}  // NOLINT: deliberately not `= default`, which would zero the bytes on value-initialisation
  [[nodiscard]] Vec2* data() { return std::launder(reinterpret_cast<Vec2*>(bytes_)); }
  [[nodiscard]] const Vec2* data() const { return std::launder(reinterpret_cast<const Vec2*>(bytes_)); }
  Vec2& operator[](std::size_t i) { return data()[i]; }
  const Vec2& operator[](std::size_t i) const { return data()[i]; }

 private:
  // an array of std::byte implicitly creates the Vec2 objects written into it.
  alignas(Vec2) std::byte bytes_[N * sizeof(Vec2)];
};

/// A fixed-capacity ring for clipping results: no allocation; points past `count` are
/// uninitialised.
struct ClipBuffer {
  VertexStorage<kMaxClipVertices> points;
  std::size_t count = 0;
  [[nodiscard]] std::span<const Vec2> ring() const { return {points.data(), count}; }
};

/// Intersection of two convex rings (Sutherland-Hodgman: `subject` clipped by each edge
/// of `clip`), written into `out`. The result is convex and counter-clockwise; it is
/// empty (count 0) when the two do not overlap, and may be degenerate (zero area) when
/// they only touch. Capacities: subject.size() + clip.size() <= kMaxClipVertices.
void intersect_convex(std::span<const Vec2> subject, std::span<const Vec2> clip, ClipBuffer& out);

/// The Minkowski sum {p + q : p in a, q in b} of two convex rings, written into `out`:
/// convex and counter-clockwise, at most a.size() + b.size() points (parallel edges of
/// the two merge into one edge, so some points may be collinear). Empty (count 0) when
/// either ring has fewer than 3 points. Capacity: a.size() + b.size() <= kMaxClipVertices.
void minkowski_sum(std::span<const Vec2> a, std::span<const Vec2> b, ClipBuffer& out);

/// Area (m^2) of the intersection of two convex rings.
double intersection_area(std::span<const Vec2> a, std::span<const Vec2> b);

/// Convenience wrapper: the intersection ring as a vector (empty when disjoint).
std::vector<Vec2> intersection(const ConvexPolygon& a, const ConvexPolygon& b);

/// Extent (m) of a ring's projection on the unit direction `u`: max - min of dot(v, u).
double width_along(std::span<const Vec2> ring, Vec2 u);

/// The direction (rad, in [0, pi)) along which a convex ring is narrowest: the normal of
/// the edge whose farthest vertex is nearest (a convex ring's least width lies across one
/// of its edges). On ties (a square, a regular polygon) the first such edge in vertex
/// order, as the widths compare in floating point; 0 for fewer than two distinct vertices.
double narrowest_direction(std::span<const Vec2> ring);

}  // namespace mog::geom
