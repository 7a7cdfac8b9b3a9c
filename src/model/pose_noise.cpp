#include "mog/model/pose_noise.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "mog/model/input_error.hpp"

namespace mog::model {

namespace {

std::string num(double v) { return format_number(v); }

}  // namespace

void validate_pose_sigma(const PoseSigma& sigma, const std::string& source) {
  if (!std::isfinite(sigma.xy_m) || sigma.xy_m < 0.0 || sigma.xy_m > kMaxPoseSigmaXy) {
    throw InputError(source, {},
                     "the position sigma must be a length in [0, " + num(kMaxPoseSigmaXy) + "] m, got " +
                         num(sigma.xy_m));
  }
  if (!std::isfinite(sigma.theta_rad) || sigma.theta_rad < 0.0 || sigma.theta_rad > kMaxPoseSigmaTheta) {
    throw InputError(source, {},
                     "the yaw sigma must be an angle in [0, " + num(kMaxPoseSigmaTheta) + "] rad, got " +
                         num(sigma.theta_rad));
  }
}

double standard_normal(Rng& rng) {
  // 1 - u lies in (0, 1], so the log is finite.
  const double u1 = 1.0 - rng.uniform();
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

geom::Pose2 perturb_pose(const geom::Pose2& X_WO, const PoseSigma& sigma, Rng& rng) {
  const double dx = standard_normal(rng);
  const double dy = standard_normal(rng);
  const double dt = standard_normal(rng);
  return {X_WO.x + sigma.xy_m * dx, X_WO.y + sigma.xy_m * dy, X_WO.theta + sigma.theta_rad * dt};
}

std::vector<SceneObject> perturb_objects(std::span<const SceneObject> objects, const PoseSigma& sigma, Rng& rng) {
  std::vector<SceneObject> out;
  out.reserve(objects.size());
  for (const SceneObject& o : objects) out.emplace_back(o.id(), o.shape(), perturb_pose(o.pose(), sigma, rng));
  return out;
}

}  // namespace mog::model
