#pragma once
// Internal: the continuous refinement of the footprints placed in a blob against the
// points of the frame, at sub-cell precision, and the curvature of the fit at its
// optimum (docs/perception.md, "Method", step 4).

#include <cstdint>
#include <span>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/perception/shape_types.hpp"

namespace mog::perception::detail {

/// What a point says about footprints.
enum class PointKind : std::uint8_t {
  free,    ///< the table, or an object of another colour: no footprint of this blob covers it
  object,  ///< a point of this blob's objects at height h
  edge,    ///< a dark point of this blob: a wall or a gap, never deep inside a footprint
};

struct RefinePoint {
  double x = 0.0;  ///< table frame (m)
  double y = 0.0;
  double h = 0.0;  ///< height above the plane (m)
  PointKind kind = PointKind::free;
};

/// One footprint being refined: type frame pose X_WT.
struct RefineObject {
  const ShapeType* type = nullptr;
  geom::Pose2 pose;
  /// Results: the fit's covariance diagonal from its curvature (m^2, m^2, rad^2; large
  /// when a direction is unconstrained) and the rms of the violating points' distances.
  double var_x = 0.0;
  double var_y = 0.0;
  double var_theta = 0.0;
  double boundary_rms_m = 0.0;
  double measured_height_m = 0.0;
};

struct RefineOptions {
  double softness_m = 0.0008;        ///< half-width of the loss's quadratic zone
  double height_tolerance_m = 0.003; ///< a point within this of the type's height is on its top
  double low_margin_m = 0.001;       ///< points below the top may lie this deep inside
  double overlap_weight = 20.0;      ///< per (penetration / softness)^2
  int sweeps = 2;
  int iterations = 120;              ///< Nelder-Mead iterations per object and sweep
};

/// The fit's cost of footprint `type` at `pose` over every point within `reach_m` of its
/// centroid (the same points for any type, so that two types' costs compare): the
/// refinement's hinge terms, `others` (fixed neighbours' footprints) covering their top
/// points and blocking overlap.
double fit_cost(std::span<const RefinePoint> points, const ShapeType& type, const geom::Pose2& pose,
                std::span<const geom::ConvexPolygon> others, double reach_m, const RefineOptions& options);

/// Refines `objects` (all of one neighbourhood; each moves with the others fixed, in
/// sweeps) against `points`; `others` are fixed footprints nearby (world frame) that
/// they must not overlap.
void refine_poses(std::span<const RefinePoint> points, std::vector<RefineObject>& objects,
                  std::span<const geom::ConvexPolygon> others, const RefineOptions& options);

}  // namespace mog::perception::detail
