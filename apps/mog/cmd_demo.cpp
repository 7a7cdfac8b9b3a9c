// mog demo: the main job on the built-in default scene.

#include <memory>

#include "commands.hpp"
#include "mog/geom/antipodal.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/io/scene_render.hpp"

namespace mog::cli {

void add_demo_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand("demo", "Run the main job on the built-in default scene and draw it");
  auto out = std::make_shared<std::string>("mog-demo.svg");
  cmd->add_option("--out", *out, "where to draw the scene")->capture_default_str()->type_name("FILE.svg");
  cmd->callback([&ctx, &action, out] {
    action = [&ctx, out] {
      const model::ObjectLibrary lib = ctx.library();
      const model::Scene scene = ctx.scene({}, lib);
      io::RenderOptions options;
      options.title = "mog default scene";
      io::write_file_atomic(*out, io::render_scene_svg(scene, {}, options));
      io::Json objects = io::Json::array();
      for (const model::SceneObject& o : scene.objects()) {
        objects.push_back({{"id", o.id()},
                           {"shape", o.shape().name},
                           {"min_diameter", geom::min_final_diameter(o.shape().footprint)}});
      }
      io::Json result = io::Json::object();
      result["scene"] = io::scene_to_json(scene);
      result["objects"] = std::move(objects);
      result["picture"] = *out;
      ctx.print(result);
    };
  });
}

}  // namespace mog::cli
