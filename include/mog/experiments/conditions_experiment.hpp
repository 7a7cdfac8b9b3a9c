#pragma once
// The paper's evaluation of the necessary conditions (sec. 7.2, Fig. 8): every
// collision-free candidate of protocol scenes checked by both conditions and simulated;
// how many of the grasps that fail in simulation (negatives) each condition predicts,
// and whether a condition ever rejects a grasp that succeeds (a false negative).

#include <cstdint>
#include <functional>
#include <vector>

#include "mog/experiments/protocol_run.hpp"
#include "mog/experiments/scene_runner.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/grasp/features.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::experiments {

struct ConditionsExperimentOptions {
  ProtocolRun run;  ///< the scenes (the paper: 20 draws x 10 placements), candidates and physics
  /// Simulate only the admissible candidates: the labelled data of the ranking model,
  /// a fifth of the simulations. The Fig. 8 shares then count only admissible failures.
  bool admissible_only = false;
  /// Keep every simulated candidate with its features and verdict (labelled()).
  bool record_candidates = false;
};

/// One simulated candidate: where it comes from, its features (grasp/features.hpp) and
/// what the physics said.
struct LabelledCandidate {
  std::size_t objects = 0;
  std::size_t scene = 0;       ///< index within its object count
  std::uint32_t candidate = 0; ///< generation index
  bool admissible = false;
  grasp::CandidateFeatures features{};
  physics::Verdict verdict = physics::Verdict::inconclusive;
};

/// Counts over the collision-free candidates of one object count (or of all: objects 0).
struct ConditionCounts {
  std::size_t objects = 0;
  std::size_t scenes = 0;
  std::size_t candidates = 0;       ///< collision-free candidates simulated
  std::size_t inconclusive = 0;     ///< left out of everything below
  std::size_t successes = 0;
  std::size_t negatives = 0;        ///< simulated failures
  std::size_t area_predicted = 0;   ///< negatives that violate the area condition
  std::size_t diameter_predicted = 0;  ///< negatives that violate the diameter condition
  std::size_t either_predicted = 0;    ///< ... either (the filter's true negatives)
  std::size_t both_predicted = 0;      ///< ... both (the overlap)
  std::size_t false_negatives = 0;     ///< successes the filter rejects
  std::size_t area_false_negatives = 0;
  std::size_t diameter_false_negatives = 0;
};

/// The counts of one scene: a scene's records in a results folder.
struct SceneConditionCounts {
  std::size_t objects = 0;
  std::size_t scene = 0;  ///< index among the scenes of its object count
  ConditionCounts counts;
  std::vector<LabelledCandidate> candidates;  ///< with record_candidates, in rank order
};

struct ConditionsExperimentResult {
  ConditionsExperimentOptions options;
  std::vector<SceneConditionCounts> scenes;  ///< every scene, by object count, then index
  std::vector<ConditionCounts> by_objects;
  ConditionCounts overall;
  std::vector<LabelledCandidate> candidates;  ///< with record_candidates, in scene and rank order
};

/// Runs the experiment; `progress` (may be empty) is called after each scene with the
/// number of scenes done and the total.
ConditionsExperimentResult run_conditions_experiment(const ConditionsExperimentOptions& options,
                                                     const model::ObjectLibrary& library,
                                                     const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The experiment for the scene runner (shards, resume, merge): scene g is scene
/// g mod P of object count object_counts[g / P] (P = combinations x scenes per
/// combination); its records are its SceneConditionCounts (experiments/records.hpp).
SceneExperiment conditions_scene_experiment(const ConditionsExperimentOptions& options,
                                            const model::ObjectLibrary& library);

/// The result from the records of scenes of conditions_scene_experiment(options): all of
/// them, or any part (then the counts are of that part). Throws InputError naming the
/// record when one is malformed.
ConditionsExperimentResult conditions_from_records(const ConditionsExperimentOptions& options,
                                                   std::span<const SceneRecords> scenes);

}  // namespace mog::experiments
