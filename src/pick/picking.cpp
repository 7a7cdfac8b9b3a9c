#include "mog/pick/picking.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "mog/model/input_error.hpp"
#include "mog/pick/object_groups.hpp"

namespace mog::pick {

std::string_view to_string(PickMode m) { return m == PickMode::multi ? "multi" : "single"; }

std::optional<PickMode> parse_pick_mode(std::string_view text) {
  if (text == "multi") return PickMode::multi;
  if (text == "single") return PickMode::single;
  return std::nullopt;
}

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::table_clear: return "table_clear";
    case StopReason::no_grasp: return "no_grasp";
    case StopReason::attempt_limit: return "attempt_limit";
    case StopReason::time_limit: return "time_limit";
    case StopReason::observation: return "observation";
  }
  return "unknown";
}

PickingMetrics compute_metrics(const PickingResult& r) {
  PickingMetrics m;
  m.attempts = r.attempts.size();
  m.objects_total = r.objects_total;
  m.objects_picked = r.picked.size();
  for (const AttemptRecord& a : r.attempts) {
    if (a.execution.outcome == physics::AttemptOutcome::picked) ++m.successful_attempts;
    m.attempt_time_s += a.planning_time_s + a.motion_time_s;
    m.planning_time_total_s += a.planning_time_s;
    m.planning_time_max_s = std::max(m.planning_time_max_s, a.planning_time_s);
  }
  m.planning_time_total_s += r.final_planning_time_s;
  const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
  m.success_rate_percent = 100.0 * ratio(static_cast<double>(m.successful_attempts), static_cast<double>(m.attempts));
  m.picked_percent = 100.0 * ratio(static_cast<double>(m.objects_picked), static_cast<double>(m.objects_total));
  m.pph = 3600.0 * ratio(static_cast<double>(m.objects_picked), m.attempt_time_s);
  m.objects_per_successful_attempt = ratio(static_cast<double>(m.objects_picked), static_cast<double>(m.successful_attempts));
  m.planning_time_mean_s = ratio(m.planning_time_total_s - r.final_planning_time_s, static_cast<double>(m.attempts));
  return m;
}

namespace {

using Clock = std::chrono::steady_clock;

void check_options(const PickingOptions& o) {
  const bool ok = std::isfinite(o.motion_time_s) && o.motion_time_s >= 0.0 && o.motion_time_s <= 3600.0 &&
                  o.max_attempts >= 1 && std::isfinite(o.time_limit_s) && o.time_limit_s >= 0.0;
  if (!ok) throw std::invalid_argument("PickingOptions: motion time, attempt limit or time limit out of range");
}

std::vector<std::string> ids_of(const model::Scene& s, const ObjectGroup& g) {
  std::vector<std::string> ids;
  ids.reserve(g.size());
  for (const std::size_t i : g) ids.push_back(s.object(i).id());
  std::sort(ids.begin(), ids.end());
  return ids;
}

// what the planner tries this attempt, in order: ranked groups, or the objects in a
// random order.
std::vector<ObjectGroup> what_to_try(const model::Scene& seen, PickMode mode, model::Rng& draws) {
  std::vector<ObjectGroup> order;
  if (mode == PickMode::multi) {
    order = create_object_groups(seen, group_radius(seen.gripper()));
    rank_object_groups(order);
    return order;
  }
  std::vector<std::size_t> objects(seen.size());
  for (std::size_t i = 0; i < objects.size(); ++i) objects[i] = i;
  draws.shuffle(std::span<std::size_t>(objects));
  for (const std::size_t i : objects) order.push_back({i});
  return order;
}

// the table changed between two observations when an object appeared, vanished, or moved
// beyond what the camera's noise explains.
class ChangeDetector {
 public:
  explicit ChangeDetector(const model::PoseSigma& noise)
      : distance_m_(1e-3 + 4.0 * std::sqrt(2.0) * noise.xy_m),
        angle_rad_(0.0174532925199432958 + 4.0 * std::sqrt(2.0) * noise.theta_rad) {}

  // true when `seen` differs from the last observation given (and remembers it).
  bool changed(const model::Scene& seen) {
    std::map<std::string, geom::Pose2> now;
    for (const model::SceneObject& o : seen.objects()) now.emplace(o.id(), o.pose());
    bool changed = now.size() != last_.size();
    for (const auto& [id, p] : now) {
      const auto it = last_.find(id);
      if (it == last_.end()) {
        changed = true;
        break;
      }
      const geom::Pose2& q = it->second;
      if (std::hypot(p.x - q.x, p.y - q.y) > distance_m_ || std::abs(model::wrap_angle(p.theta - q.theta)) > angle_rad_) {
        changed = true;
        break;
      }
    }
    last_ = std::move(now);
    return changed;
  }

 private:
  double distance_m_;
  double angle_rad_;
  std::map<std::string, geom::Pose2> last_;
};

std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s;
}

}  // namespace

