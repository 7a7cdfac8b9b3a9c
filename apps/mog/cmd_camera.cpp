// mog camera: the picking cell's RGB-D camera. `camera render` writes the frame it takes
// of a table (color.png, depth.png, camera.json); `camera default` prints its default
// camera file; `camera validate` reads a frame's files.

#include <algorithm>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "camera_flags.hpp"
#include "mog/io/camera_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/rgbd_files.hpp"
#include "mog/model/input_error.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::cli {

namespace {

struct CameraRenderFlags {
  std::string scene;
  std::string out;
  std::string seed = "0";
  CameraLookFlags look;
};

struct CameraValidateFlags {
  std::string dir;
  std::string color;
  std::string depth;
  std::string camera;
};

struct CameraDefaultFlags {
  double height_m = 0.85;
  double x_m = 0.0, y_m = 0.0;           ///< the table point below the camera
  double tilt_rad = 0.0, yaw_rad = 0.0;
};


void add_render(CLI::App& parent, Context& ctx, Action& action) {
  CLI::App* cmd = parent.add_subcommand(
      "render", "Render the RGB-D frame the cell's camera takes of a table: color.png, depth.png and camera.json into --out");
  auto f = std::make_shared<CameraRenderFlags>();
  cmd->add_option("--scene", f->scene, "the table: a scene JSON file (its objects' true poses)")->type_name("FILE")->required();
  cmd->add_option("--out", f->out, "folder for color.png, depth.png and camera.json (created if missing)")
      ->type_name("DIR")
      ->required();
  cmd->add_option("--seed", f->seed, "seed of the sensor noise (a non-negative integer)")->type_name("N")->capture_default_str();
  add_camera_look_flags(*cmd, f->look);
  on_parsed(*cmd, action, [&ctx, f] {
    const model::ObjectLibrary lib = ctx.library();
    const model::Scene table = ctx.scene(f->scene, lib);
    const model::CameraModel camera = camera_of(f->look);
    const std::uint64_t seed = io::parse_uint(f->seed, "--seed");
    const physics::CameraRenderOptions options = camera_render_options(f->look);
    std::error_code ec;
    if (std::filesystem::exists(f->out, ec) && !std::filesystem::is_directory(f->out, ec)) {
      throw InputError(f->out, {}, "cannot write: exists and is not a folder");
    }
    physics::CameraRenderer renderer(options);
    const model::RgbdFrame frame = renderer.render(table, camera, seed);
    const physics::RenderStats stats = renderer.last_stats();
    io::Json result = io::Json::object();
    result["out"] = f->out;
    result["files"] = io::write_rgbd_frame(frame, f->out);
    result["objects"] = table.size();
    result["seed"] = seed;
    result["noise"] = options.noise;
    result["lighting"] = f->look.lighting;
    result["gl"] = {{"backend", physics::to_string(renderer.backend())}, {"renderer", renderer.gl_renderer()}};
    result["render_size"] = {stats.render_width, stats.render_height};
    result["resampled"] = stats.resampled;
    result["frame_s"] = stats.total_s;
    ctx.print(result);
  });
}

void add_default(CLI::App& parent, Context& ctx, Action& action) {
  CLI::App* cmd = parent.add_subcommand("default", "Print the cell's default camera file (an Astra-like 640 x 480 camera looking down)");
  auto f = std::make_shared<CameraDefaultFlags>();
  cmd->add_option("--height", f->height_m, "height of the camera above the table top (m)")
      ->check(CLI::Range(0.1, 10.0))
      ->capture_default_str();
  cmd->add_option("--x", f->x_m, "table point below the camera: x (m)")->check(CLI::Range(-10.0, 10.0))->capture_default_str();
  cmd->add_option("--y", f->y_m, "table point below the camera: y (m)")->check(CLI::Range(-10.0, 10.0))->capture_default_str();
  cmd->add_option("--tilt", f->tilt_rad, "tilt about the camera's x axis (rad), still aimed at the same table point")
      ->check(CLI::Range(-1.2, 1.2))
      ->capture_default_str();
  cmd->add_option("--yaw", f->yaw_rad, "turn about the optical axis (rad)")->check(CLI::Range(-7.0, 7.0))->capture_default_str();
  on_parsed(*cmd, action, [&ctx, f] {
    model::CameraModel c = model::overhead_camera(f->height_m, f->x_m, f->y_m);
    if (f->tilt_rad != 0.0 || f->yaw_rad != 0.0) c = model::tilted(c, f->tilt_rad, f->yaw_rad);
    ctx.print(io::camera_to_json(c));
  });
}

void add_validate(CLI::App& parent, Context& ctx, Action& action) {
  CLI::App* cmd = parent.add_subcommand("validate", "Read an RGB-D frame's files and print what they hold, or the error with exit code 2");
  auto f = std::make_shared<CameraValidateFlags>();
  cmd->add_option("DIR", f->dir, "folder holding color.png, depth.png and camera.json");
  cmd->add_option("--color", f->color, "the colour image (default DIR/color.png)")->type_name("FILE.png");
  cmd->add_option("--depth", f->depth, "the depth image (default DIR/depth.png)")->type_name("FILE.png");
  cmd->add_option("--camera", f->camera, "the camera file (default DIR/camera.json)")->type_name("FILE.json");
  on_parsed(*cmd, action, [&ctx, f] {
    const auto path = [&](const std::string& given, const char* name, const char* flag) {
      if (!given.empty()) return given;
      if (f->dir.empty()) throw InputError(flag, {}, "is required without a frame folder DIR");
      return (std::filesystem::path(f->dir) / name).string();
    };
    const std::string color = path(f->color, io::kColorFile, "--color");
    const std::string depth = path(f->depth, io::kDepthFile, "--depth");
    const std::string camera = path(f->camera, io::kCameraFile, "--camera");
    const model::RgbdFrame frame = io::load_rgbd_frame(color, depth, camera);
    std::size_t readings = 0;
    std::uint16_t lo = 0xffff;
    std::uint16_t hi = 0;
    for (const std::uint16_t d : frame.depth) {
      if (d == 0) continue;
      ++readings;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    io::Json result = io::Json::object();
    result["color"] = color;
    result["depth"] = depth;
    result["camera"] = io::camera_to_json(frame.camera);
    result["depth_readings"] = static_cast<double>(readings) / static_cast<double>(frame.pixels());
    result["depth_range_m"] = readings == 0 ? io::Json(nullptr)
                                            : io::Json{lo * frame.camera.depth_scale, hi * frame.camera.depth_scale};
    ctx.print(result);
  });
}

}  // namespace

void add_camera_command(CLI::App& app, Context& ctx, Action& action) {
  CLI::App* camera = app.add_subcommand("camera", "The picking cell's RGB-D camera (MuJoCo's renderer, offscreen)");
  camera->require_subcommand(1);
  add_render(*camera, ctx, action);
  add_default(*camera, ctx, action);
  add_validate(*camera, ctx, action);
}

}  // namespace mog::cli
