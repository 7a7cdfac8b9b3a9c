#include "mog/io/picker_json.hpp"

#include <cstdio>
#include <stdexcept>

#include "mog/io/grasp_json.hpp"
#include "mog/io/options_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/robot_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

constexpr const char* kStateFormat = "mog-picker-state";
constexpr std::uint64_t kStateVersion = 1;

std::vector<std::string> ids_from(const Json& j, const std::string& path) {
  const Json& a = require_array(j, path);
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < a.size(); ++i) ids.push_back(require_string(a[i], path_index(path, i)));
  return ids;
}

std::size_t size_from(const Json& j, const std::string& path) { return static_cast<std::size_t>(require_uint(j, path)); }

grasp::Grasp grasp_from(const Json& j, const std::string& path) {
  const Json& a = require_array(j, path);
  if (a.size() != 3) throw InputError({}, path, "must be [x, y, theta] (m, m, rad), got " + brief(a));
  return {require_number(a[0], path_index(path, 0)), require_number(a[1], path_index(path, 1)),
          require_number(a[2], path_index(path, 2))};
}

pick::StopReason stop_from(const Json& j, const std::string& path) {
  const std::string name = require_string(j, path);
  for (const pick::StopReason r : {pick::StopReason::table_clear, pick::StopReason::no_grasp, pick::StopReason::attempt_limit,
                                   pick::StopReason::time_limit, pick::StopReason::observation}) {
    if (name == pick::to_string(r)) return r;
  }
  throw InputError({}, path, "unknown stop reason " + brief(j) + " (table_clear, no_grasp, attempt_limit, time_limit, observation)");
}

// a 64-bit word as hex text: JSON numbers beyond 2^53 do not survive every reader.
std::string hex(std::uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::uint64_t from_hex(const Json& j, const std::string& path) {
  const std::string s = require_string(j, path);
  const bool ok = s.size() == 18 && s[0] == '0' && s[1] == 'x' &&
                  s.find_first_not_of("0123456789abcdef", 2) == std::string::npos;
  if (!ok) throw InputError({}, path, "must be a 64-bit word as \"0x\" and 16 hex digits, got " + brief(j));
  return std::stoull(s.substr(2), nullptr, 16);
}

std::optional<model::PoseSigma> optional_sigma(const Json& j, const std::string& path) {
  if (j.is_null()) return std::nullopt;
  return pose_sigma_from_json(j, path);
}

// the step part of an attempt record as the state keeps a waiting step: its planned
// fields, no outcome.
Json pending_to_json(const pick::AttemptRecord& a) {
  Json j = attempt_to_json(a);
  for (const char* k : {"objects_picked", "picked", "outcome", "failure", "reason", "objects_after", "execution"}) j.erase(k);
  return j;
}

pick::AttemptRecord pending_from_json(const Json& j, const std::string& path) {
  Json full = j;
  full["objects_after"] = 0;
  full["execution"] = Json{{"outcome", "missed"}};
  return attempt_from_json(full, path);
}

}  // namespace

Json step_to_json(const pick::Step& s) {
  Json j = Json::object();
  j["attempt"] = s.attempt;
  j["group"] = s.group;
  j["grasp"] = grasp_to_json(s.grasp);
  if (s.push) {
    j["push"] = push_to_json(*s.push);
    j["pushed"] = s.pushed;
  }
  if (s.robot_push) {
    j["id"] = "attempt " + std::to_string(s.attempt);
    write_robot_push(j, *s.robot_push);
  }
  j["planning_time_s"] = s.planning_time_s;
  j["groups_planned"] = s.groups_planned;
  j["simulations"] = s.simulations;
  j["objects_seen"] = s.objects_seen;
  if (s.robot) {
    j["id"] = "attempt " + std::to_string(s.attempt);
    write_robot_grasp(j, *s.robot, s.group);
  }
  return j;
}

