#pragma once
// Object library files: {"objects": [{"name", "vertices", "height", "color", "class",
// "scene_spacing_width"}, ...]} with optional "units" (must be metres), "frame",
// "source" and "classes" descriptions.

#include <string>
#include <string_view>

#include "mog/io/json_read.hpp"
#include "mog/model/object_shape.hpp"

namespace mog::io {

/// Adds every shape of a library document to `library`. Throws InputError naming
/// `source`, the path and the value.
void add_library(std::string_view text, const std::string& source, model::ObjectLibrary& library);

/// The library built into the binary: the paper's 34 shapes (data/objects/paper_objects.json).
const model::ObjectLibrary& builtin_library();

/// The built-in library plus the shapes of each file, in order.
model::ObjectLibrary load_library(std::span<const std::string> extra_files);

/// Reads a shape's "vertices" array (object frame, any order, convex) at `path`.
geom::ConvexPolygon read_footprint(const Json& vertices, const std::string& path);

/// The shape described by the object `j` at `path` (a scene's inline object, a library
/// entry): its "vertices" (object frame, any order, convex), "height" and optional
/// "color". Other fields are not looked at. Throws InputError naming the path and the
/// value; model::validate_shape checks the dimensions.
model::ObjectShape read_inline_shape(const Json& j, const std::string& path);

/// One shape as JSON: name, class, color, vertices, height, area, min_diameter,
/// scene_spacing_width.
Json shape_to_json(const model::ObjectShape& shape);

/// A fingerprint of every shape of the library, in order (64-bit FNV-1a of their JSON, as
/// 16 hex digits): results folders record it, so runs on different libraries never merge.
std::string library_fingerprint(const model::ObjectLibrary& library);

}  // namespace mog::io
