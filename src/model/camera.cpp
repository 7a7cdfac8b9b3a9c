#include "mog/model/camera.hpp"

#include <cmath>
#include <string>

#include "mog/model/input_error.hpp"

namespace mog::model {

namespace {

std::string num(double v) { return format_number(v); }

double& at(Transform3& t, int r, int c) { return t[transform_index(r, c)]; }
double at(const Transform3& t, int r, int c) { return t[transform_index(r, c)]; }

Transform3 identity() {
  Transform3 t{};
  for (int i = 0; i < 4; ++i) at(t, i, i) = 1.0;
  return t;
}

// rotation about the x or the z axis, as a transform.
Transform3 rotation_x(double a) {
  Transform3 t = identity();
  at(t, 1, 1) = std::cos(a);
  at(t, 1, 2) = -std::sin(a);
  at(t, 2, 1) = std::sin(a);
  at(t, 2, 2) = std::cos(a);
  return t;
}
Transform3 rotation_z(double a) {
  Transform3 t = identity();
  at(t, 0, 0) = std::cos(a);
  at(t, 0, 1) = -std::sin(a);
  at(t, 1, 0) = std::sin(a);
  at(t, 1, 1) = std::cos(a);
  return t;
}

// OpenCV's distortion of normalised coordinates.
std::array<double, 2> distort(const std::array<double, 5>& D, double x, double y) {
  const double r2 = x * x + y * y;
  const double radial = 1.0 + D[0] * r2 + D[1] * r2 * r2 + D[4] * r2 * r2 * r2;
  return {x * radial + 2.0 * D[2] * x * y + D[3] * (r2 + 2.0 * x * x),
          y * radial + D[2] * (r2 + 2.0 * y * y) + 2.0 * D[3] * x * y};
}

}  // namespace

bool CameraModel::distorted() const {
  for (const double d : D) {
    if (d != 0.0) return true;
  }
  return false;
}

CameraModel overhead_camera(double height_m, double x_m, double y_m) {
  CameraModel c;
  c.width = 640;
  c.height = 480;
  // 570 px focal length: 58.6 x 45.6 degrees over 640 x 480 (an Astra's colour stream).
  c.K = {570.0, 0.0, 319.5, 0.0, 570.0, 239.5, 0.0, 0.0, 1.0};
  c.depth_scale = 0.001;
  // camera x along the table's x, y (image rows) along -y, z (optical axis) down.
  c.table_from_camera = {1.0, 0.0, 0.0, x_m, 0.0, -1.0, 0.0, y_m, 0.0, 0.0, -1.0, height_m, 0.0, 0.0, 0.0, 1.0};
  return c;
}

CameraModel tilted(const CameraModel& camera, double tilt_rad, double yaw_rad) {
  const Transform3& X = camera.table_from_camera;
  const Vec3 origin{at(X, 0, 3), at(X, 1, 3), at(X, 2, 3)};
  const Vec3 axis = rotate_vector(X, {0.0, 0.0, 1.0});
  // where the optical axis meets the table plane z = 0, and how far that is.
  const double d = std::abs(axis.z) > 1e-9 ? -origin.z / axis.z : origin.z;
  const Vec3 target{origin.x + d * axis.x, origin.y + d * axis.y, origin.z + d * axis.z};
  Transform3 turned = compose(compose(X, rotation_x(tilt_rad)), rotation_z(yaw_rad));
  const Vec3 new_axis = rotate_vector(turned, {0.0, 0.0, 1.0});
  at(turned, 0, 3) = target.x - d * new_axis.x;
  at(turned, 1, 3) = target.y - d * new_axis.y;
  at(turned, 2, 3) = target.z - d * new_axis.z;
  CameraModel out = camera;
  out.table_from_camera = turned;
  return out;
}

void validate_camera(const CameraModel& c, const std::string& source) {
  if (c.width < 16 || c.width > 8192) throw InputError(source, "width", "must be 16..8192 pixels, got " + std::to_string(c.width));
  if (c.height < 16 || c.height > 8192) {
    throw InputError(source, "height", "must be 16..8192 pixels, got " + std::to_string(c.height));
  }
  for (std::size_t i = 0; i < c.K.size(); ++i) {
    if (!std::isfinite(c.K[i])) throw InputError(source, "K[" + std::to_string(i) + "]", "must be finite, got " + num(c.K[i]));
  }
  if (!(c.K[0] > 0.0) || !(c.K[4] > 0.0)) {
    throw InputError(source, "K", "fx (K[0]) and fy (K[4]) must be positive, got " + num(c.K[0]) + " and " + num(c.K[4]));
  }
  if (c.K[1] != 0.0 || c.K[3] != 0.0 || c.K[6] != 0.0 || c.K[7] != 0.0 || c.K[8] != 1.0) {
    throw InputError(source, "K", "must be a pinhole matrix [fx, 0, cx, 0, fy, cy, 0, 0, 1]");
  }
  for (std::size_t i = 0; i < c.D.size(); ++i) {
    if (!std::isfinite(c.D[i]) || std::abs(c.D[i]) > 100.0) {
      throw InputError(source, "D[" + std::to_string(i) + "]", "must be finite and within +-100, got " + num(c.D[i]));
    }
  }
  if (!std::isfinite(c.depth_scale) || !(c.depth_scale > 0.0) || c.depth_scale > 1.0) {
    throw InputError(source, "depth_scale", "must be a positive number of metres per unit (at most 1), got " + num(c.depth_scale));
  }
  validate_rigid(c.table_from_camera, source, "table_from_camera");
}

std::array<double, 2> project(const CameraModel& c, const Vec3& p) {
  double x = p.x / p.z;
  double y = p.y / p.z;
  if (c.distorted()) {
    const auto d = distort(c.D, x, y);
    x = d[0];
    y = d[1];
  }
  return {c.fx() * x + c.cx(), c.fy() * y + c.cy()};
}

Vec3 back_project(const CameraModel& c, double u, double v, double z_m) {
  const double xd = (u - c.cx()) / c.fx();
  const double yd = (v - c.cy()) / c.fy();
  double x = xd;
  double y = yd;
  if (c.distorted()) {
    // fixed-point iteration as OpenCV's undistortPoints does
    for (int it = 0; it < 20; ++it) {
      const double r2 = x * x + y * y;
      const double radial = 1.0 + c.D[0] * r2 + c.D[1] * r2 * r2 + c.D[4] * r2 * r2 * r2;
      const double dx = 2.0 * c.D[2] * x * y + c.D[3] * (r2 + 2.0 * x * x);
      const double dy = c.D[2] * (r2 + 2.0 * y * y) + 2.0 * c.D[3] * x * y;
      x = (xd - dx) / radial;
      y = (yd - dy) / radial;
    }
  }
  return {x * z_m, y * z_m, z_m};
}

}  // namespace mog::model
