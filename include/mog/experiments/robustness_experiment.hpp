#pragma once
// Planning on a camera's observation (docs/experiments.md, "Plans that survive pose
// error"): each protocol scene is observed with Gaussian pose noise, the observation is
// resolved (model::resolve_observation at the sigma's tolerance) and planned on, and the
// returned grasp is simulated on the true scene.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mog/experiments/protocol_run.hpp"
#include "mog/experiments/statistics.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::experiments {

/// One planner under test.
struct RobustnessPlanner {
  grasp::Ranking ranking = grasp::Ranking::predicted;
  /// Give the planner the noise's sigma (PlannerOptions::pose_sigma), so that it verifies
  /// its answer on perturbed copies of the observation.
  bool verify = false;
  /// "area", "predicted", "predicted+verify", ...
  [[nodiscard]] std::string name() const;
};

struct RobustnessExperimentOptions {
  ProtocolRun run;  ///< the scenes (as Fig. 9's: 20 draws x 10 placements), candidates and physics
  /// The observation noise levels: exact, 1 mm / 1 degree, 2 mm / 2 degrees.
  std::vector<model::PoseSigma> noise{
      {0.0, 0.0}, {0.001, 0.017453292519943295}, {0.002, 0.03490658503988659}};
  /// The paper's planner, mog's default, and mog's default told the sigma.
  std::vector<RobustnessPlanner> planners{{grasp::Ranking::area, false},
                                          {grasp::Ranking::predicted, false},
                                          {grasp::Ranking::predicted, true}};
};

/// One planner on one observation of one scene.
struct RobustnessRecord {
  std::size_t objects = 0;
  std::size_t scene = 0;   ///< index within its object count
  std::size_t noise = 0;   ///< index into options.noise
  std::size_t planner = 0; ///< index into options.planners
  bool planned = false;    ///< the observation was accepted (not beyond the overlap tolerance)
  bool found = false;
  bool held = false;       ///< the returned grasp succeeds on the true scene
  double max_adjustment_m = 0.0;  ///< of the observation's resolution
  std::size_t simulated = 0;      ///< by the planner, verification included
  std::size_t verification_simulations = 0;
  double planning_time_s = 0.0;
};

/// Per noise level and planner.
struct RobustnessSummary {
  std::size_t noise = 0;
  std::size_t planner = 0;
  std::size_t observations = 0;
  std::size_t planned = 0;
  std::size_t found = 0;
  std::size_t held = 0;
  Summary simulations;      ///< per plan (planned observations)
  Summary planning_time_s;  ///< per plan
};

struct RobustnessExperimentResult {
  RobustnessExperimentOptions options;
  std::vector<RobustnessRecord> records;
  std::vector<RobustnessSummary> summaries;  ///< noise-major, then planner
};

/// Runs the experiment; `progress` (may be empty) is called after each scene with the
/// number of scenes done and the total. Every planner sees the same observation.
RobustnessExperimentResult run_robustness_experiment(const RobustnessExperimentOptions& options,
                                                     const model::ObjectLibrary& library,
                                                     const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace mog::experiments