PickingResult run_picking(physics::PickingCell& cell, const PickingOptions& o, const AttemptCallback& on_attempt) {
  check_options(o);
  const auto wall_start = Clock::now();
  PickingResult result;
  result.mode = o.mode;
  result.objects_total = cell.table().size();
  model::Rng camera_rng(o.seed);
  model::Rng draw_rng(o.seed ^ 0x5851f42d4c957f2dull);
  ChangeDetector detector(o.camera.noise);
  // groups whose grasp failed since the table last changed: planning them again on the
  // same table would give the same failed grasp.
  std::set<std::vector<std::string>> failed;
  double attempt_time = 0.0;

  for (;;) {
    if (cell.table().size() == 0) {
      result.stop = StopReason::table_clear;
      result.stop_detail = "the table is clear";
      break;
    }
    if (result.attempts.size() >= o.max_attempts) {
      result.stop = StopReason::attempt_limit;
      result.stop_detail = "stopped after " + std::to_string(o.max_attempts) + " attempts";
      break;
    }
    if (o.time_limit_s > 0.0 && attempt_time >= o.time_limit_s) {
      result.stop = StopReason::time_limit;
      result.stop_detail = "stopped after the time limit of " + std::to_string(o.time_limit_s) + " s";
      break;
    }
    std::optional<model::ResolvedObservation> obs;
    try {
      obs = observe(cell.table(), o.camera, camera_rng);
    } catch (const InputError& e) {
      result.stop = StopReason::observation;
      result.stop_detail = std::string("the camera's observations overlap beyond the tolerance: ") + e.what();
      break;
    }
    const model::Scene& seen = obs->scene;
    if (detector.changed(seen)) failed.clear();

    AttemptRecord a;
    a.index = result.attempts.size() + 1;
    a.objects_before = seen.size();
    a.observation_adjustment_m = obs->max_adjustment_m;
    std::optional<plan::PlanResult> plan;
    std::vector<std::string> plan_ids;
    std::size_t skipped = 0;
    // groups that had admissible grasps, all beyond the landing limit: (least risk, group).
    std::vector<std::pair<double, ObjectGroup>> risky;
    const auto try_group = [&](const ObjectGroup& g, const plan::PlannerOptions& planner) {
      plan::PlanResult r = plan::plan_grasp(seen, g, planner, o.planner_physics);
      ++a.groups_planned;
      a.simulations += r.simulated;
      a.planning_time_s += r.planning_time_s;
      if (r.found) {
        plan = std::move(r);
        plan_ids = ids_of(seen, g);
      } else if (r.landing_filtered > 0 && r.least_landing_risk) {
        risky.emplace_back(*r.least_landing_risk, g);
      }
      return plan.has_value();
    };
    for (const ObjectGroup& g : what_to_try(seen, o.mode, draw_rng)) {
      if (failed.contains(ids_of(seen, g))) {
        ++skipped;
        continue;
      }
      if (try_group(g, o.planner)) break;
    }
    if (!plan && !risky.empty()) {
      // every grasp left would land a jaw near an object the camera may have misplaced:
      // the groups whose jaws come closest to free space, without the landing limit.
      std::stable_sort(risky.begin(), risky.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      plan::PlannerOptions unlimited = o.planner;
      unlimited.max_landing_risk = 1.0;
      const std::vector<std::pair<double, ObjectGroup>> fallback = std::move(risky);
      risky.clear();
      for (const auto& [least, g] : fallback) {
        if (try_group(g, unlimited)) {
          a.landing_limit_lifted = true;
          break;
        }
      }
    }
    if (!plan) {
      result.final_planning_time_s = a.planning_time_s;
      result.stop = StopReason::no_grasp;
      result.stop_detail = "the planner found no grasp for any of the " + std::to_string(a.groups_planned) +
                           (o.mode == PickMode::multi ? " groups" : " objects") + " on the table";
      if (skipped > 0) {
        result.stop_detail += " (" + std::to_string(skipped) + " more skipped: their grasps failed on this table)";
      }
      break;
    }
    a.group = plan_ids;
    a.grasp = *plan->grasp;
    a.landing_risk = plan->landing_risk;
    a.motion_time_s = o.motion_time_s;
    if (o.record) {
      a.table = cell.table();
      a.observed = seen;
    }
    a.execution = cell.execute(a.grasp, o.record);
    a.objects_after = cell.table().size();
    attempt_time += a.planning_time_s + a.motion_time_s;
    result.picked.insert(result.picked.end(), a.execution.picked.begin(), a.execution.picked.end());
    result.fell_off.insert(result.fell_off.end(), a.execution.fell_off.begin(), a.execution.fell_off.end());
    if (a.execution.outcome != physics::AttemptOutcome::picked) failed.insert(plan_ids);
    result.attempts.push_back(std::move(a));
    if (on_attempt) on_attempt(result.attempts.back(), cell.table().size());
  }

  for (const model::SceneObject& obj : cell.table().objects()) result.objects_left.push_back(obj.id());
  if (!result.objects_left.empty()) result.stop_detail += "; left on the table: " + joined(result.objects_left);
  if (!result.fell_off.empty()) result.stop_detail += "; fell off the table: " + joined(result.fell_off);
  if (o.record) result.final_table = cell.table();
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

}  // namespace mog::pick
