#include "mog/experiments/picking_records.hpp"

#include <utility>
#include <vector>

#include "mog/grasp/ranking.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/options_json.hpp"
#include "mog/io/rgbd_camera_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::experiments {

namespace {

using io::path_index;
using io::path_key;

// named double fields of an options struct, written and read the same way.
using Numbers = std::vector<std::pair<const char*, double*>>;

// the double fields of each part of the options and records, one list for both ways.
Numbers table_numbers(PaperTableOptions& t) {
  return {{"area_size_x_m", &t.area_size_x_m},
          {"area_size_y_m", &t.area_size_y_m},
          {"cluster_separation_m", &t.cluster_separation_m},
          {"cluster_spread_m", &t.cluster_spread_m},
          {"yaw_spread_rad", &t.yaw_spread_rad},
          {"min_gap_m", &t.min_gap_m}};
}

Numbers picking_numbers(pick::PickingOptions& p) {
  return {{"motion_time_s", &p.motion_time_s},
          {"time_limit_s", &p.time_limit_s},
          {"pose_noise_xy_m", &p.camera.noise.xy_m},
          {"pose_noise_theta_rad", &p.camera.noise.theta_rad},
          {"overlap_tolerance_m", &p.camera.resolve.overlap_tolerance_m},
          {"touch_tolerance_m", &p.camera.resolve.touch_tolerance_m},
          {"clearance_m", &p.camera.resolve.clearance_m},
          {"push_fixed_time_s", &p.push.fixed_time_s},
          {"push_speed_mps", &p.push.speed_mps},
          {"push_reach_m", &p.push.reach_m},
          {"push_gather_reach_m", &p.push.gather_reach_m}};
}

Numbers cell_numbers(physics::CellOptions& c) {
  return {{"lift_height_m", &c.lift_height_m},
          {"arm_speed_mps", &c.arm_speed_mps},
          {"arm_acceleration_mps2", &c.arm_acceleration_mps2},
          {"hold_s", &c.hold_s},
          {"settle_s", &c.settle_s},
          {"push_speed_mps", &c.push_speed_mps},
          {"neighbourhood_m", &c.neighbourhood_m}};
}

Numbers run_numbers(PickingRunRecord& r) {
  pick::PickingMetrics& m = r.metrics;
  return {{"success_rate_percent", &m.success_rate_percent},
          {"picked_percent", &m.picked_percent},
          {"attempt_time_s", &m.attempt_time_s},
          {"push_time_s", &m.push_time_s},
          {"pph", &m.pph},
          {"objects_per_successful_attempt", &m.objects_per_successful_attempt},
          {"planning_time_mean_s", &m.planning_time_mean_s},
          {"planning_time_max_s", &m.planning_time_max_s},
          {"planning_time_total_s", &m.planning_time_total_s},
          {"wall_time_s", &r.wall_time_s}};
}

io::Json numbers_to_json(const Numbers& fields) {
  io::Json j = io::Json::object();
  for (const auto& [name, value] : fields) j[name] = *value;
  return j;
}

void numbers_from_json(const io::Json& j, const std::string& path, const Numbers& fields) {
  io::require_object(j, path);
  for (const auto& [name, value] : fields) {
    if (const io::Json* v = io::optional_field(j, name)) *value = io::require_number(*v, path_key(path, name));
  }
}

io::Json rect_to_json(const physics::Rect& r) { return io::Json::array({r.center.x, r.center.y, r.size_x_m, r.size_y_m}); }

physics::Rect rect_from_json(const io::Json& j, const std::string& path) {
  const io::Json& a = io::require_array(j, path);
  if (a.size() != 4) throw InputError({}, path, "expected [x, y, size_x, size_y], got " + io::brief(j));
  double v[4];
  for (std::size_t i = 0; i < 4; ++i) v[i] = io::require_number(a[i], path_index(path, i));
  return {{v[0], v[1]}, v[2], v[3]};
}

std::size_t read_size(const io::Json& obj, std::string_view key, const std::string& path) {
  return static_cast<std::size_t>(io::require_uint(io::require_field(obj, key, path), path_key(path, key)));
}

pick::PickMode read_mode(const io::Json& v, const std::string& path) {
  const std::string name = io::require_string(v, path);
  const std::optional<pick::PickMode> m = pick::parse_pick_mode(name);
  if (!m) throw InputError({}, path, "unknown mode " + io::brief(v) + " (" + pick::pick_mode_names() + ")");
  return *m;
}

}  // namespace

