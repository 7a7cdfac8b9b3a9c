#include "mog/geom/polygon_ops.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace mog::geom {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a ring of fewer than 3 points has no interior: treated as the empty set.
bool is_empty_ring(std::span<const Vec2> ring) { return ring.size() < 3; }

struct Interval {
  double lo;
  double hi;
};

Interval project(std::span<const Vec2> ring, Vec2 axis) {
  Interval r{kInf, -kInf};
  for (const Vec2& p : ring) {
    const double d = dot(p, axis);
    r.lo = std::min(r.lo, d);
    r.hi = std::max(r.hi, d);
  }
  return r;
}

// calls f(axis, projection of a, projection of b) for the unit outward normal of each
// edge of `edges_of`.
template <typename F>
void for_each_edge_normal(std::span<const Vec2> edges_of, std::span<const Vec2> a, std::span<const Vec2> b, F&& f) {
  const std::size_t n = edges_of.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = edges_of[(i + 1) % n] - edges_of[i];
    const double len = norm(e);
    if (len <= 0.0) continue;
    const Vec2 axis{e.y / len, -e.x / len};
    f(axis, project(a, axis), project(b, axis));
  }
}

// smallest overlap of projections on the unit normals of `edges_of`'s edges.
double min_overlap_on_normals(std::span<const Vec2> edges_of, std::span<const Vec2> a,
                              std::span<const Vec2> b) {
  double best = kInf;
  for_each_edge_normal(edges_of, a, b, [&](Vec2, Interval pa, Interval pb) {
    best = std::min(best, std::min(pa.hi, pb.hi) - std::max(pa.lo, pb.lo));
  });
  return best;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = norm_squared(ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

// drops corners within kConvexityTolerance of the line through their neighbours.
void remove_collinear(std::vector<Vec2>& ring) {
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const Vec2 prev = ring[(i + ring.size() - 1) % ring.size()];
      const Vec2 next = ring[(i + 1) % ring.size()];
      const double base = norm(next - prev);
      const double off = base > 0.0 ? cross(next - prev, ring[i] - prev) / base : 0.0;
      if (std::abs(off) <= kConvexityTolerance) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
}

}  // namespace

double signed_area(std::span<const Vec2> ring) {
  if (is_empty_ring(ring)) return 0.0;
  // relative to the first vertex: exact for translated copies, better rounding.
  const Vec2 o = ring[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    twice += cross(ring[i] - o, ring[i + 1] - o);
  }
  return 0.5 * twice;
}

Vec2 centroid(std::span<const Vec2> ring) {
  if (ring.empty()) return {};
  const Vec2 o = ring[0];
  double twice_area = 0.0;
  Vec2 acc{};
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    const Vec2 a = ring[i] - o;
    const Vec2 b = ring[i + 1] - o;
    const double c = cross(a, b);
    twice_area += c;
    acc += c * (a + b);
  }
  if (std::abs(twice_area) <= 0.0) {
    Vec2 mean{};
    for (const Vec2& p : ring) mean += p;
    return (1.0 / static_cast<double>(ring.size())) * mean;
  }
  return o + (1.0 / (3.0 * twice_area)) * acc;
}

std::vector<Vec2> convex_hull(std::span<const Vec2> points) {
  std::vector<Vec2> p(points.begin(), points.end());
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(),
                      [](Vec2 a, Vec2 b) { return norm(a - b) <= kLengthTolerance; }),
          p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  // lower chain, then upper chain; pops collinear points (cross <= 0).
  for (const Vec2& q : p) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], q - hull[k - 2]) <= 0.0) --k;
    hull[k++] = q;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = p.size() - 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  remove_collinear(hull);
  return hull;
}

bool contains(std::span<const Vec2> ring, Vec2 p) {
  if (is_empty_ring(ring)) return false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i];
    const Vec2 e = ring[(i + 1) % n] - a;
    if (cross(e, p - a) < -kLengthTolerance * norm(e)) return false;
  }
  return true;
}

double penetration_depth(std::span<const Vec2> a, std::span<const Vec2> b) {
  if (is_empty_ring(a) || is_empty_ring(b)) return -kInf;
  return std::min(min_overlap_on_normals(a, a, b), min_overlap_on_normals(b, a, b));
}

bool intersects(std::span<const Vec2> a, std::span<const Vec2> b) {
  return penetration_depth(a, b) >= -kLengthTolerance;
}

bool overlaps(std::span<const Vec2> a, std::span<const Vec2> b, double tolerance_m) {
  return penetration_depth(a, b) > tolerance_m;
}

MinimumTranslation minimum_translation(std::span<const Vec2> a, std::span<const Vec2> b) {
  assert(!is_empty_ring(a) && !is_empty_ring(b));
  MinimumTranslation best{kInf, {}};
  // b moved along +axis clears a after pa.hi - pb.lo, along -axis after pb.hi - pa.lo.
  const auto consider = [&](Vec2 axis, Interval pa, Interval pb) {
    if (pa.hi - pb.lo < best.depth_m) best = {pa.hi - pb.lo, axis};
    if (pb.hi - pa.lo < best.depth_m) best = {pb.hi - pa.lo, -axis};
  };
  for_each_edge_normal(a, a, b, consider);
  for_each_edge_normal(b, a, b, consider);
  return best;
}

