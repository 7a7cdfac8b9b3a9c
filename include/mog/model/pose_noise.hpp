#pragma once
// The error of an observed pose (an overhead camera's estimate) as Gaussian noise, and
// seeded draws of it.

#include <span>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"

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

/// Throws InputError (at `source`) unless both sigmas are finite, >= 0 and within the
/// limits above.
void validate_pose_sigma(const PoseSigma& sigma, const std::string& source);

/// A standard normal draw (Box-Muller on two uniforms of `rng`): the same stream on
/// every platform, unlike std::normal_distribution.
double standard_normal(Rng& rng);

/// `X_WO` plus one draw of the error: x, y and theta each shifted by a normal draw of
/// their sigma (three draws of `rng`, in that order, also when a sigma is zero).
geom::Pose2 perturb_pose(const geom::Pose2& X_WO, const PoseSigma& sigma, Rng& rng);

/// The objects with every pose perturbed (in object order). The result may overlap:
/// resolve it with resolve_observation (observation.hpp) before making a Scene.
std::vector<SceneObject> perturb_objects(std::span<const SceneObject> objects, const PoseSigma& sigma, Rng& rng);

}  // namespace mog::model
