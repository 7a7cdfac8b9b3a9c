#include "mog/grasp/landing_risk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mog/geom/gaussian_mass.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/grasp/conditions.hpp"

namespace mog::grasp {

namespace {

using geom::Vec2;

// Gauss-Hermite rule of the standard normal (weight exp(-x^2 / 2) / sqrt(2 pi)): the
// roots of the probabilists' Hermite polynomial He_9 and n! / (n^2 He_8(x)^2).
constexpr std::array<double, kRotationNodes> kNodes{-4.5127458633997826, -3.2054290028564698, -2.0768479786778302,
                                                    -1.0232556637891326, 0.0,                 1.0232556637891326,
                                                    2.0768479786778302,  3.2054290028564703,  4.5127458633997826};
constexpr std::array<double, kRotationNodes> kWeights{
    2.2345844007746569e-05, 0.0027891413212317723, 0.049916406765217851, 0.24409750289493937, 0.40634920634920635,
    0.24409750289493937,    0.049916406765217851,  0.0027891413212317645, 2.2345844007746569e-05};

// Beyond this many sigmas of translation an object cannot reach a jaw with a
// probability above exp(-7.5^2 / 2) = 6.6e-13 (the radial tail of the 2D normal), and
// a translation must cross a half-plane this far away with a probability below
// Q(7.5) = 3.2e-14.
constexpr double kReachSigmas = 7.5;

// distance from p to the axis-aligned box [s0, s1] x [t0, t1] (0 inside).
double box_distance(Vec2 p, double s0, double s1, double t0, double t1) {
  const double ds = std::max({s0 - p.x, 0.0, p.x - s1});
  const double dt = std::max({t0 - p.y, 0.0, p.y - t1});
  return std::sqrt(ds * ds + dt * dt);
}

// The smallest signed distance (m) of the origin inside the convex ring's edge lines:
// the penetration depth when > 0 (the ring is a Minkowski sum, whose inner distance is
// how deep the objects overlap); when < 0 the origin lies outside, at least that far
// from the ring.
double inner_distance(std::span<const Vec2> ring) {
  const std::size_t n = ring.size();
  double inner = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = ring[(i + 1) % n] - ring[i];
    const double len = std::sqrt(geom::norm_squared(e));
    if (len == 0.0) continue;
    inner = std::min(inner, geom::cross(e, -ring[i]) / len);
  }
  return n < 3 ? -std::numeric_limits<double>::infinity() : inner;
}

}  // namespace

model::PoseSigma object_pose_sigma(const model::SceneObject& o, const std::optional<model::PoseSigma>& scene_wide) {
  if (o.pose_sigma()) return *o.pose_sigma();
  return scene_wide.value_or(model::PoseSigma{});
}

bool has_pose_uncertainty(const model::Scene& scene, const std::optional<model::PoseSigma>& scene_wide) {
  return std::any_of(scene.objects().begin(), scene.objects().end(),
                     [&](const model::SceneObject& o) { return !object_pose_sigma(o, scene_wide).exact(); });
}

LandingRisk::LandingRisk(const model::Scene& scene, const std::optional<model::PoseSigma>& scene_wide)
    : scene_(&scene) {
  bodies_.reserve(scene.size());
  for (const model::SceneObject& o : scene.objects()) {
    Body b;
    b.centroid_W = o.footprint().centroid();
    b.sigma = object_pose_sigma(o, scene_wide);
    const std::span<const Vec2> v = o.footprint().vertices();
    b.vertices = v.size();
    for (const Vec2& p : v) b.radius_m = std::max(b.radius_m, geom::norm(p - b.centroid_W));
    if (b.sigma.theta_rad > 0.0) {
      b.nodes = kRotationNodes;
      b.weights = kWeights;
    } else {
      b.nodes = 1;
      b.weights[0] = 1.0;
    }
    b.offsets_W.reserve(b.nodes * b.vertices);
    for (std::size_t k = 0; k < b.nodes; ++k) {
      const double angle = b.nodes == 1 ? 0.0 : b.sigma.theta_rad * kNodes[k];
      const Vec2 c = geom::unit_from_angle(angle);
      for (const Vec2& p : v) {
        const Vec2 d = p - b.centroid_W;
        b.offsets_W.push_back({c.x * d.x - c.y * d.y, c.y * d.x + c.x * d.y});
      }
    }
    bodies_.push_back(std::move(b));
  }
}

