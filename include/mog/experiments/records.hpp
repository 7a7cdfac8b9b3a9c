#pragma once
// What results folders record of the paper's experiments (experiments/scene_runner.hpp),
// as JSON both ways: the options that decide the results, and the records of one scene.
// Readers throw InputError naming the JSON path and the value.

#include <array>
#include <string>

#include "mog/experiments/conditions_experiment.hpp"
#include "mog/experiments/planning_experiment.hpp"
#include "mog/io/json_read.hpp"

namespace mog::experiments {

/// A counter of ConditionCounts and its name in records, CSV and JSON.
struct ConditionCounter {
  const char* name;
  std::size_t ConditionCounts::*member;
};

/// Every counter of ConditionCounts but `objects` and `scenes`, in declaration order.
inline constexpr std::array kConditionCounters{
    ConditionCounter{"candidates", &ConditionCounts::candidates},
    ConditionCounter{"inconclusive", &ConditionCounts::inconclusive},
    ConditionCounter{"successes", &ConditionCounts::successes},
    ConditionCounter{"negatives", &ConditionCounts::negatives},
    ConditionCounter{"area_predicted", &ConditionCounts::area_predicted},
    ConditionCounter{"diameter_predicted", &ConditionCounts::diameter_predicted},
    ConditionCounter{"either_predicted", &ConditionCounts::either_predicted},
    ConditionCounter{"both_predicted", &ConditionCounts::both_predicted},
    ConditionCounter{"false_negatives", &ConditionCounts::false_negatives},
    ConditionCounter{"area_false_negatives", &ConditionCounts::area_false_negatives},
    ConditionCounter{"diameter_false_negatives", &ConditionCounts::diameter_false_negatives},
};
static_assert(sizeof(ConditionCounts) == (kConditionCounters.size() + 2) * sizeof(std::size_t),
              "ConditionCounts has a counter kConditionCounters does not list");

/// {"gap_m", "jitter_m", "yaw_rad", "max_attempts"}.
io::Json protocol_options_to_json(const ProtocolOptions& o);
ProtocolOptions protocol_options_from_json(const io::Json& j, const std::string& path);

/// Every option that decides the results (not threads: they change none), and the
/// library's fingerprint under "library" (written, not read back: the library is given).
io::Json conditions_options_to_json(const ConditionsExperimentOptions& o, const model::ObjectLibrary& library);
ConditionsExperimentOptions conditions_options_from_json(const io::Json& j, const std::string& path);
io::Json planning_options_to_json(const PlanningExperimentOptions& o, const model::ObjectLibrary& library);
PlanningExperimentOptions planning_options_from_json(const io::Json& j, const std::string& path);

/// One scene's counts: {"objects", "scene", and every counter of ConditionCounts}.
io::Json scene_conditions_to_json(const SceneConditionCounts& c);
SceneConditionCounts scene_conditions_from_json(const io::Json& j, const std::string& path);

/// One plan: every field of PlanRecord, the method by name, simulation times included.
io::Json plan_record_to_json(const PlanRecord& r);
PlanRecord plan_record_from_json(const io::Json& j, const std::string& path);

}  // namespace mog::experiments
