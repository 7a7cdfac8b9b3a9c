#include "mog/pick/push_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "mog/model/timing.hpp"

namespace mog::pick {

namespace {

// how far `object` reaches from its centroid along unit `d` (m).
double reach_along(const model::SceneObject& object, geom::Vec2 d) {
  const geom::Vec2 c = object.footprint().centroid();
  double r = 0.0;
  for (const geom::Vec2 v : object.footprint().vertices()) r = std::max(r, geom::dot(v - c, d));
  return r;
}

}  // namespace

ObjectGroup push_cluster(const model::Scene& seen, const ObjectGroup& group, const PushOptions& options) {
  for (ObjectGroup& c : clusters(seen, options.reach_m)) {
    if (std::includes(c.begin(), c.end(), group.begin(), group.end())) return c;
  }
  return group;  // the group's objects are not chained: no cluster beyond it
}

namespace {

// a planner's world for pushes: a cell of the observation with the planner's physics,
// on a table that loses nothing over its edges (the planner does not know the plant's).
physics::CellOptions push_world_options(const physics::PhysicsOptions& physics, const PushOptions& options) {
  physics::CellOptions o;
  o.physics = physics;
  o.layout.table = {{0.0, 0.0}, 100.0, 100.0};
  o.layout.bin = {{1000.0, 0.0}, 1.0, 1.0};
  o.push_speed_mps = options.speed_mps;
  return o;
}

}  // namespace

double push_time_s(const PushOptions& options, const physics::Push& push) {
  return options.fixed_time_s + push.length_m / options.speed_mps;
}

void validate_push_options(const PushOptions& o) {
  const auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(o.fixed_time_s, 0.0, 3600.0) || !in(o.speed_mps, 1e-3, 10.0) || o.max_candidates < 1 ||
      !in(o.clearance_m, 0.0, 0.1) || !in(o.stop_short_m, 0.0, 0.1) || !in(o.reach_m, 0.0, 1.0)) {
    throw std::invalid_argument("PushOptions: a time, speed, distance or candidate count out of range");
  }
}

std::vector<physics::Push> push_candidates(const model::Scene& seen, const ObjectGroup& group, const PushOptions& options,
                                           std::vector<std::size_t>* pushed) {
  const ObjectGroup cluster = push_cluster(seen, group, options);
  std::vector<geom::Vec2> centre(seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) centre[i] = seen.object(i).footprint().centroid();
  // the objects outside the group, nearest to it first.
  const auto to_group = [&](std::size_t i) {
    double d = std::numeric_limits<double>::infinity();
    for (const std::size_t g : group) d = std::min(d, geom::norm(centre[i] - centre[g]));
    return d;
  };
  std::vector<std::size_t> outside;
  for (const std::size_t i : cluster) {
    if (!std::binary_search(group.begin(), group.end(), i)) outside.push_back(i);
  }
  std::stable_sort(outside.begin(), outside.end(), [&](std::size_t a, std::size_t b) { return to_group(a) < to_group(b); });
  const double face = physics::push_face_offset_m(seen.gripper());
  std::vector<physics::Push> out;
  if (pushed != nullptr) pushed->clear();
  for (const std::size_t o : outside) {
    std::vector<std::size_t> near;
    for (const std::size_t j : cluster) {
      if (j != o) near.push_back(j);
    }
    std::stable_sort(near.begin(), near.end(),
                     [&](std::size_t a, std::size_t b) { return geom::norm(centre[a] - centre[o]) < geom::norm(centre[b] - centre[o]); });
    if (near.size() > 2) near.resize(2);
    for (const std::size_t t : near) {
      const geom::Vec2 line = centre[t] - centre[o];
      const double distance = geom::norm(line);
      if (distance <= 0.0) continue;
      const geom::Vec2 d = (1.0 / distance) * line;
      // the gap along the line of centres, as far as the two reach along it.
      const double travel = distance - reach_along(seen.object(o), d) - reach_along(seen.object(t), -d) - options.stop_short_m;
      if (travel <= 0.002) continue;  // already touching: nothing to gain
      const double behind = reach_along(seen.object(o), -d) + face + options.clearance_m;
      physics::Push p{centre[o] - behind * d, std::atan2(d.y, d.x), std::min(1.0, options.clearance_m + travel)};
      out.push_back(p);
      if (pushed != nullptr) pushed->push_back(o);
      if (out.size() >= options.max_candidates) return out;
    }
  }
  return out;
}

PushSearch plan_push(const model::Scene& seen, const GraspNow& now, const plan::PlannerOptions& planner,
                     const physics::PhysicsOptions& physics, const PushOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PushSearch search;
  const ObjectGroup cluster = push_cluster(seen, now.group, options);
  if (cluster.size() <= now.group.size() || now.motion_time_s <= 0.0) return search;
  std::vector<std::size_t> pushed;
  const std::vector<physics::Push> candidates = push_candidates(seen, now.group, options, &pushed);
  search.candidates = candidates.size();
  const double rate_now = now.success * static_cast<double>(now.group.size()) / now.motion_time_s;
  const physics::CellOptions world = push_world_options(physics, options);
  double best = rate_now;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const physics::Push& p = candidates[k];
    const double total_time = push_time_s(options, p) + now.motion_time_s;
    // the most a push can do: the whole cluster in one sure grasp.
    if (static_cast<double>(std::min(cluster.size(), kMaxSubGroupSize)) / total_time <= best) continue;
    const std::unique_ptr<physics::PickingCell> cell = physics::make_mujoco_cell(seen, world);
    const physics::Execution e = cell->push(p);
    ++search.simulated;
    if (e.outcome != physics::AttemptOutcome::pushed || !e.fell_off.empty()) continue;
    const model::Scene& after = cell->table();
    const std::string& pushed_id = seen.object(pushed[k]).id();
    // the sub-groups of the cluster's objects that hold the pushed object, on the table the
    // push leaves: what the push can have made graspable. Largest first.
    for (const ObjectGroup& g : create_sub_groups(after, after.gripper().opening_m, kMaxSubGroupSize, kMaxSubGroups)) {
      if (static_cast<double>(g.size()) / total_time <= best) break;  // largest first: none better
      bool in_cluster = true;
      bool holds_pushed = false;
      for (const std::size_t i : g) {
        const std::optional<std::size_t> before = seen.find(after.object(i).id());
        in_cluster = in_cluster && before && std::binary_search(cluster.begin(), cluster.end(), *before);
        holds_pushed = holds_pushed || after.object(i).id() == pushed_id;
      }
      if (!in_cluster || !holds_pushed) continue;
      plan::PlanResult r = plan::plan_grasp(after, g, planner, physics);
      ++search.grasp_plans;
      if (!r.found) continue;
      const double success = r.predicted_success.value_or(1.0);
      const double rate = success * static_cast<double>(g.size()) / total_time;
      if (rate > best) {
        best = rate;
        PushChoice c;
        c.push = p;
        c.pushed = pushed[k];
        for (const std::size_t i : g) c.group_after.push_back(*seen.find(after.object(i).id()));
        std::sort(c.group_after.begin(), c.group_after.end());
        c.success_after = success;
        c.rate_per_s = rate;
        c.rate_now_per_s = rate_now;
        search.choice = std::move(c);
      }
      break;  // the largest group with a grasp on this table
    }
  }
  search.planning_time_s = model::seconds_since(start);
  return search;
}

}  // namespace mog::pick
