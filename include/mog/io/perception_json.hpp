#pragma once
// What `mog perceive` prints: the observed scene as a scene document (every command
// reads it: `mog plan --scene`), each object with its "pose_sigma" and "confidence", plus
// a "perception" block that scene readers skip:
//
//   "perception": {
//     "plane": {"normal": [nx, ny, nz], "offset": m, "tilt": rad, "height": m,
//               "inliers": n, "samples": n, "rms": m, "table_from_camera": [[...], ...]},
//     "unexplained": {"foreground": n, "unsupported": n, "foreground_total": n, "share": x},
//     "objects": [{"id", "candidates": [shape, ...], "visible_share", "support",
//                  "boundary_rms": m, "height": m}],
//     "missing": [id, ...], "unexpected": [id, ...],
//     "time_s": {"points", "grid", "identification", "refinement", "total"}}
//
// The plane's normal and offset are in the camera's nominal table frame; its
// table_from_camera is the corrected camera pose the scene's poses are in.

#include "mog/io/json_read.hpp"
#include "mog/perception/perceive.hpp"

namespace mog::io {

/// The scene document of `r` with its "perception" block.
Json perception_to_json(const perception::PerceptionResult& r);

/// The "plane" block alone.
Json table_plane_to_json(const perception::TablePlane& plane);

}  // namespace mog::io
