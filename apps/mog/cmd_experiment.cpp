// mog experiment planning | conditions: the paper's Fig. 9 and Fig. 8 on freshly
// generated protocol scenes, whole or one shard at a time (--shard, --results);
// mog experiment merge: the outputs of the whole run from its shards' results folders;
// mog experiment robustness: planning on noisy observations; mog experiment fit-ranking:
// the predicted ranking's model from labelled candidates.

#include <algorithm>
#include <charconv>
#include <memory>
#include <ostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "physics_flags.hpp"
#include "planner_flags.hpp"
#include "protocol_flags.hpp"
#include "run_flags.hpp"
#include "scene_flags.hpp"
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

// the flags of the experiments on protocol scenes, bound to their options.
struct PlanningFlags {
  experiments::PlanningExperimentOptions options;
  RunFlags run;
};

struct ConditionsFlags {
  experiments::ConditionsExperimentOptions options;
  std::string candidates_csv;
  RunFlags run;
};

struct RobustnessFlags {
  experiments::RobustnessExperimentOptions options;
  OutputFlags outputs;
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

// "a,b,c": the names of `items`, `separator` between them.
template <class T, class Name>
std::string names(const std::vector<T>& items, Name name, const char* separator = ",") {
  std::string text;
  for (const T& item : items) text += (text.empty() ? "" : separator) + std::string(name(item));
  return text;
}

// the shortest text that reads back as `v`.
std::string shortest(double v) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

std::vector<model::PoseSigma> parse_noise(const std::string& noise) {
  std::vector<model::PoseSigma> levels;
  for (std::size_t a = 0; a <= noise.size();) {
    const std::size_t b = std::min(noise.find(';', a), noise.size());
    const auto sigma = pose_sigma_of(noise.substr(a, b - a));
    if (!sigma) throw InputError("--noise", {}, "has an empty level in \"" + noise + "\"");
    levels.push_back(*sigma);
    a = b + 1;
  }
  return levels;
}

std::vector<experiments::RobustnessPlanner> parse_planners(const std::string& text) {
  std::vector<experiments::RobustnessPlanner> planners;
  for (const std::string& item : io::parse_id_list(text, "--planners")) {
    const bool verify = item.ends_with("+verify");
    const auto ranking = grasp::parse_ranking(verify ? item.substr(0, item.size() - 7) : item);
    if (!ranking) throw InputError("--planners", {}, "unknown planner \"" + item + "\" (area, predicted, predicted+verify)");
    planners.push_back({*ranking, verify});
  }
  return planners;
}

// the flags of an experiment on protocol scenes run on the scene runner (shards, results
// folders).
void add_common_flags(CLI::App& cmd, experiments::ProtocolRun& run, RunFlags& flags) {
  add_protocol_run_flags(cmd, run);
  add_run_flags(cmd, flags);
  add_physics_flags(cmd, run.physics);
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

void add_experiment_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* exp = app.add_subcommand("experiment", "The paper's experiments on freshly generated scenes");
  exp->require_subcommand(1);

  CLI::App* planning = exp->add_subcommand(
      "planning", "Fig. 9: planning time and simulations per plan of gp and the baselines on protocol scenes");
  auto f = std::make_shared<PlanningFlags>();
  add_common_flags(*planning, f->options.run, f->run);
  experiments::PlanningExperimentOptions& planned = f->options;
  planning->add_option_function<std::string>(
              "--methods", [&planned](const std::string& v) { planned.methods = parse_methods(v); }, "methods to compare")
      ->default_str(names(planned.methods, plan::to_string));
  add_ranking_flag(*planning, planned.ranking, "area (the paper's, the default here) or predicted (mog plan's default)");
  on_parsed(*planning, action, [&ctx, f] {
    run_scene_experiment(ctx, f->run, experiments::planning_scene_experiment(f->options, ctx.library()));
  });

  CLI::App* conditions = exp->add_subcommand(
      "conditions",
      "Fig. 8: simulate every collision-free candidate; the share of failures each necessary condition predicts");
  auto g = std::make_shared<ConditionsFlags>();
  add_common_flags(*conditions, g->options.run, g->run);
  conditions->add_flag("--admissible-only", g->options.admissible_only,
                       "simulate only the admissible candidates (the ranking model's training data)");
  conditions->add_option("--candidates-csv", g->candidates_csv,
                         "also write every simulated candidate with its features and verdict (for fit-ranking)")
      ->type_name("FILE.csv");
  on_parsed(*conditions, action, [&ctx, g] {
    experiments::ConditionsExperimentOptions& o = g->options;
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
  });

  CLI::App* merge_cmd = exp->add_subcommand(
      "merge", "The outputs of a whole run from the results folders of its shards (--shard I/N --results DIR)");
  auto m = std::make_shared<MergeFlags>();
  merge_cmd->add_option("dirs", m->dirs, "the shards' results folders")->required()->type_name("DIR...");
  merge_cmd->add_flag("--partial", m->partial, "merge even when some scenes are in no folder (outputs of those present)");
  add_output_flags(*merge_cmd, m->outputs);
  on_parsed(*merge_cmd, action, [&ctx, m] { merge(ctx, *m); });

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
  on_parsed(*fit, action, [&ctx, h] {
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
  });

  CLI::App* robust = exp->add_subcommand(
      "robustness",
      "Plan on noisy observations of protocol scenes, then simulate the returned grasps on the true scenes");
  auto q = std::make_shared<RobustnessFlags>();
  add_protocol_run_flags(*robust, q->options.run);
  robust->add_option("--out", q->outputs.out, "also write the results as JSON")->type_name("FILE.json");
  robust->add_option("--plot", q->outputs.plot, "also draw the results as SVG")->type_name("FILE.svg");
  robust->add_flag("--quiet", q->outputs.quiet, "no progress on stderr");
  add_physics_flags(*robust, q->options.run.physics);
  experiments::RobustnessExperimentOptions& robustness = q->options;
  robust->add_option_function<std::string>(
            "--noise", [&robustness](const std::string& v) { robustness.noise = parse_noise(v); },
            "observation noise levels, each SXY,STH (m, rad)")
      ->default_str(names(
          robustness.noise, [](const model::PoseSigma& s) { return shortest(s.xy_m) + "," + shortest(s.theta_rad); },
          ";"))
      ->type_name("SXY,STH;...");
  robust->add_option_function<std::string>(
            "--planners", [&robustness](const std::string& v) { robustness.planners = parse_planners(v); },
            "planners: a ranking (area, predicted), +verify to give the planner the sigma")
      ->default_str(names(robustness.planners, [](const experiments::RobustnessPlanner& p) { return p.name(); }));
  on_parsed(*robust, action, [&ctx, q] {
    const experiments::RobustnessExperimentOptions& o = q->options;
    const OutputFlags& out = q->outputs;
    check_outputs(out);
    const experiments::RobustnessExperimentResult r =
        experiments::run_robustness_experiment(o, ctx.library(), progress_of(ctx, out.quiet));
    if (!out.quiet) *ctx.err << '\n';
    if (!out.out.empty()) io::write_file_atomic(out.out, io::to_pretty_json(experiments::robustness_to_json(r, true)));
    if (!out.plot.empty()) io::write_file_atomic(out.plot, experiments::robustness_plot_svg(r));
    ctx.print(experiments::robustness_to_json(r, false));
  });

  add_picking_experiment_command(*exp, ctx, action);
  add_perception_experiment_command(*exp, ctx, action);
  add_verdicts_command(*exp, ctx, action);
  add_scenes_command(*exp, ctx, action);
}

}  // namespace mog::cli
