#include "mog/perception/table_plane.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "mog/model/rng.hpp"

namespace mog::perception {

namespace {

using model::Vec3;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot3(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross3(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

struct Plane {
  Vec3 n{0.0, 0.0, 1.0};
  double d = 0.0;
};

// the inlier band of a point at depth z: the fixed band or 3 sigma of the depth noise.
double band(const PlanePoint& q, const PlaneFitOptions& o, double k) {
  return std::max(o.inlier_distance_m, 3.0 * k * q.depth_m * q.depth_m);
}

std::size_t count_inliers(std::span<const PlanePoint> pts, std::span<const double> bands, const Plane& pl) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (std::abs(dot3(pl.n, pts[i].p) + pl.d) <= bands[i]) ++n;
  }
  return n;
}

// least squares: the normal is the covariance's eigenvector of the smallest eigenvalue.
Plane least_squares(std::span<const PlanePoint> pts, std::span<const double> bands, const Plane& start) {
  Plane pl = start;
  for (int round = 0; round < 3; ++round) {
    double sx = 0.0, sy = 0.0, sz = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (std::abs(dot3(pl.n, pts[i].p) + pl.d) > bands[i]) continue;
      sx += pts[i].p.x;
      sy += pts[i].p.y;
      sz += pts[i].p.z;
      ++n;
    }
    if (n < 3) return pl;
    const double inv = 1.0 / static_cast<double>(n);
    const Vec3 c{sx * inv, sy * inv, sz * inv};
    cv::Matx33d cov = cv::Matx33d::zeros();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (std::abs(dot3(pl.n, pts[i].p) + pl.d) > bands[i]) continue;
      const Vec3 q = sub(pts[i].p, c);
      const double v[3] = {q.x, q.y, q.z};
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) cov(r, k) += v[r] * v[k];
      }
    }
    cv::Mat values, vectors;
    cv::eigen(cov, values, vectors);  // descending eigenvalues, eigenvectors as rows
    Vec3 nn{vectors.at<double>(2, 0), vectors.at<double>(2, 1), vectors.at<double>(2, 2)};
    if (nn.z < 0.0) nn = {-nn.x, -nn.y, -nn.z};
    const double len = std::sqrt(dot3(nn, nn));
    nn = {nn.x / len, nn.y / len, nn.z / len};
    pl = {nn, -dot3(nn, c)};
  }
  return pl;
}

double& at(model::Transform3& t, int r, int c) { return t[model::transform_index(r, c)]; }

// Rotation matrix taking unit vector a onto unit vector b (Rodrigues), as a transform.
model::Transform3 rotation_between(const Vec3& a, const Vec3& b) {
  const Vec3 v = cross3(a, b);
  const double s = std::sqrt(dot3(v, v));
  const double c = dot3(a, b);
  model::Transform3 t{};
  for (int i = 0; i < 4; ++i) at(t, i, i) = 1.0;
  if (s < 1e-15) return t;
  const double vx[3][3] = {{0.0, -v.z, v.y}, {v.z, 0.0, -v.x}, {-v.y, v.x, 0.0}};
  const double f = (1.0 - c) / (s * s);
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      double vv = 0.0;
      for (int m = 0; m < 3; ++m) vv += vx[r][m] * vx[m][k];
      at(t, r, k) = (r == k ? 1.0 : 0.0) + vx[r][k] + f * vv;
    }
  }
  return t;
}

}  // namespace

TablePlane fit_table_plane(std::span<const PlanePoint> points, const model::CameraModel& camera,
                           const PlaneFitOptions& options, double depth_noise_per_m2) {
  TablePlane out;
  out.table_from_camera = camera.table_from_camera;
  out.samples = points.size();
  if (points.size() < 3) return out;
  std::vector<double> bands(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) bands[i] = band(points[i], options, depth_noise_per_m2);

  const Vec3 c = model::transform_point(camera.table_from_camera, {0.0, 0.0, 0.0});
  model::Rng rng(options.seed);
  Plane best;
  std::size_t best_inliers = 0;
  const double min_cos = std::cos(options.max_tilt_rad);
  for (std::size_t it = 0; it < options.iterations; ++it) {
    const std::size_t i0 = rng.below(points.size());
    const std::size_t i1 = rng.below(points.size());
    const std::size_t i2 = rng.below(points.size());
    if (i0 == i1 || i1 == i2 || i0 == i2) continue;
    Vec3 n = cross3(sub(points[i1].p, points[i0].p), sub(points[i2].p, points[i0].p));
    const double len = std::sqrt(dot3(n, n));
    if (len < 1e-9) continue;
    n = {n.x / len, n.y / len, n.z / len};
    if (n.z < 0.0) n = {-n.x, -n.y, -n.z};
    if (n.z < min_cos) continue;
    const Plane pl{n, -dot3(n, points[i0].p)};
    // the plane's distance below the optical centre against the nominal (c.z)
    if (std::abs(dot3(n, c) + pl.d - c.z) > options.max_offset_m) continue;
    const std::size_t k = count_inliers(points, bands, pl);
    if (k > best_inliers) {
      best_inliers = k;
      best = pl;
    }
  }
  if (best_inliers == 0 ||
      static_cast<double>(best_inliers) < options.min_inlier_share * static_cast<double>(points.size())) {
    return out;
  }
  const Plane pl = least_squares(points, bands, best);
  if (pl.n.z < min_cos || std::abs(dot3(pl.n, c) + pl.d - c.z) > options.max_offset_m) return out;

  out.normal = pl.n;
  out.offset_m = pl.d;
  out.tilt_rad = std::acos(std::clamp(pl.n.z, -1.0, 1.0));
  out.height_m = c.z - (dot3(pl.n, c) + pl.d);
  out.inliers = count_inliers(points, bands, pl);
  double ss = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double e = dot3(pl.n, points[i].p) + pl.d;
    if (std::abs(e) <= bands[i]) ss += e * e;
  }
  out.rms_m = out.inliers > 0 ? std::sqrt(ss / static_cast<double>(out.inliers)) : 0.0;

  // corrected frame: p' = R (p - c) + c + t_z z, R taking n onto z; the plane's points
  // get z' = dot(n, p - c) + c.z + t_z = 0 with t_z = d + dot(n, c) - c.z.
  model::Transform3 corr = rotation_between(pl.n, {0.0, 0.0, 1.0});
  const Vec3 rc = model::rotate_vector(corr, c);
  const double tz = pl.d + dot3(pl.n, c) - c.z;
  at(corr, 0, 3) = c.x - rc.x;
  at(corr, 1, 3) = c.y - rc.y;
  at(corr, 2, 3) = c.z - rc.z + tz;
  out.table_from_camera = model::compose(corr, camera.table_from_camera);
  return out;
}

}  // namespace mog::perception
