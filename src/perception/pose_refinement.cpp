#include "pose_refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "mog/geom/polygon_ops.hpp"

namespace mog::perception::detail {

namespace {

using geom::Vec2;

// Edges of a placed footprint as inward half-planes: inside when n . p >= c for all.
struct Edges {
  std::array<Vec2, 16> n{};
  std::array<double, 16> c{};
  std::size_t count = 0;
  Vec2 centre{};
  double radius = 0.0;
};

Edges edges_of(const ShapeType& t, const geom::Pose2& pose) {
  Edges e;
  const auto v = t.footprint.vertices();
  e.count = std::min<std::size_t>(v.size(), 16);
  for (std::size_t i = 0; i < e.count; ++i) {
    const Vec2 a = pose.apply(v[i]);
    const Vec2 b = pose.apply(v[(i + 1) % v.size()]);
    const Vec2 d = b - a;
    const double len = geom::norm(d);
    const Vec2 n{-d.y / len, d.x / len};  // inward for counter-clockwise rings
    e.n[i] = n;
    e.c[i] = geom::dot(n, a);
  }
  e.centre = pose.position();
  e.radius = t.radius_m;
  return e;
}

// Signed distance, positive inside (exact inside, the largest edge-line distance outside).
double signed_distance(const Edges& e, double x, double y) {
  double s = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e.count; ++i) s = std::min(s, e.n[i].x * x + e.n[i].y * y - e.c[i]);
  return s;
}

// The smooth hinge in units of the softness: 0 below -1, (u + 1)^2 / 4 within, u above,
// capped so that flying pixels far away weigh no more than a few close ones.
double hinge(double u) {
  if (u <= -1.0) return 0.0;
  if (u < 1.0) return 0.25 * (u + 1.0) * (u + 1.0);
  return std::min(u, 5.0);
}

struct Problem {
  std::span<const RefinePoint> points;
  std::vector<std::uint32_t> near;      // point indices near the object
  std::vector<std::uint8_t> role;       // per near point: 0 free, 1 top, 2 low, 3 taller, 4 neutral
  const ShapeType* type = nullptr;
  std::vector<geom::ConvexPolygon> blockers;  // footprints it must not overlap
  const RefineOptions* opt = nullptr;

