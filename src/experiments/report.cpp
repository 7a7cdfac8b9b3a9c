#include "mog/experiments/report.hpp"

#include <cstdio>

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
  opts["object_counts"] = o.object_counts;
  opts["combinations"] = o.combinations;
  opts["scenes_per_combination"] = o.scenes_per_combination;
  io::Json methods = io::Json::array();
  for (const plan::Method m : o.methods) methods.push_back(std::string(plan::to_string(m)));
  opts["methods"] = std::move(methods);
  opts["seed"] = o.seed;
  opts["criterion"] = std::string(physics::to_string(o.physics.criterion));
  opts["positions"] = o.candidates.num_positions;
  opts["orientations"] = o.candidates.num_orientations;
  opts["ranking"] = std::string(grasp::to_string(o.ranking));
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
  j["options"] = {{"object_counts", o.object_counts},
                  {"combinations", o.combinations},
                  {"scenes_per_combination", o.scenes_per_combination},
                  {"seed", o.seed},
                  {"criterion", std::string(physics::to_string(o.physics.criterion))},
                  {"positions", o.candidates.num_positions},
                  {"orientations", o.candidates.num_orientations}};
  j["overall"] = counts_to_json(r.overall);
  io::Json per = io::Json::array();
  for (const ConditionCounts& c : r.by_objects) per.push_back(counts_to_json(c));
  j["by_objects"] = std::move(per);
  return j;
}

io::Json robustness_to_json(const RobustnessExperimentResult& r, bool records) {
  const RobustnessExperimentOptions& o = r.options;
  io::Json noise = io::Json::array();
  for (const model::PoseSigma& s : o.noise) noise.push_back({{"xy", s.xy_m}, {"theta", s.theta_rad}});
  io::Json planners = io::Json::array();
  for (const RobustnessPlanner& p : o.planners) planners.push_back(p.name());
  io::Json j = io::Json::object();
  j["experiment"] = "robustness";
  j["options"] = {{"object_counts", o.object_counts},
                  {"combinations", o.combinations},
                  {"scenes_per_combination", o.scenes_per_combination},
                  {"noise", noise},
                  {"planners", planners},
                  {"seed", o.seed},
                  {"criterion", std::string(physics::to_string(o.physics.criterion))}};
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
