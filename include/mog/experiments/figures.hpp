#pragma once
// The paper's figures of the experiments as SVG documents.

#include <string>

#include "mog/experiments/conditions_experiment.hpp"
#include "mog/experiments/picking_experiment.hpp"
#include "mog/experiments/planning_experiment.hpp"
#include "mog/experiments/robustness_experiment.hpp"

namespace mog::experiments {

/// Fig. 9 as SVG: (a) mean planning time per method and object count, log scale, with
/// 95 % confidence intervals; (b) mean simulations per plan.
std::string planning_plot_svg(const PlanningExperimentResult& r);

/// Fig. 8 as SVG: the share of simulated failures predicted by the area condition, the
/// diameter condition alone and both together, per object count.
std::string conditions_plot_svg(const ConditionsExperimentResult& r);

/// Table 1 as SVG: success rate, percent picked and PPH of each mode, means over the
/// tables with 95 % confidence intervals, beside the paper's physical results.
std::string picking_plot_svg(const PickingExperimentResult& r);
/// Planning on observations as SVG: (a) the share of returned grasps that hold on the
/// true scene and (b) simulations per plan, per noise level and planner.
std::string robustness_plot_svg(const RobustnessExperimentResult& r);

}  // namespace mog::experiments
