#include "mog/io/rgbd_camera_json.hpp"

#include <utility>
#include <vector>

#include "mog/io/camera_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {

namespace {

using Fields = std::vector<std::pair<const char*, double*>>;

Fields depth_fields(physics::DepthNoise& d) {
  return {{"sigma_at_1m", &d.sigma_at_1m_m},
          {"baseline", &d.baseline_m},
          {"edge_jump", &d.edge_jump_m},
          {"edge_dropout_probability", &d.edge_dropout_probability},
          {"holes_per_frame", &d.holes_per_frame},
          {"min_range", &d.min_range_m},
          {"max_range", &d.max_range_m}};
}

Fields lighting_fields(physics::Lighting& l) {
  return {{"key_intensity", &l.key_intensity}, {"ambient", &l.ambient}, {"specular", &l.specular}};
}

model::Rgb color_from_json(const Json& j, const std::string& path) {
  const std::string text = require_string(j, path);
  const std::optional<model::Rgb> c = model::parse_color(text);
  if (!c) throw InputError({}, path, "must be #rrggbb or a colour name, got " + brief(j));
  return *c;
}

}  // namespace

Json rgbd_camera_options_to_json(const pick::RgbdCameraOptions& options) {
  pick::RgbdCameraOptions o = options;  // the field tables point into it
  Json lighting = Json::object();
  for (const auto& [k, v] : lighting_fields(o.render.lighting)) lighting[k] = *v;
  const model::Vec3& d = o.render.lighting.key_direction;
  lighting["key_direction"] = Json::array({d.x, d.y, d.z});
  lighting["shadows"] = o.render.lighting.shadows;
  Json depth = Json::object();
  for (const auto& [k, v] : depth_fields(o.render.depth_noise)) depth[k] = *v;
  depth["edge_band_px"] = o.render.depth_noise.edge_band_px;
  depth["max_hole_radius_px"] = o.render.depth_noise.max_hole_radius_px;
  return Json{{"camera", camera_to_json(o.camera)},
              {"lighting", std::move(lighting)},
              {"table_color", model::to_hex(o.render.table_color)},
              {"sensor_noise", o.render.noise},
              {"depth_noise", std::move(depth)},
              {"color_noise", o.render.color_noise.sigma_levels}};
}

pick::RgbdCameraOptions rgbd_camera_options_from_json(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"camera", "lighting", "table_color", "sensor_noise", "depth_noise", "color_noise"}, path);
  pick::RgbdCameraOptions o;
  try {
    o.camera = camera_from_json(require_field(j, "camera", path), {});
  } catch (const InputError& e) {
    throw InputError({}, path_key(path, "camera") + (e.path().empty() ? "" : "." + e.path()), e.message());
  }
  const std::string lp = path_key(path, "lighting");
  const Json& lighting = require_object(require_field(j, "lighting", path), lp);
  for (const auto& [k, v] : lighting_fields(o.render.lighting)) *v = require_number(require_field(lighting, k, lp), path_key(lp, k));
  const std::string dp = path_key(lp, "key_direction");
  const Json& dir = require_array(require_field(lighting, "key_direction", lp), dp);
  if (dir.size() != 3) throw InputError({}, dp, "must be [x, y, z], got " + brief(dir));
  o.render.lighting.key_direction = {require_number(dir[0], path_index(dp, 0)), require_number(dir[1], path_index(dp, 1)),
                                     require_number(dir[2], path_index(dp, 2))};
  o.render.lighting.shadows = require_bool(require_field(lighting, "shadows", lp), path_key(lp, "shadows"));
  o.render.table_color = color_from_json(require_field(j, "table_color", path), path_key(path, "table_color"));
  o.render.noise = require_bool(require_field(j, "sensor_noise", path), path_key(path, "sensor_noise"));
  const std::string np = path_key(path, "depth_noise");
  const Json& depth = require_object(require_field(j, "depth_noise", path), np);
  for (const auto& [k, v] : depth_fields(o.render.depth_noise)) *v = require_number(require_field(depth, k, np), path_key(np, k));
  o.render.depth_noise.edge_band_px =
      static_cast<int>(require_uint(require_field(depth, "edge_band_px", np), path_key(np, "edge_band_px")));
  o.render.depth_noise.max_hole_radius_px =
      static_cast<int>(require_uint(require_field(depth, "max_hole_radius_px", np), path_key(np, "max_hole_radius_px")));
  o.render.color_noise.sigma_levels = require_number(require_field(j, "color_noise", path), path_key(path, "color_noise"));
  return o;
}

}  // namespace mog::io
