#pragma once
// Scene files.
//
//   {"objects": [
//      {"id": "a", "shape": "red_triangle", "pose": [0.01, -0.02, 0.3]},
//      {"id": "b", "vertices": [[-0.01,-0.01],[0.01,-0.01],[0.0,0.012]], "height": 0.03,
//       "color": "blue", "pose": [0.05, 0.0, 0.0]}],
//    "gripper": {"preset": "robotiq-2f85", "force": 80}}
//
// Poses are [x, y, theta] in the world (table) frame: metres and radians. An object
// names a library `shape`, or gives inline `vertices` (object frame, any order, convex)
// and `height`, never both. The optional `gripper` block starts from `preset` (default
// robotiq-2f85) and overrides any of opening, plate_thickness, plate_length,
// plate_height (m) and force (N). Optional top-level "name" and "description" strings, and
// a "perception" block (what `mog perceive` says of its frame, io/perception_json.hpp),
// which scene readers skip.
// An observed object may carry what its observer says of it (`mog perceive` writes
// both): "pose_sigma": [xy, theta] (m, rad), the standard deviations of its pose, which
// the planner uses in place of a scene-wide --pose-sigma, and "confidence" in [0, 1].

#include <string>
#include <string_view>

#include "mog/io/json_read.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/scene.hpp"

namespace mog::io {

/// Parses and validates a scene document. Throws InputError naming `source`, the JSON
/// path and the offending value.
model::Scene parse_scene(std::string_view text, const std::string& source, const model::ObjectLibrary& library);

/// The same validation on a document already parsed (e.g. built from a Python dict); it
/// must respect parse_json's limits (kMaxJsonDepth). Throws InputError naming `source`.
model::Scene scene_from_json(const Json& doc, const std::string& source, const model::ObjectLibrary& library);

/// A "gripper" block at `path`: the preset (default robotiq-2f85) with the fields given
/// overriding it, validated. Throws InputError naming the path and the value.
model::Gripper read_gripper(const Json& j, const std::string& path);

/// read_text_file + parse_scene.
model::Scene load_scene(const std::string& path, const model::ObjectLibrary& library);

/// Parses a scene document as a camera's observation: like parse_scene, except that
/// objects may overlap by up to options.overlap_tolerance_m and are then separated
/// (model::resolve_observation). Throws InputError naming `source`, the path and the value.
model::ResolvedObservation parse_observation(std::string_view text, const std::string& source,
                                             const model::ObjectLibrary& library,
                                             const model::ObservationOptions& options = {});

/// parse_observation of a parsed document.
model::ResolvedObservation observation_from_json(const Json& doc, const std::string& source,
                                                 const model::ObjectLibrary& library,
                                                 const model::ObservationOptions& options = {});

/// read_text_file + parse_observation.
model::ResolvedObservation load_observation(const std::string& path, const model::ObjectLibrary& library,
                                            const model::ObservationOptions& options = {});

/// observation_from_json of a camera over a picking table, where an empty "objects" list is
/// a clear table (a scene without objects), not an error.
model::ResolvedObservation table_observation_from_json(const Json& doc, const std::string& source,
                                                       const model::ObjectLibrary& library,
                                                       const model::ObservationOptions& options = {});

/// read_text_file + table_observation_from_json.
model::ResolvedObservation load_table_observation(const std::string& path, const model::ObjectLibrary& library,
                                                  const model::ObservationOptions& options = {});

/// What resolving an observation changed: {"overlap_tolerance": m, "overlaps":
/// [{"objects": [id, id], "depth": m}], "adjusted": [{"id", "observed": pose, "resolved":
/// pose, "distance": m}], "max_adjustment": m}; poses [x, y, theta] (m, m, rad).
Json observation_to_json(const model::ResolvedObservation& r, double overlap_tolerance_m);

/// The normalised scene: itself a valid scene document (library objects by name, inline
/// shapes with counter-clockwise vertices, angles wrapped to (-pi, pi], the full gripper).
Json scene_to_json(const model::Scene& scene);

/// The gripper block with every field.
Json gripper_to_json(const model::Gripper& gripper);

/// The built-in default scene (data/scenes/default.json): the paper's three-object
/// class lined up as in its protocol.
std::string_view default_scene_text();

/// The built-in default table of `mog pick` and `mog demo` (data/scenes/paper_table.json):
/// the paper's 33 objects in clusters on the picking cell's table.
std::string_view default_table_text();

}  // namespace mog::io
