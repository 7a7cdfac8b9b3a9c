#include "mog/io/pick_json.hpp"

#include "mog/grasp/ranking.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/options_json.hpp"

namespace mog::io {

Json execution_to_json(const physics::Execution& e) {
  Json j = Json::object();
  j["outcome"] = std::string(physics::to_string(e.outcome));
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
  j["wall_time_s"] = e.wall_time_s;
  return j;
}

Json attempt_to_json(const pick::AttemptRecord& a) {
  Json j = Json::object();
  j["attempt"] = a.index;
  j["group"] = a.group;
  j["grasp"] = grasp_to_json(a.grasp);
  j["objects_picked"] = a.execution.picked.size();
  j["picked"] = a.execution.picked;
  j["outcome"] = std::string(physics::to_string(a.execution.outcome));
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
  j["execution"] = execution_to_json(a.execution);
  return j;
}

Json metrics_to_json(const pick::PickingMetrics& m) {
  Json j = Json::object();
  j["attempts"] = m.attempts;
  j["successful_attempts"] = m.successful_attempts;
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

Json picking_options_to_json(const pick::PickingOptions& o) {
  Json j = Json::object();
  j["mode"] = std::string(pick::to_string(o.mode));
  j["seed"] = o.seed;
  j["motion_time_s"] = o.motion_time_s;
  j["max_attempts"] = o.max_attempts;
  j["time_limit_s"] = o.time_limit_s;
  j["pose_noise"] = pose_sigma_to_json(o.camera.noise);
  j["overlap_tolerance"] = o.camera.resolve.overlap_tolerance_m;
  j["planner"] = Json{{"method", std::string(plan::to_string(o.planner.method))},
                      {"positions", o.planner.candidates.num_positions},
                      {"orientations", o.planner.candidates.num_orientations},
                      {"criterion", std::string(physics::to_string(o.planner_physics.criterion))},
                      {"ranking", std::string(grasp::to_string(o.planner.ranking))}};
  if (o.planner.pose_sigma) {
    j["planner"]["pose_sigma"] = pose_sigma_to_json(*o.planner.pose_sigma);
    j["planner"]["max_landing_risk"] = o.planner.max_landing_risk;
  }
  return j;
}

}  // namespace mog::io
