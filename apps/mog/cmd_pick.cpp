// mog pick: clear a table in the simulated picking cell with the paper's picking system
// (Alg. 1) or the single-object baseline, and report the paper's metrics.

#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "pick_flags.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/robot_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/pick/simulated_cell.hpp"

namespace mog::cli {

namespace {

struct PickFlags {
  std::string scene;
  std::string robot;
  PickRunFlags run;
  std::string replay;
  std::string html;
  bool quiet = false;
};

}  // namespace

void add_pick_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "pick", "Clear a table in the simulated picking cell (Alg. 1) and report success rate, percent picked and PPH");
  auto f = std::make_shared<PickFlags>();
  cmd->add_option("--scene", f->scene, "the table (default: the built-in 33-object paper table)")->type_name("FILE");
  add_pick_run_flags(*cmd, f->run, true);
  add_robot_flag(*cmd, f->robot);
  cmd->add_option("--replay", f->replay, "write an SVG of the table before each attempt into this folder")->type_name("DIR");
  cmd->add_option("--html", f->html, "write the run as a replay page (one HTML file, no network needed): an episode per attempt")
      ->type_name("FILE.html");
  cmd->add_flag("--quiet", f->quiet, "no progress on stderr");
  on_parsed(*cmd, action, [&ctx, f] {
    const model::ObjectLibrary lib = ctx.library();
    const model::Scene table = f->scene.empty() ? io::parse_scene(io::default_table_text(), "<default table>", lib)
                                                : io::load_scene(f->scene, lib);
    pick::PickingOptions options = picking_options(f->run);
    options.record = !f->replay.empty() || !f->html.empty();
    const physics::CellOptions cell = cell_options(f->run);
    if (!f->robot.empty()) {
      options.robot = io::load_robot(f->robot);
      pick::validate_drop_over_bin(*options.robot, cell.layout, f->robot);
    }
    if (!f->replay.empty()) io::ensure_writable_directory(f->replay);
    if (!f->html.empty()) io::ensure_writable_file(f->html);
    const pick::PickingResult r = run_pick(table, options, cell, f->quiet ? nullptr : ctx.err);
    io::Json j = io::picking_to_json(r);
    j["options"] = io::picking_options_to_json(options);
    if (!f->replay.empty()) {
      io::Json files = io::Json::array();
      write_replay(f->replay, r, cell.layout, files);
      j["replay"] = std::move(files);
    }
    if (!f->html.empty()) {
      write_replay_page(f->html, r, cell.layout, f->scene.empty() ? std::string("the default table") : f->scene);
      j["html"] = f->html;
    }
    ctx.print(j);
  });
}

}  // namespace mog::cli
