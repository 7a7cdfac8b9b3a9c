#include "mog/pick/observation.hpp"

#include <algorithm>
#include <optional>

#include "mog/model/input_error.hpp"

namespace mog::pick {

std::string_view to_string(CameraKind k) { return k == CameraKind::rgbd ? "rgbd" : "pose-noise"; }

std::optional<CameraKind> parse_camera_kind(std::string_view text) {
  if (text == "rgbd") return CameraKind::rgbd;
  if (text == "pose-noise") return CameraKind::pose_noise;
  return std::nullopt;
}

model::PoseSigma change_tolerance(const CameraOptions& camera) {
  return camera.kind == CameraKind::rgbd ? model::kCameraPoseSigma : camera.noise;
}

model::ObservationOptions camera_observation_options(const model::PoseSigma& noise) {
  model::ObservationOptions o;
  o.overlap_tolerance_m = std::max(o.overlap_tolerance_m, model::overlap_tolerance_for(noise));
  return o;
}

model::ResolvedObservation observe_poses(const model::Scene& truth, const CameraOptions& camera, model::Rng& rng) {
  const std::size_t draws = camera.noise.exact() ? 1 : std::max<std::size_t>(1, camera.max_draws);
  std::optional<InputError> last;
  for (std::size_t k = 0; k < draws; ++k) {
    std::vector<model::SceneObject> seen = camera.noise.exact()
                                               ? std::vector<model::SceneObject>(truth.objects().begin(), truth.objects().end())
                                               : model::perturb_objects(truth.objects(), camera.noise, rng);
    try {
      return model::resolve_observation(std::move(seen), truth.gripper(), camera.resolve);
    } catch (const InputError& e) {
      last = e;
    }
  }
  throw *last;
}

}  // namespace mog::pick
