#pragma once
// JSON forms of simulations and plans.

#include "mog/io/json_read.hpp"
#include "mog/model/scene.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::io {

/// verdict, failure (its kind), reason, held (ids), final_gap, gap_criterion_met, steps, sim_time_s,
/// wall_time_s, final_poses {id: [x, y, theta]}.
Json simulation_to_json(const model::Scene& scene, const physics::SimulationResult& r);

/// method, found, grasp, group, candidates {generated, collision_free}, filtered,
/// simulated, inconclusive, rank, planning_time_s (and its parts), h_fmin, criterion,
/// simulation (of the answer, or null); predicted_success of the answer with the
/// predicted ranking, verification {verified, simulations, copies_held} when the
/// answer was verified on perturbed copies, and landing_risk (of the answer, or null),
/// least_landing_risk and landing_filtered when some pose was uncertain.
Json plan_to_json(const model::Scene& scene, const plan::PlanResult& r, physics::SuccessCriterion criterion);

}  // namespace mog::io
