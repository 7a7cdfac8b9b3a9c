// mog demo: the main job on the built-in default scene: plan a push-grasp of all its
// objects with the paper's planner, draw it, print the plan.

#include <memory>

#include "commands.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/viz/scene_render.hpp"

namespace mog::cli {

void add_demo_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("demo", "Plan a grasp on the built-in default scene, draw it and print the plan");
  auto out = std::make_shared<std::string>("mog-demo.svg");
  cmd->add_option("--out", *out, "where to draw the scene and the planned grasp")->capture_default_str()->type_name("FILE.svg");
  cmd->callback([&ctx, &action, out] {
    action = [&ctx, out] {
      const model::ObjectLibrary lib = ctx.library();
      const model::Scene scene = ctx.scene({}, lib);
      const plan::PlanResult r = plan::plan_grasp(scene, io::resolve_group(scene, {}, "--group"), {});
      viz::RenderOptions options;
      options.title = r.found ? "mog default scene: the planned push-grasp" : "mog default scene: no grasp found";
      std::vector<viz::GraspMark> marks;
      if (r.grasp) marks.push_back({.grasp = *r.grasp});
      io::write_file_atomic(*out, viz::render_scene_svg(scene, marks, options));
      io::Json result = io::Json::object();
      result["scene"] = io::scene_to_json(scene);
      result["plan"] = io::plan_to_json(scene, r, physics::PhysicsOptions{}.criterion);
      result["picture"] = *out;
      ctx.print(result);
    };
  });
}

}  // namespace mog::cli
