#pragma once
// One function per mog command: each adds its subcommand and flags to the app and
// returns the action that runs once the flags are parsed.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mog/experiments/scene_runner.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/io/json_read.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/physics/grasp_simulator.hpp"
#include "mog/physics/camera_renderer.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/pick/picking.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/scene.hpp"

namespace mog::cli {

/// How a command reads a scene file: as a camera's observation, whose overlaps up to a
/// tolerance are separated (the default), or strictly (--strict: no overlap beyond
/// 1 um). See model/observation.hpp.
struct ObservationFlags {
  std::string overlap_tolerance;  ///< --overlap-tolerance M; empty: from --pose-sigma, or the default
  std::string pose_sigma;         ///< --pose-sigma SXY,STH; empty: exact poses
  bool strict = false;            ///< --strict
};
/// --overlap-tolerance M and --strict.
void add_overlap_flags(CLI::App& cmd, ObservationFlags& flags);
/// --pose-sigma SXY,STH (m, rad): the standard deviation of the observation's position
/// (each of x and y) and yaw error.
void add_pose_sigma_flag(CLI::App& cmd, std::string& text);
/// --landing-risk P: the planner's landing limit (plan::PlannerOptions::max_landing_risk).
void add_landing_risk_flag(CLI::App& cmd, double& limit);
/// The sigma of a --pose-sigma value; nullopt when empty. Throws InputError naming the flag.
std::optional<model::PoseSigma> pose_sigma_of(const std::string& text);
/// The options the flags ask for: --overlap-tolerance when given, else the tolerance of
/// --pose-sigma when given, else the default (model::ObservationOptions).
model::ObservationOptions observation_options(const ObservationFlags& flags);

/// An observed scene and what was done to it.
struct ObservedScene {
  model::ResolvedObservation resolved;
  double overlap_tolerance_m = 0.0;  ///< 1 um with --strict
  /// `result["observation"]` = the adjustments, when any object was moved.
  void report_into(io::Json& result) const;
};

/// What every command shares: the library files given with --library.
struct Context {
  std::vector<std::string> library_files;
  std::ostream* out = nullptr;
  std::ostream* err = nullptr;  ///< progress and notes