io::Json picking_experiment_options_to_json(const PickingExperimentOptions& o, const model::ObjectLibrary& library) {
  PickingExperimentOptions c = o;  // the field tables below point into it
  io::Json modes = io::Json::array();
  for (const pick::PickMode m : c.modes) modes.push_back(std::string(pick::to_string(m)));
  io::Json table = numbers_to_json(table_numbers(c.table));
  table["objects"] = c.table.objects;
  table["layout"] = std::string(to_string(c.table.layout));
  if (c.table.layout == ClusterLayout::mixed) table["row_share"] = c.table.row_share;
  table["clusters"] = c.table.clusters;
  table["max_draws"] = c.table.max_draws;
  io::Json picking = numbers_to_json(picking_numbers(c.picking));
  picking["max_attempts"] = c.picking.max_attempts;
  picking["max_draws"] = c.picking.camera.max_draws;
  picking["max_rounds"] = c.picking.camera.resolve.max_rounds;
  picking["method"] = std::string(plan::to_string(c.picking.planner.method));
  picking["ranking"] = std::string(grasp::to_string(c.picking.planner.ranking));
  if (c.picking.planner.pose_sigma) {
    // the limit decides the runs only when the planner is told a sigma.
    picking["pose_sigma"] = io::pose_sigma_to_json(*c.picking.planner.pose_sigma);
    picking["max_landing_risk"] = c.picking.planner.max_landing_risk;
  }
  if (c.picking.camera.kind == pick::CameraKind::rgbd) {
    picking["perception"] = io::rgbd_camera_options_to_json(c.picking.camera.rgbd);
  }
  picking["candidates"] = io::candidate_options_to_json(c.picking.planner.candidates);
  picking["planner_physics"] = io::physics_options_to_json(c.picking.planner_physics);
  picking["friction_model"] = io::friction_model_to_json(c.picking.friction_model);
  io::Json cell = numbers_to_json(cell_numbers(c.cell));
  cell["table"] = rect_to_json(c.cell.layout.table);
  cell["bin"] = rect_to_json(c.cell.layout.bin);
  cell["physics"] = io::physics_options_to_json(c.cell.physics);
  return io::Json{{"tables", c.tables},   {"seed", c.seed}, {"modes", std::move(modes)}, {"table", std::move(table)},
                  {"picking", picking},   {"cell", cell},   {"library", io::library_fingerprint(library)}};
}

