#pragma once
// What results folders record of the picking experiment (experiments/scene_runner.hpp):
// its options and the records of one table, as JSON both ways. Readers throw InputError
// naming the JSON path and the value.

#include <string>

#include "mog/experiments/picking_experiment.hpp"
#include "mog/io/json_read.hpp"

namespace mog::experiments {

/// Every option that decides the records (tables, seed, modes, the table layout, the
/// picking loop, the planner and its physics, the cell and its physics, the library's
/// fingerprint), not threads.
io::Json picking_experiment_options_to_json(const PickingExperimentOptions& o, const model::ObjectLibrary& library);
/// The inverse; absent fields keep their defaults.
PickingExperimentOptions picking_experiment_options_from_json(const io::Json& j, const std::string& path);

/// One run: {"table", "mode", every metric, "stop", "objects_left", "fell_off",
/// "failures" {kind: count}, "wall_time_s"}.
io::Json picking_run_record_to_json(const PickingRunRecord& r);
PickingRunRecord picking_run_record_from_json(const io::Json& j, const std::string& path);

}  // namespace mog::experiments
