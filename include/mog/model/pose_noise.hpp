#pragma once
// The error of an observed pose (an overhead camera's estimate) as Gaussian noise, and
// seeded draws of it.

#include <span>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/model/pose_sigma.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"

namespace mog::model {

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
