#pragma once
// Experiment results as JSON and CSV.

#include <string>

#include "mog/experiments/conditions_experiment.hpp"
#include "mog/experiments/picking_experiment.hpp"
#include "mog/experiments/planning_experiment.hpp"
#include "mog/experiments/robustness_experiment.hpp"
#include "mog/io/json_read.hpp"

namespace mog::experiments {

io::Json summary_to_json(const Summary& s);

/// The summary: options, per method (overall and per object count): plans, found,
/// planning time and simulations per plan (mean, median, 95 % CI), one simulation's wall
/// time; the speed-up of gp over rand-phys; scenes rand-phys solved and gp missed. With
/// `records`, every plan too.
io::Json planning_to_json(const PlanningExperimentResult& r, bool records);

/// One line per plan: objects,scene,method,found,collision_free,filtered,simulated,
/// inconclusive,planning_time_s.
std::string planning_to_csv(const PlanningExperimentResult& r);

/// Fig. 8: per object count and overall, the share of simulated failures (negatives)
/// that the area condition, the diameter condition, the diameter condition alone (the
/// paper's split: area + diameter_only = either), either, and both predict; false
/// negatives; candidates per scene.
io::Json conditions_to_json(const ConditionsExperimentResult& r);

/// Table 1: options; per mode (`multi`, `single`) success_rate_percent, picked_percent,
/// pph (each {mean, ci95, ...} over tables), objects_per_successful_attempt, attempts
/// (total, and per table), planning time per attempt, tables cleared, failed attempts by
/// kind; pph_ratio (multi over single); with `records`, every run.
io::Json picking_to_json(const PickingExperimentResult& r, bool records);

/// One line per run: table,mode,attempts,successful_attempts,success_rate_percent,
/// objects_picked,picked_percent,pph,planning_time_mean_s,stop.
std::string picking_to_csv(const PickingExperimentResult& r);
/// One line per scene: objects,scene and every counter (kConditionCounters).
std::string conditions_to_csv(const ConditionsExperimentResult& r);
/// Planning on observations: options, then per noise level and planner the observations,
/// the share planned (accepted), found, the share of returned grasps that hold on the
/// true scene, simulations per plan and planning time. With `records`, every plan too.
io::Json robustness_to_json(const RobustnessExperimentResult& r, bool records);

}  // namespace mog::experiments
