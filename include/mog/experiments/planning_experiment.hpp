#pragma once
// The paper's grasp-planning experiment (sec. 7.3, Fig. 9): GP and its baselines on the
// same protocol scenes, timed, with simulations per plan and how often each finds a grasp.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mog/experiments/protocol_run.hpp"
#include "mog/experiments/scene_runner.hpp"
#include "mog/experiments/statistics.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::experiments {

struct PlanningExperimentOptions {
  ProtocolRun run;  ///< the scenes (the paper: 20 draws x 10 placements), candidates and physics
  std::vector<plan::Method> methods{plan::Method::gp, plan::Method::rand_phys, plan::Method::rank_phys,
                                    plan::Method::rand_fil_phys};
  /// The ranking of gp and rank-phys: the paper's area ranking, which its Fig. 9 uses.
  grasp::Ranking ranking = grasp::Ranking::area;
};

/// One plan of one method on one scene.
struct PlanRecord {
  std::size_t objects = 0;
  std::size_t scene = 0;  ///< index within its object count
  plan::Method method = plan::Method::gp;
  bool found = false;
  std::size_t collision_free = 0;
  std::size_t filtered = 0;
  std::size_t simulated = 0;
  std::size_t inconclusive = 0;
  double planning_time_s = 0.0;
  std::vector<double> simulation_times_s;
};

/// Per method (and per object count): planning time, simulations per plan, found rate.
struct MethodSummary {
  plan::Method method = plan::Method::gp;
  std::size_t objects = 0;  ///< 0: every object count
  std::size_t plans = 0;
  std::size_t found = 0;
  Summary planning_time_s;
  Summary simulations;
  Summary simulation_time_s;  ///< one simulation's wall time
};

struct PlanningExperimentResult {
  PlanningExperimentOptions options;
  std::vector<PlanRecord> records;
  std::vector<MethodSummary> by_method;             ///< over every object count
  std::vector<MethodSummary> by_method_and_objects;
  /// Mean planning time of rand-phys over that of gp (when both ran): the paper's 19x.
  double speedup_gp_over_rand_phys = 0.0;
  /// Scenes where rand-phys found a grasp and gp did not (should be 0).
  std::size_t missed_by_gp = 0;
};

/// Runs the experiment; `progress` (may be empty) is called after each scene with the
/// number of scenes done and the total.
PlanningExperimentResult run_planning_experiment(const PlanningExperimentOptions& options,
                                                 const model::ObjectLibrary& library,
                                                 const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The experiment for the scene runner (shards, resume, merge): scene g is scene
/// g mod P of object count object_counts[g / P] (P = combinations x scenes per
/// combination); its records are an array of its plans, one per method in order
/// (experiments/records.hpp).
SceneExperiment planning_scene_experiment(const PlanningExperimentOptions& options, const model::ObjectLibrary& library);

/// The result from the records of scenes of planning_scene_experiment(options): all of
/// them, or any part (then the summaries are of that part). Throws InputError naming the
/// record when one is malformed.
PlanningExperimentResult planning_from_records(const PlanningExperimentOptions& options,
                                               std::span<const SceneRecords> scenes);

}  // namespace mog::experiments
