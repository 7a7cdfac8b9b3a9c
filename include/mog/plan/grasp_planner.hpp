#pragma once
// The multi-object grasp planner (paper, Alg. 2) and its three baselines (sec. 7.3), on
// one code path: order the collision-free candidates, optionally filter them by the
// two necessary conditions, simulate in order, return the first success.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "mog/grasp/candidates.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::plan {

/// gp: ranked by total area, filtered (the paper's planner). rand_phys: random order,
/// no filter. rank_phys: ranked, no filter. rand_fil_phys: random order, filtered.
enum class Method : std::uint8_t { gp, rand_phys, rank_phys, rand_fil_phys };

/// "gp", "rand-phys", "rank-phys", "rand-fil-phys".
std::string_view to_string(Method m);
std::optional<Method> parse_method(std::string_view text);
/// Whether the method ranks by total area / filters by the conditions.
bool ranks(Method m);
bool filters(Method m);

struct PlannerOptions {
  Method method = Method::gp;
  grasp::CandidateOptions candidates;
  std::uint64_t seed = 0;   ///< the random order of rand-phys and rand-fil-phys
  /// Simulate up to this many candidates at once; the answer is still the first success
  /// in the method's order, so it does not depend on the thread count.
  std::size_t threads = 1;
};

/// What a plan found and what it cost.
struct PlanResult {
  Method method = Method::gp;
  bool found = false;
  std::optional<grasp::Grasp> grasp;
  std::vector<std::size_t> group;       ///< scene indices
  double h_fmin = 0.0;
  std::size_t generated = 0;            ///< candidates generated
  std::size_t collision_free = 0;       ///< of those, not in collision
  std::size_t filtered = 0;             ///< skipped by the conditions before the answer
  std::size_t simulated = 0;            ///< simulated, up to and including the answer
  std::size_t inconclusive = 0;         ///< of those, inconclusive
  /// Position of the answer among the collision-free candidates in the method's order.
  std::optional<std::size_t> rank;
  std::optional<physics::SimulationResult> simulation;  ///< of the answer
  /// Wall time of each simulation counted in `simulated`, in order.
  std::vector<double> simulation_times_s;
  double candidates_time_s = 0.0;       ///< generating, checking and ranking
  double simulator_setup_time_s = 0.0;  ///< building the physics model
  double planning_time_s = 0.0;         ///< everything, including the above
};

/// Alg. 2 on prepared candidates and a simulator of the same scene.
PlanResult plan_with(const grasp::GraspEvaluator& evaluator, const grasp::CandidateSet& candidates,
                     const physics::GraspSimulator& simulator, const PlannerOptions& options);

/// The whole planner: candidates for `group` (scene indices) of `scene`, a MuJoCo
/// simulator of the scene around the group, then plan_with. planning_time_s covers all
/// of it.
PlanResult plan_grasp(const model::Scene& scene, std::vector<std::size_t> group, const PlannerOptions& options,
                      const physics::PhysicsOptions& physics_options = {});

}  // namespace mog::plan
