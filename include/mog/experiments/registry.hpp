#pragma once
// The experiments that run on the scene runner (experiments/scene_runner.hpp), by name:
// how each one's outputs follow from the options recorded with its records and the
// records of its scenes. Every run of an experiment, whole, resumed or merged from
// shards, computes its outputs here, so merged shards give the unsharded run's outputs.

#include <span>
#include <string>
#include <string_view>

#include "mog/experiments/scene_runner.hpp"

namespace mog::experiments {

/// What an experiment prints and writes.
struct ExperimentOutputs {
  io::Json summary;      ///< printed on stdout
  io::Json document;     ///< written by --out (the summary, with every record for some)
  std::string csv;       ///< written by --csv: one line per record
  std::string plot_svg;  ///< written by --plot: the paper's figure
};

/// One experiment known by name.
struct ExperimentKind {
  std::string_view name;  ///< SceneExperiment::name
  /// The outputs from SceneExperiment::options as recorded and the records of the scenes
  /// run, in scene order (all scenes, or a part: then the outputs are of that part).
  /// Throws InputError naming the option or record when one is malformed.
  ExperimentOutputs (*outputs)(const io::Json& options, std::span<const SceneRecords> scenes);
};

/// Every experiment known, in a fixed order.
std::span<const ExperimentKind> experiment_kinds();

/// The experiment of that name, or nullptr.
const ExperimentKind* find_experiment_kind(std::string_view name);

}  // namespace mog::experiments
