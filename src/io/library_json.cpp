#include "mog/io/library_json.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

#include "mog/geom/antipodal.hpp"
#include "mog/io/file_io.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::io {

std::string_view builtin_library_text();  // generated from data/objects/paper_objects.json

geom::ConvexPolygon read_footprint(const Json& vertices, const std::string& path) {
  require_array(vertices, path);
  if (vertices.size() > 4 * geom::kMaxPolygonVertices) {
    throw InputError({}, path,
                     "has " + std::to_string(vertices.size()) + " vertices; at most " +
                         std::to_string(geom::kMaxPolygonVertices) + " corners are supported");
  }
  std::vector<geom::Vec2> points;
  points.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::string vp = path_index(path, i);
    const Json& v = require_array(vertices[i], vp);
    if (v.size() != 2) {
      throw InputError({}, vp, "a vertex must be [x, y] in metres, got " + brief(v));
    }
    geom::Vec2 p{require_number(v[0], path_index(vp, 0)), require_number(v[1], path_index(vp, 1))};
    for (std::size_t k = 0; k < 2; ++k) {
      const double c = k == 0 ? p.x : p.y;
      if (std::abs(c) > model::kMaxAbsCoordinate) {
        throw InputError({}, path_index(vp, k),
                         "magnitude must be at most " + std::to_string(static_cast<int>(model::kMaxAbsCoordinate)) +
                             " m, got " + brief(v[k]));
      }
    }
    points.push_back(p);
  }
  geom::PolygonResult r = geom::ConvexPolygon::make(points);
  if (!r.ok()) {
    throw InputError({}, path, std::string(geom::describe(r.error)) + ": " + r.detail);
  }
  return std::move(*r.polygon);
}

model::ObjectShape read_inline_shape(const Json& j, const std::string& path) {
  model::ObjectShape shape{
      .name = {},
      .object_class = {},
      .footprint = read_footprint(require_field(j, "vertices", path), path_key(path, "vertices")),
      .height_m = require_number(require_field(j, "height", path), path_key(path, "height")),
      .color_name = {},
      .color = model::kDefaultObjectColor,
      .spacing_width_m = 0.0,
  };
  if (const Json* c = optional_field(j, "color")) {
    shape.color_name = require_string(*c, path_key(path, "color"));
    const auto rgb = model::parse_color(shape.color_name);
    if (!rgb) {
      throw InputError({}, path_key(path, "color"),
                       "unknown colour \"" + shape.color_name + "\" (use " + std::string(model::color_names()) + ")");
    }
    shape.color = *rgb;
  }
  return shape;
}

namespace {

model::ObjectShape read_shape(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"name", "class", "color", "vertices", "height", "scene_spacing_width"}, path);
  const std::string name = require_string(require_field(j, "name", path), path_key(path, "name"));
  model::ObjectShape shape = read_inline_shape(j, path);
  shape.name = name;
  if (const Json* c = optional_field(j, "class")) shape.object_class = require_string(*c, path_key(path, "class"));
  if (const Json* w = optional_field(j, "scene_spacing_width")) {
    shape.spacing_width_m = require_number(*w, path_key(path, "scene_spacing_width"));
    if (shape.spacing_width_m < 0.0 || shape.spacing_width_m > model::kMaxLength) {
      throw InputError({}, path_key(path, "scene_spacing_width"), "must be in [0, 10] m, got " + brief(*w));
    }
  }
  model::validate_shape(shape, path);
  return shape;
}

}  // namespace

void add_library(std::string_view text, const std::string& source, model::ObjectLibrary& library) {
  try {
    const Json doc = parse_json(text, source);
    require_object(doc, "(document)");
    reject_unknown_keys(doc, {"objects", "units", "frame", "source", "classes"}, "");
    if (const Json* u = optional_field(doc, "units")) {
      const std::string units = require_string(*u, "units");
      if (units != "metres" && units != "meters" && units != "m") {
        throw InputError({}, "units", "must be \"metres\", got " + brief(*u));
      }
    }
    const Json& objects = require_array(require_field(doc, "objects", ""), "objects");
    if (objects.empty()) throw InputError({}, "objects", "is empty; a library needs at least one shape");
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const std::string path = path_index("objects", i);
      library.add(read_shape(objects[i], path), path);
    }
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source(source) : e;
  }
}

const model::ObjectLibrary& builtin_library() {
  static const model::ObjectLibrary library = [] {
    model::ObjectLibrary lib;
    add_library(builtin_library_text(), "<built-in library>", lib);
    return lib;
  }();
  return library;
}

model::ObjectLibrary load_library(std::span<const std::string> extra_files) {
  model::ObjectLibrary lib = builtin_library();
  for (const std::string& file : extra_files) add_library(read_text_file(file), file, lib);
  return lib;
}

Json shape_to_json(const model::ObjectShape& shape) {
  Json vertices = Json::array();
  for (const geom::Vec2& v : shape.footprint.vertices()) vertices.push_back({v.x, v.y});
  Json j = Json::object();
  j["name"] = shape.name;
  j["class"] = shape.object_class;
  j["color"] = shape.color_name.empty() ? model::to_hex(shape.color) : shape.color_name;
  j["vertices"] = std::move(vertices);
  j["height"] = shape.height_m;
  j["area"] = shape.footprint.area();
  j["min_diameter"] = geom::min_final_diameter(shape.footprint);
  j["scene_spacing_width"] = shape.spacing_width_m;
  return j;
}

std::string library_fingerprint(const model::ObjectLibrary& library) {
  std::uint64_t h = 1469598103934665603ull;
  for (const model::ObjectShape& shape : library.shapes()) {
    for (const char c : shape_to_json(shape).dump()) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ull;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace mog::io