double distance(std::span<const Vec2> a, std::span<const Vec2> b) {
  if (is_empty_ring(a) || is_empty_ring(b)) return kInf;
  if (intersects(a, b)) return 0.0;
  // disjoint convex sets: the closest pair involves a vertex of one and an edge of the other.
  double best = kInf;
  for (int pass = 0; pass < 2; ++pass) {
    const std::span<const Vec2> v = pass == 0 ? a : b;
    const std::span<const Vec2> e = pass == 0 ? b : a;
    for (const Vec2& p : v) {
      for (std::size_t i = 0; i < e.size(); ++i) {
        best = std::min(best, point_segment_distance(p, e[i], e[(i + 1) % e.size()]));
      }
    }
  }
  return best;
}

double distance(std::span<const Vec2> ring, Vec2 p) {
  if (is_empty_ring(ring)) return kInf;
  if (contains(ring, p)) return 0.0;
  double best = kInf;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    best = std::min(best, point_segment_distance(p, ring[i], ring[(i + 1) % ring.size()]));
  }
  return best;
}

void intersect_convex(std::span<const Vec2> subject, std::span<const Vec2> clip, ClipBuffer& out) {
  out.count = 0;
  if (is_empty_ring(subject) || is_empty_ring(clip)) return;
  assert(subject.size() + clip.size() <= kMaxClipVertices);
  VertexStorage<kMaxClipVertices> scratch;
  std::array<double, kMaxClipVertices> side;  // of each vertex: cross(e, p - c0)
  // ping-pong between `out` and `scratch`; an edge that keeps every vertex leaves the
  // ring where it is.
  Vec2* src = scratch.data();
  Vec2* dst = out.points.data();
  std::size_t n = subject.size();
  const std::size_t m = clip.size();
  std::copy(subject.begin(), subject.end(), src);
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 c0 = clip[j];
    const Vec2 e = clip[j + 1 == m ? 0 : j + 1] - c0;
    std::size_t outside = 0;  // vertices not on the inner side (NaN included), counted without branches
    for (std::size_t i = 0; i < n; ++i) {
      side[i] = cross(e, src[i] - c0);
      outside += side[i] >= 0.0 ? 0u : 1u;
    }
    if (outside == 0) continue;  // every vertex kept, no edge crossing: the ring unchanged
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t next = i + 1 == n ? 0 : i + 1;
      const double dp = side[i];
      const double dq = side[next];
      if (dp >= 0.0) dst[k++] = src[i];
      // strict signs: a vertex on the line is kept once, never duplicated.
      if ((dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0)) {
        const double t = dp / (dp - dq);
        dst[k++] = src[i] + t * (src[next] - src[i]);
      }
    }
    n = k;
    std::swap(src, dst);
    if (n < 3) {
      n = 0;
      break;
    }
  }
  if (src != out.points.data()) std::copy(src, src + n, out.points.data());
  out.count = n;
}

void minkowski_sum(std::span<const Vec2> a, std::span<const Vec2> b, ClipBuffer& out) {
  out.count = 0;
  if (is_empty_ring(a) || is_empty_ring(b)) return;
  assert(a.size() + b.size() <= kMaxClipVertices);
  // both rings from their lowest point (then leftmost), edges merged by angle.
  const auto lowest = [](std::span<const Vec2> r) {
    std::size_t k = 0;
    for (std::size_t i = 1; i < r.size(); ++i) {
      if (r[i].y < r[k].y || (r[i].y == r[k].y && r[i].x < r[k].x)) k = i;
    }
    return k;
  };
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  if (n == 0 || m == 0) return;  // is_empty_ring above; stated for the analyser
  const std::size_t ia = lowest(a);
  const std::size_t ib = lowest(b);
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < n || j < m) {
    out.points[out.count++] = a[(ia + i) % n] + b[(ib + j) % m];
    const Vec2 ea = a[(ia + i + 1) % n] - a[(ia + i) % n];
    const Vec2 eb = b[(ib + j + 1) % m] - b[(ib + j) % m];
    const double turn = cross(ea, eb);
    if (j == m || (i < n && turn > 0.0)) {
      ++i;
    } else if (i == n || turn < 0.0) {
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
}

double intersection_area(std::span<const Vec2> a, std::span<const Vec2> b) {
  ClipBuffer buf;
  intersect_convex(a, b, buf);
  return std::max(0.0, signed_area(buf.ring()));
}

std::vector<Vec2> intersection(const ConvexPolygon& a, const ConvexPolygon& b) {
  ClipBuffer buf;
  intersect_convex(a.vertices(), b.vertices(), buf);
  const std::span<const Vec2> r = buf.ring();
  return {r.begin(), r.end()};
}

double width_along(std::span<const Vec2> ring, Vec2 u) {
  if (ring.empty()) return 0.0;
  const Interval iv = project(ring, u);
  return iv.hi - iv.lo;
}

double narrowest_direction(std::span<const Vec2> ring) {
  double best_width = std::numeric_limits<double>::infinity();
  double best = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 e = ring[(i + 1) % ring.size()] - ring[i];
    const double length = norm(e);
    if (length <= 0.0) continue;
    const Vec2 u{-e.y / length, e.x / length};
    const double w = width_along(ring, u);
    double theta = std::atan2(u.y, u.x);
    if (!(theta > 0.0)) theta += std::numbers::pi;  // -0.0 too
    if (theta >= std::numbers::pi) theta -= std::numbers::pi;
    if (w < best_width) {
      best_width = w;
      best = theta;
    }
  }
  return best;
}

}  // namespace mog::geom
