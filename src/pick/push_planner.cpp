#include "mog/pick/push_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "mog/geom/polygon_ops.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/model/timing.hpp"
#include "mog/pick/clearing_cover.hpp"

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
  const std::vector<ObjectGroup> all = clusters(seen, options.reach_m);
  const auto holds_group = [&](const ObjectGroup& c) { return std::includes(c.begin(), c.end(), group.begin(), group.end()); };
  const auto it = std::find_if(all.begin(), all.end(), holds_group);
  if (it == all.end()) return group;  // the group's objects are not chained: no cluster beyond it
  ObjectGroup out = *it;
  // the lone objects (clusters of one) within the gathering reach of the cluster.
  for (const ObjectGroup& c : all) {
    if (c.size() != 1 || c == *it) continue;
    const geom::Vec2 p = seen.object(c.front()).footprint().centroid();
    const bool near = std::any_of(it->begin(), it->end(), [&](std::size_t i) {
      return geom::norm(seen.object(i).footprint().centroid() - p) <= options.gather_reach_m;
    });
    if (near) out.push_back(c.front());
  }
  std::sort(out.begin(), out.end());
  return out;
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
      !in(o.clearance_m, 0.0, 0.1) || !in(o.stop_short_m, 0.0, 0.1) || !in(o.reach_m, 0.0, 1.0) ||
      !in(o.gather_reach_m, 0.0, 1.0)) {
    throw std::invalid_argument("PushOptions: a time, speed, distance or candidate count out of range");
  }
}

namespace {

// the objects of `cluster` outside `group` (both sorted), in cluster order.
std::vector<std::size_t> outside_of(const ObjectGroup& cluster, const ObjectGroup& group) {
  std::vector<std::size_t> outside;
  std::set_difference(cluster.begin(), cluster.end(), group.begin(), group.end(), std::back_inserter(outside));
  return outside;
}

// push_candidates on the push cluster `cluster` of `group`.
std::vector<physics::Push> line_pushes(const model::Scene& seen, const ObjectGroup& group, const ObjectGroup& cluster,
                                       const PushOptions& options, std::vector<std::size_t>* pushed) {
  std::vector<geom::Vec2> centre(seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) centre[i] = seen.object(i).footprint().centroid();
  // the objects outside the group, nearest to it first.
  const auto to_group = [&](std::size_t i) {
    double d = std::numeric_limits<double>::infinity();
    for (const std::size_t g : group) d = std::min(d, geom::norm(centre[i] - centre[g]));
    return d;
  };
  std::vector<std::size_t> outside = outside_of(cluster, group);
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

// the group's extent along unit `u` from `c`: [lo, hi] of dot(v - c, u) over its vertices.
std::pair<double, double> extent_along(const model::Scene& seen, const ObjectGroup& group, geom::Vec2 c, geom::Vec2 u) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const std::size_t g : group) {
    for (const geom::Vec2 v : seen.object(g).footprint().vertices()) {
      lo = std::min(lo, geom::dot(v - c, u));
      hi = std::max(hi, geom::dot(v - c, u));
    }
  }
  return {lo, hi};
}

// the push that brings object `o` onto the axis through `c` along unit `u`, its centre
// just beyond the group's end on its side, when the group and it side by side fit between
// the open jaws.
std::optional<physics::Push> onto_axis(const model::Scene& seen, const ObjectGroup& group, std::size_t o, geom::Vec2 c,
                                       geom::Vec2 u, const PushOptions& options) {
  const auto [lo, hi] = extent_along(seen, group, c, u);
  const model::SceneObject& obj = seen.object(o);
  const geom::Vec2 p = obj.footprint().centroid();
  const double ahead = reach_along(obj, u);
  const double behind = reach_along(obj, -u);
  if ((hi - lo) + options.stop_short_m + ahead + behind > seen.gripper().opening_m - 2.0 * options.stop_short_m) {
    return std::nullopt;
  }
  const bool plus = geom::dot(p - c, u) >= 0.0;
  const geom::Vec2 target = plus ? c + (hi + options.stop_short_m + behind) * u : c + (lo - options.stop_short_m - ahead) * u;
  const geom::Vec2 line = target - p;
  const double distance = geom::norm(line);
  if (distance <= 0.002) return std::nullopt;  // there already
  const geom::Vec2 d = (1.0 / distance) * line;
  const double back = reach_along(obj, -d) + physics::push_face_offset_m(seen.gripper()) + options.clearance_m;
  return physics::Push{p - back * d, std::atan2(d.y, d.x), std::min(1.0, options.clearance_m + distance)};
}

// the objects of `cluster` outside `group`, nearest to `c` first.
std::vector<std::size_t> outside_nearest(const model::Scene& seen, const ObjectGroup& cluster, const ObjectGroup& group,
                                         geom::Vec2 c) {
  std::vector<std::size_t> outside = outside_of(cluster, group);
  const auto to_c = [&](std::size_t i) { return geom::norm(seen.object(i).footprint().centroid() - c); };
  std::stable_sort(outside.begin(), outside.end(), [&](std::size_t a, std::size_t b) { return to_c(a) < to_c(b); });
  return outside;
}

