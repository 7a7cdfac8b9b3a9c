#pragma once
// The table plane in a depth image: a seeded RANSAC over the back-projected points near
// the camera's nominal plane, refined by least squares on its inliers. The found plane
// corrects the camera's height and tilt.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "mog/model/camera.hpp"

namespace mog::perception {

/// The plane search. Lengths in m, angles in rad.
struct PlaneFitOptions {
  std::uint64_t seed = 1;             ///< of the RANSAC's draws
  std::size_t iterations = 200;       ///< RANSAC hypotheses
  /// A point within this distance of the plane (or 3 sigma of the depth noise at its
  /// depth, whichever is larger) is an inlier (m).
  double inlier_distance_m = 0.004;
  /// Planes tilted more than this from the nominal table plane are not the table (rad):
  /// 10 degrees.
  double max_tilt_rad = 0.17453292519943295;
  /// Planes farther than this from the nominal table plane, below the camera's optical
  /// centre along the plane normal, are not the table (m).
  double max_offset_m = 0.06;
  /// The table must hold at least this share of the sampled valid depth points.
  double min_inlier_share = 0.10;
  /// Every `stride`-th pixel of every `stride`-th row is sampled for the search.
  int stride = 4;
};

/// The table plane found in a frame.
struct TablePlane {
  /// Unit normal (pointing up, towards the camera) in the camera's nominal table frame;
  /// the plane is {p : dot(normal, p) + offset_m = 0}.
  model::Vec3 normal{0.0, 0.0, 1.0};
  double offset_m = 0.0;
  /// Angle between the found normal and the nominal table's z axis (rad).
  double tilt_rad = 0.0;
  /// Height of the found plane above the nominal table plane, under the camera (m).
  double height_m = 0.0;
  /// The camera's pose in the corrected table frame (the found plane is z = 0): the
  /// nominal pose turned about the camera's optical centre by the smallest rotation that
  /// levels the plane, then moved along z. The table's x, y and yaw are not observable
  /// from a plane and stay the nominal ones.
  model::Transform3 table_from_camera{};
  std::size_t inliers = 0;       ///< of the sampled points
  std::size_t samples = 0;       ///< sampled valid points
  double rms_m = 0.0;            ///< of the inliers' distances to the plane
  friend bool operator==(const TablePlane&, const TablePlane&) = default;
};

/// A point of the depth image in the camera's nominal table frame (m), and its depth
/// along the optical axis (m).
struct PlanePoint {
  model::Vec3 p;
  double depth_m = 0.0;
};

/// Fits the table plane to `points` (in the nominal table frame of `camera`). Returns
/// nullopt-like (inliers == 0) when no plane within the options' limits holds
/// min_inlier_share of the points. `depth_noise_per_m2` widens the inlier band with depth.
TablePlane fit_table_plane(std::span<const PlanePoint> points, const model::CameraModel& camera,
                           const PlaneFitOptions& options, double depth_noise_per_m2);

}  // namespace mog::perception
