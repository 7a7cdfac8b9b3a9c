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

// whether fl(overlap / |axis|) > kCollisionTolerance, for overlap > 0 and a non-zero
// axis: decided on squares, without the square root, where they are far enough apart
// for their rounding not to matter (relative errors of a few 1e-16 against a margin of
// 1e-12) and all of them normal numbers; computed as it reads otherwise.
bool beyond_tolerance(double overlap, Vec2 axis) {
  constexpr double kLo = 1e-100;
  constexpr double kHi = 1e100;
  const double len2 = geom::dot(axis, axis);
  if (overlap > kLo && overlap < kHi && len2 > kLo && len2 < kHi) {
    const double o2 = overlap * overlap;
    const double t2 = (kCollisionTolerance * kCollisionTolerance) * len2;
    if (o2 > t2 * (1.0 + 1e-12)) return true;
    if (o2 < t2 * (1.0 - 1e-12)) return false;
  }
  return overlap / geom::norm(axis) > kCollisionTolerance;
}

// whether the SAT penetration depth of `poly` (n points, bounding box `bounds`) into
// `box` exceeds kCollisionTolerance: the smallest overlap of their projections over the
// box axes and the polygon's edge normals, each over the normal's length. Decides as
// min(depth over the axes) > kCollisionTolerance would (an edge of length 0, whose
// quotient is NaN, does not count), stopping at the first axis that fails.
bool penetrates(const Vec2* poly, std::size_t n, const Box& bounds, const Box& box) {
  const double depth = std::min(std::min(bounds.s1, box.s1) - std::max(bounds.s0, box.s0),
                                std::min(bounds.t1, box.t1) - std::max(bounds.t0, box.t0));
  if (!(depth > kCollisionTolerance)) return false;
  const std::array<Vec2, 4> corners{{{box.s0, box.t0}, {box.s1, box.t0}, {box.s1, box.t1}, {box.s0, box.t1}}};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[i + 1 == n ? 0 : i + 1] - poly[i];
    const Vec2 axis{e.y, -e.x};  // outward normal, unnormalised
    if (axis.x == 0.0 && axis.y == 0.0) continue;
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
    const double overlap = std::min(phi, bhi) - std::max(plo, blo);
    if (!(overlap > 0.0) || !beyond_tolerance(overlap, axis)) return false;
  }
  return true;
}

// a convex ring in the grasp frame with its bounding box (s0, s1: of the x coordinates).
struct Ring {
  Vec2* points;
  std::size_t n;
  Box bounds;
};

// clips `ring` to one side of the axis-aligned line coord == at (coord: x when kS, else
// y), keeping where coord <= at (kBelow) or coord >= at; writes into `out` unless the
// whole ring is on the kept side (then the clip would copy it unchanged). Returns the
// vertex count; 0 when fewer than 3 remain.
template <bool kS, bool kBelow>
std::size_t clip_half(Ring& ring, Vec2* out, double at) {
  const double lo = kS ? ring.bounds.s0 : ring.bounds.t0;
  const double hi = kS ? ring.bounds.s1 : ring.bounds.t1;
  if (kBelow ? hi <= at : lo >= at) return ring.n;  // every vertex has d <= 0 below
  if (kBelow ? lo > at : hi < at) return ring.n = 0;  // every vertex has d > 0
  // d: the signed distance to the line, positive on the side cut off.
  const auto dist = [at](Vec2 p) {
    const double d = (kS ? p.x : p.y) - at;
    return kBelow ? d : -d;
  };
  const std::size_t n = ring.n;
  std::size_t k = 0;
  Box b{kInf, -kInf, kInf, -kInf};
  const auto put = [&](Vec2 p) {
    out[k++] = p;
    b = {std::min(b.s0, p.x), std::max(b.s1, p.x), std::min(b.t0, p.y), std::max(b.t1, p.y)};
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = ring.points[i];
    const Vec2 q = ring.points[i + 1 == n ? 0 : i + 1];
    const double dp = dist(p);
    const double dq = dist(q);
    if (dp <= 0.0) put(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) put(p + (dp / (dp - dq)) * (q - p));
  }
  ring.points = out;
  ring.bounds = b;
  return ring.n = k < 3 ? 0 : k;
}

// clips a convex ring to the box, using `spare` (room for the result) as scratch;
// returns the vertex count, the result and its bounding box in `ring`.
std::size_t clip_to_box(Ring& ring, Vec2* spare, const Box& box) {
  Vec2* other[2] = {ring.points, spare};
  const auto free_buffer = [&] { return ring.points == other[0] ? other[1] : other[0]; };
  if (clip_half<true, true>(ring, free_buffer(), box.s1) == 0) return 0;
  if (clip_half<true, false>(ring, free_buffer(), box.s0) == 0) return 0;
  if (clip_half<false, true>(ring, free_buffer(), box.t1) == 0) return 0;
  return clip_half<false, false>(ring, free_buffer(), box.t0);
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

GraspEvaluator::GraspEvaluator(const model::Scene& scene, std::vector<std::size_t> group, ConditionSet conditions)
    : scene_(&scene), group_(std::move(group)), conditions_(conditions) {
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
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (std::find(group_.begin(), group_.end(), i) == group_.end()) others_.push_back(i);
  }
}

namespace {

// the open gripper in the grasp frame: its jaws and the region S between them.
struct Jaws {
  explicit Jaws(const model::Gripper& gr)
      : ho(0.5 * gr.opening_m),
        hl(0.5 * gr.plate_length_m),
        thickness(gr.plate_thickness_m),
        left{ho, ho + gr.plate_thickness_m, -hl, hl},
        right{-ho - gr.plate_thickness_m, -ho, -hl, hl},
        region{-ho, ho, -hl, hl} {}

