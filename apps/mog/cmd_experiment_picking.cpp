// mog experiment picking: the paper's Table 1 in the simulated picking cell, whole or one
// shard of the tables at a time (--shard, --results).

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "pick_flags.hpp"
#include "run_flags.hpp"
#include "table_flags.hpp"
#include "mog/experiments/picking_experiment.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

void add_picking_experiment_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* picking = exp.add_subcommand(
      "picking", "Table 1: clear generated 33-object tables with the multi-object picking system and the single-object baseline");
  struct PickingFlags {
    experiments::PickingExperimentOptions options;
    RunFlags run;
    PickRunFlags pick;
    std::vector<std::string> modes{"multi", "single"};
  };
  auto p = std::make_shared<PickingFlags>();
  // the tables' seed (--seed), whose default is the experiment's.
  p->pick.candidates.seed = std::to_string(p->options.seed);
  add_paper_table_flags(*picking, p->options.tables, p->options.table, "tables, each cleared in both modes (the paper: 20)",
                        "how a table's clusters lie: rows, scatter or mixed (40 % rows, like the paper's tables; docs/picking.md)");
  picking->add_option("--threads", p->options.threads, "a table's modes at once; the results do not change")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  picking->add_option("--modes", p->modes,
                      "the modes each table is cleared in, comma-separated: multi, single, multi+push (docs/picking.md)")
      ->delimiter(',')
      ->check(CLI::IsMember({"multi", "single", "multi+push"}))
      ->capture_default_str();
  add_run_flags(*picking, p->run);
  add_pick_run_flags(*picking, p->pick, false);
  on_parsed(*picking, action, [&ctx, p] {
    experiments::PickingExperimentOptions& o = p->options;
    o.picking = picking_options(p->pick);
    o.seed = o.picking.seed;
    o.cell = cell_options(p->pick);
    o.modes.clear();
    for (const std::string& m : p->modes) {
      if (std::ranges::find(o.modes, *pick::parse_pick_mode(m)) != o.modes.end()) {
        throw InputError("--modes", {}, "names \"" + m + "\" twice");
      }
      o.modes.push_back(*pick::parse_pick_mode(m));
    }
    check_criterion(p->pick, o.picking, o.modes);
    run_scene_experiment(ctx, p->run, experiments::picking_scene_experiment(o, ctx.library()));
  });
}

}  // namespace mog::cli
