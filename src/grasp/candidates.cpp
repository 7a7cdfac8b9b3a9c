#include "mog/grasp/candidates.hpp"

#include <limits>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "mog/geom/polygon_ops.hpp"
#include "mog/model/rng.hpp"

namespace mog::grasp {

std::string_view to_string(PositionScheme scheme) {
  switch (scheme) {
    case PositionScheme::grid: return "grid";
    case PositionScheme::random: return "random";
  }
  return "unknown";
}

namespace {

std::vector<geom::Vec2> group_vertices(const GraspEvaluator& ev) {
  std::vector<geom::Vec2> pts;
  for (const std::size_t i : ev.group()) {
    const auto v = ev.scene().object(i).footprint().vertices();
    pts.insert(pts.end(), v.begin(), v.end());
  }
  return pts;
}

}  // namespace

std::vector<geom::Vec2> position_samples(const GraspEvaluator& ev, const CandidateOptions& options) {
  const std::vector<geom::Vec2> pts = group_vertices(ev);
  const std::vector<geom::Vec2> hull = geom::convex_hull(pts);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -std::numeric_limits<double>::infinity(), ymin = std::numeric_limits<double>::infinity(), ymax = -std::numeric_limits<double>::infinity();
  for (const geom::Vec2& p : pts) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  std::vector<geom::Vec2> samples;
  const std::size_t n = options.num_positions;
  if (n == 0) return samples;
  if (options.scheme == PositionScheme::grid) {
    // 7 : 10 like the paper's 7 x 10 grid, the 10 along the longer side.
    const auto n_long = static_cast<std::size_t>(std::max(1.0, std::round(std::sqrt(static_cast<double>(n) * 10.0 / 7.0))));
    const std::size_t n_short = std::max<std::size_t>(1, n / n_long);
    const bool x_long = (xmax - xmin) >= (ymax - ymin);
    const std::size_t nx = x_long ? n_long : n_short;
    const std::size_t ny = x_long ? n_short : n_long;
    const double dx = (xmax - xmin) / static_cast<double>(nx);
    const double dy = (ymax - ymin) / static_cast<double>(ny);
    for (std::size_t i = 0; i < nx; ++i) {
      for (std::size_t j = 0; j < ny; ++j) {
        const geom::Vec2 p{xmin + (static_cast<double>(i) + 0.5) * dx, ymin + (static_cast<double>(j) + 0.5) * dy};
        if (geom::contains(hull, p)) samples.push_back(p);
      }
    }
    return samples;
  }
  model::Rng rng(options.seed);
  // rejection sampling from the box; a hull is at least a small fraction of its box
  // except for slivers, for which the attempt budget bounds the work.
  const std::size_t budget = 1000 * n + 1000;
  for (std::size_t attempt = 0; attempt < budget && samples.size() < n; ++attempt) {
    const geom::Vec2 p{rng.uniform(xmin, xmax), rng.uniform(ymin, ymax)};
    if (geom::contains(hull, p)) samples.push_back(p);
  }
  return samples;
}

void rank_by_total_area(std::span<Candidate> candidates) {
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.conditions.total_area != b.conditions.total_area) return a.conditions.total_area > b.conditions.total_area;
    return a.index < b.index;
  });
}

std::vector<double> candidate_orientations(const GraspEvaluator& ev, const CandidateOptions& options) {
  std::vector<double> thetas;
  thetas.reserve(options.num_orientations + ev.group().size());
  for (std::size_t k = 0; k < options.num_orientations; ++k) {
    thetas.push_back(std::numbers::pi * static_cast<double>(k) / static_cast<double>(options.num_orientations));
  }
  if (!options.object_orientations) return thetas;
  const auto apart = [](double a, double b) {
    const double d = std::fmod(std::abs(a - b), std::numbers::pi);
    return std::min(d, std::numbers::pi - d) >= kSameOrientationRad;
  };
  const auto add = [&](double theta) {
    if (std::all_of(thetas.begin(), thetas.end(), [&](double t) { return apart(t, theta); })) thetas.push_back(theta);
  };
  for (const std::size_t i : ev.group()) add(geom::narrowest_direction(ev.scene().object(i).footprint().vertices()));
  // the line of the group: through its two centres farthest apart.
  double longest = 0.0;
  geom::Vec2 line{};
  for (const std::size_t i : ev.group()) {
    for (const std::size_t j : ev.group()) {
      const geom::Vec2 d = ev.scene().object(j).footprint().centroid() - ev.scene().object(i).footprint().centroid();
      if (i < j && geom::norm(d) > longest) {
        longest = geom::norm(d);
        line = d;
      }
    }
  }
  if (longest > 0.0) add(std::fmod(std::atan2(line.y, line.x) + std::numbers::pi, std::numbers::pi));
  return thetas;
}

CandidateSet generate_candidates(const GraspEvaluator& ev, const CandidateOptions& options) {
  assert(options.num_positions <= kMaxPositions && options.num_orientations <= kMaxOrientations);
  CandidateSet set;
  set.group_size = ev.group().size();
  set.h_fmin = ev.h_fmin();
  const std::vector<geom::Vec2> positions = position_samples(ev, options);
  set.positions = positions.size();
  const std::vector<double> thetas = candidate_orientations(ev, options);
  const std::size_t total = positions.size() * thetas.size();
  set.area_table.assign(total * set.group_size, 0.0);
  set.ranked.reserve(total);
  set.colliding.reserve(total);
  std::uint32_t index = 0;
  for (const geom::Vec2& p : positions) {
    for (const double theta : thetas) {
      Candidate c;
      c.grasp = {p.x, p.y, theta};
      c.index = index;
      c.conditions = ev.evaluate(c.grasp, {set.area_table.data() + static_cast<std::size_t>(index) * set.group_size,
                                           set.group_size});
      (c.conditions.collision ? set.colliding : set.ranked).push_back(c);
      ++index;
    }
  }
  rank_by_total_area(set.ranked);
  return set;
}

}  // namespace mog::grasp
