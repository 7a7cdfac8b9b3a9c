#pragma once
// The picking cell's RGB-D camera as recorded with a run's options: the camera file, the
// cell's lighting and colours, and the sensor's noise.
//
//   {"camera": {...camera file...}, "lighting": {"key_direction": [x, y, z], "key_intensity",
//    "ambient", "specular", "shadows"}, "table_color": "#rrggbb", "sensor_noise": true,
//    "depth_noise": {"sigma_at_1m": m, "baseline": m, ...}, "color_noise": levels}

#include <string>

#include "mog/io/json_read.hpp"
#include "mog/pick/observation.hpp"

namespace mog::io {

Json rgbd_camera_options_to_json(const pick::RgbdCameraOptions& options);

/// Throws InputError naming the path and the value.
pick::RgbdCameraOptions rgbd_camera_options_from_json(const Json& j, const std::string& path);

}  // namespace mog::io