PickingExperimentOptions picking_experiment_options_from_json(const io::Json& j, const std::string& path) {
  io::require_object(j, path);
  io::reject_unknown_keys(j, {"tables", "seed", "modes", "table", "picking", "cell", "library"}, path);
  PickingExperimentOptions o;
  o.tables = read_size(j, "tables", path);
  o.seed = io::require_uint(io::require_field(j, "seed", path), path_key(path, "seed"));
  const std::string modes_path = path_key(path, "modes");
  const io::Json& modes = io::require_array(io::require_field(j, "modes", path), modes_path);
  o.modes.clear();
  for (std::size_t i = 0; i < modes.size(); ++i) o.modes.push_back(read_mode(modes[i], path_index(modes_path, i)));

  const std::string tp = path_key(path, "table");
  const io::Json& table = io::require_field(j, "table", path);
  numbers_from_json(table, tp, table_numbers(o.table));
  o.table.objects = read_size(table, "objects", tp);
  o.table.clusters = read_size(table, "clusters", tp);
  o.table.max_draws = read_size(table, "max_draws", tp);
  const std::string layout = io::require_string(io::require_field(table, "layout", tp), path_key(tp, "layout"));
  const std::optional<ClusterLayout> l = parse_cluster_layout(layout);
  if (!l) throw InputError({}, path_key(tp, "layout"), "unknown layout \"" + layout + "\" (" + cluster_layout_names() + ")");
  o.table.layout = *l;
  if (const io::Json* v = io::optional_field(table, "row_share")) o.table.row_share = io::require_number(*v, path_key(tp, "row_share"));

  const std::string pp = path_key(path, "picking");
  const io::Json& picking = io::require_field(j, "picking", path);
  numbers_from_json(picking, pp, picking_numbers(o.picking));
  o.picking.max_attempts = read_size(picking, "max_attempts", pp);
  o.picking.camera.max_draws = read_size(picking, "max_draws", pp);
  o.picking.camera.resolve.max_rounds = read_size(picking, "max_rounds", pp);
  const std::string method = io::require_string(io::require_field(picking, "method", pp), path_key(pp, "method"));
  const std::optional<plan::Method> m = plan::parse_method(method);
  if (!m) throw InputError({}, path_key(pp, "method"), "unknown method \"" + method + "\"");
  o.picking.planner.method = *m;
  // runs recorded before the predicted ranking existed planned with the paper's.
  o.picking.planner.ranking = grasp::Ranking::area;
  if (const io::Json* v = io::optional_field(picking, "ranking")) {
    o.picking.planner.ranking = io::ranking_from_json(*v, path_key(pp, "ranking"));
  }
  if (const io::Json* v = io::optional_field(picking, "pose_sigma")) {
    o.picking.planner.pose_sigma = io::pose_sigma_from_json(*v, path_key(pp, "pose_sigma"));
    // runs recorded before the landing limit existed had none.
    o.picking.planner.max_landing_risk = 1.0;
  }
  if (const io::Json* v = io::optional_field(picking, "max_landing_risk")) {
    const std::string lp = path_key(pp, "max_landing_risk");
    o.picking.planner.max_landing_risk = io::require_number(*v, lp);
    if (o.picking.planner.max_landing_risk < 0.0 || o.picking.planner.max_landing_risk > 1.0) {
      throw InputError({}, lp, "a landing limit must lie in [0, 1], got " + io::brief(*v));
    }
  }
  if (const io::Json* v = io::optional_field(picking, "perception")) {
    o.picking.camera.kind = pick::CameraKind::rgbd;
    o.picking.camera.rgbd = io::rgbd_camera_options_from_json(*v, path_key(pp, "perception"));
  }
  o.picking.planner.candidates =
      io::candidate_options_from_json(io::require_field(picking, "candidates", pp), path_key(pp, "candidates"));
  o.picking.planner_physics =
      io::physics_options_from_json(io::require_field(picking, "planner_physics", pp), path_key(pp, "planner_physics"));
  o.picking.friction_model =
      io::friction_model_from_json(io::optional_field(picking, "friction_model"), path_key(pp, "friction_model"));

  const std::string cp = path_key(path, "cell");
  const io::Json& cell = io::require_field(j, "cell", path);
  numbers_from_json(cell, cp, cell_numbers(o.cell));
  o.cell.layout.table = rect_from_json(io::require_field(cell, "table", cp), path_key(cp, "table"));
  o.cell.layout.bin = rect_from_json(io::require_field(cell, "bin", cp), path_key(cp, "bin"));
  o.cell.physics = io::physics_options_from_json(io::require_field(cell, "physics", cp), path_key(cp, "physics"));
  if (const io::Json* lib = io::optional_field(j, "library")) io::require_string(*lib, path_key(path, "library"));
  return o;
}

