// mog experiment planning: the paper's Fig. 9 on freshly generated protocol scenes.

#include <functional>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mog/experiments/figures.hpp"
#include "mog/experiments/report.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

namespace {

struct ExperimentFlags {
  std::string objects = "2,3,4,5,6,7";
  std::size_t combinations = 20;
  std::size_t scenes = 10;
  std::string methods = "gp,rand-phys,rank-phys,rand-fil-phys";
  std::string seed = "2022";
  std::size_t threads = 1;
  std::string out;
  std::string csv;
  std::string plot;
  bool quiet = false;
  CandidateFlags candidates;
  PhysicsFlags physics;
};

std::vector<std::size_t> parse_counts(const std::string& text) {
  std::vector<std::size_t> counts;
  for (const std::string& item : io::parse_id_list(text, "--objects")) {
    const std::uint64_t n = io::parse_uint(item, "--objects");
    if (n < 2 || n > 7) throw InputError("--objects", {}, "object counts must be 2 to 7, got " + item);
    counts.push_back(static_cast<std::size_t>(n));
  }
  return counts;
}

std::vector<plan::Method> parse_methods(const std::string& text) {
  std::vector<plan::Method> methods;
  for (const std::string& item : io::parse_id_list(text, "--methods")) {
    const auto m = plan::parse_method(item);
    if (!m) throw InputError("--methods", {}, "unknown method \"" + item + "\" (gp, rand-phys, rank-phys, rand-fil-phys)");
    methods.push_back(*m);
  }
  return methods;
}

// the flags both experiments share.
void add_common_flags(CLI::App& cmd, ExperimentFlags& f) {
  cmd.add_option("--objects", f.objects, "object counts (2-7)")->capture_default_str();
  cmd.add_option("--combinations", f.combinations, "shape draws per object count (the paper: 20)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option("--scenes", f.scenes, "placements per draw (the paper: 10)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd.add_option("--seed", f.seed, "seed of the scenes and random orders")->capture_default_str();
  cmd.add_option("--threads", f.threads, "simulations at once")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  cmd.add_option("--out", f.out, "also write the results as JSON")->type_name("FILE.json");
  cmd.add_option("--plot", f.plot, "also draw the paper's figure as SVG")->type_name("FILE.svg");
  cmd.add_flag("--quiet", f.quiet, "no progress on stderr");
  add_physics_flags(cmd, f.physics);
}

std::function<void(std::size_t, std::size_t)> progress_of(const std::shared_ptr<ExperimentFlags>& f) {
  return [f](std::size_t done, std::size_t total) {
    if (!f->quiet && (done % 10 == 0 || done == total)) std::cerr << "experiment: " << done << "/" << total << " scenes\r" << std::flush;
  };
}

}  // namespace

void add_experiment_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* exp = app.add_subcommand("experiment", "The paper's experiments on freshly generated scenes");
  exp->require_subcommand(1);

  CLI::App* planning = exp->add_subcommand(
      "planning", "Fig. 9: planning time and simulations per plan of gp and the baselines on protocol scenes");
  auto f = std::make_shared<ExperimentFlags>();
  add_common_flags(*planning, *f);
  planning->add_option("--methods", f->methods, "methods to compare")->capture_default_str();
  planning->add_option("--csv", f->csv, "also write every plan as CSV")->type_name("FILE.csv");
  planning->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      experiments::PlanningExperimentOptions o;
      o.object_counts = parse_counts(f->objects);
      o.combinations = f->combinations;
      o.scenes_per_combination = f->scenes;
      o.methods = parse_methods(f->methods);
      o.seed = io::parse_uint(f->seed, "--seed");
      o.threads = f->threads;
      o.physics = physics_options(f->physics);
      // refuse unwritable outputs before hours of work, without writing anything yet.
      for (const std::string* file : {&f->out, &f->csv, &f->plot}) {
        if (!file->empty()) io::ensure_writable_file(*file);
      }
      const experiments::PlanningExperimentResult r =
          experiments::run_planning_experiment(o, ctx.library(), progress_of(f));
      if (!f->quiet) std::cerr << '\n';
      if (!f->out.empty()) io::write_file_atomic(f->out, io::to_pretty_json(experiments::planning_to_json(r, true)));
      if (!f->csv.empty()) io::write_file_atomic(f->csv, experiments::planning_to_csv(r));
      if (!f->plot.empty()) io::write_file_atomic(f->plot, experiments::planning_plot_svg(r));
      ctx.print(experiments::planning_to_json(r, false));
    };
  });

  CLI::App* conditions = exp->add_subcommand(
      "conditions",
      "Fig. 8: simulate every collision-free candidate; the share of failures each necessary condition predicts");
  auto g = std::make_shared<ExperimentFlags>();
  add_common_flags(*conditions, *g);
  conditions->callback([&ctx, &action, g] {
    action = [&ctx, g] {
      experiments::ConditionsExperimentOptions o;
      o.object_counts = parse_counts(g->objects);
      o.combinations = g->combinations;
      o.scenes_per_combination = g->scenes;
      o.seed = io::parse_uint(g->seed, "--seed");
      o.threads = g->threads;
      o.physics = physics_options(g->physics);
      for (const std::string* file : {&g->out, &g->plot}) {
        if (!file->empty()) io::ensure_writable_file(*file);
      }
      const experiments::ConditionsExperimentResult r =
          experiments::run_conditions_experiment(o, ctx.library(), progress_of(g));
      if (!g->quiet) std::cerr << '\n';
      const io::Json j = experiments::conditions_to_json(r);
      if (!g->out.empty()) io::write_file_atomic(g->out, io::to_pretty_json(j));
      if (!g->plot.empty()) io::write_file_atomic(g->plot, experiments::conditions_plot_svg(r));
      ctx.print(j);
    };
  });

  CLI::App* picking = exp->add_subcommand(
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
