#pragma once
// RGB-D frames as files: color.png (8-bit RGB), depth.png (16-bit grey, units of the
// camera's depth_scale, 0 where there is no reading) and camera.json (io/camera_json.hpp),
// the way camera drivers' recorders store them. See docs/perception.md.

#include <string>

#include "mog/io/json_read.hpp"
#include "mog/model/rgbd_frame.hpp"

namespace mog::io {

/// The three file names write_rgbd_frame writes into its folder.
inline constexpr const char* kColorFile = "color.png";
inline constexpr const char* kDepthFile = "depth.png";
inline constexpr const char* kCameraFile = "camera.json";

/// Reads a frame. Throws InputError naming the file and the field for a missing or
/// unreadable file, a colour image that is not 8-bit RGB, a depth image that is not
/// 16-bit single-channel, a bad camera file, or images whose sizes disagree with each
/// other ("size") or with the camera's "width" and "height".
model::RgbdFrame load_rgbd_frame(const std::string& color_path, const std::string& depth_path, const std::string& camera_path);

/// Writes color.png, depth.png and camera.json into `dir` (created if missing), each file
/// atomically (io/file_io.hpp); everything is encoded before the first file is written.
/// Returns {"color": path, "depth": path, "camera": path}. Throws InputError for a folder
/// that cannot be written and std::invalid_argument for a frame whose images do not have
/// its camera's size.
Json write_rgbd_frame(const model::RgbdFrame& frame, const std::string& dir);

}  // namespace mog::io
