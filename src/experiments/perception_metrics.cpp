#include "mog/experiments/perception_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "mog/geom/polygon_ops.hpp"

namespace mog::experiments {

namespace {


geom::Vec2 rotated(geom::Vec2 p, geom::Vec2 c, double a) {
  const geom::Vec2 d = p - c;
  return {c.x + std::cos(a) * d.x - std::sin(a) * d.y, c.y + std::sin(a) * d.x + std::cos(a) * d.y};
}

double max_vertex_distance(std::span<const geom::Vec2> from, std::span<const geom::Vec2> to) {
  double h = 0.0;
  for (const geom::Vec2& p : from) h = std::max(h, geom::distance(to, p));
  return h;
}

}  // namespace

int rotational_symmetry(const geom::ConvexPolygon& footprint, double tolerance_m) {
  const geom::Vec2 c = footprint.centroid();
  const auto v = footprint.vertices();
  for (int k = static_cast<int>(v.size()); k >= 2; --k) {
    std::vector<geom::Vec2> r;
    r.reserve(v.size());
    for (const geom::Vec2& p : v) r.push_back(rotated(p, c, 2.0 * std::numbers::pi / k));
    if (max_vertex_distance(r, v) <= tolerance_m && max_vertex_distance(v, r) <= tolerance_m) return k;
  }
  return 1;
}

double hausdorff_distance(const geom::ConvexPolygon& a, const geom::ConvexPolygon& b) {
  return std::max(max_vertex_distance(a.vertices(), b.vertices()), max_vertex_distance(b.vertices(), a.vertices()));
}

SceneMatch match_scenes(const model::Scene& truth, const model::Scene& observed, double match_radius_m) {
  SceneMatch out;
  out.objects.resize(truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) out.objects[i].truth = i;
  std::vector<bool> used(observed.size(), false);
  const auto centroid_distance = [&](std::size_t t, std::size_t e) {
    return geom::norm(truth.object(t).footprint().centroid() - observed.object(e).footprint().centroid());
  };
  // 1. the same type, nearest first
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    for (std::size_t e = 0; e < observed.size(); ++e) {
      if (!model::same_type(truth.object(t).shape(), observed.object(e).shape())) continue;
      const double d = centroid_distance(t, e);
      if (d <= match_radius_m) pairs.emplace_back(d, t, e);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, t, e] : pairs) {
    if (out.objects[t].estimate || used[e]) continue;
    out.objects[t].estimate = e;
    out.objects[t].identified = true;
    used[e] = true;
  }
  // 2. any type, by overlap or a near centroid
  pairs.clear();
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (out.objects[t].estimate) continue;
    for (std::size_t e = 0; e < observed.size(); ++e) {
      if (used[e]) continue;
      const double d = centroid_distance(t, e);
      const bool overlapping = geom::intersection_area(truth.object(t).footprint().vertices(),
                                                       observed.object(e).footprint().vertices()) > 0.0;
      if (overlapping || d <= 0.5 * match_radius_m) pairs.emplace_back(d, t, e);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, t, e] : pairs) {
    if (out.objects[t].estimate || used[e]) continue;
    out.objects[t].estimate = e;
    used[e] = true;
  }
  for (ObjectMatch& m : out.objects) {
    if (!m.estimate) continue;
    const model::SceneObject& t = truth.object(m.truth);
    const model::SceneObject& e = observed.object(*m.estimate);
    const geom::Vec2 d = e.footprint().centroid() - t.footprint().centroid();
    m.dx_m = d.x;
    m.dy_m = d.y;
    m.centroid_error_m = geom::norm(d);
    m.hausdorff_m = hausdorff_distance(t.footprint(), e.footprint());
    m.sigma = e.pose_sigma();
    if (m.identified) {
      const double period = 2.0 * std::numbers::pi / rotational_symmetry(t.shape().footprint);
      double y = std::remainder(e.pose().theta - t.pose().theta, period);
      if (y <= -0.5 * period) y += period;
      m.yaw_error_rad = y;
    }
  }
  for (std::size_t e = 0; e < observed.size(); ++e) {
    if (!used[e]) out.spurious.push_back(e);
  }
  return out;
}

}  // namespace mog::experiments
