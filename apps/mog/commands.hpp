#pragma once
// One function per mog command: each adds its subcommand and flags to the app and
// returns the action that runs once the flags are parsed.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mog/grasp/candidates.hpp"
#include "mog/io/json_read.hpp"
#include "mog/physics/grasp_simulator.hpp"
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
  std::ostream* err = nullptr;

  /// The built-in library plus --library files.
  [[nodiscard]] model::ObjectLibrary library() const;
  /// The scene of a --scene value, strictly; the built-in default scene when `path` is empty.
  [[nodiscard]] model::Scene scene(const std::string& path, const model::ObjectLibrary& library) const;
  /// The scene of a --scene value read by the observation flags. Moved objects are also
  /// noted on `err`, one line each.
  [[nodiscard]] ObservedScene observe(const std::string& path, const model::ObjectLibrary& library,
                                      const ObservationFlags& flags) const;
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
  std::string criterion = "lift";
};
void add_physics_flags(CLI::App& cmd, PhysicsFlags& flags);
physics::PhysicsOptions physics_options(const PhysicsFlags& flags);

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
