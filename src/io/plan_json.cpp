#include "mog/io/plan_json.hpp"

#include "mog/io/grasp_json.hpp"
#include "mog/io/timing_json.hpp"

namespace mog::io {

Json simulation_to_json(const model::Scene& scene, const physics::SimulationResult& r) {
  Json j = Json::object();
  j["verdict"] = std::string(physics::to_string(r.verdict));
  j["criterion"] = std::string(physics::to_string(r.criterion));
  j["failure"] = std::string(physics::to_string(r.failure.kind));
  j["reason"] = r.reason;
  j["held"] = ids_to_json(scene, r.held);
  j["final_gap"] = r.final_gap_m;
  j["h_fmin"] = r.h_fmin_m;
  j["gap_criterion_met"] = r.gap_criterion_met;
  j["steps"] = r.steps;
  j["sim_time_s"] = r.sim_time_s;
  write_timing(j, r.timing);
  Json poses = Json::object();
  for (std::size_t i = 0; i < r.final_poses.size() && i < scene.size(); ++i) {
    const geom::Pose2& p = r.final_poses[i];
    poses[scene.object(i).id()] = Json::array({p.x, p.y, p.theta});
  }
  j["final_poses"] = std::move(poses);
  return j;
}

Json plan_to_json(const model::Scene& scene, const plan::PlanResult& r, physics::SuccessCriterion criterion) {
  Json j = Json::object();
  j["method"] = std::string(plan::to_string(r.method));
  j["found"] = r.found;
  j["grasp"] = r.grasp ? grasp_to_json(*r.grasp) : Json(nullptr);
  j["group"] = ids_to_json(scene, r.group);
  j["candidates"] = Json{{"generated", r.generated}, {"collision_free", r.collision_free}};
  j["filtered"] = r.filtered;
  j["simulated"] = r.simulated;
  j["inconclusive"] = r.inconclusive;
  if (r.predicted_success) j["predicted_success"] = *r.predicted_success;
  if (r.landing_risk || r.least_landing_risk) {
    // some pose was uncertain: the answer's landing risk and what the limit skipped.
    j["landing_risk"] = r.landing_risk ? Json(*r.landing_risk) : Json(nullptr);
    j["least_landing_risk"] = r.least_landing_risk ? Json(*r.least_landing_risk) : Json(nullptr);
    j["landing_filtered"] = r.landing_filtered;
  }
  if (r.copies_held) {
    j["verification"] = Json{{"verified", r.verified},
                             {"simulations", r.verification_simulations},
                             {"copies_held", *r.copies_held}};
  }
  j["rank"] = r.rank ? Json(*r.rank) : Json(nullptr);
  write_timing(j, r.timing);
  j["h_fmin"] = r.h_fmin;
  j["criterion"] = std::string(physics::to_string(criterion));
  j["simulation"] = r.simulation ? simulation_to_json(scene, *r.simulation) : Json(nullptr);
  return j;
}

}  // namespace mog::io
