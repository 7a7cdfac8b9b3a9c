// mog experiment planning | conditions: the paper's Fig. 9 and Fig. 8 on freshly
// generated protocol scenes, whole or one shard at a time (--shard, --results);
// mog experiment merge: the outputs of the whole run from its shards' results folders;
// mog experiment robustness: planning on noisy observations; mog experiment fit-ranking:
// the predicted ranking's model from labelled candidates.

#include <functional>
#include <ostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "mog/experiments/conditions_experiment.hpp"
#include "mog/experiments/figures.hpp"
#include "mog/experiments/planning_experiment.hpp"
#include "mog/experiments/ranking_fit.hpp"
#include "mog/experiments/registry.hpp"
#include "mog/experiments/report.hpp"
#include "mog/experiments/robustness_experiment.hpp"
#include "mog/grasp/ranking.hpp"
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
  std::string ranking = "area";
  std::string candidates_csv;
  bool admissible_only = false;
  RunFlags run;
  PhysicsFlags physics;
};

struct MergeFlags {
  std::vector<std::string> dirs;
  bool partial = false;
  OutputFlags outputs;
};

std::vector<plan::Method> parse_methods(const std::string& text) {
  std::vector<plan::Method> methods;
  for (const std::string& item : io::parse_id_list(text, "--methods")) {
    const auto m = plan::parse_method(item);
    if (!m) throw InputError("--methods", {}, "unknown method \"" + item + "\" (gp, rand-phys, rank-phys, rand-fil-phys)");
    methods.push_back(*m);
  }
  return methods;
}

// the flags every experiment on protocol scenes shares; `runner`: it runs on the scene
// runner (shards, results folders).
void add_common_flags(CLI::App& cmd, ExperimentFlags& f, bool runner = true) {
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
  if (runner) {
    add_run_flags(cmd, f.run);
  } else {
    cmd.add_option("--out", f.run.outputs.out, "also write the results as JSON")->type_name("FILE.json");
    cmd.add_option("--plot", f.run.outputs.plot, "also draw the results as SVG")->type_name("FILE.svg");
    cmd.add_flag("--quiet", f.run.outputs.quiet, "no progress on stderr");
  }
  add_physics_flags(cmd, f.physics);
}

std::function<void(std::size_t, std::size_t)> progress_of(const Context& ctx, bool quiet) {
  if (quiet) return {};
  return [err = ctx.err](std::size_t done, std::size_t total) {
    if (done % 10 == 0 || done == total) *err << "experiment: " << done << "/" << total << " scenes\r" << std::flush;
  };
}

// refuse unwritable outputs before hours of work, without writing anything yet.
void check_outputs(const OutputFlags& f) {
  for (const std::string* file : {&f.out, &f.csv, &f.plot}) {
    if (!file->empty()) io::ensure_writable_file(*file);
  }
}

void write_outputs(const Context& ctx, const OutputFlags& f, const experiments::ExperimentOutputs& o) {
  if (!f.out.empty()) io::write_file_atomic(f.out, io::to_pretty_json(o.document));
  if (!f.csv.empty()) io::write_file_atomic(f.csv, o.csv);
  if (!f.plot.empty()) io::write_file_atomic(f.plot, o.plot_svg);
  ctx.print(o.summary);
}

void merge(const Context& ctx, const MergeFlags& f) {
  check_outputs(f.outputs);
  const experiments::MergedResults m = experiments::merge_results(f.dirs);
  if (!m.missing.empty()) {
    const std::string what = std::to_string(m.missing.size()) + " of the " + std::to_string(m.header.scenes) +
                             " scenes are in no folder: " + experiments::scene_ranges(m.missing);
    if (!f.partial) {
      throw InputError("merge", {}, what + "; run (or resume) the shards that hold them, or merge with --partial");
    }
    if (!f.outputs.quiet) *ctx.err << "merge: " << what << " (left out: --partial)\n";
  }
  const experiments::ExperimentKind* kind = experiments::find_experiment_kind(m.header.experiment);
  if (kind == nullptr) {
    std::string known;
    for (const experiments::ExperimentKind& k : experiments::experiment_kinds()) {
      known += (known.empty() ? "" : ", ") + std::string(k.name);
    }
    throw InputError(f.dirs.front(), "experiment",
                     "unknown experiment \"" + m.header.experiment + "\" (this mog knows " + known + ")");
  }
  try {
    write_outputs(ctx, f.outputs, kind->outputs(m.header.options, m.scenes));
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source("results of " + m.header.experiment) : e;
  }
}

}  // namespace