double LandingRisk::body_probability(const Body& b, Vec2 center, Vec2 axis, Jaw jaw) const {
  const model::Gripper& gr = scene_->gripper();
  const double ho = 0.5 * gr.opening_m;
  const double hl = 0.5 * gr.plate_length_m;
  // the jaw as a box of the grasp frame (s along the closing axis, t across it).
  const double s0 = jaw == Jaw::left ? ho : -ho - gr.plate_thickness_m;
  const double s1 = jaw == Jaw::left ? ho + gr.plate_thickness_m : -ho;
  const Vec2 across = geom::perp(axis);
  const Vec2 d = b.centroid_W - center;
  const Vec2 c{geom::dot(d, axis), geom::dot(d, across)};
  // rotation about the centroid keeps the footprint in its disc, so only a translation
  // of at least `gap` can bring the object under the jaw.
  const double gap = box_distance(c, s0, s1, -hl, hl) - b.radius_m;
  if (gap >= kReachSigmas * b.sigma.xy_m) return 0.0;
  const std::array<Vec2, 4> box{{{s0, -hl}, {s1, -hl}, {s1, hl}, {s0, hl}}};
  std::array<Vec2, geom::kMaxPolygonVertices> negated;
  geom::ClipBuffer sum;
  double p = 0.0;
  for (std::size_t k = 0; k < b.nodes; ++k) {
    // the footprint at this rotation, negated: the object moved by t lands on the jaw
    // when t lies in the Minkowski sum of the jaw and the negated footprint.
    for (std::size_t i = 0; i < b.vertices; ++i) {
      const Vec2 o = b.offsets_W[k * b.vertices + i];
      negated[i] = {-(c.x + geom::dot(o, axis)), -(c.y + geom::dot(o, across))};
    }
    geom::minkowski_sum(box, {negated.data(), b.vertices}, sum);
    const double inner = inner_distance(sum.ring());
    double mass = 0.0;
    if (b.sigma.xy_m == 0.0) {
      mass = inner > kCollisionTolerance ? 1.0 : 0.0;
    } else if (inner > -kReachSigmas * b.sigma.xy_m) {  // else out of reach at this rotation
      mass = geom::gaussian_mass(sum.ring(), Vec2{}, b.sigma.xy_m);
    }
    p += b.weights[k] * mass;
  }
  return std::clamp(p, 0.0, 1.0);
}

double LandingRisk::probability(const Grasp& g, std::size_t i, Jaw jaw) const {
  return body_probability(bodies_[i], {g.x, g.y}, geom::unit_from_angle(g.theta), jaw);
}

double LandingRisk::risk(const Grasp& g) const {
  const Vec2 center{g.x, g.y};
  const Vec2 axis = geom::unit_from_angle(g.theta);
  double none = 1.0;  // no object lands
  for (const Body& b : bodies_) {
    const double either =
        std::min(1.0, body_probability(b, center, axis, Jaw::left) + body_probability(b, center, axis, Jaw::right));
    none *= 1.0 - either;
  }
  return std::clamp(1.0 - none, 0.0, 1.0);
}

std::vector<ObjectLanding> LandingRisk::by_object(const Grasp& g) const {
  const Vec2 center{g.x, g.y};
  const Vec2 axis = geom::unit_from_angle(g.theta);
  std::vector<ObjectLanding> out;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    ObjectLanding l{i, body_probability(bodies_[i], center, axis, Jaw::left),
                    body_probability(bodies_[i], center, axis, Jaw::right), 0.0};
    l.either = std::min(1.0, l.left + l.right);
    if (l.either > 0.0) out.push_back(l);
  }
  return out;
}

void set_landing_risks(const LandingRisk& risk, CandidateSet& set, bool admissible_only, bool colliding) {
  for (Candidate& c : set.ranked) {
    if (!admissible_only || c.conditions.reason == Reason::admissible) c.landing_risk = risk.risk(c.grasp);
  }
  if (colliding) {
    for (Candidate& c : set.colliding) c.landing_risk = risk.risk(c.grasp);
  }
}

}  // namespace mog::grasp
