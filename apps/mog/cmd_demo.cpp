// mog demo: the main job on the built-in default table: clear it in the simulated
// picking cell with the paper's picking system (Alg. 1), draw every attempt, print the
// summary.

#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "pick_flags.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::cli {

namespace {

struct DemoFlags {
  std::string out = "mog-demo";
  PickRunFlags run;
  bool quiet = false;
};

}  // namespace

void add_demo_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "demo", "Clear the built-in 33-object table with the paper's picking system, draw every attempt, print the summary");
  auto f = std::make_shared<DemoFlags>();
  cmd->add_option("--out", f->out, "folder for the pictures (one SVG per attempt, the final table, and replay.html playing the run)")
      ->capture_default_str()
      ->type_name("DIR");
  cmd->add_flag("--quiet", f->quiet, "no progress on stderr");
  add_pick_run_flags(*cmd, f->run, true);
  on_parsed(*cmd, action, [&ctx, f] {
    const model::ObjectLibrary lib = ctx.library();
    const model::Scene table = io::parse_scene(io::default_table_text(), "<default table>", lib);
    io::ensure_writable_directory(f->out);
    pick::PickingOptions options = picking_options(f->run);
    options.record = true;
    const physics::CellOptions cell = cell_options(f->run);
    const pick::PickingResult r = run_pick(table, options, cell, f->quiet ? nullptr : ctx.err);
    io::Json j = io::picking_to_json(r, false);
    io::Json files = io::Json::array();
    write_replay(f->out, r, cell.layout, files);
    const std::string page = (std::filesystem::path(f->out) / "replay.html").string();
    write_replay_page(page, r, cell.layout, "the default table");
    j["pictures"] = f->out;
    j["html"] = page;
    io::Json log = io::Json::array();  // a line per attempt; `mog pick` prints the whole log
    for (const pick::AttemptRecord& a : r.attempts) {
      log.push_back(io::Json{{"attempt", a.index}, {"outcome", std::string(physics::to_string(a.execution.outcome))},
                             {"picked", a.execution.picked}});
    }
    j["attempts_log"] = std::move(log);
    ctx.print(j);
  });
}

}  // namespace mog::cli