std::vector<std::size_t> parse_object_counts(const std::string& text) {
  std::vector<std::size_t> counts;
  for (const std::string& item : io::parse_id_list(text, "--objects")) {
    const std::uint64_t n = io::parse_uint(item, "--objects");
    if (n < 2 || n > 7) throw InputError("--objects", {}, "object counts must be 2 to 7, got " + item);
    counts.push_back(static_cast<std::size_t>(n));
  }
  return counts;
}

void add_output_flags(CLI::App& cmd, OutputFlags& f) {
  cmd.add_option("--out", f.out, "also write the results as JSON")->type_name("FILE.json");
  cmd.add_option("--csv", f.csv, "also write every record as CSV")->type_name("FILE.csv");
  cmd.add_option("--plot", f.plot, "also draw the paper's figure as SVG")->type_name("FILE.svg");
  cmd.add_flag("--quiet", f.quiet, "no progress on stderr");
}

void add_run_flags(CLI::App& cmd, RunFlags& f) {
  cmd.add_option("--shard", f.shard,
                 "run only shard I of N (0-based): the scenes whose index is I modulo N; needs --results when N > 1")
      ->type_name("I/N")
      ->capture_default_str();
  cmd.add_option("--results", f.results,
                 "append each finished scene's records to this folder and skip the scenes already there (resume)")
      ->type_name("DIR");
  add_output_flags(cmd, f.outputs);
}

experiments::SceneRun run_scene_experiment(const Context& ctx, const RunFlags& f, const experiments::SceneExperiment& e) {
  const experiments::Shard shard = experiments::parse_shard(f.shard, "--shard");
  if (shard.count > 1) {
    if (f.results.empty()) {
      throw InputError("--shard", {}, "a shard's records are kept for the merge: add --results DIR (one folder per shard)");
    }
    const std::pair<const std::string*, const char*> outputs[] = {
        {&f.outputs.out, "--out"}, {&f.outputs.csv, "--csv"}, {&f.outputs.plot, "--plot"}};
    for (const auto& [file, flag] : outputs) {
      if (!file->empty()) {
        throw InputError(flag, {}, "a shard has no outputs of its own: run `mog experiment merge DIR... " +
                                       std::string(flag) + " FILE` on the shards' folders");
      }
    }
  }
  check_outputs(f.outputs);
  const experiments::SceneRun run = experiments::run_scenes(e, {shard, f.results, progress_of(ctx, f.outputs.quiet)});
  if (!f.outputs.quiet) {
    *ctx.err << '\n';
    if (run.resumed > 0) *ctx.err << "experiment: " << run.resumed << " scene(s) were already in " << f.results << '\n';
  }
  if (shard.count > 1) {
    io::Json status = io::Json::object();
    status["experiment"] = e.name;
    status["shard"] = experiments::to_string(shard);
    status["results"] = f.results;
    status["scenes"] = run.scenes.size();
    status["resumed"] = run.resumed;
    status["run"] = run.scenes.size() - run.resumed;
    ctx.print(status);
    return run;
  }
  const experiments::ExperimentKind* kind = experiments::find_experiment_kind(e.name);
  if (kind == nullptr) throw std::logic_error("experiment \"" + e.name + "\" is missing from experiments/registry.cpp");
  write_outputs(ctx, f.outputs, kind->outputs(e.options, run.scenes));
  return run;
}

