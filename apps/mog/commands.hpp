#pragma once
// One function per mog command: each adds its subcommand and flags to the app and
// returns the action that runs once the flags are parsed.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mog/experiments/scene_runner.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/io/json_read.hpp"
#include "mog/physics/grasp_simulator.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/model/scene.hpp"

namespace mog::cli {

/// What every command shares: the library files given with --library.
struct Context {
  std::vector<std::string> library_files;
  std::ostream* out = nullptr;
  std::ostream* err = nullptr;  ///< progress and warnings

  /// The built-in library plus --library files.
  [[nodiscard]] model::ObjectLibrary library() const;
  /// The scene of a --scene value; the built-in default scene when `path` is empty.
  [[nodiscard]] model::Scene scene(const std::string& path, const model::ObjectLibrary& library) const;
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

/// Flags of the physics check.
struct PhysicsFlags {
  std::string criterion = "lift";
};
void add_physics_flags(CLI::App& cmd, PhysicsFlags& flags);
physics::PhysicsOptions physics_options(const PhysicsFlags& flags);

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
void run_scene_experiment(const Context& ctx, const RunFlags& flags, const experiments::SceneExperiment& experiment);

/// Each registers a subcommand on `app`; `action` is set to run it.
void add_objects_command(CLI::App& app, Context& ctx, Action& action);
void add_scene_command(CLI::App& app, Context& ctx, Action& action);
void add_render_command(CLI::App& app, Context& ctx, Action& action);
void add_demo_command(CLI::App& app, Context& ctx, Action& action);
void add_check_command(CLI::App& app, Context& ctx, Action& action);
void add_candidates_command(CLI::App& app, Context& ctx, Action& action);
void add_plan_command(CLI::App& app, Context& ctx, Action& action);
void add_experiment_command(CLI::App& app, Context& ctx, Action& action);

}  // namespace mog::cli
