#pragma once
// Camera files: the intrinsics, depth unit and pose of an RGB-D frame's camera.
//
//   {"width": 640, "height": 480, "K": [fx, 0, cx, 0, fy, cy, 0, 0, 1], "depth_scale": 0.001,
//    "table_from_camera": [[r00, r01, r02, tx], [r10, r11, r12, ty], [r20, r21, r22, tz], [0, 0, 0, 1]],
//    "D": [k1, k2, p1, p2, k3]}
//
// K is row-major as ROS's CameraInfo.k (pixels); the camera axes are OpenCV's optical
// convention (x right, y down, z forward); pixel (0, 0) is the centre of the top-left
// pixel. depth_scale is metres per unit of the 16-bit depth image. table_from_camera is
// the camera's pose in the table frame (z up, the table top at z = 0), translation in
// metres. "D" (OpenCV's five distortion coefficients) is optional: absent, no distortion.

#include <string>
#include <string_view>

#include "mog/io/json_read.hpp"
#include "mog/model/camera.hpp"

namespace mog::io {

/// Parses and validates a camera document (model::validate_camera). Throws InputError
/// naming `source`, the field ("K", "table_from_camera[1][2]", ...) and the value for a
/// missing or unknown field, a wrong count, a non-finite number, a K that is not a pinhole
/// matrix or a transform that is not rigid.
model::CameraModel parse_camera(std::string_view text, const std::string& source);

/// The same on a parsed document (e.g. built from a Python dict).
model::CameraModel camera_from_json(const Json& doc, const std::string& source);

/// read_text_file + parse_camera.
model::CameraModel load_camera(const std::string& path);

/// The camera document; "D" only when the camera is distorted.
Json camera_to_json(const model::CameraModel& camera);

}  // namespace mog::io
