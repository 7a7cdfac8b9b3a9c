#pragma once
// How well an observed scene matches the true one: which true objects were found, which
// identified (their shape type), which estimates are spurious, and the pose errors of the
// identified ones, with the estimates' own pose sigmas for calibration.

#include <cstddef>
#include <optional>
#include <vector>

#include "mog/model/object_shape.hpp"
#include "mog/model/scene.hpp"

namespace mog::experiments {

/// The order of the footprint's rotational symmetry about its centroid (1 for none, 2 for
/// a rectangle, 4 for a square, ...): the largest k whose rotation by 2 pi / k moves the
/// footprint by at most `tolerance_m` (Hausdorff). The default, 0.5 mm, is below what a
/// camera resolves: the paper's hexagons and pentagons are regular to 0.3 mm, so their
/// yaws modulo 60 and 72 degrees are what can be seen.
int rotational_symmetry(const geom::ConvexPolygon& footprint, double tolerance_m = 5e-4);

/// The Hausdorff distance (m) between two convex regions: the largest distance from a
/// point of either to the other (attained at a vertex).
double hausdorff_distance(const geom::ConvexPolygon& a, const geom::ConvexPolygon& b);

/// One true object and what became of it.
struct ObjectMatch {
  std::size_t truth = 0;                ///< index in the true scene
  std::optional<std::size_t> estimate;  ///< index in the observed scene, when found
  bool identified = false;              ///< found as its own type
  bool cut_by_border = false;           ///< set by the caller: partly outside the image
  double centroid_error_m = 0.0;        ///< between the footprints' centroids
  double dx_m = 0.0;                    ///< estimated minus true centroid, table frame
  double dy_m = 0.0;
  double yaw_error_rad = 0.0;           ///< modulo the shape's symmetry, in (-pi/k, pi/k]
  double hausdorff_m = 0.0;             ///< between the footprints
  std::optional<model::PoseSigma> sigma;  ///< what the estimate said of itself
};

struct SceneMatch {
  std::vector<ObjectMatch> objects;     ///< one per true object, in its order
  std::vector<std::size_t> spurious;    ///< estimates that match no true object
};

/// Matches estimates to true objects: first of the same type, nearest centroids first
/// (within `match_radius_m`), then what is left of either by footprint overlap or a
/// centroid within half the radius (found, not identified). Estimates left are spurious.
SceneMatch match_scenes(const model::Scene& truth, const model::Scene& observed, double match_radius_m = 0.02);

}  // namespace mog::experiments
