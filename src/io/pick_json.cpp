#include "mog/io/pick_json.hpp"

#include "mog/grasp/ranking.hpp"
#include "mog/io/rgbd_camera_json.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/options_json.hpp"
#include "mog/io/robot_json.hpp"
#include "mog/io/timing_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {


Json execution_to_json(const physics::Execution& e) {
  Json j = Json::object();
  j["outcome"] = std::string(physics::to_string(e.outcome));
  j["failure"] = std::string(physics::to_string(e.failure.kind));
  j["reason"] = e.reason;
  j["picked"] = e.picked;
  j["dropped"] = e.dropped;
  j["fell_off"] = e.fell_off;
  j["moved"] = e.moved;
  j["adjusted"] = e.adjusted;
  j["max_adjustment"] = e.max_adjustment_m;
  j["simulated_objects"] = e.simulated_objects;
  j["steps"] = e.steps;
  j["sim_time_s"] = e.sim_time_s;
  write_timing(j, e.timing);
  return j;
}

physics::AttemptOutcome outcome_from_json(const Json& j, const std::string& path) {
  if (const std::optional<physics::AttemptOutcome> o = physics::parse_attempt_outcome(require_string(j, path))) return *o;
  throw InputError({}, path, "unknown outcome " + brief(j) + " (" + physics::attempt_outcome_names() + ")");
}

physics::FailureKind failure_kind_from_json(const Json& j, const std::string& path) {
  if (const std::optional<physics::FailureKind> k = physics::parse_failure_kind(require_string(j, path))) return *k;
  throw InputError({}, path, "unknown failure " + brief(j) + " (" + physics::failure_kind_names() + ")");
}

namespace {

std::vector<std::string> ids_from_json(const Json& j, const std::string& path) {
  const Json& a = require_array(j, path);
  std::vector<std::string> ids;
  ids.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) ids.push_back(require_string(a[i], path_index(path, i)));
  return ids;
}

std::size_t size_from_json(const Json& j, const std::string& path) { return static_cast<std::size_t>(require_uint(j, path)); }

}  // namespace

physics::Execution execution_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j,
                      {"outcome", "failure", "reason", "picked", "dropped", "fell_off", "moved", "adjusted", "max_adjustment",
                       "simulated_objects", "steps", "sim_time_s", "wall_time_s"},
                      path);
  physics::Execution e;
  e.outcome = outcome_from_json(require_field(j, "outcome", path), path_key(path, "outcome"));
  const auto at = [&](const char* key) { return path_key(path, key); };
  if (const Json* v = optional_field(j, "reason")) e.reason = require_string(*v, at("reason"));
  // without "failure" (a cell that says why in words only, or a file from before it): the
  // reason's text is all there is.
  e.failure.kind = e.outcome == physics::AttemptOutcome::picked ? physics::FailureKind::none : physics::FailureKind::unspecified;
  if (const Json* v = optional_field(j, "failure")) e.failure.kind = failure_kind_from_json(*v, at("failure"));
  if (e.failure.kind == physics::FailureKind::unspecified) e.failure.detail = e.reason;
  for (const auto& [key, ids] : {std::pair{"picked", &e.picked}, std::pair{"dropped", &e.dropped},
                                 std::pair{"fell_off", &e.fell_off}, std::pair{"moved", &e.moved},
                                 std::pair{"adjusted", &e.adjusted}}) {
    if (const Json* v = optional_field(j, key)) *ids = ids_from_json(*v, at(key));
  }
  for (const auto& [key, value] : {std::pair{"max_adjustment", &e.max_adjustment_m}, std::pair{"sim_time_s", &e.sim_time_s},
                                   std::pair{"wall_time_s", &e.timing.wall_s}}) {
    if (const Json* v = optional_field(j, key)) *value = require_number(*v, at(key));
  }
  if (const Json* v = optional_field(j, "simulated_objects")) e.simulated_objects = size_from_json(*v, at("simulated_objects"));
  if (const Json* v = optional_field(j, "steps")) e.steps = size_from_json(*v, at("steps"));
  return e;
}

Json push_to_json(const physics::Push& p) {
  return Json{{"start", Json::array({p.start.x, p.start.y})}, {"direction", p.direction_rad}, {"length", p.length_m}};
}

