// mog check: the necessary conditions at one grasp.

#include <array>
#include <memory>

#include "commands.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::cli {

namespace {

struct CheckFlags {
  std::string scene;
  std::string grasp;
  std::string group;
  bool simulate = false;
  PhysicsFlags physics;
  ObservationFlags observation;
};

}  // namespace

void add_check_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("check", "Check the two necessary conditions (and collisions) at a grasp");
  auto f = std::make_shared<CheckFlags>();
  add_scene_flag(*cmd, f->scene);
  cmd->add_option("--grasp", f->grasp, "X,Y,THETA (m, m, rad); theta is the closing axis")
      ->required()
      ->type_name("X,Y,THETA");
  add_group_flag(*cmd, f->group);
  cmd->add_flag("--simulate", f->simulate, "also simulate the grasp in MuJoCo");
  add_physics_flags(*cmd, f->physics);
  add_overlap_flags(*cmd, f->observation);
  add_pose_sigma_flag(*cmd, f->observation.pose_sigma);
  cmd->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      const model::ObjectLibrary lib = ctx.library();
      const ObservedScene observed = ctx.observe(f->scene, lib, f->observation);
      const model::Scene& scene = observed.resolved.scene;
      const grasp::Grasp g = io::parse_grasp(f->grasp, "--grasp");
      const grasp::GraspEvaluator ev(scene, group_of(scene, f->group));
      io::Json result = io::check_to_json(ev, g);
      if (f->simulate) {
        const std::array<geom::Vec2, 1> focus{geom::Vec2{g.x, g.y}};
        const auto sim = physics::make_mujoco_simulator(scene, physics_options(f->physics), focus);
        result["simulation"] = io::simulation_to_json(scene, sim->simulate(g, ev.group()));
      }
      observed.report_into(result);
      ctx.print(result);
    };
  });
}

}  // namespace mog::cli
