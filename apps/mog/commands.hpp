#pragma once
// One function per mog command: each adds its subcommand and flags to the app and sets
// the action that runs once the flags are parsed. The flags they share are declared by
// group: scene_flags.hpp, planner_flags.hpp, physics_flags.hpp, camera_flags.hpp,
// pick_flags.hpp, protocol_flags.hpp and run_flags.hpp.

#include "context.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace mog::cli {

/// Sets `action` to `run` once `cmd`'s flags are parsed (CLI11's callback of `cmd`).
void on_parsed(CLI::App& cmd, Action& action, Action run);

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
/// `experiment verdicts` and `experiment scenes`, registered on the `experiment` subcommand.
void add_verdicts_command(CLI::App& experiment, Context& ctx, Action& action);
void add_scenes_command(CLI::App& experiment, Context& ctx, Action& action);
/// `experiment picking` and `experiment perception`, registered on the `experiment` subcommand.
void add_picking_experiment_command(CLI::App& experiment, Context& ctx, Action& action);
void add_perception_experiment_command(CLI::App& experiment, Context& ctx, Action& action);

}  // namespace mog::cli