  /// The built-in library plus --library files.
  [[nodiscard]] model::ObjectLibrary library() const;
  /// The scene of a --scene value, strictly; the built-in default scene when `path` is empty.
  [[nodiscard]] model::Scene scene(const std::string& path, const model::ObjectLibrary& library) const;
  /// The scene of a --scene value read by the observation flags. Moved objects are also
  /// noted on `err`, one line each.
  [[nodiscard]] ObservedScene observe(const std::string& path, const model::ObjectLibrary& library,
                                      const ObservationFlags& flags) const;
  /// Notes each object the observation's resolution moved on `err`, one line each.
  void note_adjustments(const model::ResolvedObservation& resolved) const;
  /// Writes a result document to `out`, pretty-printed.
  void print(const io::Json& result) const;
};

using Action = std::function<void()>;

/// --scene FILE (optional: the built-in default scene without it).
void add_scene_flag(CLI::App& cmd, std::string& path);
/// --group ID,ID,... (optional: every object without it).
void add_group_flag(CLI::App& cmd, std::string& ids);

/// --group ID,ID,...: the scene indices of those ids, or every object without the flag.
std::vector<std::size_t> group_of(const model::Scene& scene, const std::string& group_flag);

/// Flags of candidate generation, shared by candidates, render and plan.
struct CandidateFlags {
  std::size_t positions = 70;
  std::size_t orientations = 7;
  std::string seed = "0";
  std::string scheme = "grid";
};
void add_candidate_flags(CLI::App& cmd, CandidateFlags& flags);
grasp::CandidateOptions candidate_options(const CandidateFlags& flags);

/// --ranking area|predicted into `text` (which holds the default); `what` is the help.
void add_ranking_flag(CLI::App& cmd, std::string& text, const std::string& what);

/// Flags of the physics check.
struct PhysicsFlags {
  std::string preset = "mog";  ///< --physics: mog or reference
  std::string criterion;       ///< empty: the preset's
  std::string object_model;    ///< --object-model solid|hollow; empty: the preset's
};
void add_physics_flags(CLI::App& cmd, PhysicsFlags& flags);
physics::PhysicsOptions physics_options(const PhysicsFlags& flags);

/// How the cell's RGB-D camera sees its table: --camera, --lighting, --table-color,
/// --no-noise, --gl (mog camera render, and picking runs with --perception rgbd).
struct CameraLookFlags {
  std::string camera;                 ///< camera JSON file; empty: model::overhead_camera()
  std::string lighting = "overhead";
  std::string table_color;            ///< empty: the renderer's default
  bool no_noise = false;
  std::string gl = "auto";
};
/// Adds the flags; `what` says in the help which run they are for.
void add_camera_look_flags(CLI::App& cmd, CameraLookFlags& flags);
/// The render options of the flags; throws InputError naming the flag.
physics::CameraRenderOptions camera_render_options(const CameraLookFlags& flags);
/// The camera of the flags: the file, or the default overhead camera.
model::CameraModel camera_of(const CameraLookFlags& flags);

/// Flags of a picking run, shared by pick, demo and experiment picking.
struct PickRunFlags {
  std::string mode = "multi";
  std::string pose_noise = "0,0";
  double motion_time_s = 10.5;
  std::size_t max_attempts = 100;
  double time_limit_s = 0.0;
  std::size_t threads = 1;
  double object_friction = 0.3;
  double table_friction = 0.3;
  double jaw_friction = 0.8;
  double arm_speed_mps = 0.5;
  std::string ranking = "predicted";
  std::string pose_sigma;  ///< the planner's --pose-sigma; empty: none
  std::string perception = "pose-noise";  ///< --perception: the cell's camera model
  CameraLookFlags look;    ///< the RGB-D camera's view and the cell's look
  double landing_risk = plan::kDefaultMaxLandingRisk;  ///< the planner's --landing-risk
  CandidateFlags candidates;
  PhysicsFlags physics;
};
/// The flags of `flags`; --mode and --threads only for `one_run` (mog pick): an
/// experiment runs both modes, and its --threads runs tables at once. The simulated
/// cell's flags (--plant-*, --arm-speed) only with `plant` (not for mog next).
void add_pick_run_flags(CLI::App& cmd, PickRunFlags& flags, bool one_run, bool plant = true);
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
/// Where an experiment's outputs go, for runs and merges alike.
struct OutputFlags {
  std::string out;   ///< --out FILE.json
  std::string csv;   ///< --csv FILE.csv
  std::string plot;  ///< --plot FILE.svg
  bool quiet = false;
};
/// --out, --csv, --plot, --quiet.
void add_output_flags(CLI::App& cmd, OutputFlags& flags);

/// How a scene-indexed experiment runs: whole or one shard, into a results folder or not.
struct RunFlags {
  std::string shard = "0/1";
  std::string results;
  OutputFlags outputs;
};
/// --shard I/N, --results DIR and the output flags.
void add_run_flags(CLI::App& cmd, RunFlags& flags);

/// Runs a scene-indexed experiment (experiments/scene_runner.hpp) as the flags say: the
/// whole of it, printing its summary and writing --out, --csv, --plot; or one shard into
/// its --results folder, printing what it ran. Its outputs come from the experiment's
/// entry in experiments/registry.hpp, so `mog experiment merge` needs no code of its own.
/// Returns the run: every scene's records (of the shard).
experiments::SceneRun run_scene_experiment(const Context& ctx, const RunFlags& flags, const experiments::SceneExperiment& experiment);
/// The replay page of a recorded run at `path` (an episode per attempt), titled "multi-object
/// picking of <table_name>" (or single-); InputError when the run made no attempt.
void write_replay_page(const std::string& path, const pick::PickingResult& r, const physics::CellLayout& layout,
                       const std::string& table_name);

/// Each registers a subcommand on `app`; `action` is set to run it.
void add_objects_command(CLI::App& app, Context& ctx, Action& action);
void add_scene_command(CLI::App& app, Context& ctx, Action& action);
/// `scene generate`, registered on the `scene` subcommand.
void add_scene_generate_command(CLI::App& scene, Context& ctx, Action& action);
void add_pick_command(CLI::App& app, Context& ctx, Action& action);
void add_render_command(CLI::App& app, Context& ctx, Action& action);
void add_demo_command(CLI::App& app, Context& ctx, Action& action);
void add_check_command(CLI::App& app, Context& ctx, Action& action);
void add_candidates_command(CLI::App& app, Context& ctx, Action& action);
void add_plan_command(CLI::App& app, Context& ctx, Action& action);
void add_next_command(CLI::App& app, Context& ctx, Action& action);
void add_experiment_command(CLI::App& app, Context& ctx, Action& action);
void add_camera_command(CLI::App& app, Context& ctx, Action& action);
void add_perceive_command(CLI::App& app, Context& ctx, Action& action);
/// --objects of the protocol experiments: object counts 2 to 7, "2,3,4". Throws InputError.
std::vector<std::size_t> parse_object_counts(const std::string& text);
/// The protocol experiments' shared options (object counts, combinations, scenes, seed,
/// threads, physics) from flags with the fields objects, combinations, scenes, seed,
/// threads and physics.
template <typename Options, typename Flags>
void set_protocol_options(Options& o, const Flags& f) {
  o.run.object_counts = parse_object_counts(f.objects);
  o.run.combinations = f.combinations;
  o.run.scenes_per_combination = f.scenes;
  o.run.seed = io::parse_uint(f.seed, "--seed");
  o.run.threads = f.threads;
  o.run.physics = physics_options(f.physics);
}
/// `experiment verdicts` and `experiment scenes`, registered on the `experiment` subcommand.
void add_verdicts_command(CLI::App& experiment, Context& ctx, Action& action);
void add_scenes_command(CLI::App& experiment, Context& ctx, Action& action);
/// `experiment picking`, registered on the `experiment` subcommand.
void add_picking_experiment_command(CLI::App& experiment, Context& ctx, Action& action);
void add_perception_experiment_command(CLI::App& experiment, Context& ctx, Action& action);

}  // namespace mog::cli
