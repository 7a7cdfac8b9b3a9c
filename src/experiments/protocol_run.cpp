#include "mog/experiments/protocol_run.hpp"

#include <memory>
#include <utility>

namespace mog::experiments {

std::vector<model::Scene> protocol_scenes(const ProtocolRun& run, std::size_t num_objects,
                                          const model::ObjectLibrary& library) {
  return protocol_scenes(num_objects, run.combinations, run.scenes_per_combination, run.seed + num_objects, library,
                         run.protocol);
}

SceneExperiment protocol_scene_experiment(
    std::string name, io::Json options, const ProtocolRun& run, const model::ObjectLibrary& library,
    std::function<io::Json(const model::Scene& scene, std::size_t objects, std::size_t position)> run_scene) {
  return protocol_scene_experiment(std::move(name), std::move(options),
                                   std::make_shared<ProtocolSceneSet>(run.object_counts, run.combinations,
                                                                      run.scenes_per_combination, run.seed, library,
                                                                      run.protocol),
                                   std::move(run_scene));
}

}  // namespace mog::experiments