pick::Step step_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  const auto at = [&](const char* key) { return path_key(path, key); };
  const auto field = [&](const char* key) -> const Json& { return require_field(j, key, path); };
  pick::Step s;
  s.attempt = size_from(field("attempt"), at("attempt"));
  s.group = ids_from(field("group"), at("group"));
  s.grasp = grasp_from(field("grasp"), at("grasp"));
  if (const Json* v = optional_field(j, "push")) {
    s.push = push_from_json(*v, at("push"));
    s.pushed = require_string(field("pushed"), at("pushed"));
    if (has_robot_push(j)) s.robot_push = read_robot_push(j, path, *s.push);
  }
  if (const Json* v = optional_field(j, "planning_time_s")) s.planning_time_s = require_number(*v, at("planning_time_s"));
  if (const Json* v = optional_field(j, "groups_planned")) s.groups_planned = size_from(*v, at("groups_planned"));
  if (const Json* v = optional_field(j, "simulations")) s.simulations = size_from(*v, at("simulations"));
  if (const Json* v = optional_field(j, "objects_seen")) s.objects_seen = size_from(*v, at("objects_seen"));
  if (has_robot_grasp(j)) s.robot = read_robot_grasp(j, path);
  return s;
}

pick::StepReport parse_report(std::string_view text, const std::string& source) {
  if (text == "failed") return pick::StepReport::failed();
  if (text == "picked") return pick::StepReport::success();
  constexpr std::string_view prefix = "picked:";
  if (text.substr(0, prefix.size()) == prefix) {
    const std::vector<std::string> ids = parse_id_list(text.substr(prefix.size()), source);
    if (ids.empty()) throw InputError(source, {}, "\"picked:\" must list the ids that reached the bin, e.g. picked:a,b");
    return pick::StepReport::picked(ids);
  }
  throw InputError(source, {},
                   "must be picked:ID,ID,... (those reached the bin), picked (something did) or failed, got \"" +
                       std::string(text) + "\"");
}

Json picking_options_state_to_json(const pick::PickingOptions& o) {
  if (o.planner.success_model != nullptr) {
    throw std::invalid_argument("picking options with a custom success model cannot be written to a state");
  }
  const plan::PlannerOptions& p = o.planner;
  Json planner = Json::object();
  planner["method"] = std::string(plan::to_string(p.method));
  planner["candidates"] = candidate_options_to_json(p.candidates);
  planner["seed"] = p.seed;
  planner["threads"] = p.threads;
  planner["ranking"] = std::string(grasp::to_string(p.ranking));
  planner["min_predicted_success"] = p.min_predicted_success;
  planner["pose_sigma"] = p.pose_sigma ? pose_sigma_to_json(*p.pose_sigma) : Json(nullptr);
  planner["robustness_samples"] = p.robustness_samples;
  planner["verify_copies"] = p.verify_copies;
  planner["verify_candidates"] = p.verify_candidates;
  planner["verify_seed"] = p.verify_seed;
  const model::ObservationOptions& r = o.camera.resolve;
  Json camera = Json{{"noise", pose_sigma_to_json(o.camera.noise)},
                     {"overlap_tolerance", r.overlap_tolerance_m},
                     {"touch_tolerance", r.touch_tolerance_m},
                     {"clearance", r.clearance_m},
                     {"max_rounds", r.max_rounds},
                     {"max_draws", o.camera.max_draws}};
  Json j = Json::object();
  j["mode"] = std::string(pick::to_string(o.mode));
  j["seed"] = o.seed;
  j["motion_time_s"] = o.motion_time_s;
  j["push"] = Json{{"fixed_time_s", o.push.fixed_time_s},
                   {"speed_mps", o.push.speed_mps},
                   {"max_candidates", o.push.max_candidates},
                   {"max_in_a_row", o.push.max_in_a_row},
                   {"clearance_m", o.push.clearance_m},
                   {"stop_short_m", o.push.stop_short_m},
                   {"reach_m", o.push.reach_m},
                   {"gather_reach_m", o.push.gather_reach_m}};
  j["max_attempts"] = o.max_attempts;
  j["time_limit_s"] = o.time_limit_s;
  j["record"] = o.record;
  j["camera"] = std::move(camera);
  j["planner"] = std::move(planner);
  j["planner_physics"] = physics_options_to_json(o.planner_physics);
  j["friction_model"] = friction_model_to_json(o.friction_model);
  j["robot"] = o.robot ? robot_to_json(*o.robot) : Json(nullptr);
  return j;
}

