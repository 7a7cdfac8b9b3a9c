// mog experiment perception: paper tables rendered by the cell's camera and perceived,
// compared with the truth (found, identified, pose errors, calibration, time per frame);
// whole or one shard of the tables at a time (--shard, --results).

#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "camera_flags.hpp"
#include "run_flags.hpp"
#include "table_flags.hpp"
#include "mog/experiments/perception_experiment.hpp"
#include "mog/io/parse_text.hpp"

namespace mog::cli {

void add_perception_experiment_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* cmd = exp.add_subcommand(
      "perception", "Perception on rendered RGB-D frames of generated 33-object tables: found, identified, pose error, time");
  struct PerceptionFlags {
    experiments::PerceptionExperimentOptions options;
    std::string views = "fixed";
    RunFlags run;
    CameraLookFlags look;
  };
  auto p = std::make_shared<PerceptionFlags>();
  experiments::PerceptionExperimentOptions& options = p->options;
  add_paper_table_flags(*cmd, options.tables, options.table, "tables, one frame each",
                        "how a table's clusters lie: rows (objects 1 mm apart), scatter or mixed (docs/picking.md)");
  cmd->add_option("--views", p->views,
                  "fixed: --camera and --lighting for every table; varied: per table a camera 0.75-0.95 m high, tilted up "
                  "to 8 degrees, any yaw, a lighting preset and a table colour")
      ->check(CLI::IsMember({"fixed", "varied"}))
      ->capture_default_str();
  cmd->add_option_function<std::string>(
         "--seed", [&options](const std::string& v) { options.seed = io::parse_uint(v, "--seed"); },
         "table k is generated from seed + k")
      ->default_str(std::to_string(options.seed));
  cmd->add_flag("--expect", options.expect, "perceive with the table's objects expected, as the picking cell does");
  add_camera_look_flags(*cmd, p->look);
  add_run_flags(*cmd, p->run);
  on_parsed(*cmd, action, [&ctx, p] {
    experiments::PerceptionExperimentOptions& o = p->options;
    o.views = p->views == "fixed" ? experiments::CameraViews::fixed : experiments::CameraViews::varied;
    o.camera.camera = camera_of(p->look);
    o.camera.render = camera_render_options(p->look);
    run_scene_experiment(ctx, p->run, experiments::perception_scene_experiment(o, ctx.library()));
  });
}

}  // namespace mog::cli
