#pragma once
// The probability that a normally distributed point of the plane lies in a convex
// polygon, exactly (Owen's T function), without sampling.

#include <span>

#include "mog/geom/vec2.hpp"

namespace mog::geom {

/// P(X in ring) for X normal with mean `mean` and standard deviation `sigma_m` along
/// each axis, independent (isotropic), for a convex counter-clockwise ring (m). Exact up
/// to rounding: the ring is the signed sum of the triangles (mean, v_i, v_i+1), and each
/// triangle, split at the foot of the perpendicular from the mean, is two right
/// triangles whose mass is atan(k / h) / (2 pi) - T(h, k / h), with h and k the legs in
/// units of sigma and T Owen's T function (docs/design.md, "Landing risk"). A ring of
/// fewer than 3 points has mass 0; sigma_m = 0 gives 1 for a mean strictly inside and
/// 0 otherwise. In [0, 1].
double gaussian_mass(std::span<const Vec2> ring, Vec2 mean, double sigma_m);

}  // namespace mog::geom
