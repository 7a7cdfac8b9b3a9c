#pragma once
// The uncertainty of an observed pose: standard deviations of its position and yaw.

namespace mog::model {

/// Standard deviations of an observed pose's error: each position coordinate (x and y,
/// independent) and the yaw. Zero for both is an exact observation.
struct PoseSigma {
  double xy_m = 0.0;       ///< of x and of y (m), >= 0
  double theta_rad = 0.0;  ///< of the yaw (rad), >= 0
  [[nodiscard]] bool exact() const { return xy_m == 0.0 && theta_rad == 0.0; }
  friend bool operator==(const PoseSigma&, const PoseSigma&) = default;
};

/// The pose error of an overhead RGB-D estimate of objects a few centimetres across:
/// 1 mm and 1 degree. The default overlap tolerance (observation.hpp) and the default
/// ranking's perturbations (grasp/robustness.hpp) assume it.
inline constexpr PoseSigma kCameraPoseSigma{0.001, 0.017453292519943295};

/// Largest sigma accepted: 20 mm and 0.5 rad; beyond that the pose of an object a few
/// centimetres across says nothing.
inline constexpr double kMaxPoseSigmaXy = 0.02;
inline constexpr double kMaxPoseSigmaTheta = 0.5;

}  // namespace mog::model