physics::Push push_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"start", "direction", "length"}, path);
  const std::string sp = path_key(path, "start");
  const Json& s = require_array(require_field(j, "start", path), sp);
  if (s.size() != 2) throw InputError({}, sp, "must be [x, y] (m), got " + brief(s));
  physics::Push p;
  p.start = {require_number(s[0], path_index(sp, 0)), require_number(s[1], path_index(sp, 1))};
  p.direction_rad = require_number(require_field(j, "direction", path), path_key(path, "direction"));
  p.length_m = require_number(require_field(j, "length", path), path_key(path, "length"));
  if (!(p.length_m > 0.0 && p.length_m <= 1.0)) {
    throw InputError({}, path_key(path, "length"), "a push's length must lie in (0, 1] m, got " + brief(require_field(j, "length", path)));
  }
  return p;
}

pick::AttemptRecord attempt_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  const auto at = [&](const char* key) { return path_key(path, key); };
  const auto field = [&](const char* key) -> const Json& { return require_field(j, key, path); };
  pick::AttemptRecord a;
  a.index = size_from_json(field("attempt"), at("attempt"));
  a.group = ids_from_json(field("group"), at("group"));
  const Json& g = require_array(field("grasp"), at("grasp"));
  if (g.size() != 3) throw InputError({}, at("grasp"), "must be [x, y, theta] (m, m, rad), got " + brief(g));
  a.grasp = {require_number(g[0], path_index(at("grasp"), 0)), require_number(g[1], path_index(at("grasp"), 1)),
             require_number(g[2], path_index(at("grasp"), 2))};
  if (const Json* v = optional_field(j, "push")) {
    a.push = push_from_json(*v, at("push"));
    a.pushed = require_string(field("pushed"), at("pushed"));
    if (has_robot_push(j)) a.robot_push = read_robot_push(j, path, *a.push);
  }
  a.planning_time_s = require_number(field("planning_time_s"), at("planning_time_s"));
  a.motion_time_s = require_number(field("motion_time_s"), at("motion_time_s"));
  a.groups_planned = size_from_json(field("groups_planned"), at("groups_planned"));
  a.simulations = size_from_json(field("simulations"), at("simulations"));
  a.objects_before = size_from_json(field("objects_before"), at("objects_before"));
  a.objects_after = size_from_json(field("objects_after"), at("objects_after"));
  a.observation_adjustment_m = require_number(field("observation_adjustment"), at("observation_adjustment"));
  if (const Json* v = optional_field(j, "landing_risk")) {
    a.landing_risk = require_number(*v, at("landing_risk"));
    a.landing_limit_lifted = require_bool(field("landing_limit_lifted"), at("landing_limit_lifted"));
  }
  if (const Json* v = optional_field(j, "perception")) {
    const std::string pp = at("perception");
    require_object(*v, pp);
    const auto pf = [&](const char* key) -> const Json& { return require_field(*v, key, pp); };
    pick::PerceptionReport p;
    p.found = size_from_json(pf("found"), path_key(pp, "found"));
    p.missing = ids_from_json(pf("missing"), path_key(pp, "missing"));
    p.unexpected = ids_from_json(pf("unexpected"), path_key(pp, "unexpected"));
    p.unexplained_share = require_number(pf("unexplained_share"), path_key(pp, "unexplained_share"));
    p.render_s = require_number(pf("render_time_s"), path_key(pp, "render_time_s"));
    p.perceive_s = require_number(pf("perception_time_s"), path_key(pp, "perception_time_s"));
    a.perception = std::move(p);
  }
  a.execution = execution_from_json(field("execution"), at("execution"));
  if (has_robot_grasp(j)) a.robot = read_robot_grasp(j, path);
  return a;
}