pick::PickingOptions picking_options_state_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j,
                      {"mode", "seed", "motion_time_s", "push", "max_attempts", "time_limit_s", "record", "camera", "planner",
                       "planner_physics", "friction_model", "robot"},
                      path);
  const auto at = [&](const std::string& base, const char* key) { return path_key(base, key); };
  pick::PickingOptions o;
  if (const Json* v = optional_field(j, "mode")) {
    const std::optional<pick::PickMode> m = pick::parse_pick_mode(require_string(*v, at(path, "mode")));
    if (!m) throw InputError({}, at(path, "mode"), "unknown mode " + brief(*v) + " (" + pick::pick_mode_names() + ")");
    o.mode = *m;
  }
  if (const Json* v = optional_field(j, "seed")) o.seed = require_uint(*v, at(path, "seed"));
  if (const Json* v = optional_field(j, "motion_time_s")) o.motion_time_s = require_number(*v, at(path, "motion_time_s"));
  if (const Json* p = optional_field(j, "push")) {
    const std::string pp = at(path, "push");
    require_object(*p, pp);
    reject_unknown_keys(*p,
                        {"fixed_time_s", "speed_mps", "max_candidates", "max_in_a_row", "clearance_m", "stop_short_m",
                         "reach_m", "gather_reach_m"},
                        pp);
    pick::PushOptions& u = o.push;
    for (const auto& [key, value] : {std::pair{"fixed_time_s", &u.fixed_time_s}, std::pair{"speed_mps", &u.speed_mps},
                                     std::pair{"clearance_m", &u.clearance_m}, std::pair{"stop_short_m", &u.stop_short_m},
                                     std::pair{"reach_m", &u.reach_m}, std::pair{"gather_reach_m", &u.gather_reach_m}}) {
      if (const Json* v = optional_field(*p, key)) *value = require_number(*v, at(pp, key));
    }
    if (const Json* v = optional_field(*p, "max_candidates")) u.max_candidates = size_from(*v, at(pp, "max_candidates"));
    if (const Json* v = optional_field(*p, "max_in_a_row")) u.max_in_a_row = size_from(*v, at(pp, "max_in_a_row"));
  }
  if (const Json* v = optional_field(j, "max_attempts")) o.max_attempts = size_from(*v, at(path, "max_attempts"));
  if (const Json* v = optional_field(j, "time_limit_s")) o.time_limit_s = require_number(*v, at(path, "time_limit_s"));
  if (const Json* v = optional_field(j, "record")) o.record = require_bool(*v, at(path, "record"));
  if (const Json* c = optional_field(j, "camera")) {
    const std::string cp = at(path, "camera");
    require_object(*c, cp);
    reject_unknown_keys(*c, {"noise", "overlap_tolerance", "touch_tolerance", "clearance", "max_rounds", "max_draws"}, cp);
    model::ObservationOptions& r = o.camera.resolve;
    if (const Json* v = optional_field(*c, "noise")) o.camera.noise = pose_sigma_from_json(*v, at(cp, "noise"));
    if (const Json* v = optional_field(*c, "overlap_tolerance")) r.overlap_tolerance_m = require_number(*v, at(cp, "overlap_tolerance"));
    if (const Json* v = optional_field(*c, "touch_tolerance")) r.touch_tolerance_m = require_number(*v, at(cp, "touch_tolerance"));
    if (const Json* v = optional_field(*c, "clearance")) r.clearance_m = require_number(*v, at(cp, "clearance"));
    if (const Json* v = optional_field(*c, "max_rounds")) r.max_rounds = size_from(*v, at(cp, "max_rounds"));
    if (const Json* v = optional_field(*c, "max_draws")) o.camera.max_draws = size_from(*v, at(cp, "max_draws"));
  }
  if (const Json* p = optional_field(j, "planner")) {
    const std::string pp = at(path, "planner");
    require_object(*p, pp);
    reject_unknown_keys(*p,
                        {"method", "candidates", "seed", "threads", "ranking", "min_predicted_success", "pose_sigma",
                         "robustness_samples", "verify_copies", "verify_candidates", "verify_seed"},
                        pp);
    plan::PlannerOptions& q = o.planner;
    if (const Json* v = optional_field(*p, "method")) {
      const std::optional<plan::Method> m = plan::parse_method(require_string(*v, at(pp, "method")));
      if (!m) throw InputError({}, at(pp, "method"), "unknown method " + brief(*v));
      q.method = *m;
    }
    if (const Json* v = optional_field(*p, "candidates")) q.candidates = candidate_options_from_json(*v, at(pp, "candidates"));
    if (const Json* v = optional_field(*p, "seed")) q.seed = require_uint(*v, at(pp, "seed"));
    if (const Json* v = optional_field(*p, "threads")) q.threads = size_from(*v, at(pp, "threads"));
    if (const Json* v = optional_field(*p, "ranking")) q.ranking = ranking_from_json(*v, at(pp, "ranking"));
    if (const Json* v = optional_field(*p, "min_predicted_success")) {
      q.min_predicted_success = require_number(*v, at(pp, "min_predicted_success"));
    }
    if (const Json* v = optional_field(*p, "pose_sigma")) q.pose_sigma = optional_sigma(*v, at(pp, "pose_sigma"));
    if (const Json* v = optional_field(*p, "robustness_samples")) q.robustness_samples = size_from(*v, at(pp, "robustness_samples"));
    if (const Json* v = optional_field(*p, "verify_copies")) q.verify_copies = size_from(*v, at(pp, "verify_copies"));
    if (const Json* v = optional_field(*p, "verify_candidates")) q.verify_candidates = size_from(*v, at(pp, "verify_candidates"));
    if (const Json* v = optional_field(*p, "verify_seed")) q.verify_seed = require_uint(*v, at(pp, "verify_seed"));
  }
  if (const Json* v = optional_field(j, "planner_physics")) {
    o.planner_physics = physics_options_from_json(*v, at(path, "planner_physics"));
  }
  o.friction_model = friction_model_from_json(optional_field(j, "friction_model"), at(path, "friction_model"));
  if (const Json* v = optional_field(j, "robot"); v != nullptr && !v->is_null()) o.robot = robot_from_json(*v, at(path, "robot"));
  return o;
}

