// mog experiment planning: the paper's Fig. 9 on freshly generated protocol scenes.

#include <functional>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mog/experiments/figures.hpp"
#include "mog/experiments/ranking_fit.hpp"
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
  std::string ranking = "area";
  std::string candidates_csv;
  bool admissible_only = false;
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

// the options every experiment shares, from the common flags.
template <typename Options>
void set_common_options(Options& o, const ExperimentFlags& f) {
  o.object_counts = parse_counts(f.objects);
  o.combinations = f.combinations;
  o.scenes_per_combination = f.scenes;
  o.seed = io::parse_uint(f.seed, "--seed");
  o.threads = f.threads;
  o.physics = physics_options(f.physics);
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
  add_ranking_flag(*planning, f->ranking, "area (the paper's, the default here) or predicted (mog plan's default)");
  planning->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      experiments::PlanningExperimentOptions o;
      set_common_options(o, *f);
      o.methods = parse_methods(f->methods);
      o.ranking = *grasp::parse_ranking(f->ranking);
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
  conditions->add_flag("--admissible-only", g->admissible_only,
                       "simulate only the admissible candidates (the ranking model's training data)");
  conditions->add_option("--candidates-csv", g->candidates_csv,
                         "also write every simulated candidate with its features and verdict (for fit-ranking)")
      ->type_name("FILE.csv");
  conditions->callback([&ctx, &action, g] {
    action = [&ctx, g] {
      experiments::ConditionsExperimentOptions o;
      set_common_options(o, *g);
      o.admissible_only = g->admissible_only;
      o.record_candidates = !g->candidates_csv.empty();
      for (const std::string* file : {&g->out, &g->plot, &g->candidates_csv}) {
        if (!file->empty()) io::ensure_writable_file(*file);
      }
      const experiments::ConditionsExperimentResult r =
          experiments::run_conditions_experiment(o, ctx.library(), progress_of(g));
      if (!g->quiet) std::cerr << '\n';
      const io::Json j = experiments::conditions_to_json(r);
      if (!g->out.empty()) io::write_file_atomic(g->out, io::to_pretty_json(j));
      if (!g->plot.empty()) io::write_file_atomic(g->plot, experiments::conditions_plot_svg(r));
      if (!g->candidates_csv.empty()) {
        io::write_file_atomic(g->candidates_csv, experiments::labelled_candidates_to_csv(r.candidates));
      }
      ctx.print(j);
    };
  });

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
  add_common_flags(*robust, *q);
  robust->add_option("--noise", *noise, "observation noise levels, each SXY,STH (m, rad)")
      ->capture_default_str()
      ->type_name("SXY,STH;...");
  robust->add_option("--planners", q->methods,
                     "planners: a ranking (area, predicted), +verify to give the planner the sigma")
      ->capture_default_str();
  robust->callback([&ctx, &action, q, noise] {
    action = [&ctx, q, noise] {
      experiments::RobustnessExperimentOptions o;
      set_common_options(o, *q);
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
      for (const std::string* file : {&q->out, &q->plot}) {
        if (!file->empty()) io::ensure_writable_file(*file);
      }
      const experiments::RobustnessExperimentResult r =
          experiments::run_robustness_experiment(o, ctx.library(), progress_of(q));
      if (!q->quiet) std::cerr << '\n';
      if (!q->out.empty()) io::write_file_atomic(q->out, io::to_pretty_json(experiments::robustness_to_json(r, true)));
      if (!q->plot.empty()) io::write_file_atomic(q->plot, experiments::robustness_plot_svg(r));
      ctx.print(experiments::robustness_to_json(r, false));
    };
  });
}

}  // namespace mog::cli
