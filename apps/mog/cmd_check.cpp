// mog check: the necessary conditions at one grasp.

#include <array>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "physics_flags.hpp"
#include "scene_flags.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/grasp/landing_risk.hpp"
#include "mog/grasp/robustness.hpp"
#include "mog/physics/mujoco_simulator.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::cli {

namespace {

// perturbed copies for the conditions' robustness at one grasp: cheap, so many.
constexpr std::size_t kCheckCopies = 256;

struct CheckFlags {
  std::string scene;
  std::string grasp;
  std::string group;
  bool simulate = false;
  physics::PhysicsOptions physics;
  ObservationFlags observation;
};

}  // namespace

void add_check_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("check", "Check the two necessary conditions (and collisions) at a grasp");
  auto f = std::make_shared<CheckFlags>();
  add_scene_flag(*cmd, f->scene);
  add_grasp_flag(*cmd, f->grasp, "the grasp to check")->required();
  add_group_flag(*cmd, f->group);
  cmd->add_flag("--simulate", f->simulate, "also simulate the grasp in MuJoCo");
  add_physics_flags(*cmd, f->physics);
  add_observation_flags(*cmd, f->observation);
  on_parsed(*cmd, action, [&ctx, f] {
    const ObservedScene observed = ctx.observe(f->scene, f->observation);
    const model::Scene& scene = observed.resolved.scene;
    const grasp::Grasp g = io::parse_grasp(f->grasp, "--grasp");
    const grasp::GraspEvaluator ev(scene, group_of(scene, f->group));
    const std::optional<model::PoseSigma> sigma = pose_sigma_of(f->observation.pose_sigma);
    std::optional<grasp::LandingRisk> landing;
    if (grasp::has_pose_uncertainty(scene, sigma)) landing.emplace(scene, sigma);
    io::Json result = io::check_to_json(ev, g, landing ? &*landing : nullptr);
    if (sigma) {
      // how the conditions and the predicted success fare on tables the camera could have seen so.
      const grasp::RobustnessEstimator copies(ev, {.sigma = *sigma, .samples = kCheckCopies, .seed = 0});
      result["robustness"] = {{"pose_sigma", {sigma->xy_m, sigma->theta_rad}},
                              {"copies", copies.samples()},
                              {"admissible_share", copies.admissible_share(g)},
                              {"expected_success", copies.expected_success(g, grasp::builtin_success_model())}};
    }
    if (f->simulate) {
      const std::array<geom::Vec2, 1> focus{geom::Vec2{g.x, g.y}};
      const physics::PhysicsOptions physics = f->physics;
      const auto sim = physics::make_mujoco_simulator(scene, physics, focus);
      result["simulation"] = io::simulation_to_json(scene, sim->simulate(g, ev.group()));
      if (sigma) {
        const plan::PlannerOptions defaults;
        const auto verifier =
            plan::make_mujoco_verifier(scene, ev.group(), *sigma, defaults.verify_copies, 0, physics);
        result["robustness"]["copies_simulated"] = verifier->copies();
        result["robustness"]["copies_held"] = verifier->held(g, ev.group());
      }
    }
    observed.report_into(result);
    ctx.print(result);
  });
}

}  // namespace mog::cli
