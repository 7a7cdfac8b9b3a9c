// mog experiment picking: the paper's Table 1 in the simulated picking cell, whole or one
// shard of the tables at a time (--shard, --results).

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "pick_flags.hpp"
#include "run_flags.hpp"
#include "table_flags.hpp"
#include "mog/experiments/picking_experiment.hpp"

namespace mog::cli {

void add_picking_experiment_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* picking = exp.add_subcommand(
      "picking", "Table 1: clear generated 33-object tables with the multi-object picking system and the single-object baseline");
  struct PickingFlags {
    experiments::PickingExperimentOptions options;
    RunFlags run;
    PickRunFlags pick;
  };
  auto p = std::make_shared<PickingFlags>();
  // the tables' seed (--seed), whose default is the experiment's.
  p->pick.candidates.seed = std::to_string(p->options.seed);
  add_paper_table_flags(*picking, p->options.tables, p->options.table, "tables, each cleared in both modes (the paper: 20)",
                        "how a table's clusters lie: rows or scatter (docs/picking.md)");
  picking->add_option("--threads", p->options.threads, "a table's two modes at once (2); the results do not change")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  add_run_flags(*picking, p->run);
  add_pick_run_flags(*picking, p->pick, false);
  on_parsed(*picking, action, [&ctx, p] {
    experiments::PickingExperimentOptions& o = p->options;
    o.picking = picking_options(p->pick);
    o.seed = o.picking.seed;
    o.cell = cell_options(p->pick);
    run_scene_experiment(ctx, p->run, experiments::picking_scene_experiment(o, ctx.library()));
  });
}

}  // namespace mog::cli
