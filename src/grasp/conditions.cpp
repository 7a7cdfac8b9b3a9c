#include "mog/grasp/conditions.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include "mog/geom/antipodal.hpp"
#include "mog/geom/polygon_ops.hpp"

namespace mog::grasp {

namespace {

using geom::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();

// an axis-aligned box in the grasp frame.
struct Box {
  double s0, s1, t0, t1;
};

// smallest overlap between the projections of `poly` (n points) and `box` over the box
// axes and the polygon's edge normals: the SAT penetration depth.
double penetration(const Vec2* poly, std::size_t n, const Box& box) {
  double smin = kInf, smax = -kInf, tmin = kInf, tmax = -kInf;
  for (std::size_t i = 0; i < n; ++i) {
    smin = std::min(smin, poly[i].x);
    smax = std::max(smax, poly[i].x);
    tmin = std::min(tmin, poly[i].y);
    tmax = std::max(tmax, poly[i].y);
  }
  double depth = std::min(std::min(smax, box.s1) - std::max(smin, box.s0), std::min(tmax, box.t1) - std::max(tmin, box.t0));
  if (depth <= 0.0) return depth;
  const std::array<Vec2, 4> corners{{{box.s0, box.t0}, {box.s1, box.t0}, {box.s1, box.t1}, {box.s0, box.t1}}};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    const Vec2 axis{e.y, -e.x};  // outward normal, unnormalised
    const double len = geom::norm(axis);
    double plo = kInf, phi = -kInf, blo = kInf, bhi = -kInf;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = geom::dot(poly[k], axis);
      plo = std::min(plo, d);
      phi = std::max(phi, d);
    }
    for (const Vec2& c : corners) {
      const double d = geom::dot(c, axis);
      blo = std::min(blo, d);
      bhi = std::max(bhi, d);
    }
    depth = std::min(depth, (std::min(phi, bhi) - std::max(plo, blo)) / len);
    if (depth <= 0.0) return depth;
  }
  return depth;
}

// clips the ring (in, n) to one side of an axis-aligned line; keep where sign*(coord-at)<=0.
std::size_t clip_half(const Vec2* in, std::size_t n, Vec2* out, bool use_s, double at, double sign) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = in[i];
    const Vec2 q = in[(i + 1) % n];
    const double dp = sign * ((use_s ? p.x : p.y) - at);
    const double dq = sign * ((use_s ? q.x : q.y) - at);
    if (dp <= 0.0) out[k++] = p;
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) out[k++] = p + (dp / (dp - dq)) * (q - p);
  }
  return k;
}

// clips a convex ring to the box; returns the vertex count, the result in `a`.
std::size_t clip_to_box(Vec2* a, Vec2* b, std::size_t n, const Box& box) {
  n = clip_half(a, n, b, true, box.s1, 1.0);
  if (n < 3) return 0;
  n = clip_half(b, n, a, true, box.s0, -1.0);
  if (n < 3) return 0;
  n = clip_half(a, n, b, false, box.t1, 1.0);
  if (n < 3) return 0;
  n = clip_half(b, n, a, false, box.t0, -1.0);
  return n < 3 ? 0 : n;
}

}  // namespace

std::string_view to_string(Reason reason) {
  switch (reason) {
    case Reason::admissible: return "admissible";
    case Reason::collision: return "collision";
    case Reason::too_wide: return "too_wide";
    case Reason::area: return "area";
    case Reason::diameter: return "diameter";
  }
  return "unknown";
}

GraspEvaluator::GraspEvaluator(const model::Scene& scene, std::vector<std::size_t> group)
    : scene_(&scene), group_(std::move(group)) {
  assert(!group_.empty());
  bodies_.reserve(scene.size());
  for (const model::SceneObject& o : scene.objects()) {
    const std::span<const Vec2> v = o.footprint().vertices();
    const Vec2 c = o.footprint().centroid();
    double r = 0.0;
    for (const Vec2& p : v) r = std::max(r, geom::norm(p - c));
    bodies_.push_back({v, c, r});
  }
  for (const std::size_t i : group_) {
    assert(i < scene.size());
    h_fmin_ += geom::min_final_diameter(scene.object(i).shape().footprint);
  }
}

std::size_t GraspEvaluator::to_grasp_frame(const Body& b, Vec2 c, Vec2 axis, Vec2* out) const {
  const Vec2 across = geom::perp(axis);
  for (std::size_t i = 0; i < b.vertices_W.size(); ++i) {
    const Vec2 d = b.vertices_W[i] - c;
    out[i] = {geom::dot(d, axis), geom::dot(d, across)};
  }
  return b.vertices_W.size();
}