  // whether a body of radius r whose centre is at (s, t) may overlap a jaw: the disc
  // test against the hull of both jaws and S, and against the free space between them.
  [[nodiscard]] bool may_overlap(double s, double t, double r) const {
    if (std::abs(t) >= hl + r || std::abs(s) >= ho + thickness + r) return false;
    return std::abs(s) + r > ho;  // otherwise entirely between the inner faces
  }
  // whether the body `ring` (grasp frame) overlaps a jaw by more than the tolerance.
  [[nodiscard]] bool overlapped_by(const Ring& ring) const {
    return penetrates(ring.points, ring.n, ring.bounds, left) || penetrates(ring.points, ring.n, ring.bounds, right);
  }

  double ho, hl, thickness;
  Box left, right, region;
};

// the body's vertices in the grasp frame (s along the axis, t across it) into `ring`
// (room for them), with their bounding box.
void to_grasp_frame(std::span<const Vec2> vertices_W, Vec2 c, Vec2 axis, Ring& ring) {
  const Vec2 across = geom::perp(axis);
  Box& bounds = ring.bounds;
  bounds = {kInf, -kInf, kInf, -kInf};
  for (std::size_t i = 0; i < vertices_W.size(); ++i) {
    const Vec2 d = vertices_W[i] - c;
    const Vec2 p{geom::dot(d, axis), geom::dot(d, across)};
    ring.points[i] = p;
    bounds = {std::min(bounds.s0, p.x), std::max(bounds.s1, p.x), std::min(bounds.t0, p.y), std::max(bounds.t1, p.y)};
  }
  ring.n = vertices_W.size();
}

}  // namespace

bool GraspEvaluator::jaw_overlaps(const Body& b, Vec2 c, Vec2 axis) const {
  const Jaws jaws(scene_->gripper());
  const Vec2 d = b.center_W - c;
  if (!jaws.may_overlap(geom::dot(d, axis), geom::dot(d, geom::perp(axis)), b.radius)) return false;
  geom::VertexStorage<geom::kMaxPolygonVertices> local;
  Ring ring{local.data(), 0, {}};
  to_grasp_frame(b.vertices_W, c, axis, ring);
  return jaws.overlapped_by(ring);
}

ConditionResult GraspEvaluator::evaluate(const Grasp& g, std::span<double> areas) const {
  assert(areas.empty() || areas.size() == group_.size());
  const model::Gripper& gr = scene_->gripper();
  const Vec2 c{g.x, g.y};
  const Vec2 axis = geom::unit_from_angle(g.theta);
  const Jaws jaws(gr);
  ConditionResult r;
  double s_max = -kInf;  // extent of the union of the o_i along the axis
  double s_min = kInf;
  bool all_reach = true;
  geom::VertexStorage<geom::kMaxClipVertices> a;  // the object in the grasp frame, then its part in S
  geom::VertexStorage<geom::kMaxClipVertices> b;
  // the group's objects: each put into the grasp frame once, for the collision check
  // (until one collides) and for its part in S.
  for (std::size_t k = 0; k < group_.size(); ++k) {
    const Body& body = bodies_[group_[k]];
    double area = 0.0;
    const Vec2 d = body.center_W - c;
    const double s = geom::dot(d, axis);
    const double t = geom::dot(d, geom::perp(axis));
    const bool check_jaws = !r.collision && jaws.may_overlap(s, t, body.radius);
    const bool in_reach = std::abs(s) < jaws.ho + body.radius && std::abs(t) < jaws.hl + body.radius;
    if (check_jaws || in_reach) {
      Ring ring{a.data(), 0, {}};
      to_grasp_frame(body.vertices_W, c, axis, ring);
      r.collision = r.collision || (check_jaws && jaws.overlapped_by(ring));
      if (in_reach && clip_to_box(ring, b.data(), jaws.region) > 0) {
        area = std::max(0.0, geom::signed_area({ring.points, ring.n}));
        if (area > kAreaTolerance) {
          s_max = std::max(s_max, ring.bounds.s1);
          s_min = std::min(s_min, ring.bounds.s0);
        } else {
          area = 0.0;
        }
      }
    }
    if (!areas.empty()) areas[k] = area;
    r.total_area += area;
    all_reach = all_reach && area > 0.0;
  }
  // the other objects of the scene: the collision check only.
  for (std::size_t i = 0; i < others_.size() && !r.collision; ++i) r.collision = jaw_overlaps(bodies_[others_[i]], c, axis);
  const double ho = jaws.ho;
  // eq. 4: h0 = w - (b_l + b_r) with b_l = ho - s_max, b_r = s_min + ho: the o_i lie in
  // S, which spans the jaws' length, so their distance to a jaw is along the axis.
  r.h0 = s_max >= s_min ? s_max - s_min : 0.0;
  r.b_left = s_max >= s_min ? ho - s_max : gr.opening_m;
  r.b_right = s_max >= s_min ? s_min + ho : gr.opening_m;
  r.area_ok = all_reach;
  r.diameter_ok = r.h0 >= h_fmin_;
  const bool diameter_decides = conditions_ == ConditionSet::frictionless;
  if (r.collision) {
    r.reason = Reason::collision;
  } else if (diameter_decides && too_wide()) {
    r.reason = Reason::too_wide;
  } else if (!r.area_ok) {
    r.reason = Reason::area;
  } else if (diameter_decides && !r.diameter_ok) {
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
