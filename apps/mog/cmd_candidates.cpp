// mog candidates: generated, filtered and ranked grasp candidates.

#include <chrono>
#include <memory>

#include "commands.hpp"
#include "mog/io/grasp_json.hpp"

namespace mog::cli {

namespace {

struct CandidatesFlags {
  std::string scene;
  std::string group;
  CandidateFlags candidates;
};

}  // namespace

void add_candidates_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "candidates", "Generate grasp candidates over the group's hull, check them and rank them by total area");
  auto f = std::make_shared<CandidatesFlags>();
  add_scene_flag(*cmd, f->scene);
  add_group_flag(*cmd, f->group);
  add_candidate_flags(*cmd, f->candidates);
  cmd->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      const model::ObjectLibrary lib = ctx.library();
      const model::Scene scene = ctx.scene(f->scene, lib);
      const grasp::CandidateOptions options = candidate_options(f->candidates);
      const auto start = std::chrono::steady_clock::now();
      const grasp::GraspEvaluator ev(scene, group_of(scene, f->group));
      const grasp::CandidateSet set = grasp::generate_candidates(ev, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ctx.print(io::candidates_to_json(ev, set, options, seconds));
    };
  });
}

}  // namespace mog::cli
