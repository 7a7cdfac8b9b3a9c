// mog plan: a grasp for a group by the paper's planner (Alg. 2) or a baseline.

#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "physics_flags.hpp"
#include "planner_flags.hpp"
#include "scene_flags.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/plan_json.hpp"

namespace mog::cli {

namespace {

struct PlanFlags {
  std::string scene;
  std::string group;
  std::string method = "gp";
  std::size_t threads = 1;
  grasp::Ranking ranking = grasp::Ranking::predicted;
  double landing_risk = plan::kDefaultMaxLandingRisk;
  CandidateFlags candidates;
  physics::PhysicsOptions physics;
  ObservationFlags observation;
};

}  // namespace

void add_plan_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("plan", "Plan a push-grasp of a group: rank, filter, verify in MuJoCo");
  auto f = std::make_shared<PlanFlags>();
  add_scene_flag(*cmd, f->scene);
  add_group_flag(*cmd, f->group);
  cmd->add_option("--method", f->method,
                  "gp (rank + filter + simulate, the paper's planner), rand-phys, rank-phys, rand-fil-phys")
      ->check(CLI::IsMember({"gp", "rand-phys", "rank-phys", "rand-fil-phys"}))
      ->capture_default_str();
  cmd->add_option("--threads", f->threads, "simulate this many candidates at once (the answer does not change)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  add_candidate_flags(*cmd, f->candidates);
  add_ranking_flag(*cmd, f->ranking,
                   "predicted (the success a fitted model predicts; with --pose-sigma averaged over perturbed "
                   "copies, and the answer verified on them) or area (the paper's)");
  add_physics_flags(*cmd, f->physics);
  add_observation_flags(*cmd, f->observation);
  add_landing_risk_flag(*cmd, f->landing_risk);
  on_parsed(*cmd, action, [&ctx, f] {
    const ObservedScene observed = ctx.observe(f->scene, f->observation);
    const model::Scene& scene = observed.resolved.scene;
    plan::PlannerOptions options;
    options.method = *plan::parse_method(f->method);
    options.candidates = candidate_options(f->candidates);
    options.seed = options.candidates.seed;
    options.threads = f->threads;
    options.ranking = f->ranking;
    options.pose_sigma = pose_sigma_of(f->observation.pose_sigma);
    options.max_landing_risk = f->landing_risk;
    const physics::PhysicsOptions physics = f->physics;
    const plan::PlanResult r = plan::plan_grasp(scene, group_of(scene, f->group), options, physics);
    io::Json result = io::plan_to_json(scene, r, physics.criterion);
    if (plan::ranks(r.method)) result["ranking"] = std::string(grasp::to_string(f->ranking));
    observed.report_into(result);
    ctx.print(result);
  });
}

}  // namespace mog::cli
