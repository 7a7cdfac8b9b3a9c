#pragma once
// The picking algorithm (paper, Alg. 1) and its single-object baseline (sec. 7.4), run
// against a picking cell: observe the table, choose what to grasp, plan it with the grasp
// planner (Alg. 2), execute it in the cell, observe again, until the table is clear.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/physics/picking_cell.hpp"
#include "mog/pick/cell_observer.hpp"
#include "mog/pick/observation.hpp"
#include "mog/pick/push_planner.hpp"
#include "mog/pick/robot.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::pick {

/// multi: the paper's picking system (the largest groups first). single: the baseline,
/// each attempt on one object drawn at random among those on the table. multi_push
/// ("multi+push"): the groups of a fewest-grasps cover of the table's sub-groups before
/// the others and single objects, and pushes that gather a cluster when the grasps they
/// save pay for their time (docs/picking.md, "The multi+push mode").
enum class PickMode : std::uint8_t { multi, single, multi_push };

/// "multi", "single", "multi+push".
std::string_view to_string(PickMode m);
std::optional<PickMode> parse_pick_mode(std::string_view text);
/// Every mode's name, ", " between them (for messages).
std::string pick_mode_names();

/// Why a run stopped.
enum class StopReason : std::uint8_t {
  table_clear,     ///< nothing left on the table
  no_grasp,        ///< the planner found no grasp for any group (or object) on the table
  attempt_limit,   ///< max_attempts reached
  time_limit,      ///< the attempts' time reached time_limit_s
  observation,     ///< the camera's observations kept overlapping beyond the tolerance, or perception refused a frame
};

/// "table_clear", "no_grasp", "attempt_limit", "time_limit", "observation".
std::string_view to_string(StopReason r);

struct PickingOptions {
  PickMode mode = PickMode::multi;
  /// The grasp planner and its own physics model (the paper's GP by default); its
  /// `threads` simulate candidates at once without changing any answer.
  plan::PlannerOptions planner;
  physics::PhysicsOptions planner_physics;
  /// The planner's friction model, applied to planner_physics
  /// (physics::with_friction_model). Unset: the mode's, frictional for multi+push (it
  /// measures better there, with and without camera error: docs/experiments.md),
  /// planner_physics as given for multi and single.
  std::optional<physics::FrictionModel> friction_model;
  CameraOptions camera;
  /// The arm's motion time per attempt (s), added to its planning time for PPH: the
  /// execution time per attempt of the paper's released robot data, 12.2 s (with it the
  /// paper's attempt counts and planning times give its Table 1: docs/picking.md).
  double motion_time_s = 12.2;
  /// The multi+push mode's pushes: their time and search.
  PushOptions push;
  /// Grasps and pushes at most.
  std::size_t max_attempts = 100;
  /// Stop once the attempts' time (planning + motion) reaches this (s); 0: no limit.
  /// Planning time is measured, so where a limited run stops depends on the machine.
  double time_limit_s = 0.0;
  /// Seeds the camera's noise and the single mode's draws.
  std::uint64_t seed = 0;
  /// Keep each attempt's table and the cell's frames (for replays).
  bool record = false;
  /// The robot that executes the grasps: with one, each step also gives its grasp in the
  /// robot's base frame, and the simulated cell executes that (docs/robot.md).
  std::optional<Robot> robot;
};

/// One attempt: a planned grasp executed in the cell, or (multi+push) a push.
struct AttemptRecord {
  std::size_t index = 0;                 ///< 1-based
  /// ids of the group the grasp was planned for; of a push, the group it gathers.
  std::vector<std::string> group;
  grasp::Grasp grasp;                    ///< unused for a push
  /// A push in place of a grasp, and the id of the object it pushes.
  std::optional<physics::Push> push;
  std::string pushed;
  std::optional<RobotPush> robot_push;   ///< the push in the robot's base frame, with a robot
  std::size_t groups_planned = 0;        ///< groups (or objects) the planner tried in this attempt
  std::size_t simulations = 0;           ///< planner simulations over those
  double planning_time_s = 0.0;          ///< planning of every group tried in this attempt
  /// The planner's landing risk of the grasp (when told a pose sigma, or the observation
  /// carries its own): the predicted probability that its jaws land on an object.
  std::optional<double> landing_risk;
  /// Whether no group had a grasp within the planner's landing limit, so that the grasp
  /// is that of the group whose jaws came closest to free space, planned without it.
  bool landing_limit_lifted = false;
  double motion_time_s = 0.0;           ///< of a push, push_time_s
  std::size_t objects_before = 0;        ///< on the table when the attempt was planned
  std::size_t objects_after = 0;
  double observation_adjustment_m = 0.0; ///< largest pose change resolving the observation
  physics::Execution execution;          ///< what the cell did
  /// The grasp in the robot's base frame, when the run has a robot.
  std::optional<RobotGrasp> robot;
  /// With record: the true table and the observation the attempt was planned on.
  std::optional<model::Scene> table;
  std::optional<model::Scene> observed;
  /// With the RGB-D camera: what perception made of the attempt's frame, and (with
  /// record) the estimate drawn over the frame, PNG bytes.
  std::optional<PerceptionReport> perception;
  std::vector<std::uint8_t> overlay_png;
};