// the pushes onto_axis gives for each object of `cluster` outside `group`, nearest to `c`
// first, each onto the axis through `c` along axis_of(object), at most max_candidates.
template <class AxisOf>
std::vector<physics::Push> onto_axes(const model::Scene& seen, const ObjectGroup& group, const ObjectGroup& cluster,
                                     geom::Vec2 c, const AxisOf& axis_of, const PushOptions& options,
                                     std::vector<std::size_t>* pushed) {
  if (pushed != nullptr) pushed->clear();
  std::vector<physics::Push> out;
  if (group.empty()) return out;
  for (const std::size_t o : outside_nearest(seen, cluster, group, c)) {
    const std::optional<physics::Push> p = onto_axis(seen, group, o, c, axis_of(o), options);
    if (!p) continue;
    out.push_back(*p);
    if (pushed != nullptr) pushed->push_back(o);
    if (out.size() >= options.max_candidates) break;
  }
  return out;
}

// axis_push_candidates on the push cluster `cluster` of `group`.
std::vector<physics::Push> axis_pushes(const model::Scene& seen, const ObjectGroup& group, const ObjectGroup& cluster,
                                       const grasp::Grasp& grasp, const PushOptions& options,
                                       std::vector<std::size_t>* pushed) {
  const geom::Vec2 u{std::cos(grasp.theta), std::sin(grasp.theta)};
  return onto_axes(seen, group, cluster, {grasp.x, grasp.y}, [&](std::size_t) { return u; }, options, pushed);
}

// face_push_candidates on the push cluster `cluster` of `group`.
std::vector<physics::Push> face_pushes(const model::Scene& seen, const ObjectGroup& group, const ObjectGroup& cluster,
                                       const PushOptions& options, std::vector<std::size_t>* pushed) {
  geom::Vec2 c{};
  for (const std::size_t g : group) c = c + seen.object(g).footprint().centroid();
  if (!group.empty()) c = (1.0 / static_cast<double>(group.size())) * c;
  const auto own_axis = [&](std::size_t o) {
    const double theta = geom::narrowest_direction(seen.object(o).footprint().vertices());
    return geom::Vec2{std::cos(theta), std::sin(theta)};
  };
  return onto_axes(seen, group, cluster, c, own_axis, options, pushed);
}

}  // namespace

std::vector<physics::Push> push_candidates(const model::Scene& seen, const ObjectGroup& group, const PushOptions& options,
                                           std::vector<std::size_t>* pushed) {
  return line_pushes(seen, group, push_cluster(seen, group, options), options, pushed);
}

std::vector<physics::Push> axis_push_candidates(const model::Scene& seen, const ObjectGroup& group,
                                                const grasp::Grasp& grasp, const PushOptions& options,
                                                std::vector<std::size_t>* pushed) {
  return axis_pushes(seen, group, push_cluster(seen, group, options), grasp, options, pushed);
}

std::vector<physics::Push> face_push_candidates(const model::Scene& seen, const ObjectGroup& group,
                                                const PushOptions& options, std::vector<std::size_t>* pushed) {
  return face_pushes(seen, group, push_cluster(seen, group, options), options, pushed);
}

namespace {

// The fewest-grasps cover of `objects` (scene indices of `scene`), planned on those
// objects alone: the others lie beyond the push reach of every one of them, so no jaw
// over these comes down on them. Its groups are given as indices of `scene`.
struct ClusterCover {
  std::size_t grasps = 0;
  std::vector<ScoredGroup> groups;
};

ClusterCover cover_of(const model::Scene& scene, const ObjectGroup& objects, const plan::PlannerOptions& planner,
                      const physics::PhysicsOptions& physics) {
  std::vector<model::SceneObject> kept;
  kept.reserve(objects.size());
  for (const std::size_t i : objects) kept.push_back(scene.object(i));
  const model::Scene alone = model::Scene::make(std::move(kept), scene.gripper());
  std::vector<ScoredGroup> scored = score_sub_groups(alone, planner, physics);
  for (ScoredGroup& g : scored) {
    for (std::size_t& k : g.group) k = objects[k];  // `objects` is sorted, so each group stays sorted
  }
  ClusterCover c;
  c.groups = fewest_grasps_cover(scored);
  std::size_t held = 0;
  for (const ScoredGroup& g : c.groups) held += g.group.size();
  c.grasps = c.groups.size() + (objects.size() - held);
  return c;
}

}  // namespace

std::optional<model::Scene> aimed_table(const model::Scene& seen, std::size_t o, const physics::Push& p,
                                        const PushOptions& options) {
  const double travel = std::max(0.0, p.length_m - options.clearance_m);
  const geom::Pose2 at = seen.object(o).pose();
  const model::SceneObject moved = seen.object(o).with_pose(
      {at.x + travel * std::cos(p.direction_rad), at.y + travel * std::sin(p.direction_rad), at.theta});
  std::vector<model::SceneObject> objects(seen.objects().begin(), seen.objects().end());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (i != o && geom::overlaps(objects[i].footprint().vertices(), moved.footprint().vertices())) return std::nullopt;
  }
  objects[o] = moved;
  return model::Scene::make(std::move(objects), seen.gripper());
}

