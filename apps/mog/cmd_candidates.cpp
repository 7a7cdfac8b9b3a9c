// mog candidates: generated, filtered and ranked grasp candidates.

#include <chrono>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "planner_flags.hpp"
#include "scene_flags.hpp"
#include "mog/grasp/landing_risk.hpp"
#include "mog/grasp/ranking.hpp"
#include "mog/io/grasp_json.hpp"

namespace mog::cli {

namespace {

struct CandidatesFlags {
  std::string scene;
  std::string group;
  CandidateFlags candidates;
  ObservationFlags observation;
  grasp::Ranking ranking = grasp::Ranking::predicted;
};

}  // namespace

void add_candidates_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "candidates", "Generate grasp candidates over the group's hull, check them and rank them (by predicted success, or --ranking area)");
  auto f = std::make_shared<CandidatesFlags>();
  add_scene_flag(*cmd, f->scene);
  add_group_flag(*cmd, f->group);
  add_candidate_flags(*cmd, f->candidates);
  add_ranking_flag(*cmd, f->ranking,
                   "predicted (admissible candidates by the success a fitted model predicts, averaged over "
                   "perturbed copies with --pose-sigma) or area (the paper's: total area)");
  add_observation_flags(*cmd, f->observation);
  on_parsed(*cmd, action, [&ctx, f] {
    const ObservedScene observed = ctx.observe(f->scene, f->observation);
    const model::Scene& scene = observed.resolved.scene;
    const grasp::CandidateOptions options = candidate_options(f->candidates);
    const auto start = std::chrono::steady_clock::now();
    const grasp::GraspEvaluator ev(scene, group_of(scene, f->group));
    grasp::CandidateSet set = grasp::generate_candidates(ev, options);
    grasp::RankingOptions ranking{f->ranking, nullptr, std::nullopt};
    const std::optional<model::PoseSigma> sigma = pose_sigma_of(f->observation.pose_sigma);
    if (grasp::has_pose_uncertainty(scene, sigma)) {
      // every candidate's landing risk, the colliding ones' too; objects' own sigmas override --pose-sigma.
      grasp::set_landing_risks(grasp::LandingRisk(scene, sigma), set, false, true);
      ranking.robustness =
          grasp::RobustnessOptions{.sigma = sigma.value_or(model::PoseSigma{}), .samples = 32, .seed = options.seed};
    }
    grasp::rank_candidates(ev, set, ranking);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::Json j = io::candidates_to_json(ev, set, options, seconds);
    j["ranking"] = std::string(grasp::to_string(f->ranking));
    observed.report_into(j);
    ctx.print(j);
  });
}

}  // namespace mog::cli
