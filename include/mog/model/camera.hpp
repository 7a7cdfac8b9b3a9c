#pragma once
// An overhead RGB-D camera: pinhole intrinsics (OpenCV's optical convention: x right,
// y down, z forward; pixel (0, 0) the centre of the top-left pixel), optional
// distortion, the depth image's unit, and the camera's pose in the table frame. Plain
// data, shared by the cell's camera (physics) and perception.

#include <array>
#include <string>

#include "mog/model/transform3.hpp"

namespace mog::model {

/// The camera of a frame, as its JSON file says (io/camera_json.hpp):
///   {"width": 640, "height": 480, "K": [fx, 0, cx, 0, fy, cy, 0, 0, 1],
///    "depth_scale": 0.001, "table_from_camera": [[...], [...], [...], [0, 0, 0, 1]],
///    "D": [k1, k2, p1, p2, k3]}   (D optional)
struct CameraModel {
  int width = 640;                 ///< pixels
  int height = 480;                ///< pixels
  std::array<double, 9> K{};       ///< intrinsics, row-major as ROS's CameraInfo.k (pixels)
  std::array<double, 5> D{};       ///< OpenCV's k1, k2, p1, p2, k3; all zero: none
  double depth_scale = 0.001;      ///< metres per unit of the 16-bit depth image
  Transform3 table_from_camera{};  ///< X_TC: the camera's pose in the table frame

  [[nodiscard]] double fx() const { return K[0]; }
  [[nodiscard]] double fy() const { return K[4]; }
  [[nodiscard]] double cx() const { return K[2]; }
  [[nodiscard]] double cy() const { return K[5]; }
  [[nodiscard]] bool distorted() const;
  friend bool operator==(const CameraModel&, const CameraModel&) = default;
};

/// An Astra-like camera (the paper's, sec. 7.4): 640 x 480, about 58 x 45 degrees of
/// view, depth in millimetres, looking straight down from `height_m` above the table
/// point (x, y), image rows along the table's -y.
CameraModel overhead_camera(double height_m = 0.85, double x_m = 0.0, double y_m = 0.0);

/// The same camera tilted by `tilt_rad` about its own x axis (the image's rows) and
/// turned by `yaw_rad` about its optical axis, then moved so that its optical axis still
/// meets the table at the point it met before.
CameraModel tilted(const CameraModel& camera, double tilt_rad, double yaw_rad);

/// Throws InputError naming `source`, the field ("K", "width", "table_from_camera[1][2]",
/// ...) and the value when a number is not finite, the size is not within 16..8192
/// pixels, K is not a pinhole matrix (fx, fy > 0, zero skew, last row 0 0 1), the depth
/// scale is not positive, or table_from_camera is not a rigid transform (orthonormal
/// rotation to 1e-6, determinant +1, last row 0 0 0 1).
void validate_camera(const CameraModel& camera, const std::string& source);

/// The pixel (u, v) of a point in the camera frame (z > 0), distortion applied.
std::array<double, 2> project(const CameraModel& camera, const Vec3& p_C);
/// The point in the camera frame seen at pixel (u, v) with optical-axis depth z (m),
/// distortion removed (OpenCV's iterative undistortion).
Vec3 back_project(const CameraModel& camera, double u, double v, double z_m);

}  // namespace mog::model
