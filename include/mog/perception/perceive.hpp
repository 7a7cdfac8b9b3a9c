#pragma once
// Perception: one RGB-D frame of the table in, the observed scene out. The table plane
// is found in the depth image, what stands above it is rasterised into a metric
// top-down grid on that plane, split into blobs, and each blob is explained by library
// footprints (docs/perception.md, "Method").

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/model/camera.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/model/rgbd_frame.hpp"
#include "mog/model/scene.hpp"
#include "mog/perception/table_plane.hpp"

namespace mog::perception {

/// How perception reads a frame. Lengths in m, angles in rad.
struct PerceptionOptions {
  /// What stands at least this high above the found plane is an object (m).
  double min_object_height_m = 0.006;
  /// Side of a cell of the top-down grid on the table plane (m).
  double cell_size_m = 0.001;
  /// The table plane's search (RANSAC near the camera's nominal plane).
  PlaneFitOptions plane;
  /// Standard deviation of the depth noise per z^2 (1/m): sigma(z) = k z^2, about 1 mm at
  /// 0.85 m for an Astra-like structured-light camera. Sets the height tolerances.
  double depth_noise_per_m2 = 0.0014;
  /// Angle step (rad) of the coarse search of a footprint's yaw (over its rotational
  /// symmetry): 3 degrees.
  double search_angle_step_rad = 0.05235987755982988;
  /// The reported pose sigma: sqrt(floor^2 + (scale * s)^2), s from the curvature of the
  /// refinement's fit at its optimum; floors (m, rad) and scales measured so that about
  /// 95 % of true errors lie within 2 sigma (docs/perception.md, "Measurements").
  double min_sigma_xy_m = 0.0001;
  double sigma_xy_scale = 0.8;
  double min_sigma_theta_rad = 0.004;
  double sigma_theta_scale = 1.0;
  /// A pixel whose colour is within this chromaticity distance of the table's (plus the
  /// table's own spread) is table when its depth is missing.
  double table_color_distance = 0.04;
  /// A foreground pixel's colour names a library colour when within this chromaticity
  /// distance of it.
  double object_color_distance = 0.09;
};

/// Names of a frame's parts in error messages (the files as the user gave them).
struct FrameSources {
  std::string color = "color";
  std::string depth = "depth";
  std::string camera = "camera";
};

/// Image pixels the estimate does not account for.
struct UnexplainedPixels {
  /// Foreground pixels (standing above the plane) whose point lies outside every
  /// estimated footprint (by more than 2 grid cells).
  std::size_t foreground = 0;
  /// Pixels inside an estimated object's projected top face where the image shows the
  /// table.
  std::size_t unsupported = 0;
  /// Foreground pixels in all.
  std::size_t foreground_total = 0;
  /// (foreground + unsupported) / max(1, foreground_total).
  double share = 0.0;
  friend bool operator==(const UnexplainedPixels&, const UnexplainedPixels&) = default;
};

/// What perception says of one object of the scene, beyond its pose.
struct ObjectEvidence {
  std::string id;
  /// The library shapes it could be (same footprint, height and colour); the scene's
  /// object has the first, or the expected object's.
  std::vector<std::string> candidates;
  /// Share of the footprint inside the camera's view, [0, 1].
  double visible_share = 1.0;
  /// Share of the footprint's grid cells that the image shows occupied, [0, 1].
  double support = 0.0;
  /// Root mean square distance (m) of the boundary evidence to the fitted outline.
  double boundary_rms_m = 0.0;
  /// Top height measured above the plane (m).
  double measured_height_m = 0.0;
  friend bool operator==(const ObjectEvidence&, const ObjectEvidence&) = default;
};

/// The deterministic result: the same frame gives the same Perception.
struct Perception {
  /// The observed scene: poses X_WO in the table frame of the corrected camera (the
  /// found plane is z = 0), each object with pose_sigma and confidence set; valid (no
  /// overlaps: model::resolve_observation). Gripper: the expected scene's, or the
  /// default.
  model::Scene scene = model::Scene::make({});
  /// Per object of the scene, in the same order.
  std::vector<ObjectEvidence> evidence;
  TablePlane plane;
  UnexplainedPixels unexplained;
  /// With expected objects: the expected ids not found, in the expected scene's order.
  std::vector<std::string> missing;
  /// With expected objects: ids of the scene's objects that no expected object explains
  /// (detections of library shapes beyond the expected types and counts).
  std::vector<std::string> unexpected;
};

/// Wall-clock time of the stages (s); not part of the deterministic result.
struct PerceptionTimings {
  double points_s = 0.0;          ///< back-projection and the plane fit
  double grid_s = 0.0;            ///< top-down grid and blobs
  double identification_s = 0.0;  ///< footprint search
  double refinement_s = 0.0;      ///< continuous pose refinement, sigmas, the scene
  double total_s = 0.0;
};

struct PerceptionResult {
  Perception perception;
  PerceptionTimings timings;
};

/// Perception of frames from one camera with one library: keeps the per-pixel rays and
/// the rasterised footprints between frames. Not copyable; perceive() is const and
/// safe to call from several threads.
class Perceiver {
 public:
  /// Throws InputError (at sources.camera) for an invalid camera (model::validate_camera)
  /// and (at "library") for a library without shapes.
  Perceiver(const model::CameraModel& camera, const model::ObjectLibrary& library, const PerceptionOptions& options = {},
            const FrameSources& sources = {});
  ~Perceiver();
  Perceiver(const Perceiver&) = delete;
  Perceiver& operator=(const Perceiver&) = delete;
  Perceiver(Perceiver&&) noexcept;
  Perceiver& operator=(Perceiver&&) noexcept;

  /// The scene seen in `frame` (whose camera must have this Perceiver's intrinsics and
  /// size; its table_from_camera is the nominal pose). With `expected`, only its objects'
  /// types and counts are sought first; found objects take the ids of the expected ones
  /// (an optimal assignment by distance within a type), the others are reported missing;
  /// foreground they do not explain is explained with the whole library and reported
  /// unexpected. An empty table gives an empty scene.
  ///
  /// Throws InputError naming the source (sources.color, .depth, .camera) and the field:
  /// images whose sizes disagree with the camera's, a depth image without any reading,
  /// no table plane near the nominal one, a camera other than this Perceiver's.
  [[nodiscard]] PerceptionResult perceive(const model::RgbdFrame& frame, const model::Scene* expected = nullptr) const;

  [[nodiscard]] const PerceptionOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Perceiver(frame.camera, library, options, sources).perceive(frame, expected).
PerceptionResult perceive(const model::RgbdFrame& frame, const model::ObjectLibrary& library,
                          const PerceptionOptions& options = {}, const model::Scene* expected = nullptr,
                          const FrameSources& sources = {});

}  // namespace mog::perception
