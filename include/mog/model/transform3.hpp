#pragma once
// Rigid transforms in 3D as plain row-major 4x4 arrays, and 3D points: the frames of a
// camera and of a robot relative to the table.

#include <array>
#include <cstddef>
#include <string>

namespace mog::model {

/// A 4x4 rigid transform, row-major: rotation in the upper-left 3x3, translation (m) in
/// the last column, last row 0 0 0 1.
using Transform3 = std::array<double, 16>;

/// The index in a Transform3 of row r, column c (each 0-3).
constexpr std::size_t transform_index(int r, int c) { return 4 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c); }

/// A point or direction in 3D (m).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// a * b.
Transform3 compose(const Transform3& a, const Transform3& b);
/// The inverse of a rigid transform.
Transform3 inverse_rigid(const Transform3& a);
/// a applied to a point.
Vec3 transform_point(const Transform3& a, const Vec3& p);
/// The rotation of a applied to a direction.
Vec3 rotate_vector(const Transform3& a, const Vec3& d);

/// Throws InputError naming `source`, `field` ("table_from_camera[1][2]" for an entry) and
/// the value unless `t` is a rigid transform: finite entries within 1000 m, last row
/// 0 0 0 1, an orthonormal rotation (to 1e-6) with determinant +1.
void validate_rigid(const Transform3& t, const std::string& source, const std::string& field);

}  // namespace mog::model