io::Json picking_run_record_to_json(const PickingRunRecord& r) {
  PickingRunRecord c = r;
  pick::PickingMetrics& m = c.metrics;
  io::Json j = numbers_to_json(run_numbers(c));
  j["table"] = c.table;
  j["mode"] = std::string(pick::to_string(c.mode));
  j["attempts"] = m.attempts;
  j["successful_attempts"] = m.successful_attempts;
  j["pushes"] = m.pushes;
  j["objects_total"] = m.objects_total;
  j["objects_picked"] = m.objects_picked;
  j["stop"] = std::string(pick::to_string(c.stop));
  j["objects_left"] = c.objects_left;
  j["fell_off"] = c.fell_off;
  io::Json failures = io::Json::object();
  for (const auto& [kind, n] : c.failures) failures[kind] = n;
  j["failures"] = std::move(failures);
  io::Json log = io::Json::array();
  for (const PickingAttemptSummary& a : c.attempts) {
    log.push_back({{"landing_risk", a.landing_risk ? io::Json(*a.landing_risk) : io::Json(nullptr)},
                   {"landed", a.landed},
                   {"landing_limit_lifted", a.landing_limit_lifted},
                   {"planning_time_s", a.planning_time_s},
                   {"group_size", a.group_size},
                   {"push", a.push}});
  }
  j["attempt_log"] = std::move(log);
  return j;
}

PickingRunRecord picking_run_record_from_json(const io::Json& j, const std::string& path) {
  PickingRunRecord r;
  pick::PickingMetrics& m = r.metrics;
  numbers_from_json(j, path, run_numbers(r));
  r.table = read_size(j, "table", path);
  r.mode = read_mode(io::require_field(j, "mode", path), path_key(path, "mode"));
  m.attempts = read_size(j, "attempts", path);
  m.successful_attempts = read_size(j, "successful_attempts", path);
  // records written before pushes existed had none.
  if (io::optional_field(j, "pushes") != nullptr) m.pushes = read_size(j, "pushes", path);
  m.objects_total = read_size(j, "objects_total", path);
  m.objects_picked = read_size(j, "objects_picked", path);
  const std::string stop = io::require_string(io::require_field(j, "stop", path), path_key(path, "stop"));
  bool known = false;
  for (const pick::StopReason s : {pick::StopReason::table_clear, pick::StopReason::no_grasp, pick::StopReason::attempt_limit,
                                   pick::StopReason::time_limit, pick::StopReason::observation}) {
    if (pick::to_string(s) == stop) {
      r.stop = s;
      known = true;
    }
  }
  if (!known) throw InputError({}, path_key(path, "stop"), "unknown stop reason \"" + stop + "\"");
  r.objects_left = read_size(j, "objects_left", path);
  r.fell_off = read_size(j, "fell_off", path);
  const std::string fp = path_key(path, "failures");
  const io::Json& failures = io::require_object(io::require_field(j, "failures", path), fp);
  for (const auto& [kind, n] : failures.items()) r.failures[kind] = static_cast<std::size_t>(io::require_uint(n, path_key(fp, kind)));
  // records written before the attempts were kept have none.
  if (const io::Json* log = io::optional_field(j, "attempt_log")) {
    const std::string lp = path_key(path, "attempt_log");
    io::require_array(*log, lp);
    for (std::size_t i = 0; i < log->size(); ++i) {
      const std::string ap = path_index(lp, i);
      const io::Json& a = io::require_object((*log)[i], ap);
      PickingAttemptSummary s;
      const io::Json& risk = io::require_field(a, "landing_risk", ap);
      if (!risk.is_null()) s.landing_risk = io::require_number(risk, path_key(ap, "landing_risk"));
      s.landed = io::require_bool(io::require_field(a, "landed", ap), path_key(ap, "landed"));
      s.landing_limit_lifted =
          io::require_bool(io::require_field(a, "landing_limit_lifted", ap), path_key(ap, "landing_limit_lifted"));
      s.planning_time_s = io::require_number(io::require_field(a, "planning_time_s", ap), path_key(ap, "planning_time_s"));
      // attempts recorded before group sizes and pushes were kept: grasps of unknown size.
      if (io::optional_field(a, "group_size") != nullptr) s.group_size = read_size(a, "group_size", ap);
      if (const io::Json* v = io::optional_field(a, "push")) s.push = io::require_bool(*v, path_key(ap, "push"));
      r.attempts.push_back(s);
    }
  }
  return r;
}

}  // namespace mog::experiments
