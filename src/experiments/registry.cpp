#include "mog/experiments/registry.hpp"

#include <array>

#include "mog/experiments/figures.hpp"
#include "mog/experiments/perception_experiment.hpp"
#include "mog/experiments/picking_records.hpp"
#include "mog/experiments/records.hpp"
#include "mog/experiments/report.hpp"

namespace mog::experiments {

namespace {

ExperimentOutputs conditions_outputs(const io::Json& options, std::span<const SceneRecords> scenes) {
  const ConditionsExperimentResult r = conditions_from_records(conditions_options_from_json(options, "options"), scenes);
  io::Json summary = conditions_to_json(r);
  return {summary, summary, conditions_to_csv(r), conditions_plot_svg(r)};
}

ExperimentOutputs planning_outputs(const io::Json& options, std::span<const SceneRecords> scenes) {
  const PlanningExperimentResult r = planning_from_records(planning_options_from_json(options, "options"), scenes);
  return {planning_to_json(r, false), planning_to_json(r, true), planning_to_csv(r), planning_plot_svg(r)};
}

ExperimentOutputs perception_outputs(const io::Json& options, std::span<const SceneRecords> scenes) {
  const std::vector<PerceptionTableRecord> records = perception_records(scenes);
  io::Json summary = perception_summary_to_json(perception_summary(records), options);
  return {summary, summary, perception_to_csv(records), perception_plot_svg(records)};
}

ExperimentOutputs picking_outputs(const io::Json& options, std::span<const SceneRecords> scenes) {
  const PickingExperimentResult r = picking_from_records(picking_experiment_options_from_json(options, "options"), scenes);
  return {picking_to_json(r, false), picking_to_json(r, true), picking_to_csv(r), picking_plot_svg(r)};
}

constexpr std::array kKinds{
    ExperimentKind{"conditions", &conditions_outputs},
    ExperimentKind{"planning", &planning_outputs},
    ExperimentKind{"picking", &picking_outputs},
    ExperimentKind{"perception", &perception_outputs},
};

}  // namespace

std::span<const ExperimentKind> experiment_kinds() { return kKinds; }

const ExperimentKind* find_experiment_kind(std::string_view name) {
  for (const ExperimentKind& k : kKinds) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

}  // namespace mog::experiments