bool GraspEvaluator::jaw_overlaps(const Body& b, Vec2 c, Vec2 axis) const {
  const model::Gripper& gr = scene_->gripper();
  const double ho = 0.5 * gr.opening_m;
  const double hl = 0.5 * gr.plate_length_m;
  const Vec2 d = b.center_W - c;
  const double s = geom::dot(d, axis);
  const double t = geom::dot(d, geom::perp(axis));
  // disc test against the hull of both jaws and S.
  if (std::abs(t) >= hl + b.radius || std::abs(s) >= ho + gr.plate_thickness_m + b.radius) return false;
  if (std::abs(s) + b.radius <= ho) return false;  // entirely between the inner faces
  std::array<Vec2, geom::kMaxPolygonVertices> local;
  const std::size_t n = to_grasp_frame(b, c, axis, local.data());
  const Box left{ho, ho + gr.plate_thickness_m, -hl, hl};
  const Box right{-ho - gr.plate_thickness_m, -ho, -hl, hl};
  return penetration(local.data(), n, left) > kCollisionTolerance ||
         penetration(local.data(), n, right) > kCollisionTolerance;
}

ConditionResult GraspEvaluator::evaluate(const Grasp& g, std::span<double> areas) const {
  assert(areas.empty() || areas.size() == group_.size());
  const model::Gripper& gr = scene_->gripper();
  const Vec2 c{g.x, g.y};
  const Vec2 axis = geom::unit_from_angle(g.theta);
  ConditionResult r;
  for (const Body& b : bodies_) {
    if (jaw_overlaps(b, c, axis)) {
      r.collision = true;
      break;
    }
  }
  const double ho = 0.5 * gr.opening_m;
  const double hl = 0.5 * gr.plate_length_m;
  const Box region{-ho, ho, -hl, hl};
  double s_max = -kInf;  // extent of the union of the o_i along the axis
  double s_min = kInf;
  bool all_reach = true;
  std::array<Vec2, geom::kMaxClipVertices> a;
  std::array<Vec2, geom::kMaxClipVertices> b;
  for (std::size_t k = 0; k < group_.size(); ++k) {
    const Body& body = bodies_[group_[k]];
    double area = 0.0;
    const Vec2 d = body.center_W - c;
    const double s = geom::dot(d, axis);
    const double t = geom::dot(d, geom::perp(axis));
    if (std::abs(s) < ho + body.radius && std::abs(t) < hl + body.radius) {
      std::size_t n = to_grasp_frame(body, c, axis, a.data());
      n = clip_to_box(a.data(), b.data(), n, region);
      area = std::max(0.0, geom::signed_area({a.data(), n}));
      if (area > kAreaTolerance) {
        for (std::size_t i = 0; i < n; ++i) {
          s_max = std::max(s_max, a[i].x);
          s_min = std::min(s_min, a[i].x);
        }
      } else {
        area = 0.0;
      }
    }
    if (!areas.empty()) areas[k] = area;
    r.total_area += area;
    all_reach = all_reach && area > 0.0;
  }
  // eq. 4: h0 = w - (b_l + b_r) with b_l = ho - s_max, b_r = s_min + ho: the o_i lie in
  // S, which spans the jaws' length, so their distance to a jaw is along the axis.
  r.h0 = s_max >= s_min ? s_max - s_min : 0.0;
  r.b_left = s_max >= s_min ? ho - s_max : gr.opening_m;
  r.b_right = s_max >= s_min ? s_min + ho : gr.opening_m;
  r.area_ok = all_reach;
  r.diameter_ok = r.h0 >= h_fmin_;
  if (r.collision) {
    r.reason = Reason::collision;
  } else if (too_wide()) {
    r.reason = Reason::too_wide;
  } else if (!r.area_ok) {
    r.reason = Reason::area;
  } else if (!r.diameter_ok) {
    r.reason = Reason::diameter;
  } else {
    r.reason = Reason::admissible;
  }
  return r;
}

std::vector<std::size_t> GraspEvaluator::colliding_objects(const Grasp& g) const {
  std::vector<std::size_t> out;
  const Vec2 c{g.x, g.y};
  const Vec2 axis = geom::unit_from_angle(g.theta);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (jaw_overlaps(bodies_[i], c, axis)) out.push_back(i);
  }
  return out;
}

}  // namespace mog::grasp
