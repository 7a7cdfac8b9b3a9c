#pragma once
// The MJCF text of what the cell's camera sees: the floor, the table top, the bin and one
// body per object, an extruded prism of its footprint, at the origin (the renderer moves
// the bodies to the objects' poses before each frame). No MuJoCo types here.

#include <span>
#include <string>

#include "mog/model/scene.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::physics::detail {

/// Body of object k of the visual model: "object<k>".
std::string camera_object_body(std::size_t k);

/// The visual model of `objects` (shapes and colours; their poses are not in the text)
/// with `o`'s lights, colours and layout.
std::string build_camera_mjcf(std::span<const model::ObjectShape> objects, const CameraRenderOptions& o);

/// The key light's position (table frame, m): 2 m back along its direction from the
/// middle of the cell, so its shadow map covers the table and the bin.
model::Vec3 key_light_position(const CameraRenderOptions& o);

}  // namespace mog::physics::detail