PushSearch plan_push(const model::Scene& seen, const GraspNow& now, const plan::PlannerOptions& planner,
                     const physics::PhysicsOptions& physics, const PushOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PushSearch search;
  const ObjectGroup cluster = push_cluster(seen, now.group, options);
  if (cluster.size() <= now.group.size() || now.motion_time_s <= 0.0) return search;
  std::vector<std::size_t> pushed;
  std::vector<physics::Push> candidates;
  if (now.grasp) {
    // onto the grasp's axis first: the pushes most likely to lengthen its line.
    candidates = axis_pushes(seen, now.group, cluster, *now.grasp, options, &pushed);
  }
  const auto append = [&](const std::vector<physics::Push>& more, const std::vector<std::size_t>& objects) {
    for (std::size_t k = 0; k < more.size() && candidates.size() < options.max_candidates; ++k) {
      candidates.push_back(more[k]);
      pushed.push_back(objects[k]);
    }
  };
  std::vector<std::size_t> pushed_more;
  const std::vector<physics::Push> face = face_pushes(seen, now.group, cluster, options, &pushed_more);
  append(face, pushed_more);
  const std::vector<physics::Push> along = line_pushes(seen, now.group, cluster, options, &pushed_more);
  append(along, pushed_more);
  search.candidates = candidates.size();
  if (candidates.empty()) {
    search.planning_time_s = model::seconds_since(start);
    return search;
  }
  // grasping now: the group, then the rest of its cluster in the fewest grasps.
  const ObjectGroup rest = outside_of(cluster, now.group);
  const std::size_t grasps_now = 1 + cover_of(seen, rest, planner, physics).grasps;
  // the most a push can leave: the cluster in groups of the largest size.
  const std::size_t fewest = (cluster.size() + kMaxSubGroupSize - 1) / kMaxSubGroupSize;
  const physics::CellOptions world = push_world_options(physics, options);
  double best = 0.0;  // the best expected time saved so far (s)
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const physics::Push& p = candidates[k];
    const double push_time = push_time_s(options, p);
    if (static_cast<double>(grasps_now - std::min(grasps_now, fewest)) * now.motion_time_s - push_time <= best) continue;
    // a push that would save no grasp even if it went exactly as aimed is not simulated.
    if (const std::optional<model::Scene> aimed = aimed_table(seen, pushed[k], p, options)) {
      if (cover_of(*aimed, cluster, planner, physics).grasps >= grasps_now) {
        ++search.not_aimed;
        continue;
      }
    }
    const std::unique_ptr<physics::PickingCell> cell = physics::make_mujoco_cell(seen, world);
    const physics::Execution e = cell->push(p);
    ++search.simulated;
    if (e.outcome != physics::AttemptOutcome::pushed || !e.fell_off.empty()) continue;
    const model::Scene& after = cell->table();
    // the cluster's objects on the table the push leaves, and the grasps they then need.
    ObjectGroup moved;
    for (const std::size_t i : cluster) {
      if (const std::optional<std::size_t> j = after.find(seen.object(i).id())) moved.push_back(*j);
    }
    std::sort(moved.begin(), moved.end());
    const ClusterCover c = cover_of(after, moved, planner, physics);
    if (c.grasps >= grasps_now || c.groups.empty()) continue;
    const double saved_upper = static_cast<double>(grasps_now - c.grasps) * now.motion_time_s - push_time;
    if (saved_upper <= best) continue;
    // the grasp it makes possible: the cover's largest group that holds the pushed object,
    // else its largest.
    const std::optional<std::size_t> pushed_after = after.find(seen.object(pushed[k]).id());
    const ObjectGroup* target = &c.groups.front().group;
    for (const ScoredGroup& g : c.groups) {
      if (pushed_after && std::binary_search(g.group.begin(), g.group.end(), *pushed_after)) {
        target = &g.group;
        break;
      }
    }
    const plan::PlanResult r = plan::plan_grasp(after, *target, planner, physics);
    ++search.grasp_plans;
    if (!r.found) continue;
    const double success = r.predicted_success.value_or(1.0);
    const double saved = success * static_cast<double>(grasps_now - c.grasps) * now.motion_time_s - push_time;
    if (saved <= best) continue;
    best = saved;
    PushChoice choice;
    choice.push = p;
    choice.pushed = pushed[k];
    for (const std::size_t i : *target) choice.group_after.push_back(*seen.find(after.object(i).id()));
    std::sort(choice.group_after.begin(), choice.group_after.end());
    choice.success_after = success;
    choice.grasps_now = grasps_now;
    choice.grasps_after = c.grasps;
    choice.time_saved_s = saved;
    search.choice = std::move(choice);
  }
  search.planning_time_s = model::seconds_since(start);
  return search;
}

}  // namespace mog::pick
