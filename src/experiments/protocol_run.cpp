#include "mog/experiments/protocol_run.hpp"

namespace mog::experiments {

std::vector<model::Scene> protocol_scenes(const ProtocolRun& run, std::size_t num_objects,
                                          const model::ObjectLibrary& library) {
  return protocol_scenes(num_objects, run.combinations, run.scenes_per_combination, run.seed + num_objects, library,
                         run.protocol);
}

std::shared_ptr<ProtocolSceneSet> protocol_scene_set(const ProtocolRun& run, const model::ObjectLibrary& library) {
  return std::make_shared<ProtocolSceneSet>(run.object_counts, run.combinations, run.scenes_per_combination, run.seed,
                                            library, run.protocol);
}

}  // namespace mog::experiments
