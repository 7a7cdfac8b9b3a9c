#pragma once
// A rigid transform in the plane.

#include "mog/geom/vec2.hpp"

namespace mog::geom {

/// Pose of a frame B in a frame A (X_AB): position (x, y) in metres and rotation
/// theta in radians, counter-clockwise. apply(p_B) gives the point in frame A.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  /// p_A = R(theta) p_B + t.
  [[nodiscard]] Vec2 apply(Vec2 p_B) const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {c * p_B.x - s * p_B.y + x, s * p_B.x + c * p_B.y + y};
  }
  /// Rotation only, for directions: v_A = R(theta) v_B.
  [[nodiscard]] Vec2 rotate(Vec2 v_B) const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {c * v_B.x - s * v_B.y, s * v_B.x + c * v_B.y};
  }
  /// X_BA, the inverse transform.
  [[nodiscard]] Pose2 inverse() const {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {-(c * x + s * y), s * x - c * y, -theta};
  }
  [[nodiscard]] Vec2 position() const { return {x, y}; }
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

/// X_AC = X_AB * X_BC.
inline Pose2 compose(const Pose2& X_AB, const Pose2& X_BC) {
  const Vec2 p = X_AB.apply({X_BC.x, X_BC.y});
  return {p.x, p.y, X_AB.theta + X_BC.theta};
}

}  // namespace mog::geom
