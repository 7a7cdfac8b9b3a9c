// mog experiment picking: the paper's Table 1 in the simulated picking cell.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mog/experiments/figures.hpp"
#include "mog/experiments/report.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"

namespace mog::cli {

void add_picking_experiment_command(CLI::App& exp, Context& ctx, Action& action) {
  CLI::App* picking = exp.add_subcommand(
      "picking", "Table 1: clear generated 33-object tables with the multi-object picking system and the single-object baseline");
  struct PickingFlags {
    std::size_t tables = 20;
    std::size_t objects = 33;
    std::size_t threads = 1;
    std::string out, csv, plot;
    bool quiet = false;
    PickRunFlags run;
  };
  auto p = std::make_shared<PickingFlags>();
  p->run.candidates.seed = "2022";
  picking->add_option("--tables", p->tables, "tables, each cleared in both modes (the paper: 20)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  picking->add_option("--objects", p->objects, "objects per table (the paper: 33)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{33}))
      ->capture_default_str();
  picking->add_option("--threads", p->threads, "runs (a table in one mode) at once; the results do not change")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  picking->add_option("--out", p->out, "also write the results as JSON")->type_name("FILE.json");
  picking->add_option("--csv", p->csv, "also write every run as CSV")->type_name("FILE.csv");
  picking->add_option("--plot", p->plot, "also draw Table 1 as SVG")->type_name("FILE.svg");
  picking->add_flag("--quiet", p->quiet, "no progress on stderr");
  add_pick_run_flags(*picking, p->run, false);
  picking->callback([&ctx, &action, p] {
    action = [&ctx, p] {
      experiments::PickingExperimentOptions o;
      o.tables = p->tables;
      o.table.objects = p->objects;
      o.threads = p->threads;
      o.picking = picking_options(p->run);
      o.seed = o.picking.seed;
      o.cell = cell_options(p->run);
      for (const std::string* file : {&p->out, &p->csv, &p->plot}) {
        if (!file->empty()) io::ensure_writable_file(*file);
      }
      const auto progress = [p](std::size_t done, std::size_t total) {
        if (!p->quiet) std::cerr << "experiment: " << done << "/" << total << " runs\r" << std::flush;
      };
      const experiments::PickingExperimentResult r = experiments::run_picking_experiment(o, ctx.library(), progress);
      if (!p->quiet) std::cerr << '\n';
      if (!p->out.empty()) io::write_file_atomic(p->out, io::to_pretty_json(experiments::picking_to_json(r, true)));
      if (!p->csv.empty()) io::write_file_atomic(p->csv, experiments::picking_to_csv(r));
      if (!p->plot.empty()) io::write_file_atomic(p->plot, experiments::picking_plot_svg(r));
      ctx.print(experiments::picking_to_json(r, false));
    };
  });
}

}  // namespace mog::cli
