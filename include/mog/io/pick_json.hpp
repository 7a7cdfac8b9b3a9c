#pragma once
// JSON forms of picking runs: executions in the cell, attempts, metrics, whole runs.

#include "mog/io/json_read.hpp"
#include "mog/pick/picking.hpp"

namespace mog::io {

/// outcome, failure (its kind), reason, picked, dropped, fell_off, moved (ids), adjusted, max_adjustment,
/// simulated_objects, steps, sim_time_s, wall_time_s.
Json execution_to_json(const physics::Execution& e);

/// The inverse, frames aside; every field but outcome may be absent (a robot's report
/// says little more than that). Throws InputError (no source) naming the field.
physics::Execution execution_from_json(const Json& j, const std::string& path);

/// The outcome of its name (to_string), or InputError naming `path`.
physics::AttemptOutcome outcome_from_json(const Json& j, const std::string& path);
/// A failure kind's name (physics::to_string(FailureKind)); InputError naming `path` otherwise.
physics::FailureKind failure_kind_from_json(const Json& j, const std::string& path);

/// A push: {"start": [x, y], "direction": rad, "length": m}.
Json push_to_json(const physics::Push& p);
/// The inverse; InputError (no source) naming the field, for a length outside (0, 1] m too.
physics::Push push_from_json(const Json& j, const std::string& path);

/// attempt, group, grasp, push and pushed (of a push), objects_picked (count), picked (ids), outcome, reason,
/// planning_time_s, motion_time_s, groups_planned, simulations, objects_before,
/// objects_after, observation_adjustment, execution; with a robot-frame grasp its fields
/// (io/robot_json.hpp).
Json attempt_to_json(const pick::AttemptRecord& a);
/// The inverse, recorded tables and frames aside. Throws InputError (no source).
pick::AttemptRecord attempt_from_json(const Json& j, const std::string& path);

/// The metrics under the names of the paper and of `mog pick`: attempts,
/// successful_attempts, pushes, push_time_s, success_rate_percent, objects_total, objects_picked,
/// picked_percent, pph, objects_per_successful_attempt, attempt_time_s, planning_time_s
/// {mean, max, total}.
Json metrics_to_json(const pick::PickingMetrics& m);

/// A run: mode, the metrics (flat, as metrics_to_json), objects_left, fell_off, stop
/// {reason, detail}, final_planning_time_s, wall_time_s, and with `attempts_log` every
/// attempt.
Json picking_to_json(const pick::PickingResult& r, bool attempts_log = true);

/// What the run's mode plans with (pick::mode_planner, pick::mode_planner_physics):
/// {criterion, friction_model, object_orientations}.
Json mode_planner_to_json(const pick::PickingOptions& o);

/// The options a run was made with (for experiment files): mode, seed, motion_time_s,
/// max_attempts, time_limit_s, pose_noise [xy, theta], overlap_tolerance, planner
/// {method, positions, orientations, ranking, and mode_planner_to_json's fields}, and the
/// robot block when there is one.
Json picking_options_to_json(const pick::PickingOptions& o);

}  // namespace mog::io
