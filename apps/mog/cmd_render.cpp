// mog render: an SVG of a scene seen from above, with an optional grasp.

#include <memory>

#include "commands.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/scene_render.hpp"

namespace mog::cli {

namespace {

struct RenderFlags {
  std::string scene;
  std::string grasp;
  std::string out;
  double width_px = 900.0;
  std::string title;
};

}  // namespace

void add_render_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("render", "Draw a scene (and a grasp) as SVG");
  auto f = std::make_shared<RenderFlags>();
  cmd->add_option("--scene", f->scene, "scene JSON file (default: the built-in default scene)")->type_name("FILE");
  cmd->add_option("--grasp", f->grasp, "grasp to draw: X,Y,THETA (m, m, rad); theta is the closing axis")
      ->type_name("X,Y,THETA");
  cmd->add_option("--out", f->out, "output SVG file")->required()->type_name("FILE.svg");
  cmd->add_option("--width", f->width_px, "picture width in pixels")->check(CLI::Range(100.0, 10000.0));
  cmd->add_option("--title", f->title, "caption at the top");
  cmd->callback([&ctx, &action, f] {
    action = [&ctx, f] {
      const model::ObjectLibrary lib = ctx.library();
      const model::Scene scene = ctx.scene(f->scene, lib);
      std::vector<io::GraspMark> marks;
      io::Json result = io::Json::object();
      if (!f->grasp.empty()) {
        const grasp::Grasp g = io::parse_grasp(f->grasp, "--grasp");
        marks.push_back({.grasp = g});
        result["grasp"] = {g.x, g.y, g.theta};
      }
      io::RenderOptions options;
      options.width_px = f->width_px;
      options.title = f->title;
      io::write_file_atomic(f->out, io::render_scene_svg(scene, marks, options));
      result["out"] = f->out;
      result["objects"] = scene.size();
      ctx.print(result);
    };
  });
}

}  // namespace mog::cli
