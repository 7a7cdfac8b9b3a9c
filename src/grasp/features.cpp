#include "mog/grasp/features.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "mog/geom/antipodal.hpp"
#include "mog/geom/polygon_ops.hpp"

namespace mog::grasp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// the angle between two lines (directions mod pi), in [0, pi/2].
double line_angle(double a, double b) {
  const double d = std::abs(std::remainder(a - b, std::numbers::pi));
  return std::min(d, std::numbers::pi - d);
}

}  // namespace

FeatureExtractor::FeatureExtractor(const GraspEvaluator& evaluator) : ev_(&evaluator) {
  for (const std::size_t i : evaluator.group()) {
    const model::SceneObject& o = evaluator.scene().object(i);
    areas_.push_back(o.footprint().area());
    centroids_.push_back(o.footprint().centroid());
    std::vector<double> angles;
    for (const geom::AntipodalConfig& c : geom::antipodal_configurations(o.shape().footprint)) {
      angles.push_back(o.pose().theta + std::atan2(c.normal.y, c.normal.x));
    }
    stable_angles_.push_back(std::move(angles));
  }
}

CandidateFeatures FeatureExtractor::features(const CandidateSet& set, const Candidate& c) const {
  return features(c.grasp, c.conditions, set.areas(c));
}

void FeatureExtractor::features(const CandidateSet& set, std::span<const Candidate* const> candidates,
                                std::span<CandidateFeatures> out) const {
  assert(out.size() == candidates.size());
  // what depends on the orientation alone, once for each: candidates share a few (N_theta).
  std::vector<Orientation> seen;
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const Candidate& c = *candidates[j];
    auto known = std::find_if(seen.begin(), seen.end(), [&](const Orientation& o) { return o.theta == c.grasp.theta; });
    if (known == seen.end()) known = seen.insert(seen.end(), orientation(c.grasp.theta));
    out[j] = features(c.grasp, c.conditions, set.areas(c), *known);
  }
}

CandidateFeatures FeatureExtractor::features(const Grasp& grasp, const ConditionResult& r,
                                             std::span<const double> areas) const {
  return features(grasp, r, areas, orientation(grasp.theta));
}

FeatureExtractor::Orientation FeatureExtractor::orientation(double theta) const {
  return {theta, geom::unit_from_angle(theta), turn_max(theta)};
}

double FeatureExtractor::turn_max(double theta) const {
  double turn_max = 0.0;
  for (const std::vector<double>& angles : stable_angles_) {
    double turn = std::numbers::pi / 2.0;
    for (const double a : angles) turn = std::min(turn, line_angle(a, theta));
    turn_max = std::max(turn_max, turn);
  }
  return turn_max;
}

CandidateFeatures FeatureExtractor::features(const Grasp& grasp, const ConditionResult& r,
                                             std::span<const double> areas, const Orientation& o) const {
  const model::Scene& scene = ev_->scene();
  const model::Gripper& gr = scene.gripper();
  // S and the grasp frame as grasp_geometry() makes them (its jaws are not needed here).
  struct {
    geom::Vec2 center, axis, across;
    Quad region;
  } g;
  g.center = {grasp.x, grasp.y};
  g.axis = o.axis;
  g.across = geom::perp(g.axis);
  g.region = oriented_rectangle(g.center, g.axis, 0.5 * gr.opening_m, 0.5 * gr.plate_length_m);
  const std::span<const std::size_t> group = ev_->group();
  double min_share = kInf, min_area = kInf, centroid_margin = kInf, across_min = kInf, along_min = kInf;
  geom::ClipBuffer o_i;
  for (std::size_t k = 0; k < group.size(); ++k) {
    const geom::ConvexPolygon& fp = scene.object(group[k]).footprint();
    min_share = std::min(min_share, areas[k] / areas_[k]);
    min_area = std::min(min_area, areas[k]);
    centroid_margin = std::min(centroid_margin, 0.5 * gr.plate_length_m - std::abs(geom::dot(centroids_[k] - g.center, g.across)));
    // extents of o_i across and along the axis, and of the whole object along it.
    geom::intersect_convex(fp.vertices(), ring(g.region), o_i);
    double t_lo = kInf, t_hi = -kInf, s_lo = kInf, s_hi = -kInf, whole_lo = kInf, whole_hi = -kInf;
    for (const geom::Vec2& p : o_i.ring()) {
      t_lo = std::min(t_lo, geom::dot(p - g.center, g.across));
      t_hi = std::max(t_hi, geom::dot(p - g.center, g.across));
      s_lo = std::min(s_lo, geom::dot(p - g.center, g.axis));
      s_hi = std::max(s_hi, geom::dot(p - g.center, g.axis));
    }
    for (const geom::Vec2& p : fp.vertices()) {
      whole_lo = std::min(whole_lo, geom::dot(p - g.center, g.axis));
      whole_hi = std::max(whole_hi, geom::dot(p - g.center, g.axis));
    }
    const bool in_s = o_i.count >= 3;
    across_min = std::min(across_min, in_s ? (t_hi - t_lo) / gr.plate_length_m : 0.0);
    along_min = std::min(along_min, in_s ? (s_hi - s_lo) / (whole_hi - whole_lo) : 0.0);
  }
  const double h_fmin = ev_->h_fmin();
  const double slack = gr.opening_m - h_fmin;
  const double margin = r.h0 - h_fmin;
  return {r.total_area,
          min_share,
          min_area,
          margin,
          slack,
          slack > 0.0 ? margin / slack : 0.0,
          centroid_margin,
          across_min,
          along_min,
          static_cast<double>(group.size()),
          h_fmin,
          std::min(r.b_left, r.b_right),
          std::max(r.b_left, r.b_right),
          o.turn_max};
}

}  // namespace mog::grasp
