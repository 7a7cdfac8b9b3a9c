// mog scene validate [FILE]: the normalised scene, or the error with exit code 2.

#include "commands.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::cli {

void add_scene_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* scene = app.add_subcommand("scene", "Scene files");
  scene->require_subcommand(1);
  CLI::App* validate = scene->add_subcommand(
      "validate", "Validate a scene and print it normalised (the built-in default scene without FILE)");
  auto file = std::make_shared<std::string>();
  validate->add_option("FILE", *file, "scene JSON file, or - for standard input");
  add_scene_generate_command(*scene, ctx, action);
  validate->callback([&ctx, &action, file] {
    action = [&ctx, file] {
      const model::ObjectLibrary lib = ctx.library();
      ctx.print(io::scene_to_json(ctx.scene(*file, lib)));
    };
  });
}

}  // namespace mog::cli
