#include "mog/model/observation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"
#include "scene_checks.hpp"

namespace mog::model {

namespace {

using geom::Vec2;

std::string num(double v) { return format_number(v); }

// n . (d_second - d_first) >= rhs, on the translations d (one per object).
struct Constraint {
  std::size_t first;
  std::size_t second;
  Vec2 normal;
  double rhs;
  double lambda = 0.0;  // its multiplier, >= 0
};

// Hildreth's method on min 1/2 sum |d_i|^2 s.t. the constraints: coordinate ascent on
// the dual, d = sum lambda_k a_k. Each row has |a_k|^2 = 2. Converges to the exact
// minimiser; warm-started from the multipliers of the previous round.
void solve(std::vector<Constraint>& cs, std::vector<Vec2>& d) {
  constexpr double kFeasible = 1e-13;  // m: a constraint violated by less is met
  constexpr std::size_t kMaxSweeps = 100000;
  const auto primal = [&] {
    // objects without an active constraint get exactly zero.
    std::fill(d.begin(), d.end(), Vec2{});
    for (const Constraint& c : cs) {
      if (c.lambda == 0.0) continue;
      d[c.first] -= c.lambda * c.normal;
      d[c.second] += c.lambda * c.normal;
    }
  };
  primal();
  for (std::size_t sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double worst = 0.0;
    double largest_step = 0.0;
    for (Constraint& c : cs) {
      const double slack = geom::dot(c.normal, d[c.second] - d[c.first]) - c.rhs;
      worst = std::max(worst, -slack);
      const double step = std::max(-c.lambda, -slack / 2.0);
      c.lambda += step;
      d[c.first] -= step * c.normal;
      d[c.second] += step * c.normal;
      largest_step = std::max(largest_step, std::abs(step));
    }
    // feasible and no multiplier moving: the KKT conditions hold.
    if (worst <= kFeasible && largest_step <= kFeasible) break;
  }
  primal();
}

std::vector<SceneObject> moved(std::span<const SceneObject> objects, std::span<const Vec2> d) {
  std::vector<SceneObject> out;
  out.reserve(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const geom::Pose2& p = objects[i].pose();
    out.push_back(objects[i].with_pose(geom::Pose2{p.x + d[i].x, p.y + d[i].y, p.theta}));
  }
  return out;
}

}  // namespace

double overlap_tolerance_for(const PoseSigma& sigma) {
  const double lever = kToleranceLeverArm * sigma.theta_rad;
  const double spread = std::sqrt(2.0 * sigma.xy_m * sigma.xy_m + 2.0 * lever * lever);
  return std::max(kOverlapTolerance, kToleranceSigmas * spread);
}

double overlap_tolerance_for(const PoseSigma& a, const PoseSigma& b) {
  const double lever2 = kToleranceLeverArm * kToleranceLeverArm;
  const double spread = std::sqrt(a.xy_m * a.xy_m + b.xy_m * b.xy_m +
                                  lever2 * (a.theta_rad * a.theta_rad + b.theta_rad * b.theta_rad));
  return std::max(kOverlapTolerance, kToleranceSigmas * spread);
}

ResolvedObservation resolve_observation(std::vector<SceneObject> objects, Gripper gripper,
                                        const ObservationOptions& options) {
  const bool sane = std::isfinite(options.overlap_tolerance_m) && options.overlap_tolerance_m >= 0.0 &&
                    std::isfinite(options.touch_tolerance_m) && options.touch_tolerance_m >= 0.0 &&
                    std::isfinite(options.clearance_m) && options.clearance_m >= 0.0 &&
                    options.clearance_m <= kMaxLength;
  if (!sane) throw std::invalid_argument("ObservationOptions: tolerances and clearance must be finite and >= 0");
  validate_scene_parts(objects, gripper);
  const std::vector<OverlappingPair> observed = overlapping_pairs(objects, options.touch_tolerance_m);
  for (const OverlappingPair& p : observed) {
    const SceneObject& a = objects[p.first];
    const SceneObject& b = objects[p.second];
    const double tolerance = options.object_sigmas && (a.pose_sigma() || b.pose_sigma())
                                 ? overlap_tolerance_for(a.pose_sigma().value_or(options.pose_sigma),
                                                         b.pose_sigma().value_or(options.pose_sigma))
                                 : options.overlap_tolerance_m;
    if (p.translation.depth_m > tolerance) {
      throw overlap_error(objects, p, ", more than the overlap tolerance of " + num(tolerance) + " m");
    }
  }
  std::vector<ObservedOverlap> overlaps;
  overlaps.reserve(observed.size());
  for (const OverlappingPair& p : observed) overlaps.push_back({p.first, p.second, p.translation.depth_m});
  if (observed.empty()) {
    return {Scene::make(std::move(objects), std::move(gripper)), {}, {}, 0.0, 0};
  }

  std::vector<Vec2> d(objects.size());
  std::vector<Constraint> constraints;
  std::vector<OverlappingPair> pairs = observed;
  std::size_t rounds = 0;
  std::vector<SceneObject> current;
  while (!pairs.empty()) {
    if (rounds == options.max_rounds) {
      const OverlappingPair& p = pairs.front();
      throw InputError({}, "objects[" + std::to_string(p.second) + "]",
                       "object \"" + objects[p.second].id() + "\" and object \"" + objects[p.first].id() +
                           "\" cannot be separated within " + std::to_string(options.max_rounds) +
                           " rounds; the objects are packed too tightly to be an observation of a real table");
    }
    ++rounds;
    // a pair found at the current translations d: apart along n once
    // n . (d_j - d_i) >= its depth now + n . (d_j - d_i) now + clearance; exact for
    // translations, since a projection on a fixed axis moves with the object.
    for (const OverlappingPair& p : pairs) {
      const Vec2 n = p.translation.normal;
      const double now = geom::dot(n, d[p.second] - d[p.first]);
      constraints.push_back({p.first, p.second, n, p.translation.depth_m + now + options.clearance_m});
    }
    solve(constraints, d);
    current = moved(objects, d);
    pairs = overlapping_pairs(current, options.touch_tolerance_m);
  }

  std::vector<PoseAdjustment> adjustments;
  double largest = 0.0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const double dist = geom::norm(d[i]);
    if (dist == 0.0) continue;
    adjustments.push_back({i, objects[i].pose(), current[i].pose(), dist});
    largest = std::max(largest, dist);
  }
  return {Scene::make(std::move(current), std::move(gripper)), std::move(overlaps), std::move(adjustments), largest,
          rounds};
}

std::vector<Scene> perturbed_scenes(const Scene& scene, const PoseSigma& sigma, std::size_t copies, std::uint64_t seed) {
  const ObservationOptions separate{.overlap_tolerance_m = kMaxOverlapTolerance, .object_sigmas = false};
  Rng rng(seed);
  std::vector<Scene> out;
  out.reserve(copies);
  constexpr std::size_t kDraws = 100;
  for (std::size_t k = 0; k < copies; ++k) {
    bool made = false;
    for (std::size_t attempt = 0; attempt < kDraws && !made; ++attempt) {
      try {
        std::vector<SceneObject> drawn;
        drawn.reserve(scene.size());
        for (const SceneObject& o : scene.objects()) {
          drawn.emplace_back(o.id(), o.shape(), perturb_pose(o.pose(), o.pose_sigma().value_or(sigma), rng));
        }
        out.push_back(resolve_observation(std::move(drawn), scene.gripper(), separate).scene);
        made = true;
      } catch (const InputError&) {
        // noise no tolerance admits, or objects that cannot be separated: draw again.
      }
    }
    if (!made) out.push_back(scene);
  }
  return out;
}

}  // namespace mog::model