  double cost(const geom::Pose2& pose, double* violation_ss = nullptr, std::size_t* violations = nullptr) const {
    const Edges e = edges_of(*type, pose);
    const double inv = 1.0 / opt->softness_m;
    double c = 0.0;
    for (std::size_t k = 0; k < near.size(); ++k) {
      const RefinePoint& p = points[near[k]];
      const double s = signed_distance(e, p.x, p.y);
      double u = 0.0;
      switch (role[k]) {
        case 0:
        case 3: u = s * inv; break;
        case 1: u = -s * inv; break;
        case 2: u = (s - opt->low_margin_m) * inv; break;
        default: continue;
      }
      c += hinge(u);
      if (violation_ss != nullptr && u > 0.0) {
        *violation_ss += s * s;
        ++*violations;
      }
    }
    if (!blockers.empty()) {
      const geom::ConvexPolygon placed = type->footprint.transformed(pose);
      for (const geom::ConvexPolygon& b : blockers) {
        const double d = geom::minimum_translation(b.vertices(), placed.vertices()).depth_m;
        if (d > 0.0) c += opt->overlap_weight * (d * inv) * (d * inv);
      }
    }
    return c;
  }
};

// Nelder-Mead over (x, y, theta) scaled to comparable units.
geom::Pose2 minimise(const Problem& pr, const geom::Pose2& start, int iterations) {
  constexpr double kXy = 0.0005;    // m per unit
  constexpr double kTheta = 0.02;   // rad per unit
  auto pose_of = [&](const std::array<double, 3>& u) {
    return geom::Pose2{start.x + u[0] * kXy, start.y + u[1] * kXy, start.theta + u[2] * kTheta};
  };
  std::array<std::array<double, 3>, 4> s{};
  std::array<double, 4> f{};
  s[1][0] = 1.0;
  s[2][1] = 1.0;
  s[3][2] = 1.0;
  for (std::size_t i = 0; i < 4; ++i) f[i] = pr.cost(pose_of(s[i]));
  for (int it = 0; it < iterations; ++it) {
    std::array<std::size_t, 4> idx{0, 1, 2, 3};
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
    const std::size_t best = idx[0], worst = idx[3], second = idx[2];
    if (f[worst] - f[best] < 1e-6) {
      double spread = 0.0;
      for (std::size_t k = 0; k < 3; ++k) spread = std::max(spread, std::abs(s[worst][k] - s[best][k]));
      if (spread < 0.02) break;
    }
    std::array<double, 3> centroid{};
    for (std::size_t i = 0; i < 4; ++i) {
      if (i == worst) continue;
      for (std::size_t k = 0; k < 3; ++k) centroid[k] += s[i][k] / 3.0;
    }
    auto along = [&](double t) {
      std::array<double, 3> p{};
      for (std::size_t k = 0; k < 3; ++k) p[k] = centroid[k] + t * (s[worst][k] - centroid[k]);
      return p;
    };
    const auto xr = along(-1.0);
    const double fr = pr.cost(pose_of(xr));
    if (fr < f[best]) {
      const auto xe = along(-2.0);
      const double fe = pr.cost(pose_of(xe));
      if (fe < fr) {
        s[worst] = xe;
        f[worst] = fe;
      } else {
        s[worst] = xr;
        f[worst] = fr;
      }
    } else if (fr < f[second]) {
      s[worst] = xr;
      f[worst] = fr;
    } else {
      const auto xc = fr < f[worst] ? along(-0.5) : along(0.5);
      const double fc = pr.cost(pose_of(xc));
      if (fc < std::min(fr, f[worst])) {
        s[worst] = xc;
        f[worst] = fc;
      } else {
        for (std::size_t i = 0; i < 4; ++i) {
          if (i == best) continue;
          for (std::size_t k = 0; k < 3; ++k) s[i][k] = s[best][k] + 0.5 * (s[i][k] - s[best][k]);
          f[i] = pr.cost(pose_of(s[i]));
        }
      }
    }
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < 4; ++i) {
    if (f[i] < f[best]) best = i;
  }
  return pose_of(s[best]);
}

// The inverse Hessian's diagonal by central differences (cost units: the hinge's).
void curvature(const Problem& pr, const geom::Pose2& at, RefineObject& out) {
  const std::array<double, 3> step{0.0003, 0.0003, 0.006};
  auto shifted = [&](int a, double da, int b, double db) {
    std::array<double, 3> d{};
    d[static_cast<std::size_t>(a)] += da;
    if (b >= 0) d[static_cast<std::size_t>(b)] += db;
    return pr.cost({at.x + d[0], at.y + d[1], at.theta + d[2]});
  };
  const double f0 = pr.cost(at);
  double H[3][3];
  for (int i = 0; i < 3; ++i) {
    const double hi = step[static_cast<std::size_t>(i)];
    H[i][i] = (shifted(i, hi, -1, 0.0) - 2.0 * f0 + shifted(i, -hi, -1, 0.0)) / (hi * hi);
    for (int j = i + 1; j < 3; ++j) {
      const double hj = step[static_cast<std::size_t>(j)];
      H[i][j] = H[j][i] = (shifted(i, hi, j, hj) - shifted(i, hi, j, -hj) - shifted(i, -hi, j, hj) +
                           shifted(i, -hi, j, -hj)) /
                          (4.0 * hi * hj);
    }
  }
  // inverse by cofactors; an indefinite or singular Hessian leaves the pose unconstrained
  const double det = H[0][0] * (H[1][1] * H[2][2] - H[1][2] * H[2][1]) - H[0][1] * (H[1][0] * H[2][2] - H[1][2] * H[2][0]) +
                     H[0][2] * (H[1][0] * H[2][1] - H[1][1] * H[2][0]);
  const double big_xy = 1e-4;      // (10 mm)^2
  const double big_theta = 0.04;   // (0.2 rad)^2
  if (!(det > 0.0) || !(H[0][0] > 0.0) || !(H[1][1] > 0.0) || !(H[2][2] > 0.0)) {
    out.var_x = out.var_y = big_xy;
    out.var_theta = big_theta;
    return;
  }
  out.var_x = std::min(big_xy, (H[1][1] * H[2][2] - H[1][2] * H[2][1]) / det);
  out.var_y = std::min(big_xy, (H[0][0] * H[2][2] - H[0][2] * H[2][0]) / det);
  out.var_theta = std::min(big_theta, (H[0][0] * H[1][1] - H[0][1] * H[1][0]) / det);
  if (!(out.var_x > 0.0) || !(out.var_y > 0.0) || !(out.var_theta > 0.0)) {
    out.var_x = out.var_y = big_xy;
    out.var_theta = big_theta;
  }
}

// `reach_m` < 0: the type's radius and 6 mm, points near the outline only (the
// refinement); else every point within reach_m (fit_cost).
Problem problem_for(std::span<const RefinePoint> points, std::vector<RefineObject>& objects, std::size_t i,
                    std::span<const geom::ConvexPolygon> others, const RefineOptions& opt, double reach_m = -1.0) {
  Problem pr;
  pr.points = points;
  pr.type = objects[i].type;
  pr.opt = &opt;
  const ShapeType& t = *objects[i].type;
  const Vec2 c = objects[i].pose.position();
  const bool band_only = reach_m < 0.0;
  const double reach = band_only ? t.radius_m + 0.006 : reach_m;
  std::vector<Edges> neighbours;
  for (std::size_t j = 0; j < objects.size(); ++j) {
    if (j == i) continue;
    const Edges e = edges_of(*objects[j].type, objects[j].pose);
    if (geom::norm(e.centre - c) > reach + e.radius) continue;
    neighbours.push_back(e);
    pr.blockers.push_back(objects[j].type->footprint.transformed(objects[j].pose));
  }
  for (const geom::ConvexPolygon& o : others) {
    if (geom::distance(o.vertices(), c) <= reach) pr.blockers.push_back(o);
  }
  const Edges self = edges_of(t, objects[i].pose);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const RefinePoint& p = points[k];
    if (std::abs(p.x - c.x) > reach || std::abs(p.y - c.y) > reach) continue;
    // points deep inside or far outside weigh nothing for moves of a few millimetres
    const double s0 = signed_distance(self, p.x, p.y);
    if (band_only && (s0 > 0.005 || s0 < -0.005)) continue;
    std::uint8_t role = 0;
    if (p.kind == PointKind::edge) {
      role = 2;
    } else if (p.kind == PointKind::object) {
      if (p.h > t.height_m + opt.height_tolerance_m) {
        role = 3;
      } else if (p.h >= t.height_m - opt.height_tolerance_m) {
        role = 1;
        // a top point another footprint covers (within 1 mm) is that one's
        for (const Edges& e : neighbours) {
          if (signed_distance(e, p.x, p.y) > -0.001) {
            role = 4;
            break;
          }
        }
      } else {
        role = 2;
      }
    }
    pr.near.push_back(static_cast<std::uint32_t>(k));
    pr.role.push_back(role);
  }
  return pr;
}

}  // namespace

