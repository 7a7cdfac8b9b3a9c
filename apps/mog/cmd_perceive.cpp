// mog perceive: an RGB-D frame (color.png, depth.png, camera.json) in, the observed scene
// out: the poses of the library's objects on the table with their pose sigmas and
// confidences, and what perception says of the frame (docs/perception.md).

#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/perception_json.hpp"
#include "mog/io/rgbd_files.hpp"
#include "mog/model/input_error.hpp"
#include "mog/perception/overlay.hpp"
#include "mog/perception/perceive.hpp"
#include "mog/viz/perception_overlay.hpp"

namespace mog::cli {

namespace {

struct PerceiveFlags {
  std::string color;
  std::string depth;
  std::string camera;
  std::string expect;
  std::string overlay;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

void add_perceive_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "perceive", "Estimate the objects on the table from an RGB-D frame: prints the observed scene (with pose sigmas and "
                  "confidences) and a \"perception\" block");
  auto f = std::make_shared<PerceiveFlags>();
  cmd->add_option("--color", f->color, "the colour image: an 8-bit RGB PNG")->type_name("C.png")->required();
  cmd->add_option("--depth", f->depth, "the depth image registered to it: a 16-bit grey PNG in the camera's depth_scale")
      ->type_name("D.png")
      ->required();
  cmd->add_option("--camera", f->camera, "the camera file (intrinsics, depth scale, nominal pose on the table)")
      ->type_name("CAM.json")
      ->required();
  cmd->add_option("--expect", f->expect,
                  "the objects expected on the table (a scene file): only their shapes and counts are sought first; found "
                  "ones take their ids, the others are reported missing")
      ->type_name("SCENE.json");
  cmd->add_option("--overlay", f->overlay,
                  "draw the estimate over the colour image into this file: .png, or .svg (the image embedded)")
      ->type_name("FILE.svg|FILE.png");
  on_parsed(*cmd, action, [&ctx, f] {
    if (!f->overlay.empty() && !ends_with(f->overlay, ".png") && !ends_with(f->overlay, ".svg")) {
      throw InputError("--overlay", {}, "must name a .png or an .svg file, got \"" + f->overlay + "\"");
    }
    if (!f->overlay.empty()) io::ensure_writable_file(f->overlay);
    const model::ObjectLibrary lib = ctx.library();
    const model::RgbdFrame frame = io::load_rgbd_frame(f->color, f->depth, f->camera);
    std::optional<model::Scene> expected;
    if (!f->expect.empty()) expected = ctx.scene(f->expect, lib);
    const perception::FrameSources sources{.color = f->color, .depth = f->depth, .camera = f->camera};
    const perception::PerceptionResult r =
        perception::perceive(frame, lib, {}, expected ? &*expected : nullptr, sources);
    if (!f->overlay.empty()) {
      const model::Scene* reference = expected ? &*expected : nullptr;
      if (ends_with(f->overlay, ".svg")) {
        io::write_file_atomic(f->overlay, viz::perception_overlay_svg(frame, r.perception, reference));
      } else {
        const std::vector<std::uint8_t> png = perception::overlay_png(frame, r.perception, reference);
        io::write_file_atomic(f->overlay, std::string(png.begin(), png.end()));
      }
    }
    ctx.print(io::perception_to_json(r));
  });
}

}  // namespace mog::cli