/// A whole run.
struct PickingResult {
  PickMode mode = PickMode::multi;
  std::vector<AttemptRecord> attempts;
  std::size_t objects_total = 0;
  std::vector<std::string> picked;      ///< ids, in the order they reached the bin
  std::vector<std::string> fell_off;    ///< lost off the table
  std::vector<std::string> objects_left;///< still on the table at the end
  StopReason stop = StopReason::table_clear;
  std::string stop_detail;              ///< in words, with the objects left and why
  /// Planning after the last attempt that found nothing to grasp (not part of any
  /// attempt's time).
  double final_planning_time_s = 0.0;
  double wall_time_s = 0.0;
  std::optional<model::Scene> final_table;  ///< with record
};

/// The paper's metrics (sec. 7.4) of a run.
struct PickingMetrics {
  std::size_t attempts = 0;               ///< grasps (pushes are counted apart)
  std::size_t pushes = 0;
  double push_time_s = 0.0;               ///< planning + motion of the pushes
  std::size_t successful_attempts = 0;    ///< moved at least one object into the bin
  double success_rate_percent = 0.0;      ///< successful / attempts
  std::size_t objects_total = 0;
  std::size_t objects_picked = 0;
  double picked_percent = 0.0;            ///< picked / on the table at the start
  double attempt_time_s = 0.0;            ///< sum of planning + motion over the attempts and pushes
  double pph = 0.0;                       ///< picks per hour: picked / attempt time
  double objects_per_successful_attempt = 0.0;
  double planning_time_mean_s = 0.0;      ///< per attempt
  double planning_time_max_s = 0.0;
  double planning_time_total_s = 0.0;     ///< over the attempts and the final planning
};

PickingMetrics compute_metrics(const PickingResult& r);

/// The planner options the mode plans with: multi+push's also close along its objects'
/// own narrowest directions and its group's line (grasp::CandidateOptions::
/// object_orientations); the others' are options.planner.
plan::PlannerOptions mode_planner(const PickingOptions& options);

/// The planner physics the mode plans with: options.planner_physics with
/// options.friction_model, or with the mode's (PickingOptions::friction_model).
physics::PhysicsOptions mode_planner_physics(const PickingOptions& options);

/// The friction model mode_planner_physics applies: options.friction_model, else
/// frictional for multi+push, else frictionless (planner_physics as given).
physics::FrictionModel mode_friction_model(const PickingOptions& options);

/// For a criterion the user set (`criterion`: the flag or keyword that set it): throws
/// InputError naming it when one of `modes` plans with the frictional model, which sets
/// the criterion (lift-frictional); `frictionless` says how to choose the frictionless
/// model instead (a flag or a keyword).
void check_criterion_given(const PickingOptions& options, std::span<const PickMode> modes, const std::string& criterion,
                           const std::string& frictionless);

/// Called after each attempt with the record and the objects left on the table.
using AttemptCallback = std::function<void(const AttemptRecord&, std::size_t objects_left)>;

/// Runs Alg. 1 (or the baseline) until the table is clear or a limit is reached: a
/// Picker (pick/picker.hpp) driving the cell through its camera (SimulatedCell, seeded by
/// options.seed). The planner sees only the camera's observations of the cell, never its
/// true state. Deterministic for a seed (timings aside), whatever planner.threads is.
/// Throws std::invalid_argument for options out of range.
PickingResult run_picking(physics::PickingCell& cell, const PickingOptions& options,
                          const AttemptCallback& on_attempt = {});

class Cell;

/// The same loop on any camera and arm (pick/cell.hpp), e.g. a user's robot: the objects
/// left are those of the last observation. `on_attempt` is called as each attempt is
/// settled, with its objects_after.
PickingResult run_picking(Cell& cell, const PickingOptions& options, const AttemptCallback& on_attempt = {});

}  // namespace mog::pick