double fit_cost(std::span<const RefinePoint> points, const ShapeType& type, const geom::Pose2& pose,
                std::span<const geom::ConvexPolygon> others, double reach_m, const RefineOptions& options) {
  std::vector<RefineObject> one{{&type, pose}};
  const Problem pr = problem_for(points, one, 0, others, options, reach_m);
  return pr.cost(pose);
}

void refine_poses(std::span<const RefinePoint> points, std::vector<RefineObject>& objects,
                  std::span<const geom::ConvexPolygon> others, const RefineOptions& options) {
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Problem pr = problem_for(points, objects, i, others, options);
      objects[i].pose = minimise(pr, objects[i].pose, options.iterations);
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Problem pr = problem_for(points, objects, i, others, options);
    curvature(pr, objects[i].pose, objects[i]);
    double ss = 0.0;
    std::size_t n = 0;
    pr.cost(objects[i].pose, &ss, &n);
    objects[i].boundary_rms_m = n > 0 ? std::sqrt(ss / static_cast<double>(n)) : 0.0;
    // the measured top: median height of the top points inside
    std::vector<double> hs;
    const Edges e = edges_of(*objects[i].type, objects[i].pose);
    for (std::size_t k = 0; k < pr.near.size(); ++k) {
      const RefinePoint& p = points[pr.near[k]];
      if (p.kind == PointKind::object && signed_distance(e, p.x, p.y) > 0.0015) hs.push_back(p.h);
    }
    if (!hs.empty()) {
      std::nth_element(hs.begin(), hs.begin() + static_cast<std::ptrdiff_t>(hs.size() / 2), hs.end());
      objects[i].measured_height_m = hs[hs.size() / 2];
    }
  }
}

}  // namespace mog::perception::detail