void add_experiment_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* exp = app.add_subcommand("experiment", "The paper's experiments on freshly generated scenes");
  exp->require_subcommand(1);

  CLI::App* planning = exp->add_subcommand(
      "planning", "Fig. 9: planning time and simulations per plan of gp and the baselines on protocol scenes");
  auto f = std::make_shared<ExperimentFlags>();
  add_common_flags(*planning, *f);
  planning->add_option("--methods", f->methods, "methods to compare")->capture_default_str();
  add_ranking_flag(*planning, f->ranking, "area (the paper's, the default here) or predicted (mog plan's default)");
  planning->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      experiments::PlanningExperimentOptions o;
      set_protocol_options(o, *f);
      o.methods = parse_methods(f->methods);
      o.ranking = *grasp::parse_ranking(f->ranking);
      run_scene_experiment(ctx, f->run, experiments::planning_scene_experiment(o, ctx.library()));
    };
  });

  CLI::App* conditions = exp->add_subcommand(
      "conditions",
      "Fig. 8: simulate every collision-free candidate; the share of failures each necessary condition predicts");
  auto g = std::make_shared<ExperimentFlags>();
  add_common_flags(*conditions, *g);
  conditions->add_flag("--admissible-only", g->admissible_only,
                       "simulate only the admissible candidates (the ranking model's training data)");
  conditions->add_option("--candidates-csv", g->candidates_csv,
                         "also write every simulated candidate with its features and verdict (for fit-ranking)")
      ->type_name("FILE.csv");
  conditions->callback([&ctx, &action, g] {
    action = [&ctx, g] {
      experiments::ConditionsExperimentOptions o;
      set_protocol_options(o, *g);
      o.admissible_only = g->admissible_only;
      o.record_candidates = !g->candidates_csv.empty();
      if (!g->candidates_csv.empty()) {
        if (experiments::parse_shard(g->run.shard, "--shard").count > 1) {
          throw InputError("--candidates-csv", {},
                           "a shard has no outputs of its own; run the whole experiment (resumable with --results "
                           "DIR) to write the candidates");
        }
        io::ensure_writable_file(g->candidates_csv);
      }
      const experiments::SceneRun run =
          run_scene_experiment(ctx, g->run, experiments::conditions_scene_experiment(o, ctx.library()));
      if (!g->candidates_csv.empty()) {
        io::write_file_atomic(g->candidates_csv,
                              experiments::labelled_candidates_to_csv(experiments::conditions_from_records(o, run.scenes).candidates));
      }
    };
  });

  CLI::App* merge_cmd = exp->add_subcommand(
      "merge", "The outputs of a whole run from the results folders of its shards (--shard I/N --results DIR)");
  auto m = std::make_shared<MergeFlags>();
  merge_cmd->add_option("dirs", m->dirs, "the shards' results folders")->required()->type_name("DIR...");
  merge_cmd->add_flag("--partial", m->partial, "merge even when some scenes are in no folder (outputs of those present)");
  add_output_flags(*merge_cmd, m->outputs);
  merge_cmd->callback([&ctx, &action, m] { action = [&ctx, m] { merge(ctx, *m); }; });

  CLI::App* fit = exp->add_subcommand(
      "fit-ranking",
      "Fit the predicted ranking's success model to labelled candidates (conditions --candidates-csv)");
  struct FitFlags {
    std::string data;
    std::string out;
    std::string seed = "1";
    experiments::RankingFitOptions options;
  };
  auto h = std::make_shared<FitFlags>();
  fit->add_option("--data", h->data, "labelled candidates: CSV files of `experiment conditions --candidates-csv`")
      ->required()
      ->type_name("FILE.csv,...");
  fit->add_option("--out", h->out, "where to write the model (data/models/success_model.txt is the built-in one)")
      ->required()
      ->type_name("FILE.txt");
  fit->add_option("--rounds", h->options.rounds, "boosting rounds (trees)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10000}))
      ->capture_default_str();
  fit->add_option("--depth", h->options.max_depth, "largest tree depth")
      ->check(CLI::Range(std::size_t{1}, std::size_t{12}))
      ->capture_default_str();
  fit->add_option("--seed", h->seed, "seed of the row and feature samples")->capture_default_str();
  fit->callback([&ctx, &action, h] {
    action = [&ctx, h] {
      h->options.seed = io::parse_uint(h->seed, "--seed");
      io::ensure_writable_file(h->out);
      std::vector<experiments::LabelledCandidate> data;
      for (const std::string& file : io::parse_id_list(h->data, "--data")) {
        const std::vector<experiments::LabelledCandidate> part =
            experiments::parse_labelled_candidates_csv(io::read_text_file(file), file);
        data.insert(data.end(), part.begin(), part.end());
      }
      const std::string about = "mog experiment fit-ranking --data " + h->data + " --rounds " +
                                std::to_string(h->options.rounds) + " --depth " +
                                std::to_string(h->options.max_depth) + " --seed " + h->seed;
      const experiments::RankingFit r = experiments::fit_success_model(data, h->options, about);
      io::write_file_atomic(h->out, r.model.to_text());
      ctx.print(io::Json{{"model", h->out},
                         {"about", about},
                         {"samples", r.samples},
                         {"successes", r.successes},
                         {"trees", r.model.trees().size()},
                         {"log_loss", r.log_loss}});
    };
  });

  CLI::App* robust = exp->add_subcommand(
      "robustness",
      "Plan on noisy observations of protocol scenes, then simulate the returned grasps on the true scenes");
  auto q = std::make_shared<ExperimentFlags>();
  q->methods = "area,predicted,predicted+verify";
  auto noise = std::make_shared<std::string>("0,0;0.001,0.017453292519943295;0.002,0.03490658503988659");
  add_common_flags(*robust, *q, false);
  robust->add_option("--noise", *noise, "observation noise levels, each SXY,STH (m, rad)")
      ->capture_default_str()
      ->type_name("SXY,STH;...");
  robust->add_option("--planners", q->methods,
                     "planners: a ranking (area, predicted), +verify to give the planner the sigma")
      ->capture_default_str();
  robust->callback([&ctx, &action, q, noise] {
    action = [&ctx, q, noise] {
      experiments::RobustnessExperimentOptions o;
      set_protocol_options(o, *q);
      o.noise.clear();
      for (std::size_t a = 0; a <= noise->size();) {
        const std::size_t b = std::min(noise->find(';', a), noise->size());
        const auto sigma = pose_sigma_of(noise->substr(a, b - a));
        if (!sigma) throw InputError("--noise", {}, "has an empty level in \"" + *noise + "\"");
        o.noise.push_back(*sigma);
        a = b + 1;
      }
      o.planners.clear();
      for (const std::string& item : io::parse_id_list(q->methods, "--planners")) {
        const bool verify = item.ends_with("+verify");
        const auto ranking = grasp::parse_ranking(verify ? item.substr(0, item.size() - 7) : item);
        if (!ranking) {
          throw InputError("--planners", {}, "unknown planner \"" + item + "\" (area, predicted, predicted+verify)");
        }
        o.planners.push_back({*ranking, verify});
      }
      const OutputFlags& out = q->run.outputs;
      check_outputs(out);
      const experiments::RobustnessExperimentResult r =
          experiments::run_robustness_experiment(o, ctx.library(), progress_of(ctx, out.quiet));
      if (!out.quiet) *ctx.err << '\n';
      if (!out.out.empty()) io::write_file_atomic(out.out, io::to_pretty_json(experiments::robustness_to_json(r, true)));
      if (!out.plot.empty()) io::write_file_atomic(out.plot, experiments::robustness_plot_svg(r));
      ctx.print(experiments::robustness_to_json(r, false));
    };
  });

  add_picking_experiment_command(*exp, ctx, action);
  add_perception_experiment_command(*exp, ctx, action);
  add_verdicts_command(*exp, ctx, action);
  add_scenes_command(*exp, ctx, action);
}

}  // namespace mog::cli
