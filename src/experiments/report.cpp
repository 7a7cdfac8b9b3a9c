#include "mog/experiments/report.hpp"

#include <cstdio>

#include "mog/experiments/records.hpp"
#include "mog/io/options_json.hpp"
#include "mog/io/pick_json.hpp"

namespace mog::experiments {

io::Json summary_to_json(const Summary& s) {
  return io::Json{{"n", s.n}, {"mean", s.mean}, {"median", s.median}, {"ci95", s.ci95}, {"min", s.min}, {"max", s.max}};
}

namespace {

io::Json method_to_json(const MethodSummary& m) {
  io::Json j = io::Json::object();
  j["method"] = std::string(plan::to_string(m.method));
  if (m.objects != 0) j["objects"] = m.objects;
  j["plans"] = m.plans;
  j["found"] = m.found;
  j["found_rate"] = m.plans > 0 ? static_cast<double>(m.found) / static_cast<double>(m.plans) : 0.0;
  j["planning_time_s"] = summary_to_json(m.planning_time_s);
  j["simulations_per_plan"] = summary_to_json(m.simulations);
  j["simulation_wall_time_s"] = summary_to_json(m.simulation_time_s);
  return j;
}

}  // namespace

io::Json planning_to_json(const PlanningExperimentResult& r, bool records) {
  const PlanningExperimentOptions& o = r.options;
  io::Json opts = io::Json::object();
  opts["object_counts"] = o.run.object_counts;
  opts["combinations"] = o.run.combinations;
  opts["scenes_per_combination"] = o.run.scenes_per_combination;
  io::Json methods = io::Json::array();
  for (const plan::Method m : o.methods) methods.push_back(std::string(plan::to_string(m)));
  opts["methods"] = std::move(methods);
  opts["seed"] = o.run.seed;
  opts["criterion"] = std::string(physics::to_string(o.run.physics.criterion));
  opts["positions"] = o.run.candidates.num_positions;
  opts["orientations"] = o.run.candidates.num_orientations;
  io::Json j = io::Json::object();
  j["experiment"] = "planning";
  j["options"] = std::move(opts);
  io::Json overall = io::Json::array();
  for (const MethodSummary& m : r.by_method) overall.push_back(method_to_json(m));
  j["methods"] = std::move(overall);
  j["speedup_gp_over_rand_phys"] = r.speedup_gp_over_rand_phys;
  j["scenes_missed_by_gp"] = r.missed_by_gp;
  io::Json per = io::Json::array();
  for (const MethodSummary& m : r.by_method_and_objects) per.push_back(method_to_json(m));
  j["by_objects"] = std::move(per);
  if (records) {
    io::Json list = io::Json::array();
    for (const PlanRecord& p : r.records) {
      list.push_back({{"objects", p.objects}, {"scene", p.scene}, {"method", std::string(plan::to_string(p.method))},
                      {"found", p.found}, {"collision_free", p.collision_free}, {"filtered", p.filtered},
                      {"simulated", p.simulated}, {"inconclusive", p.inconclusive},
                      {"planning_time_s", p.planning_time_s}});
    }
    j["records"] = std::move(list);
  }
  return j;
}

std::string planning_to_csv(const PlanningExperimentResult& r) {
  std::string csv = "objects,scene,method,found,collision_free,filtered,simulated,inconclusive,planning_time_s\n";
  for (const PlanRecord& p : r.records) {
    char line[256];
    std::snprintf(line, sizeof line, "%zu,%zu,%s,%d,%zu,%zu,%zu,%zu,%.6f\n", p.objects, p.scene,
                  std::string(plan::to_string(p.method)).c_str(), p.found ? 1 : 0, p.collision_free, p.filtered,
                  p.simulated, p.inconclusive, p.planning_time_s);
    csv += line;
  }
  return csv;
}

namespace {


io::Json counts_to_json(const ConditionCounts& c) {
  io::Json j = io::Json::object();
  if (c.objects != 0) j["objects"] = c.objects;
  j["scenes"] = c.scenes;
  j["candidates"] = c.candidates;
  j["candidates_per_scene"] = share(c.candidates, c.scenes);
  j["successes"] = c.successes;
  j["negatives"] = c.negatives;
  j["inconclusive"] = c.inconclusive;
  j["true_negatives_predicted"] = {{"area", share(c.area_predicted, c.negatives)},
                                   {"diameter", share(c.diameter_predicted, c.negatives)},
                                   {"diameter_only", share(c.either_predicted - c.area_predicted, c.negatives)},
                                   {"either", share(c.either_predicted, c.negatives)},
                                   {"both", share(c.both_predicted, c.negatives)}};
  j["false_negatives"] = {{"either", c.false_negatives},
                          {"area", c.area_false_negatives},
                          {"diameter", c.diameter_false_negatives}};
  return j;
}

}  // namespace

io::Json conditions_to_json(const ConditionsExperimentResult& r) {
  const ConditionsExperimentOptions& o = r.options;
  io::Json j = io::Json::object();
  j["experiment"] = "conditions";
  j["options"] = {{"object_counts", o.run.object_counts},
                  {"combinations", o.run.combinations},
                  {"scenes_per_combination", o.run.scenes_per_combination},
                  {"seed", o.run.seed},
                  {"criterion", std::string(physics::to_string(o.run.physics.criterion))},
                  {"positions", o.run.candidates.num_positions},
                  {"orientations", o.run.candidates.num_orientations}};
  j["overall"] = counts_to_json(r.overall);
  io::Json per = io::Json::array();
  for (const ConditionCounts& c : r.by_objects) per.push_back(counts_to_json(c));
  j["by_objects"] = std::move(per);
  return j;
}

namespace {

io::Json failures_to_json(const std::map<std::string, std::size_t>& failures) {
  io::Json j = io::Json::object();
  for (const auto& [kind, n] : failures) j[kind] = n;
  return j;
}

io::Json landing_bin_json(const LandingBin& b) {
  const double n = static_cast<double>(b.attempts);
  return io::Json{{"risk", io::Json::array({b.lo, b.hi})},
                  {"attempts", b.attempts},
                  {"predicted_mean", b.attempts > 0 ? b.predicted_sum / n : 0.0},
                  {"expected_landings", b.predicted_sum},
                  {"landed", b.landed},
                  {"landed_share", share(b.landed, b.attempts)}};
}

io::Json picking_metrics_json(const pick::PickingMetrics& m) {
  return io::Json{{"attempts", m.attempts},
                  {"successful_attempts", m.successful_attempts},
                  {"pushes", m.pushes},
                  {"success_rate_percent", m.success_rate_percent},
                  {"objects_picked", m.objects_picked},
                  {"objects_total", m.objects_total},
                  {"picked_percent", m.picked_percent},
                  {"pph", m.pph},
                  {"objects_per_successful_attempt", m.objects_per_successful_attempt},
                  {"planning_time_mean_s", m.planning_time_mean_s},
                  {"planning_time_max_s", m.planning_time_max_s}};
}

}  // namespace

io::Json picking_to_json(const PickingExperimentResult& r, bool records) {
  const PickingExperimentOptions& o = r.options;
  io::Json j = io::Json::object();
  j["experiment"] = "picking";
  io::Json modes = io::Json::array();
  for (const pick::PickMode m : o.modes) modes.push_back(std::string(pick::to_string(m)));
  j["options"] = {{"tables", o.tables},
                  {"seed", o.seed},
                  {"modes", std::move(modes)},
                  {"objects", o.table.objects},
                  {"motion_time_s", o.picking.motion_time_s},
                  {"max_attempts", o.picking.max_attempts},
                  {"pose_noise", io::pose_sigma_to_json(o.picking.camera.noise)},
                  {"criterion", std::string(physics::to_string(o.picking.planner_physics.criterion))},
                  {"ranking", std::string(grasp::to_string(o.picking.planner.ranking))},
                  {"pose_sigma", o.picking.planner.pose_sigma ? io::pose_sigma_to_json(*o.picking.planner.pose_sigma)
                                                              : io::Json(nullptr)},
                  {"plant_object_friction", o.cell.physics.object_friction},
                  {"plant_table_friction", o.cell.physics.table_friction},
                  {"plant_jaw_friction", o.cell.physics.jaw_friction},
                  {"arm_speed_mps", o.cell.arm_speed_mps}};
  for (const PickingModeSummary& s : r.by_mode) {
    io::Json m = io::Json::object();
    m["tables"] = s.tables;
    m["success_rate_percent"] = summary_to_json(s.success_rate_percent);
    m["picked_percent"] = summary_to_json(s.picked_percent);
    m["pph"] = summary_to_json(s.pph);
    m["objects_per_successful_attempt"] = s.objects_per_successful_attempt;
    m["attempts"] = s.attempts_total;
    m["attempts_per_table"] = summary_to_json(s.attempts);
    m["successful_attempts"] = s.successful_attempts;
    m["objects_picked"] = s.objects_picked;
    m["planning_time_per_attempt_s"] = summary_to_json(s.planning_time_s);
    m["attempt_planning_time_s"] = summary_to_json(s.attempt_planning_time_s);
    m["tables_cleared"] = s.tables_cleared;
    m["failed_attempts"] = failures_to_json(s.failures);
    m["landings"] = s.landings;
    if (s.pph_over_single > 0.0) m["pph_over_single"] = s.pph_over_single;
    m["group_sizes"] = s.group_sizes;
    m["pushes_per_table"] = summary_to_json(s.pushes);
    m["push_time_per_table_s"] = summary_to_json(s.push_time_s);
    // what the mode planned with (multi+push has its own defaults: pick::mode_planner).
    pick::PickingOptions as_run = o.picking;
    as_run.mode = s.mode;
    m["planner"] = io::mode_planner_to_json(as_run);
    if (s.landing_total.attempts > 0) {
      // the planner's predicted landing risk against the landings the cell observed.
      io::Json bins = io::Json::array();
      for (const LandingBin& b : s.landing_calibration) bins.push_back(landing_bin_json(b));
      m["landing_calibration"] = {{"bins", std::move(bins)}, {"all", landing_bin_json(s.landing_total)}};
      m["landing_limit_lifted"] = s.landing_limit_lifted;
    }
    j[std::string(pick::to_string(s.mode))] = std::move(m);
  }
  j["pph_ratio"] = r.pph_ratio;
  j["wall_time_s"] = r.wall_time_s;
  if (records) {
    io::Json list = io::Json::array();
    for (const PickingRunRecord& p : r.records) {
      io::Json rec = picking_metrics_json(p.metrics);
      rec["table"] = p.table;
      rec["mode"] = std::string(pick::to_string(p.mode));
      rec["stop"] = std::string(pick::to_string(p.stop));
      rec["objects_left"] = p.objects_left;
      rec["fell_off"] = p.fell_off;
      rec["failed_attempts"] = failures_to_json(p.failures);
      rec["wall_time_s"] = p.wall_time_s;
      list.push_back(std::move(rec));
    }
    j["records"] = std::move(list);
  }
  return j;
}

std::string picking_to_csv(const PickingExperimentResult& r) {
  std::string csv =
      "table,mode,attempts,successful_attempts,success_rate_percent,objects_picked,picked_percent,pph,planning_time_mean_s,"
      "stop\n";
  for (const PickingRunRecord& p : r.records) {
    char line[256];
    std::snprintf(line, sizeof line, "%zu,%s,%zu,%zu,%.4f,%zu,%.4f,%.4f,%.6f,%s\n", p.table,
                  std::string(pick::to_string(p.mode)).c_str(), p.metrics.attempts, p.metrics.successful_attempts,
                  p.metrics.success_rate_percent, p.metrics.objects_picked, p.metrics.picked_percent, p.metrics.pph,
                  p.metrics.planning_time_mean_s, std::string(pick::to_string(p.stop)).c_str());
    csv += line;
  }
  return csv;
}

std::string conditions_to_csv(const ConditionsExperimentResult& r) {
  std::string csv = "objects,scene";
  for (const ConditionCounter& k : kConditionCounters) csv.append(",").append(k.name);
  csv += '\n';
  for (const SceneConditionCounts& c : r.scenes) {
    csv.append(std::to_string(c.objects)).append(",").append(std::to_string(c.scene));
    for (const ConditionCounter& k : kConditionCounters) csv.append(",").append(std::to_string(c.counts.*k.member));
    csv += '\n';
  }
  return csv;
}


io::Json robustness_to_json(const RobustnessExperimentResult& r, bool records) {
  const RobustnessExperimentOptions& o = r.options;
  io::Json noise = io::Json::array();
  for (const model::PoseSigma& s : o.noise) noise.push_back({{"xy", s.xy_m}, {"theta", s.theta_rad}});
  io::Json planners = io::Json::array();
  for (const RobustnessPlanner& p : o.planners) planners.push_back(p.name());
  io::Json j = io::Json::object();
  j["experiment"] = "robustness";
  j["options"] = {{"object_counts", o.run.object_counts},
                  {"combinations", o.run.combinations},
                  {"scenes_per_combination", o.run.scenes_per_combination},
                  {"noise", noise},
                  {"planners", planners},
                  {"seed", o.run.seed},
                  {"criterion", std::string(physics::to_string(o.run.physics.criterion))}};
  io::Json rows = io::Json::array();
  for (const RobustnessSummary& s : r.summaries) {
    rows.push_back({{"noise", noise[s.noise]},
                    {"planner", o.planners[s.planner].name()},
                    {"observations", s.observations},
                    {"planned", s.planned},
                    {"planned_share", share(s.planned, s.observations)},
                    {"found", s.found},
                    {"held", s.held},
                    {"held_share_of_returned", share(s.held, s.found)},
                    {"simulations_per_plan", summary_to_json(s.simulations)},
                    {"planning_time_s", summary_to_json(s.planning_time_s)}});
  }
  j["results"] = std::move(rows);
  if (records) {
    io::Json list = io::Json::array();
    for (const RobustnessRecord& p : r.records) {
      list.push_back({{"objects", p.objects}, {"scene", p.scene}, {"noise", p.noise},
                      {"planner", o.planners[p.planner].name()}, {"planned", p.planned}, {"found", p.found},
                      {"held", p.held}, {"max_adjustment", p.max_adjustment_m}, {"simulated", p.simulated},
                      {"verification_simulations", p.verification_simulations},
                      {"planning_time_s", p.planning_time_s}});
    }
    j["records"] = std::move(list);
  }
  return j;
}

}  // namespace mog::experiments