Json attempt_to_json(const pick::AttemptRecord& a) {
  Json j = Json::object();
  j["attempt"] = a.index;
  j["group"] = a.group;
  j["grasp"] = grasp_to_json(a.grasp);
  if (a.push) {
    j["push"] = push_to_json(*a.push);
    j["pushed"] = a.pushed;
  }
  j["objects_picked"] = a.execution.picked.size();
  j["picked"] = a.execution.picked;
  j["outcome"] = std::string(physics::to_string(a.execution.outcome));
  j["failure"] = std::string(physics::to_string(a.execution.failure.kind));
  j["reason"] = a.execution.reason;
  j["planning_time_s"] = a.planning_time_s;
  if (a.landing_risk) {
    j["landing_risk"] = *a.landing_risk;
    j["landing_limit_lifted"] = a.landing_limit_lifted;
  }
  j["motion_time_s"] = a.motion_time_s;
  j["groups_planned"] = a.groups_planned;
  j["simulations"] = a.simulations;
  j["objects_before"] = a.objects_before;
  j["objects_after"] = a.objects_after;
  j["observation_adjustment"] = a.observation_adjustment_m;
  if (a.perception) {
    const pick::PerceptionReport& p = *a.perception;
    j["perception"] = Json{{"found", p.found},
                           {"missing", p.missing},
                           {"unexpected", p.unexpected},
                           {"unexplained_share", p.unexplained_share},
                           {"render_time_s", p.render_s},
                           {"perception_time_s", p.perceive_s}};
  }
  j["execution"] = execution_to_json(a.execution);
  if (a.robot) write_robot_grasp(j, *a.robot, a.group);
  if (a.robot_push) write_robot_push(j, *a.robot_push);
  return j;
}

Json metrics_to_json(const pick::PickingMetrics& m) {
  Json j = Json::object();
  j["attempts"] = m.attempts;
  j["successful_attempts"] = m.successful_attempts;
  j["pushes"] = m.pushes;
  j["push_time_s"] = m.push_time_s;
  j["success_rate_percent"] = m.success_rate_percent;
  j["objects_total"] = m.objects_total;
  j["objects_picked"] = m.objects_picked;
  j["picked_percent"] = m.picked_percent;
  j["pph"] = m.pph;
  j["objects_per_successful_attempt"] = m.objects_per_successful_attempt;
  j["attempt_time_s"] = m.attempt_time_s;
  j["planning_time_s"] = Json{{"mean", m.planning_time_mean_s}, {"max", m.planning_time_max_s}, {"total", m.planning_time_total_s}};
  return j;
}

Json picking_to_json(const pick::PickingResult& r, bool attempts_log) {
  Json j = Json::object();
  j["mode"] = std::string(pick::to_string(r.mode));
  const Json metrics = metrics_to_json(pick::compute_metrics(r));
  for (const auto& [key, value] : metrics.items()) j[key] = value;
  j["objects_left"] = r.objects_left;
  j["fell_off"] = r.fell_off;
  j["stop"] = Json{{"reason", std::string(pick::to_string(r.stop))}, {"detail", r.stop_detail}};
  j["final_planning_time_s"] = r.final_planning_time_s;
  j["wall_time_s"] = r.wall_time_s;
  if (attempts_log) {
    Json log = Json::array();
    for (const pick::AttemptRecord& a : r.attempts) log.push_back(attempt_to_json(a));
    j["attempts_log"] = std::move(log);
  }
  return j;
}

Json mode_planner_to_json(const pick::PickingOptions& o) {
  return Json{{"criterion", std::string(physics::to_string(pick::mode_planner_physics(o).criterion))},
              {"friction_model", std::string(physics::to_string(pick::mode_friction_model(o)))},
              {"object_orientations", pick::mode_planner(o).candidates.object_orientations}};
}

Json picking_options_to_json(const pick::PickingOptions& o) {
  Json j = Json::object();
  j["mode"] = std::string(pick::to_string(o.mode));
  j["seed"] = o.seed;
  j["motion_time_s"] = o.motion_time_s;
  j["max_attempts"] = o.max_attempts;
  j["time_limit_s"] = o.time_limit_s;
  j["pose_noise"] = pose_sigma_to_json(o.camera.noise);
  j["overlap_tolerance"] = o.camera.resolve.overlap_tolerance_m;
  if (o.camera.kind == pick::CameraKind::rgbd) j["perception"] = rgbd_camera_options_to_json(o.camera.rgbd);
  j["planner"] = Json{{"method", std::string(plan::to_string(o.planner.method))},
                      {"positions", o.planner.candidates.num_positions},
                      {"orientations", o.planner.candidates.num_orientations},
                      {"ranking", std::string(grasp::to_string(o.planner.ranking))}};
  j["planner"].update(mode_planner_to_json(o));
  if (o.planner.pose_sigma) {
    j["planner"]["pose_sigma"] = pose_sigma_to_json(*o.planner.pose_sigma);
    j["planner"]["max_landing_risk"] = o.planner.max_landing_risk;
  }
  if (o.robot) j["robot"] = robot_to_json(*o.robot);
  return j;
}

}  // namespace mog::io
