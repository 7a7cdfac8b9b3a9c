#include "camera_flags.hpp"

#include <optional>
#include <string_view>

#include "mog/io/camera_json.hpp"
#include "mog/model/color.hpp"
#include "mog/model/input_error.hpp"

namespace mog::cli {

namespace {

std::string lighting_names() {
  std::string names;
  for (const std::string_view n : physics::lighting_preset_names()) names += (names.empty() ? "" : ", ") + std::string(n);
  return names;
}

}  // namespace

void add_camera_look_flags(CLI::App& cmd, CameraLookFlags& f) {
  cmd.add_option("--camera", f.camera, "the RGB-D camera's file (default: `mog camera default`, 0.85 m above the table's centre)")
      ->type_name("CAM.json");
  cmd.add_option("--lighting", f.lighting, "lighting preset: " + lighting_names())->type_name("PRESET")->capture_default_str();
  cmd.add_option("--table-color", f.table_color, "colour of the table top: #rrggbb or a colour name (default " +
                     model::to_hex(physics::CameraRenderOptions{}.table_color) + ")")
      ->type_name("C");
  cmd.add_flag("--no-noise", f.no_noise, "ideal images: no sensor noise, dropouts or holes (depth still in depth_scale units)");
  cmd.add_option("--gl", f.gl, "OpenGL backend: auto (the MOG_GL environment variable when set, else EGL, then OSMesa), egl or osmesa")
      ->type_name("BACKEND")
      ->capture_default_str();
}

physics::CameraRenderOptions camera_render_options(const CameraLookFlags& f) {
  physics::CameraRenderOptions o;
  const std::optional<physics::Lighting> lighting = physics::lighting_preset(f.lighting);
  if (!lighting) throw InputError("--lighting", {}, "must be one of " + lighting_names() + ", got \"" + f.lighting + "\"");
  o.lighting = *lighting;
  if (!f.table_color.empty()) {
    const std::optional<model::Rgb> c = model::parse_color(f.table_color);
    if (!c) {
      throw InputError("--table-color", {},
                       "must be #rrggbb or one of " + std::string(model::color_names()) + ", got \"" + f.table_color + "\"");
    }
    o.table_color = *c;
  }
  o.noise = !f.no_noise;
  const std::optional<physics::GlBackend> gl = physics::parse_gl_backend(f.gl);
  if (!gl) throw InputError("--gl", {}, "must be auto, egl or osmesa, got \"" + f.gl + "\"");
  o.backend = *gl;
  return o;
}

model::CameraModel camera_of(const CameraLookFlags& f) {
  return f.camera.empty() ? model::overhead_camera() : io::load_camera(f.camera);
}

}  // namespace mog::cli