Json picker_state_to_json(const pick::PickerState& s) {
  Json draws = Json::array();
  for (const std::uint64_t w : s.draws) draws.push_back(hex(w));
  Json last = Json::array();
  for (const auto& [id, p] : s.last_planned) last.push_back(Json{{"id", id}, {"pose", Json::array({p.x, p.y, p.theta})}});
  Json failed = Json::array();
  for (const std::vector<std::string>& g : s.failed) failed.push_back(g);
  Json attempts = Json::array();
  for (const pick::AttemptRecord& a : s.result.attempts) attempts.push_back(attempt_to_json(a));
  Json j = Json::object();
  j["format"] = kStateFormat;
  j["version"] = kStateVersion;
  j["options"] = picking_options_state_to_json(s.options);
  j["draws"] = std::move(draws);
  j["started"] = s.started;
  j["on_table"] = s.on_table;
  j["last_planned"] = std::move(last);
  j["failed"] = std::move(failed);
  j["objects_total"] = s.result.objects_total;
  j["attempts"] = std::move(attempts);
  j["stopped"] = s.stopped;
  j["stop"] = Json{{"reason", std::string(pick::to_string(s.result.stop))}, {"detail", s.result.stop_detail}};
  j["final_planning_time_s"] = s.result.final_planning_time_s;
  j["pending"] = s.pending ? pending_to_json(*s.pending) : Json(nullptr);
  j["pending_report"] = s.pending_report == pick::PendingReport::success ? "success" : "none";
  return j;
}

