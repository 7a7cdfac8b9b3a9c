#pragma once
// How the cell's RGB-D camera sees its table: --camera, --lighting, --table-color,
// --no-noise, --gl (mog camera render, experiment perception, and picking runs with
// --perception rgbd).

#include <string>

#include <CLI/CLI.hpp>

#include "mog/model/camera.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::cli {

struct CameraLookFlags {
  std::string camera;                 ///< camera JSON file; empty: model::overhead_camera()
  std::string lighting = "overhead";
  std::string table_color;            ///< empty: the renderer's default
  bool no_noise = false;
  std::string gl = "auto";
};
/// Adds the flags.
void add_camera_look_flags(CLI::App& cmd, CameraLookFlags& flags);
/// The render options of the flags; throws InputError naming the flag.
physics::CameraRenderOptions camera_render_options(const CameraLookFlags& flags);
/// The camera of the flags: the file, or the default overhead camera.
model::CameraModel camera_of(const CameraLookFlags& flags);

}  // namespace mog::cli
