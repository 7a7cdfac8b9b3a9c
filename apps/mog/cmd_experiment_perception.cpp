// mog experiment perception: paper tables rendered by the cell's camera and perceived,
// compared with the truth (found, identified, pose errors, calibration, time per frame);
// whole or one shard of the tables at a time (--shard, --results).

#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "camera_flags.hpp"
#include "run_flags.hpp"
#include "mog/experiments/perception_experiment.hpp"
#include "mog/io/parse_text.hpp"

namespace mog::cli {

void add_perception_experiment_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* cmd = exp.add_subcommand(
      "perception", "Perception on rendered RGB-D frames of generated 33-object tables: found, identified, pose error, time");
  struct PerceptionFlags {
    std::size_t tables = 20;
    std::size_t objects = 33;
    std::string layout = "rows";
    std::string views = "fixed";
    std::string seed = "2022";
    bool expect = false;
    RunFlags run;
    CameraLookFlags look;
  };
  auto p = std::make_shared<PerceptionFlags>();
  cmd->add_option("--tables", p->tables, "tables, one frame each")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd->add_option("--objects", p->objects, "objects per table (the paper: 33)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{33}))
      ->capture_default_str();
  cmd->add_option("--layout", p->layout, "how a table's clusters lie: rows (objects 1 mm apart) or scatter")
      ->check(CLI::IsMember({"rows", "scatter"}))
      ->capture_default_str();
  cmd->add_option("--views", p->views,
                  "fixed: --camera and --lighting for every table; varied: per table a camera 0.75-0.95 m high, tilted up "
                  "to 8 degrees, any yaw, a lighting preset and a table colour")
      ->check(CLI::IsMember({"fixed", "varied"}))
      ->capture_default_str();
  cmd->add_option("--seed", p->seed, "table k is generated from seed + k")->capture_default_str();
  cmd->add_flag("--expect", p->expect, "perceive with the table's objects expected, as the picking cell does");
  add_camera_look_flags(*cmd, p->look);
  add_run_flags(*cmd, p->run);
  cmd->callback([&ctx, &action, p] {
    action = [&ctx, p] {
      experiments::PerceptionExperimentOptions o;
      o.tables = p->tables;
      o.table.objects = p->objects;
      o.table.layout = p->layout == "rows" ? experiments::ClusterLayout::rows : experiments::ClusterLayout::scatter;
      o.views = p->views == "fixed" ? experiments::CameraViews::fixed : experiments::CameraViews::varied;
      o.seed = io::parse_uint(p->seed, "--seed");
      o.expect = p->expect;
      o.camera.camera = camera_of(p->look);
      o.camera.render = camera_render_options(p->look);
      run_scene_experiment(ctx, p->run, experiments::perception_scene_experiment(o, ctx.library()));
    };
  });
}

}  // namespace mog::cli
