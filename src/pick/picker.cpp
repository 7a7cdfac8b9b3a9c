#include "mog/pick/picker.hpp"

#include <algorithm>
#include <chrono>
#include <utility>
#include <cmath>
#include <stdexcept>

#include "mog/grasp/grasp.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/timing.hpp"
#include "mog/pick/clearing_cover.hpp"
#include "mog/pick/object_groups.hpp"

namespace mog::pick {

StepReport StepReport::picked(std::vector<std::string> ids) {
  StepReport r;
  r.execution.outcome = ids.empty() ? physics::AttemptOutcome::missed : physics::AttemptOutcome::picked;
  if (ids.empty()) r.execution.set_failure(physics::Failure::of(physics::FailureKind::robot_missed));
  r.execution.picked = std::move(ids);
  return r;
}

StepReport StepReport::success() {
  StepReport r;
  r.execution.outcome = physics::AttemptOutcome::picked;
  r.picked_known = false;
  return r;
}

StepReport StepReport::failed() { return picked({}); }

namespace {

void check_options(const PickingOptions& o) {
  const bool ok = std::isfinite(o.motion_time_s) && o.motion_time_s >= 0.0 && o.motion_time_s <= 3600.0 &&
                  o.max_attempts >= 1 && std::isfinite(o.time_limit_s) && o.time_limit_s >= 0.0;
  if (!ok) throw std::invalid_argument("PickingOptions: motion time, attempt limit or time limit out of range");
  validate_push_options(o.push);
  if (o.robot) validate_robot(*o.robot, "robot");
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
  if (mode == PickMode::multi_push) {
    order = create_sub_groups(seen, seen.gripper().opening_m, kMaxSubGroupSize, kMaxSubGroups);
    for (std::size_t i = 0; i < seen.size(); ++i) order.push_back({i});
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
  ChangeDetector(const model::PoseSigma& noise, std::map<std::string, geom::Pose2>& last)
      : distance_m_(1e-3 + 4.0 * std::sqrt(2.0) * noise.xy_m),
        angle_rad_(0.0174532925199432958 + 4.0 * std::sqrt(2.0) * noise.theta_rad),
        last_(last) {}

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
  std::map<std::string, geom::Pose2>& last_;
};

// the group the last attempt gathered, when it was a push made and every object of that
// group is still seen.
std::optional<ObjectGroup> gathered_group(const model::Scene& seen, const std::vector<AttemptRecord>& attempts) {
  if (attempts.empty() || !attempts.back().push || attempts.back().execution.outcome != physics::AttemptOutcome::pushed) {
    return std::nullopt;
  }
  ObjectGroup g;
  for (const std::string& id : attempts.back().group) {
    const std::optional<std::size_t> i = seen.find(id);
    if (!i) return std::nullopt;
    g.push_back(*i);
  }
  std::sort(g.begin(), g.end());
  return g;
}

// the time of the attempts so far: planning + motion, summed in attempt order.
double attempt_time(const std::vector<AttemptRecord>& attempts) {
  double t = 0.0;
  for (const AttemptRecord& a : attempts) t += a.planning_time_s + a.motion_time_s;
  return t;
}

}  // namespace

std::string end_detail(const std::vector<std::string>& objects_left, const std::vector<std::string>& fell_off) {
  const auto joined = [](const std::vector<std::string>& ids) {
    std::string s;
    for (const std::string& id : ids) s += (s.empty() ? "" : ", ") + id;
    return s;
  };
  std::string s;
  if (!objects_left.empty()) s += "; left on the table: " + joined(objects_left);
  if (!fell_off.empty()) s += "; fell off the table: " + joined(fell_off);
  return s;
}

Step step_of(const AttemptRecord& a) {
  Step s;
  s.attempt = a.index;
  s.group = a.group;
  s.grasp = a.grasp;
  s.robot = a.robot;
  s.groups_planned = a.groups_planned;
  s.simulations = a.simulations;
  s.planning_time_s = a.planning_time_s;
  s.objects_seen = a.objects_before;
  s.push = a.push;
  s.pushed = a.pushed;
  s.robot_push = a.robot_push;
  return s;
}

Picker::Picker(const PickingOptions& options) : draws_(options.seed ^ 0x5851f42d4c957f2dull) {
  check_options(options);
  state_.options = options;
  state_.result.mode = options.mode;
  state_.draws = draws_.state();
}

Picker::Picker(Resume, PickerState state) : state_(std::move(state)), draws_(model::Rng::from_state(state_.draws)) {
  check_options(state_.options);
  state_.result.mode = state_.options.mode;
}

Picker Picker::from_state(PickerState state) { return Picker(Resume{}, std::move(state)); }

std::optional<Step> Picker::pending() const {
  if (!state_.pending) return std::nullopt;
  return step_of(*state_.pending);
}

bool Picker::at_limit() const {
  const PickingOptions& o = state_.options;
  return state_.result.attempts.size() >= o.max_attempts ||
         (o.time_limit_s > 0.0 && attempt_time(state_.result.attempts) >= o.time_limit_s);
}

void Picker::settle(AttemptRecord a) {
  PickingResult& result = state_.result;
  result.picked.insert(result.picked.end(), a.execution.picked.begin(), a.execution.picked.end());
  result.fell_off.insert(result.fell_off.end(), a.execution.fell_off.begin(), a.execution.fell_off.end());
  if (!a.push && a.execution.outcome != physics::AttemptOutcome::picked) state_.failed.insert(a.group);
  result.attempts.push_back(std::move(a));
  state_.pending.reset();
  state_.pending_report = PendingReport::none;
}

void Picker::settle_pending(const model::Scene& seen) {
  if (!state_.pending) return;
  AttemptRecord a = std::move(*state_.pending);
  // what the step did, as the table now shows it: the objects gone since it was planned.
  std::vector<std::string> gone;
  for (const auto& [id, pose] : state_.last_planned) {
    if (!seen.find(id)) gone.push_back(id);
  }
  physics::Execution& e = a.execution;
  if (a.push) {
    // a push picks nothing: what it took off the table fell off.
    e.outcome = physics::AttemptOutcome::pushed;
    e.set_failure({});
    e.fell_off = std::move(gone);
    a.objects_after = seen.size();
    settle(std::move(a));
    return;
  }
  e.picked = std::move(gone);
  if (state_.pending_report == PendingReport::success || !e.picked.empty()) {
    e.outcome = physics::AttemptOutcome::picked;
    e.set_failure({});
  } else {
    e.outcome = physics::AttemptOutcome::missed;
    e.set_failure(physics::Failure::of(physics::FailureKind::nothing_gone));
  }
  a.objects_after = seen.size();
  settle(std::move(a));
}

void Picker::report(const Step& step, StepReport outcome) {
  if (!state_.pending) throw InputError("report", {}, "no step is waiting for its outcome");
  AttemptRecord& a = *state_.pending;
  if (step.attempt != a.index || step.group != a.group) {
    throw InputError("report", "attempt",
                     "the step reported is attempt " + std::to_string(step.attempt) + ", the step waiting is attempt " +
                         std::to_string(a.index));
  }
  if (state_.pending_report != PendingReport::none) {
    throw InputError("report", {}, "attempt " + std::to_string(a.index) + " was reported already");
  }
  for (const std::string& id : outcome.execution.picked) {
    if (!state_.last_planned.contains(id) && std::find(outcome.unseen.begin(), outcome.unseen.end(), id) == outcome.unseen.end()) {
      throw InputError("report", "picked",
                       "object \"" + id + "\" was not on the table when attempt " + std::to_string(a.index) +
                           " was planned");
    }
  }
  if (outcome.table && state_.options.record) a.table = std::move(outcome.table);
  a.perception = std::move(outcome.perception);
  if (state_.options.record) a.overlay_png = std::move(outcome.overlay_png);
  if (!outcome.picked_known) {
    state_.pending_report = PendingReport::success;
    return;
  }
  a.execution = std::move(outcome.execution);
  if (a.push && (a.execution.outcome == physics::AttemptOutcome::missed || a.execution.outcome == physics::AttemptOutcome::picked)) {
    // a robot that says only "done" (or "failed") of a push: it was made; what it took
    // off the table fell off.
    physics::Execution& e = a.execution;
    e.fell_off.insert(e.fell_off.end(), e.picked.begin(), e.picked.end());
    e.picked.clear();
    e.outcome = physics::AttemptOutcome::pushed;
    e.set_failure({});
  }
  const std::size_t gone = a.execution.picked.size() + a.execution.fell_off.size();
  a.objects_after = a.objects_before - std::min(gone, a.objects_before);
  settle(std::move(a));
}

std::optional<Step> Picker::stop(StopReason reason, std::string detail) {
  state_.stopped = true;
  state_.result.stop = reason;
  state_.result.stop_detail = std::move(detail);
  return std::nullopt;
}

void Picker::observation_failed(const std::string& detail) {
  const PickingOptions& o = state_.options;
  if (state_.result.attempts.size() >= o.max_attempts) {
    stop(StopReason::attempt_limit, "stopped after " + std::to_string(o.max_attempts) + " attempts");
  } else if (o.time_limit_s > 0.0 && attempt_time(state_.result.attempts) >= o.time_limit_s) {
    stop(StopReason::time_limit, "stopped after the time limit of " + std::to_string(o.time_limit_s) + " s");
  } else {
    stop(StopReason::observation, detail);
  }
}

std::optional<Step> Picker::next(const model::Scene& seen) {
  model::ResolvedObservation obs{seen, {}, {}, 0.0, 0};
  return next(obs);
}

std::optional<Step> Picker::next(const model::ResolvedObservation& obs) {
  const PickingOptions& o = state_.options;
  const model::Scene& seen = obs.scene;
  settle_pending(seen);
  if (!state_.started) {
    state_.started = true;
    state_.result.objects_total = seen.size();
  }
  // the objects known to have been on the table: a camera that missed one at first
  // shows it later, or a grasp lifts it.
  const PickingResult& sofar = state_.result;
  state_.result.objects_total = std::max(sofar.objects_total, sofar.picked.size() + sofar.fell_off.size() + seen.size());
  state_.on_table.clear();
  for (const model::SceneObject& obj : seen.objects()) state_.on_table.push_back(obj.id());
  state_.stopped = false;
  state_.result.final_planning_time_s = 0.0;

  if (seen.size() == 0) return stop(StopReason::table_clear, "the table is clear");
  if (state_.result.attempts.size() >= o.max_attempts) {
    return stop(StopReason::attempt_limit, "stopped after " + std::to_string(o.max_attempts) + " attempts");
  }
  if (o.time_limit_s > 0.0 && attempt_time(state_.result.attempts) >= o.time_limit_s) {
    return stop(StopReason::time_limit, "stopped after the time limit of " + std::to_string(o.time_limit_s) + " s");
  }
  // groups whose grasp failed since the table last changed: planning them again on the
  // same table would give the same failed grasp.
  std::set<std::vector<std::string>>& failed = state_.failed;
  if (ChangeDetector(change_tolerance(o.camera), state_.last_planned).changed(seen)) failed.clear();

  AttemptRecord a;
  a.index = state_.result.attempts.size() + 1;
  a.objects_before = seen.size();
  a.observation_adjustment_m = obs.max_adjustment_m;
  std::optional<plan::PlanResult> plan;
  std::vector<std::string> plan_ids;
  ObjectGroup plan_group;
  std::size_t skipped = 0;
  // groups that had admissible grasps, all beyond the landing limit: (least risk, group).
  std::vector<std::pair<double, ObjectGroup>> risky;
  const plan::PlannerOptions planner = mode_planner(o);
  const physics::PhysicsOptions planner_physics = mode_planner_physics(o);
  const auto try_group = [&](const ObjectGroup& g, const plan::PlannerOptions& with) {
    plan::PlanResult r = plan::plan_grasp(seen, g, with, planner_physics);
    ++a.groups_planned;
    a.simulations += r.simulated;
    a.planning_time_s += r.timing.planning_s;
    if (r.found) {
      plan = std::move(r);
      plan_ids = ids_of(seen, g);
      plan_group = g;
    } else if (r.landing_filtered > 0 && r.least_landing_risk) {
      risky.emplace_back(*r.least_landing_risk, g);
    }
    return plan.has_value();
  };
  std::set<ObjectGroup> tried;
  if (o.mode == PickMode::multi_push) {
    // the groups of a fewest-grasps cover of the table first, its largest first; a group
    // whose grasp the planner does not find leaves the cover, which is then drawn again
    // (docs/picking.md, "Fewest grasps").
    const auto scoring = std::chrono::steady_clock::now();
    std::vector<ScoredGroup> scored = score_sub_groups(
        seen, planner, planner_physics, [&](const ObjectGroup& g) { return failed.contains(ids_of(seen, g)); });
    a.planning_time_s += model::seconds_since(scoring);
    // the group the last push gathered first: the push was made for its grasp, and
    // another grasp or push first may undo what it gathered.
    if (const std::optional<ObjectGroup> g = gathered_group(seen, state_.result.attempts)) {
      if (!failed.contains(ids_of(seen, *g))) {
        tried.insert(*g);
        try_group(*g, planner);
      }
    }
    while (!plan) {
      const std::vector<ScoredGroup> cover = fewest_grasps_cover(scored);
      if (cover.empty()) break;
      const ObjectGroup g = cover.front().group;
      std::erase_if(scored, [&](const ScoredGroup& s) { return s.group == g; });
      if (!tried.insert(g).second) continue;  // the gathered group, planned above without a grasp
      try_group(g, planner);
    }
  }
  const std::vector<ObjectGroup> order = plan ? std::vector<ObjectGroup>{} : what_to_try(seen, o.mode, draws_);
  for (const ObjectGroup& g : order) {
    if (tried.contains(g)) continue;
    if (failed.contains(ids_of(seen, g))) {
      ++skipped;
      continue;
    }
    if (try_group(g, planner)) break;
  }
  if (!plan && !risky.empty()) {
    // every grasp left would land a jaw near an object the camera may have misplaced:
    // the groups whose jaws come closest to free space, without the landing limit.
    std::stable_sort(risky.begin(), risky.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    plan::PlannerOptions unlimited = planner;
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
  state_.draws = draws_.state();
  if (!plan) {
    state_.result.final_planning_time_s = a.planning_time_s;
    std::string detail = "the planner found no grasp for any of the " + std::to_string(a.groups_planned) +
                         (o.mode == PickMode::single ? " objects" : " groups") + " on the table";
    if (skipped > 0) {
      detail += " (" + std::to_string(skipped) + " more skipped: their grasps failed on this table)";
    }
    return stop(StopReason::no_grasp, std::move(detail));
  }
  if (std::optional<PushChoice> push = push_first(seen, plan_group, *plan->grasp, planner, planner_physics, a)) {
    a.group = ids_of(seen, push->group_after);
    a.push = push->push;
    a.pushed = seen.object(push->pushed).id();
    a.motion_time_s = push_time_s(o.push, push->push);
    if (o.robot) {
      a.robot_push = to_robot_push(push->push, seen.gripper(), grasp::plate_bottom_height(seen, push->group_after), *o.robot);
    }
    if (o.record) a.observed = seen;
    state_.pending = std::move(a);
    state_.pending_report = PendingReport::none;
    return step_of(*state_.pending);
  }
  a.group = plan_ids;
  a.grasp = *plan->grasp;
  a.landing_risk = plan->landing_risk;
  a.motion_time_s = o.motion_time_s;
  if (o.robot) {
    a.robot = to_robot_frame(a.grasp, seen.gripper(), grasp::plate_bottom_height(seen, plan_group), *o.robot);
  }
  if (o.record) a.observed = seen;
  state_.pending = std::move(a);
  state_.pending_report = PendingReport::none;
  return step_of(*state_.pending);
}

std::optional<PushChoice> Picker::push_first(const model::Scene& seen, const ObjectGroup& group,
                                             const grasp::Grasp& grasp, const plan::PlannerOptions& planner,
                                             const physics::PhysicsOptions& physics, AttemptRecord& a) const {
  const PickingOptions& o = state_.options;
  // pushes are the multi+push mode's, never on a grasp planned without the landing limit,
  // and at most max_in_a_row in a row.
  if (o.mode != PickMode::multi_push || a.landing_limit_lifted) return std::nullopt;
  std::size_t in_a_row = 0;
  for (auto it = state_.result.attempts.rbegin(); it != state_.result.attempts.rend() && it->push; ++it) ++in_a_row;
  if (in_a_row >= o.push.max_in_a_row) return std::nullopt;
  // the motion time alone: a measured planning time would make the choice depend on the machine.
  const GraspNow now{group, o.motion_time_s, grasp};
  const PushSearch search = plan_push(seen, now, planner, physics, o.push);
  a.planning_time_s += search.planning_time_s;
  a.simulations += search.simulated;
  return search.choice;
}

PickingResult Picker::result() const {
  PickingResult r = state_.result;
  r.objects_left = state_.on_table;
  if (!state_.stopped) {
    r.stop_detail = state_.pending ? "attempt " + std::to_string(state_.pending->index) + " waits for its outcome"
                                   : "the run goes on";
  }
  r.stop_detail += end_detail(r.objects_left, r.fell_off);
  return r;
}

}  // namespace mog::pick
