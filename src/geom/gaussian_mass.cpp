#include "mog/geom/gaussian_mass.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

// Boost.Math evaluates double functions in long double by default, several times
// slower (Owen's T calls erf with the default policy, so the macro, not a policy
// argument, decides), for accuracy far below the 1e-12 the landing risk needs. Only this
// file includes Boost.Math.
#define BOOST_MATH_PROMOTE_DOUBLE_POLICY false
#include <boost/math/special_functions/owens_t.hpp>

namespace mog::geom {

namespace {

// Beyond this many sigmas T(h, a) < T(h, infinity) = Q(h) / 2 < 5e-18: the triangle's
// mass is its angle's share alone, and Owen's T (the costly part) is not needed.
constexpr double kFarSigmas = 8.5;

// mass of the right triangle with legs h (from the mean to the foot of the perpendicular
// on the edge's line) and t (along the line from the foot, signed), in units of sigma.
double right_triangle(double h, double t) {
  if (t == 0.0) return 0.0;
  const double k = std::abs(t);
  double mass = std::atan2(k, h) / (2.0 * std::numbers::pi);
  if (h < kFarSigmas) mass -= boost::math::owens_t(h, k / h);
  return t > 0.0 ? mass : -mass;
}

}  // namespace

double gaussian_mass(std::span<const Vec2> ring, Vec2 mean, double sigma_m) {
  const std::size_t n = ring.size();
  if (n < 3) return 0.0;
  if (sigma_m <= 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = ring[(i + 1) % n] - ring[i];
      if (e != Vec2{} && cross(e, mean - ring[i]) <= 0.0) return 0.0;
    }
    return 1.0;
  }
  const double inv = 1.0 / sigma_m;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = inv * (ring[i] - mean);
    const Vec2 b = inv * (ring[(i + 1) % n] - mean);
    const Vec2 e = b - a;
    const double len = std::sqrt(norm_squared(e));  // not hypot: no overflow at these sizes, and faster
    if (len == 0.0) continue;
    const Vec2 u = (1.0 / len) * e;
    // signed distance of the mean from the edge's line: > 0 on the ring's inner side.
    const double h = cross(a, u);
    // a triangle this flat holds less than 1e-13 of the mass (and T(h, k / h) needs h > 0).
    if (std::abs(h) < 1e-13) continue;
    const double triangle = right_triangle(std::abs(h), dot(b, u)) - right_triangle(std::abs(h), dot(a, u));
    sum += h > 0.0 ? triangle : -triangle;
  }
  return std::clamp(sum, 0.0, 1.0);
}

}  // namespace mog::geom
