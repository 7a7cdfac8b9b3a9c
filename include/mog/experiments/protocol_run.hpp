#pragma once
// What the experiments on the paper's protocol scenes (sec. 7.2) share: which scenes
// (object counts, shape draws, placements, seed), how they are placed, how each check
// generates candidates and simulates them, and how many simulations run at once. Each
// experiment's options struct is a ProtocolRun plus its own options; the CLI binds its
// shared flags to it (apps/mog/protocol_flags.hpp).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mog/experiments/protocol.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::experiments {

struct ProtocolRun {
  // Constructors rather than an aggregate: GCC 12 at -O3 takes the vector of a nested
  // aggregate initialised by `Options{}` for uninitialised (-Wmaybe-uninitialized).
  ProtocolRun() = default;
  /// The defaults with `draws` shape draws per object count and `placements` per draw.
  ProtocolRun(std::size_t draws, std::size_t placements) : combinations(draws), scenes_per_combination(placements) {}

  std::vector<std::size_t> object_counts{2, 3, 4, 5, 6, 7};  ///< N of the scenes, each in 2..7
  std::size_t combinations = 20;            ///< shape draws per object count (the paper: 20)
  std::size_t scenes_per_combination = 10;  ///< placements per draw (the paper: 10)
  /// Scenes of count N come from protocol_scenes(N, ..., seed + N); random orders of the
  /// checks derive from it too.
  std::uint64_t seed = 2022;
  std::size_t threads = 1;  ///< simulations at once (the results do not depend on it)
  grasp::CandidateOptions candidates;
  physics::PhysicsOptions physics;
  ProtocolOptions protocol;
};

/// The run's scenes of object count `num_objects`: protocol_scenes(num_objects,
/// combinations, scenes_per_combination, seed + num_objects, library, protocol).
std::vector<model::Scene> protocol_scenes(const ProtocolRun& run, std::size_t num_objects,
                                          const model::ObjectLibrary& library);

/// The scene-indexed experiment over every scene of the run (a ProtocolSceneSet):
/// protocol_scene_experiment(name, options, its scenes, run_scene).
SceneExperiment protocol_scene_experiment(
    std::string name, io::Json options, const ProtocolRun& run, const model::ObjectLibrary& library,
    std::function<io::Json(const model::Scene& scene, std::size_t objects, std::size_t position)> run_scene);

}  // namespace mog::experiments
