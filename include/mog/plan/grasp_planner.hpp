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
#include "mog/grasp/ranking.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/plan/grasp_verifier.hpp"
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

/// The predicted ranking's filter: admissible candidates the model gives less than this
/// success probability are not simulated. 0.01 never dropped the last success of a scene
/// on 2 x 1200 protocol scenes the model was not fitted on (docs/design.md, "Ranking").
inline constexpr double kDefaultMinPredictedSuccess = 0.01;

/// The landing filter: filtering methods skip candidates whose landing risk (the
/// probability that an open jaw comes down on an object, grasp/landing_risk.hpp) is above
/// this. Chosen from picking runs at 1 mm / 1 degree and 2 mm / 2 degrees of camera error
/// (docs/design.md, "Landing risk").
inline constexpr double kDefaultMaxLandingRisk = 0.05;

struct PlannerOptions {
  Method method = Method::gp;
  grasp::CandidateOptions candidates;
  std::uint64_t seed = 0;   ///< the random order of rand-phys and rand-fil-phys
  /// Simulate up to this many candidates at once; the answer is still the first success
  /// in the method's order, so it does not depend on the thread count.
  std::size_t threads = 1;
  /// The order of the ranking methods (gp, rank-phys): the predicted success (default)
  /// or the paper's total area (`area`, which its experiments use).
  grasp::Ranking ranking = grasp::Ranking::predicted;
  /// The model of the predicted ranking; nullptr: the built-in one. Must outlive the plan.
  const grasp::SuccessModel* success_model = nullptr;
  /// Filtering methods with the predicted ranking skip admissible candidates predicted
  /// below this success probability (0: none).
  double min_predicted_success = kDefaultMinPredictedSuccess;
  /// The observation's pose error, of the objects that carry no pose sigma of their own
  /// (SceneObject::pose_sigma, which overrides it). When some pose is uncertain (this
  /// is given and not zero, or an object's own sigma is not zero), every admissible
  /// candidate gets its landing risk (grasp/landing_risk.hpp), filtering methods skip
  /// those above `max_landing_risk`, the predicted ranking averages its predictions over
  /// `robustness_samples` perturbed copies of the scene and weighs them by the chance of
  /// landing in free space, and a grasp that succeeds in simulation is also simulated on
  /// `verify_copies` perturbed copies (GraspVerifier); the first that holds on all is
  /// returned, and after `verify_candidates` successes that do not, the one that held on
  /// the most copies.
  std::optional<model::PoseSigma> pose_sigma;
  /// Filtering methods skip candidates with a larger landing risk (1: none skipped).
  double max_landing_risk = kDefaultMaxLandingRisk;
  std::size_t robustness_samples = 32;  ///< copies the predicted ranking averages over
  std::size_t verify_copies = 4;      ///< perturbed copies per verified grasp
  std::size_t verify_candidates = 3;  ///< successes verified before settling for the best
  std::uint64_t verify_seed = 0;      ///< of the copies
};

/// What a plan's parts took, wall time (s): measured, so kept apart from what was found
/// (model/timing.hpp).
struct PlanTiming {
  double candidates_s = 0.0;       ///< generating, checking and ranking
  double simulator_setup_s = 0.0;  ///< building the physics model
  double planning_s = 0.0;         ///< everything, including the above
  /// Wall time of each simulation counted in PlanResult::simulated, in order.
  std::vector<double> simulations_s;
};

/// What a plan found and what it cost.
struct PlanResult {
  Method method = Method::gp;
  grasp::Ranking ranking = grasp::Ranking::area;  ///< of ranking methods
  std::optional<double> predicted_success;       ///< of the answer, with the predicted ranking
  /// Of the answer, when some pose is uncertain: the probability that its open jaws land
  /// on an object (grasp/landing_risk.hpp).
  std::optional<double> landing_risk;
  /// The smallest landing risk of an admissible candidate, when some pose is uncertain
  /// and there was one: how close the group came to a grasp whose jaws land in free space.
  std::optional<double> least_landing_risk;
  bool found = false;
  std::optional<grasp::Grasp> grasp;
  std::vector<std::size_t> group;       ///< scene indices
  double h_fmin = 0.0;
  std::size_t generated = 0;            ///< candidates generated
  std::size_t collision_free = 0;       ///< of those, not in collision
  std::size_t filtered = 0;             ///< skipped by the conditions before the answer
  /// Of `filtered`, admissible candidates skipped for their landing risk alone.
  std::size_t landing_filtered = 0;
  std::size_t simulated = 0;            ///< simulated, up to and including the answer
  std::size_t inconclusive = 0;         ///< of those, inconclusive
  /// Of `simulated`, those on perturbed copies (pose_sigma): verification.
  std::size_t verification_simulations = 0;
  std::size_t verified = 0;             ///< successes verified on the copies
  std::optional<std::size_t> copies_held;  ///< copies the answer held on, when verified
  /// Position of the answer among the collision-free candidates in the method's order.
  std::optional<std::size_t> rank;
  std::optional<physics::SimulationResult> simulation;  ///< of the answer
  PlanTiming timing;
};

/// Alg. 2 on prepared candidates (ranked by rank_candidates for ranking methods) and a
/// simulator of the same scene; successes are verified on `verifier` when it is given.
PlanResult plan_with(const grasp::GraspEvaluator& evaluator, const grasp::CandidateSet& candidates,
                     const physics::GraspSimulator& simulator, const PlannerOptions& options,
                     const GraspVerifier* verifier = nullptr);

/// The whole planner: candidates for `group` (scene indices) of `scene` with their
/// landing risks (when some pose is uncertain) in the options' ranking, a MuJoCo
/// simulator of the scene around the group, a verifier of perturbed copies when some
/// pose is uncertain, then plan_with. Nothing is simulated, and no simulator built, when
/// no candidate passes a filtering method's filters. timing.planning_s covers all of it.
PlanResult plan_grasp(const model::Scene& scene, std::vector<std::size_t> group, const PlannerOptions& options,
                      const physics::PhysicsOptions& physics_options = {});

/// plan_grasp's analytic stage alone: the best predicted success (1 for an unpredicted
/// ranking) of the candidates a filtering method would simulate, or nullopt when none
/// passes its filters (or, for the other methods, none is collision-free). Nothing is
/// simulated: an estimate of whether `group` has a grasp, at a few hundred microseconds.
std::optional<double> predict_grasp(const model::Scene& scene, std::vector<std::size_t> group,
                                    const PlannerOptions& options, const physics::PhysicsOptions& physics_options = {});

/// The conditions that hold under `physics`' criterion: frictional for lift-frictional
/// (the diameter condition does not hold with friction), both otherwise. plan_grasp
/// filters by them.
grasp::ConditionSet condition_set(const physics::PhysicsOptions& physics);

}  // namespace mog::plan
