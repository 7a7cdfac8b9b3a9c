#include "mog/model/transform3.hpp"

#include <cmath>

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

}  // namespace

void validate_rigid(const Transform3& t, const std::string& source, const std::string& field) {
  const Transform3& X = t;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) {
      const double v = at(X, r, k);
      const std::string path = field + "[" + std::to_string(r) + "][" + std::to_string(k) + "]";
      if (!std::isfinite(v) || std::abs(v) > 1000.0) throw InputError(source, path, "must be finite (and within 1000 m), got " + num(v));
      if (r == 3 && v != (k == 3 ? 1.0 : 0.0)) throw InputError(source, path, "the last row must be 0 0 0 1, got " + num(v));
    }
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      double dot = 0.0;
      for (int r = 0; r < 3; ++r) dot += at(X, r, a) * at(X, r, b);
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-6) {
        throw InputError(source, field,
                         "is not a rigid transform: columns " + std::to_string(a) + " and " + std::to_string(b) +
                             " of its rotation have dot product " + num(dot));
      }
    }
  }
  const double det = at(X, 0, 0) * (at(X, 1, 1) * at(X, 2, 2) - at(X, 1, 2) * at(X, 2, 1)) -
                     at(X, 0, 1) * (at(X, 1, 0) * at(X, 2, 2) - at(X, 1, 2) * at(X, 2, 0)) +
                     at(X, 0, 2) * (at(X, 1, 0) * at(X, 2, 1) - at(X, 1, 1) * at(X, 2, 0));
  if (det < 0.0) throw InputError(source, field, "is a reflection (determinant " + num(det) + "), not a rotation");
}

Transform3 compose(const Transform3& a, const Transform3& b) {
  Transform3 t{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += at(a, r, k) * at(b, k, c);
      at(t, r, c) = s;
    }
  }
  return t;
}

Transform3 inverse_rigid(const Transform3& a) {
  Transform3 t = identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) at(t, r, c) = at(a, c, r);
  }
  for (int r = 0; r < 3; ++r) {
    at(t, r, 3) = -(at(t, r, 0) * at(a, 0, 3) + at(t, r, 1) * at(a, 1, 3) + at(t, r, 2) * at(a, 2, 3));
  }
  return t;
}

Vec3 transform_point(const Transform3& a, const Vec3& p) {
  const Vec3 r = rotate_vector(a, p);
  return {r.x + at(a, 0, 3), r.y + at(a, 1, 3), r.z + at(a, 2, 3)};
}

Vec3 rotate_vector(const Transform3& a, const Vec3& d) {
  return {at(a, 0, 0) * d.x + at(a, 0, 1) * d.y + at(a, 0, 2) * d.z, at(a, 1, 0) * d.x + at(a, 1, 1) * d.y + at(a, 1, 2) * d.z,
          at(a, 2, 0) * d.x + at(a, 2, 1) * d.y + at(a, 2, 2) * d.z};
}

}  // namespace mog::model