pick::PickerState picker_state_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j,
                      {"format", "version", "options", "draws", "started", "on_table", "last_planned", "failed",
                       "objects_total", "attempts", "stopped", "stop", "final_planning_time_s", "pending",
                       "pending_report"},
                      path);
  const auto at = [&](const char* key) { return path_key(path, key); };
  const auto field = [&](const char* key) -> const Json& { return require_field(j, key, path); };
  if (require_string(field("format"), at("format")) != kStateFormat) {
    throw InputError({}, at("format"), std::string("must be \"") + kStateFormat + "\": not a picker state");
  }
  if (require_uint(field("version"), at("version")) != kStateVersion) {
    throw InputError({}, at("version"), "must be " + std::to_string(kStateVersion) + ", got " + brief(field("version")));
  }
  pick::PickerState s;
  s.options = picking_options_state_from_json(field("options"), at("options"));
  const Json& draws = require_array(field("draws"), at("draws"));
  if (draws.size() != 4) throw InputError({}, at("draws"), "must be 4 words, got " + brief(draws));
  for (std::size_t i = 0; i < 4; ++i) s.draws[i] = from_hex(draws[i], path_index(at("draws"), i));
  if (s.draws == model::Rng::State{}) throw InputError({}, at("draws"), "the all-zero state is no generator's");
  s.started = require_bool(field("started"), at("started"));
  s.on_table = ids_from(field("on_table"), at("on_table"));
  const Json& last = require_array(field("last_planned"), at("last_planned"));
  for (std::size_t i = 0; i < last.size(); ++i) {
    const std::string ip = path_index(at("last_planned"), i);
    require_object(last[i], ip);
    reject_unknown_keys(last[i], {"id", "pose"}, ip);
    const grasp::Grasp p = grasp_from(require_field(last[i], "pose", ip), path_key(ip, "pose"));
    s.last_planned[require_string(require_field(last[i], "id", ip), path_key(ip, "id"))] = {p.x, p.y, p.theta};
  }
  const Json& failed = require_array(field("failed"), at("failed"));
  for (std::size_t i = 0; i < failed.size(); ++i) s.failed.insert(ids_from(failed[i], path_index(at("failed"), i)));
  s.result.mode = s.options.mode;
  s.result.objects_total = size_from(field("objects_total"), at("objects_total"));
  const Json& attempts = require_array(field("attempts"), at("attempts"));
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    pick::AttemptRecord a = attempt_from_json(attempts[i], path_index(at("attempts"), i));
    if (a.index != i + 1) throw InputError({}, path_key(path_index(at("attempts"), i), "attempt"), "must be " + std::to_string(i + 1));
    s.result.picked.insert(s.result.picked.end(), a.execution.picked.begin(), a.execution.picked.end());
    s.result.fell_off.insert(s.result.fell_off.end(), a.execution.fell_off.begin(), a.execution.fell_off.end());
    s.result.attempts.push_back(std::move(a));
  }
  s.stopped = require_bool(field("stopped"), at("stopped"));
  const Json& stop = require_object(field("stop"), at("stop"));
  s.result.stop = stop_from(require_field(stop, "reason", at("stop")), path_key(at("stop"), "reason"));
  s.result.stop_detail = require_string(require_field(stop, "detail", at("stop")), path_key(at("stop"), "detail"));
  s.result.final_planning_time_s = require_number(field("final_planning_time_s"), at("final_planning_time_s"));
  if (!field("pending").is_null()) {
    s.pending = pending_from_json(field("pending"), at("pending"));
    if (s.pending->index != s.result.attempts.size() + 1) {
      throw InputError({}, path_key(at("pending"), "attempt"), "must be " + std::to_string(s.result.attempts.size() + 1));
    }
  }
  const std::string report = require_string(field("pending_report"), at("pending_report"));
  if (report != "none" && report != "success") {
    throw InputError({}, at("pending_report"), "must be \"none\" or \"success\", got " + brief(field("pending_report")));
  }
  s.pending_report = report == "success" ? pick::PendingReport::success : pick::PendingReport::none;
  return s;
}

}  // namespace mog::io
