#pragma once
// JSON forms of grasps, condition checks and candidate sets.

#include <span>
#include <string>
#include <vector>

#include "mog/grasp/candidates.hpp"
#include "mog/grasp/landing_risk.hpp"
#include "mog/io/json_read.hpp"

namespace mog::io {

Json grasp_to_json(const grasp::Grasp& g);

/// Ids of scene objects by index.
Json ids_to_json(const model::Scene& scene, std::span<const std::size_t> indices);

/// {id: A_i} for a group, in group order.
Json areas_to_json(const model::Scene& scene, std::span<const std::size_t> group, std::span<const double> areas);

/// The result of `mog check`: grasp, group, collision, colliding, h0, h_fmin,
/// diameter_ok, areas, area_ok, admissible, reason; with `landing` (of the same scene,
/// when some pose is uncertain) also landing_risk and landing_objects {id: {left,
/// right}}, the objects that may lie under a jaw and the probability of each jaw.
Json check_to_json(const grasp::GraspEvaluator& evaluator, const grasp::Grasp& g,
                   const grasp::LandingRisk* landing = nullptr);

/// One candidate: grasp, total_area, h0, areas, reason, and predicted_success and
/// landing_risk when the ranking and the planner set them.
Json candidate_to_json(const grasp::GraspEvaluator& evaluator, const grasp::CandidateSet& set,
                       const grasp::Candidate& c);

/// The result of `mog candidates`: group, h_fmin, time_s, scheme, positions,
/// orientations, generated, collision_free, admissible, and candidates (the ranked
/// collision-free ones, then the colliding ones in generation order). `time_s` is what
/// generating them took (s).
Json candidates_to_json(const grasp::GraspEvaluator& evaluator, const grasp::CandidateSet& set,
                        const grasp::CandidateOptions& options, double time_s);

/// Scene indices of the ids in `ids`; the whole scene when `ids` is empty. Throws
/// InputError(source = flag) naming an unknown id and listing the scene's ids.
std::vector<std::size_t> resolve_group(const model::Scene& scene, std::span<const std::string> ids,
                                       const std::string& flag);

}  // namespace mog::io
