#pragma once
// GetCurrentState (paper, Alg. 1, line 2): what the overhead camera reports of the cell's
// table. Two camera models: the true poses plus seeded Gaussian pose error, resolved into a
// valid scene; or an RGB-D frame of the true table rendered by the cell's camera and
// perceived (pick/cell_observer.hpp).

#include <cstdint>
#include <optional>
#include <string_view>

#include "mog/model/camera.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"
#include "mog/perception/perceive.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::pick {

/// The camera model of the cell: its pose estimates as the true poses plus Gaussian error
/// (`noise`), or an RGB-D frame rendered and perceived.
enum class CameraKind : std::uint8_t { pose_noise, rgbd };

/// "pose-noise", "rgbd".
std::string_view to_string(CameraKind k);
std::optional<CameraKind> parse_camera_kind(std::string_view text);

/// The cell's RGB-D camera: where it is, how the cell looks to it, and how its frames are
/// perceived.
struct RgbdCameraOptions {
  model::CameraModel camera = model::overhead_camera();
  physics::CameraRenderOptions render;
  perception::PerceptionOptions perception;
};

/// How the camera sees the table.
struct CameraOptions {
  CameraKind kind = CameraKind::pose_noise;
  /// The error added to each true pose: x, y and yaw each get an independent normal
  /// draw of these standard deviations. Zero: exact poses.
  model::PoseSigma noise;
  /// How the noisy poses become a scene (overlap tolerance and separation). The
  /// tolerance follows from `noise` where that is larger (camera_observation_options).
  model::ObservationOptions resolve;
  /// Draws of the noise before an observation is given up, when every draw overlaps
  /// beyond the tolerance.
  std::size_t max_draws = 20;
  /// With kind rgbd.
  RgbdCameraOptions rgbd;
};

/// The pose uncertainty that explains a camera's changes between observations of an
/// unchanged table: its noise, or 1 mm and 1 degree (model::kCameraPoseSigma) for the
/// RGB-D camera, whose perception errors measure below that (docs/perception.md).
model::PoseSigma change_tolerance(const CameraOptions& camera);

/// The observation options for a camera of error `noise`: the default tolerance, or the
/// one that follows from the noise when that is larger.
model::ObservationOptions camera_observation_options(const model::PoseSigma& noise);

/// One observation of `truth`: every pose perturbed (x, y, theta draws of `rng` in
/// object order), then resolved. Exact poses (zero noise) are resolved too: objects a
/// simulation left touching may interpenetrate by micrometres. Redraws when a draw
/// overlaps beyond the tolerance; throws the last InputError after max_draws draws.
model::ResolvedObservation observe_poses(const model::Scene& truth, const CameraOptions& camera, model::Rng& rng);

}  // namespace mog::pick
