#include "mog/io/scene_json.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "mog/io/file_io.hpp"
#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"
#include "mog/model/pose_noise.hpp"

namespace mog::io {

namespace {

geom::Pose2 read_pose(const Json& j, const std::string& path) {
  require_array(j, path);
  if (j.size() != 3) throw InputError({}, path, "a pose must be [x, y, theta] (m, m, rad), got " + brief(j));
  return {require_number(j[0], path_index(path, 0)), require_number(j[1], path_index(path, 1)),
          require_number(j[2], path_index(path, 2))};
}

// the optional observation data of an object: "pose_sigma": [m, rad] and "confidence".
void read_observation_data(const Json& j, const std::string& path, model::SceneObject& o) {
  std::optional<model::PoseSigma> sigma;
  std::optional<double> confidence;
  if (const Json* s = optional_field(j, "pose_sigma")) {
    const std::string sp = path_key(path, "pose_sigma");
    require_array(*s, sp);
    if (s->size() != 2) throw InputError({}, sp, "a pose sigma must be [xy, theta] (m, rad), got " + brief(*s));
    sigma = model::PoseSigma{require_number((*s)[0], path_index(sp, 0)), require_number((*s)[1], path_index(sp, 1))};
    try {
      model::validate_pose_sigma(*sigma, {});
    } catch (const InputError& e) {
      throw InputError({}, sp, e.message());
    }
  }
  if (const Json* c = optional_field(j, "confidence")) {
    const std::string cp = path_key(path, "confidence");
    confidence = require_number(*c, cp);
    if (*confidence < 0.0 || *confidence > 1.0) {
      throw InputError({}, cp, "a confidence must lie in [0, 1], got " + format_number(*confidence));
    }
  }
  o.set_observation(sigma, confidence);
}

model::SceneObject read_object_shape_pose(const Json& j, const std::string& path, const model::ObjectLibrary& library);

model::SceneObject read_object(const Json& j, const std::string& path, const model::ObjectLibrary& library) {
  model::SceneObject o = read_object_shape_pose(j, path, library);
  read_observation_data(j, path, o);
  return o;
}

model::SceneObject read_object_shape_pose(const Json& j, const std::string& path, const model::ObjectLibrary& library) {
  require_object(j, path);
  reject_unknown_keys(j, {"id", "shape", "vertices", "height", "color", "pose", "pose_sigma", "confidence"}, path);
  const Json& id_json = require_field(j, "id", path);
  const std::string id = require_string(id_json, path_key(path, "id"));
  const Json* shape_name = optional_field(j, "shape");
  const Json* vertices = optional_field(j, "vertices");
  if (shape_name != nullptr && vertices != nullptr) {
    throw InputError({}, path, "object \"" + id + "\" gives both \"shape\" and \"vertices\"; give one");
  }
  if (shape_name == nullptr && vertices == nullptr) {
    throw InputError({}, path, "object \"" + id + "\" needs a library \"shape\" or inline \"vertices\" and \"height\"");
  }
  const geom::Pose2 pose = read_pose(require_field(j, "pose", path), path_key(path, "pose"));
  if (shape_name != nullptr) {
    for (const char* key : {"height", "color"}) {
      if (j.contains(key)) {
        throw InputError({}, path_key(path, key),
                         std::string("comes from the library shape; give \"") + key + "\" only with inline vertices");
      }
    }
    const std::string name = require_string(*shape_name, path_key(path, "shape"));
    const model::ObjectShape* shape = library.find(name);
    if (shape == nullptr) {
      throw InputError({}, path_key(path, "shape"),
                       "unknown shape \"" + name + "\" (`mog objects` lists the library)");
    }
    return {id, *shape, pose};
  }
  return {id, read_inline_shape(j, path), pose};
}

}  // namespace

model::Gripper read_gripper(const Json& j, const std::string& path) {
  require_object(j, path);
  reject_unknown_keys(j, {"preset", "opening", "plate_thickness", "plate_length", "plate_height", "force"}, path);
  model::Gripper g;
  if (const Json* p = optional_field(j, "preset")) {
    const std::string name = require_string(*p, path_key(path, "preset"));
    const auto preset = model::gripper_preset(name);
    if (!preset) {
      std::string names;
      for (std::string_view n : model::gripper_preset_names()) names += (names.empty() ? "" : ", ") + std::string(n);
      throw InputError({}, path_key(path, "preset"), "unknown gripper preset \"" + name + "\" (known: " + names + ")");
    }
    g = *preset;
  }
  const auto field = [&](const char* key, double& out) {
    if (const Json* v = optional_field(j, key)) out = require_number(*v, path_key(path, key));
  };
  field("opening", g.opening_m);
  field("plate_thickness", g.plate_thickness_m);
  field("plate_length", g.plate_length_m);
  field("plate_height", g.plate_height_m);
  field("force", g.force_n);
  model::validate_gripper(g, path);
  return g;
}

namespace {

struct SceneParts {
  std::vector<model::SceneObject> objects;
  model::Gripper gripper;
};

SceneParts read_scene_parts(const Json& doc, const model::ObjectLibrary& library, bool allow_empty = false) {
  require_object(doc, "(document)");
  // "perception": what `mog perceive` says of the frame (io/perception_json.hpp), not read
  reject_unknown_keys(doc, {"objects", "gripper", "name", "description", "perception"}, "");
  for (const char* key : {"name", "description"}) {
    if (const Json* v = optional_field(doc, key)) require_string(*v, key);
  }
  const Json& objects = require_array(require_field(doc, "objects", ""), "objects");
  if (objects.empty() && !allow_empty) throw InputError({}, "objects", "is empty; a scene needs at least one object");
  if (objects.size() > model::kMaxSceneObjects) {
    throw InputError({}, "objects",
                     "has " + std::to_string(objects.size()) + " objects, at most " +
                         std::to_string(model::kMaxSceneObjects) + " are supported");
  }
  SceneParts parts;
  parts.objects.reserve(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    parts.objects.push_back(read_object(objects[i], path_index("objects", i), library));
  }
  if (const Json* g = optional_field(doc, "gripper")) parts.gripper = read_gripper(*g, "gripper");
  return parts;
}

// errors from `build` name `source` when they do not name a file already.
template <typename F>
auto attributed(const std::string& source, F&& build) {
  try {
    return build();
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source(source) : e;
  }
}

Json pose_json(const geom::Pose2& p) { return Json::array({p.x, p.y, model::wrap_angle(p.theta)}); }

}  // namespace

model::Scene parse_scene(std::string_view text, const std::string& source, const model::ObjectLibrary& library) {
  return scene_from_json(parse_json(text, source), source, library);
}

model::Scene scene_from_json(const Json& doc, const std::string& source, const model::ObjectLibrary& library) {
  return attributed(source, [&] {
    SceneParts parts = read_scene_parts(doc, library);
    return model::Scene::make(std::move(parts.objects), std::move(parts.gripper));
  });
}

model::ResolvedObservation parse_observation(std::string_view text, const std::string& source,
                                             const model::ObjectLibrary& library,
                                             const model::ObservationOptions& options) {
  return observation_from_json(parse_json(text, source), source, library, options);
}

model::ResolvedObservation observation_from_json(const Json& doc, const std::string& source,
                                                 const model::ObjectLibrary& library,
                                                 const model::ObservationOptions& options) {
  return attributed(source, [&] {
    SceneParts parts = read_scene_parts(doc, library);
    return model::resolve_observation(std::move(parts.objects), std::move(parts.gripper), options);
  });
}

model::ResolvedObservation table_observation_from_json(const Json& doc, const std::string& source,
                                                       const model::ObjectLibrary& library,
                                                       const model::ObservationOptions& options) {
  return attributed(source, [&] {
    SceneParts parts = read_scene_parts(doc, library, true);
    return model::resolve_observation(std::move(parts.objects), std::move(parts.gripper), options);
  });
}

model::ResolvedObservation load_table_observation(const std::string& path, const model::ObjectLibrary& library,
                                                  const model::ObservationOptions& options) {
  const std::string source = path == "-" ? "<stdin>" : path;
  return table_observation_from_json(parse_json(read_text_file(path), source), source, library, options);
}

model::ResolvedObservation load_observation(const std::string& path, const model::ObjectLibrary& library,
                                            const model::ObservationOptions& options) {
  return parse_observation(read_text_file(path), path == "-" ? "<stdin>" : path, library, options);
}

Json observation_to_json(const model::ResolvedObservation& r, double overlap_tolerance_m) {
  const model::Scene& s = r.scene;
  Json overlaps = Json::array();
  for (const model::ObservedOverlap& o : r.overlaps) {
    overlaps.push_back({{"objects", {s.object(o.first).id(), s.object(o.second).id()}}, {"depth", o.depth_m}});
  }
  Json adjusted = Json::array();
  for (const model::PoseAdjustment& a : r.adjustments) {
    adjusted.push_back({{"id", s.object(a.index).id()},
                        {"observed", pose_json(a.observed)},
                        {"resolved", pose_json(a.resolved)},
                        {"distance", a.distance_m}});
  }
  Json j = Json::object();
  j["overlap_tolerance"] = overlap_tolerance_m;
  j["overlaps"] = std::move(overlaps);
  j["adjusted"] = std::move(adjusted);
  j["max_adjustment"] = r.max_adjustment_m;
  return j;
}

model::Scene load_scene(const std::string& path, const model::ObjectLibrary& library) {
  return parse_scene(read_text_file(path), path == "-" ? "<stdin>" : path, library);
}

Json gripper_to_json(const model::Gripper& g) {
  Json j = Json::object();
  j["preset"] = g.preset;
  j["opening"] = g.opening_m;
  j["plate_thickness"] = g.plate_thickness_m;
  j["plate_length"] = g.plate_length_m;
  j["plate_height"] = g.plate_height_m;
  j["force"] = g.force_n;
  return j;
}

Json scene_to_json(const model::Scene& scene) {
  Json objects = Json::array();
  for (const model::SceneObject& o : scene.objects()) {
    Json j = Json::object();
    j["id"] = o.id();
    const model::ObjectShape& s = o.shape();
    if (!s.name.empty()) {
      j["shape"] = s.name;
    } else {
      Json v = Json::array();
      for (const geom::Vec2& p : s.footprint.vertices()) v.push_back({p.x, p.y});
      j["vertices"] = std::move(v);
      j["height"] = s.height_m;
      if (!s.color_name.empty()) j["color"] = s.color_name;
    }
    j["pose"] = pose_json(o.pose());
    if (o.pose_sigma()) j["pose_sigma"] = Json::array({o.pose_sigma()->xy_m, o.pose_sigma()->theta_rad});
    if (o.confidence()) j["confidence"] = *o.confidence();
    objects.push_back(std::move(j));
  }
  Json doc = Json::object();
  doc["objects"] = std::move(objects);
  doc["gripper"] = gripper_to_json(scene.gripper());
  return doc;
}

}  // namespace mog::io
