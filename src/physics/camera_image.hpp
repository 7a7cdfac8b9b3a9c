#pragma once
// The camera's images before the sensor's quantisation: colour and metric depth, and the
// ideal pinhole that MuJoCo renders them with. No MuJoCo types here.

#include <cstdint>
#include <vector>

#include "mog/model/camera.hpp"

namespace mog::physics::detail {

/// A centred-or-not pinhole with square pixels, the camera MuJoCo 2.2 can render (fovy
/// and an off-centre frustum): width x height pixels, focal length f and principal point
/// (cx, cy) in pixels, OpenCV's axes and pixel centres.
struct PinholeView {
  int width = 0;
  int height = 0;
  double f = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// Row-major images, top-left first: R, G, B per pixel, and depth along the optical axis
/// (m; 0: no reading).
struct MetricImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<double> z_m;
};

/// How a camera's image is made from a rendered one: `direct` when the camera itself is
/// such a pinhole (square pixels, no distortion), else the pinhole to render (the same
/// orientation, f = max(fx, fy), every pixel's ray inside it with a 2-pixel margin) and
/// for each of the camera's pixels (row-major) the point of the rendered image it sees.
struct Resampling {
  PinholeView view;
  bool direct = true;
  std::vector<double> map_u;  ///< column in the rendered image (pixels, centres at integers)
  std::vector<double> map_v;  ///< row
};

/// Largest side of a rendered image (pixels).
inline constexpr int kMaxRenderSide = 8192;

/// The resampling of `camera` (validated). Throws InputError(source "camera", "D") when
/// its distortion is so strong that the rendered image would exceed kMaxRenderSide or
/// undistortion does not converge to finite rays.
Resampling plan_resampling(const model::CameraModel& camera);

/// The camera's image from the rendered one: colour bilinear, depth nearest (so no depth
/// is ever mixed across an edge); points outside the rendered image are black with no
/// depth.
MetricImage resample(const MetricImage& rendered, const Resampling& r, int width, int height);

}  // namespace mog::physics::detail
