// mog scene validate [FILE]: the normalised scene, or the error with exit code 2.
// Overlapping objects are separated first (as every command reads scenes) unless --strict.

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "scene_flags.hpp"
#include "mog/io/scene_json.hpp"

namespace mog::cli {

namespace {

struct ValidateFlags {
  std::string file;
  ObservationFlags observation;
};

}  // namespace

void add_scene_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* scene = app.add_subcommand("scene", "Scene files");
  scene->require_subcommand(1);
  CLI::App* validate = scene->add_subcommand(
      "validate",
      "Validate a scene and print it normalised, overlapping objects moved apart (the built-in default scene "
      "without FILE); what was moved is noted on stderr");
  auto f = std::make_shared<ValidateFlags>();
  validate->add_option("FILE", f->file, "scene JSON file, or - for standard input");
  add_observation_flags(*validate, f->observation);
  add_scene_generate_command(*scene, ctx, action);
  on_parsed(*validate, action, [&ctx, f] {
    const model::ObjectLibrary lib = ctx.library();
    ctx.print(io::scene_to_json(ctx.observe(f->file, lib, f->observation).resolved.scene));
  });
}

}  // namespace mog::cli
