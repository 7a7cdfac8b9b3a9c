#pragma once
// The flags of a picking run (mog pick, demo, next and experiment picking), and running
// one in a fresh simulated cell with its replay pictures and page.

#include <iosfwd>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "camera_flags.hpp"
#include "planner_flags.hpp"
#include "mog/io/json_read.hpp"
#include "physics_flags.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/pick/picking.hpp"

namespace mog::cli {

/// Flags of a picking run, shared by pick, demo, next and experiment picking. The
/// defaults are the library's (pick::PickingOptions, the cell's plant physics).
struct PickRunFlags {
  std::string mode = "multi";
  std::string pose_noise = "0,0";
  double motion_time_s = pick::PickingOptions{}.motion_time_s;
  std::size_t max_attempts = pick::PickingOptions{}.max_attempts;
  double time_limit_s = pick::PickingOptions{}.time_limit_s;
  std::size_t threads = 1;
  double object_friction = physics::default_plant_physics().object_friction;
  double table_friction = physics::default_plant_physics().table_friction;
  double jaw_friction = physics::default_plant_physics().jaw_friction;
  double arm_speed_mps = physics::CellOptions{}.arm_speed_mps;
  grasp::Ranking ranking = plan::PlannerOptions{}.ranking;
  std::string pose_sigma;  ///< the planner's --pose-sigma; empty: none
  std::string perception = "pose-noise";  ///< --perception: the cell's camera model
  CameraLookFlags look;    ///< the RGB-D camera's view and the cell's look
  double landing_risk = plan::kDefaultMaxLandingRisk;  ///< the planner's --landing-risk
  pick::PushOptions push;  ///< multi+push: --push-time, --push-reach
  CandidateFlags candidates;
  physics::PhysicsOptions physics;  ///< the planner's physics
  PhysicsChoice physics_given;       ///< --friction-model and --criterion, when given
};
/// The flags of `flags`; --mode and --threads only for `one_run` (mog pick): an
/// experiment runs both modes, and its --threads runs tables at once. The simulated
/// cell's flags (--plant-*, --arm-speed) only with `plant` (not for mog next).
void add_pick_run_flags(CLI::App& cmd, PickRunFlags& flags, bool one_run, bool plant = true);
/// Throws InputError naming --criterion when it was given for a mode that plans with the
/// frictional model, whose criterion is lift-frictional.
void check_criterion(const PickRunFlags& flags, const pick::PickingOptions& options, std::span<const pick::PickMode> modes);
/// --robot FILE: the robot block (io/robot_json.hpp).
void add_robot_flag(CLI::App& cmd, std::string& file);
/// The run's options; throws InputError for a bad --pose-noise or --seed.
pick::PickingOptions picking_options(const PickRunFlags& flags);
physics::CellOptions cell_options(const PickRunFlags& flags);
/// Runs the picking loop on `table` in a fresh MuJoCo cell, with a line of progress per
/// attempt on `progress` (none when null).
pick::PickingResult run_pick(const model::Scene& table, const pick::PickingOptions& options,
                             const physics::CellOptions& cell, std::ostream* progress);
/// attempt_NNN.svg per attempt and final.svg into `dir` (a recorded run); their paths
/// are appended to `files`.
void write_replay(const std::string& dir, const pick::PickingResult& r, const physics::CellLayout& layout, io::Json& files);
/// The replay page of a recorded run at `path` (an episode per attempt), titled "multi-object
/// picking of <table_name>" (or single-); InputError when the run made no attempt.
void write_replay_page(const std::string& path, const pick::PickingResult& r, const physics::CellLayout& layout,
                       const std::string& table_name);

}  // namespace mog::cli
