// Object shapes, the object library, the gripper, scene objects and scenes.

#include <cmath>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mog/experiments/paper_table.hpp"
#include "mog/geom/antipodal.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/color.hpp"
#include "mog/model/input_error.hpp"

namespace mog::python {

namespace {

using LibraryPtr = std::shared_ptr<model::ObjectLibrary>;

const model::ObjectLibrary& library_or_builtin(const LibraryPtr& library) {
  return library ? *library : io::builtin_library();
}

py::array_t<double> points_array(std::span<const geom::Vec2> points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = points[i].x;
    w(static_cast<py::ssize_t>(i), 1) = points[i].y;
  }
  return a;
}

geom::Pose2 pose_arg(const py::handle& pose) {
  const std::vector<double> v = numbers_arg(pose, "pose", {"x", "y", "theta"}, "metres, metres, radians", true);
  return {v[0], v[1], v[2]};
}

// runs f, naming `source` in the InputError it throws when the error names none.
template <class F>
auto attributed(const char* source, F f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source(source) : e;
  }
}

std::shared_ptr<model::Scene> make_scene(model::Scene scene) { return std::make_shared<model::Scene>(std::move(scene)); }

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<model::ObjectShape>(m, "Shape",
                                 "An extruded convex polygon: the footprint in its own frame (m) and a height.\n"
                                 "Library shapes have a name; Shape.from_vertices makes an inline one.")
      .def_static(
          "from_vertices",
          [](const py::object& vertices, const py::object& height, const py::object& color) {
            return attributed("Shape.from_vertices", [&] {
              py::dict d;
              d["vertices"] = vertices;
              d["height"] = height;
              if (!color.is_none()) d["color"] = color;
              const io::Json j = to_json(d, "Shape.from_vertices", "shape");
              model::ObjectShape shape = io::read_inline_shape(j, "shape");
              model::validate_shape(shape, "shape");
              return shape;
            });
          },
          py::arg("vertices"), py::arg("height"), py::arg("color") = py::none(),
          "An inline shape. vertices: (N, 2) array or list of [x, y] in the object frame (m), any\n"
          "order, convex; height (m); color: a CSS colour name or '#rrggbb'. Checked as a scene\n"
          "file's inline object is (ValueError naming the field).")
      .def_property_readonly("name", [](const model::ObjectShape& s) { return s.name; },
                             "Library name; '' for an inline shape.")
      .def_property_readonly("object_class", [](const model::ObjectShape& s) { return s.object_class; },
                             "'t1', 't2', 't3' for the paper's objects; may be ''.")
      .def_property_readonly("vertices", [](const model::ObjectShape& s) { return points_array(s.footprint.vertices()); },
                             "(N, 2) footprint corners in the object frame (m), counter-clockwise.")
      .def_property_readonly("height", [](const model::ObjectShape& s) { return s.height_m; }, "Extrusion height (m).")
      .def_property_readonly("color", [](const model::ObjectShape& s) { return model::to_hex(s.color); },
                             "Display colour, '#rrggbb'.")
      .def_property_readonly("area", [](const model::ObjectShape& s) { return s.footprint.area(); },
                             "Footprint area (m^2).")
      .def_property_readonly("min_diameter",
                             [](const model::ObjectShape& s) { return geom::min_final_diameter(s.footprint); },
                             "Minimum width of the footprint: its smallest stable diameter (m).")
      .def("to_dict", [](const model::ObjectShape& s) { return to_python(io::shape_to_json(s)); },
           "As `mog objects` lists it: name, class, color, vertices, height, area, min_diameter,\n"
           "scene_spacing_width.")
      .def("__repr__", [](const model::ObjectShape& s) {
        return "<mog.Shape " + (s.name.empty() ? std::string("(inline)") : s.name) + ", " +
               std::to_string(s.footprint.size()) + " vertices>";
      });

  py::class_<model::ObjectLibrary, std::shared_ptr<model::ObjectLibrary>>(
      m, "Library", "Object shapes by name: the paper's 34 (built in) and any loaded from library files.")
      .def_static(
          "load",
          [](const std::vector<std::string>& files) {
            return std::make_shared<model::ObjectLibrary>(io::load_library(files));
          },
          py::arg("files"),
          "The built-in library plus the shapes of each file (as the CLI's --library; same format\n"
          "as data/objects/paper_objects.json).")
      .def("names",
           [](const model::ObjectLibrary& l) {
             std::vector<std::string> names;
             for (const model::ObjectShape& s : l.shapes()) names.push_back(s.name);
             return names;
           },
           "Shape names in library order.")
      .def("__getitem__",
           [](const model::ObjectLibrary& l, const std::string& name) {
             const model::ObjectShape* s = l.find(name);
             if (s == nullptr) throw py::key_error("unknown shape \"" + name + "\"");
             return *s;
           })
      .def("__contains__", [](const model::ObjectLibrary& l, const std::string& name) { return l.find(name) != nullptr; })
      .def("__len__", &model::ObjectLibrary::size)
      .def("__iter__",
           [](const model::ObjectLibrary& l) {
             py::list shapes;
             for (const model::ObjectShape& s : l.shapes()) shapes.append(s);
             return py::iter(shapes);
           })
      .def("__repr__", [](const model::ObjectLibrary& l) { return "<mog.Library of " + std::to_string(l.size()) + " shapes>"; });

  m.def(
      "library", [] { return std::make_shared<model::ObjectLibrary>(io::builtin_library()); },
      "The built-in object library: the paper's 34 shapes (`mog objects`).");

  py::class_<model::Gripper>(m, "Gripper",
                             "A parallel-jaw gripper: a preset with optional overrides, as a scene file's\n"
                             "'gripper' block (m and N).")
      .def(py::init([](const std::string& preset, const py::kwargs& overrides) {
             py::dict block;
             block["preset"] = preset;
             for (const auto& [k, v] : overrides) block[k] = v;
             return attributed("Gripper", [&] { return io::read_gripper(to_json(block, "Gripper", "gripper"), "gripper"); });
           }),
           py::arg("preset") = "robotiq-2f85",
           "Gripper(preset='robotiq-2f85', *, opening=..., plate_thickness=..., plate_length=...,\n"
           "plate_height=..., force=...): the preset with any field given overriding it (m, N).\n"
           "Unknown presets and fields and bad values raise ValueError as in a scene file.")
      .def_property_readonly("preset", [](const model::Gripper& g) { return g.preset; },
                             "The preset the values started from.")
      .def_property_readonly("opening", [](const model::Gripper& g) { return g.opening_m; },
                             "Distance between the inner plate faces, open (m).")
      .def_property_readonly("plate_thickness", [](const model::Gripper& g) { return g.plate_thickness_m; },
                             "Plate size along the closing axis (m).")
      .def_property_readonly("plate_length", [](const model::Gripper& g) { return g.plate_length_m; },
                             "Plate size across the closing axis (m).")
      .def_property_readonly("plate_height", [](const model::Gripper& g) { return g.plate_height_m; },
                             "Plate size in z (m).")
      .def_property_readonly("force", [](const model::Gripper& g) { return g.force_n; },
                             "Closing force of each plate (N).")
      .def_static("presets",
                  [] {
                    std::vector<std::string> names;
                    for (const std::string_view n : model::gripper_preset_names()) names.emplace_back(n);
                    return names;
                  },
                  "Names of the gripper presets.")
      .def("to_dict", [](const model::Gripper& g) { return to_python(io::gripper_to_json(g)); },
           "The gripper block with every field, as in a normalised scene.")
      .def("__eq__", [](const model::Gripper& a, const model::Gripper& b) { return a == b; })
      .def("__repr__", [](const model::Gripper& g) { return "<mog.Gripper " + g.preset + ">"; });

  py::class_<model::SceneObject>(m, "SceneObject", "One object on the table: an id, a shape and a pose.")
      .def(py::init([](const std::string& id, const py::object& shape, const py::object& pose,
                       const LibraryPtr& library) {
             if (!PyUnicode_Check(shape.ptr())) return model::SceneObject(id, shape.cast<model::ObjectShape>(), pose_arg(pose));
             const std::string name = shape.cast<std::string>();
             const model::ObjectShape* found = library_or_builtin(library).find(name);
             if (found == nullptr) {
               throw InputError("shape", {}, "unknown shape \"" + name + "\" (mog.library().names() lists the library)");
             }
             return model::SceneObject(id, *found, pose_arg(pose));
           }),
           py::arg("id"), py::arg("shape"), py::arg("pose"), py::arg("library") = py::none(),
           "SceneObject(id, shape, pose): shape is a Shape or the name of a library shape\n"
           "(library: a mog.Library, default the built-in one); pose is (x, y, theta) of the object\n"
           "frame in the table frame (m, m, rad).")
      .def_property_readonly("id", &model::SceneObject::id, "Unique within its scene.")
      .def_property_readonly("shape", &model::SceneObject::shape, "The object's Shape (its own frame).")
      .def_property_readonly("pose", [](const model::SceneObject& o) { return py::make_tuple(o.pose().x, o.pose().y, o.pose().theta); },
                             "(x, y, theta) in the table frame (m, m, rad).")
      .def_property_readonly("vertices", [](const model::SceneObject& o) { return points_array(o.footprint().vertices()); },
                             "(N, 2) footprint corners in the table frame (m), counter-clockwise.")
      .def("__repr__", [](const model::SceneObject& o) { return "<mog.SceneObject " + o.id() + ">"; });

  py::class_<model::Scene, std::shared_ptr<model::Scene>>(
      m, "Scene",
      "Objects on the table and the gripper, validated: unique ids, sane poses, no two objects\n"
      "overlapping. Immutable, so results and threads can share it.")
      .def(py::init([](const std::vector<model::SceneObject>& objects, const std::optional<model::Gripper>& gripper) {
             return attributed("Scene", [&] { return make_scene(model::Scene::make(objects, gripper.value_or(model::Gripper{}))); });
           }),
           py::arg("objects"), py::arg("gripper") = py::none(),
           "Scene(objects, gripper=None): from SceneObjects; gripper defaults to the robotiq-2f85.")
      .def_static(
          "load",
          [](const std::string& path, const LibraryPtr& library, std::optional<double> overlap_tolerance,
             const py::object& pose_sigma, bool strict) {
            const std::string source = path == "-" ? "<stdin>" : path;
            const io::Json doc = io::parse_json(io::read_text_file(path), source);
            return make_scene(observed_scene(doc, source, library_or_builtin(library), {overlap_tolerance, strict, pose_sigma}));
          },
          py::arg("path"), py::arg("library") = py::none(), py::kw_only(), py::arg("overlap_tolerance") = py::none(),
          py::arg("pose_sigma") = py::none(), py::arg("strict") = false,
          "A scene file, as the CLI's --scene reads it (errors name the file): a camera's\n"
          "observation, so objects overlapping by up to overlap_tolerance (m; default from\n"
          "pose_sigma (sxy, stheta), else the built-in 1 mm / 1 degree one) are moved apart by the\n"
          "smallest translation, each move reported as a UserWarning; strict=True refuses any\n"
          "overlap.")
      .def_static(
          "from_json",
          [](const std::string& text, const LibraryPtr& library, const std::string& source,
             std::optional<double> overlap_tolerance, const py::object& pose_sigma, bool strict) {
            return make_scene(observed_scene(io::parse_json(text, source), source, library_or_builtin(library),
                                             {overlap_tolerance, strict, pose_sigma}));
          },
          py::arg("text"), py::arg("library") = py::none(), py::arg("source") = "<string>", py::kw_only(),
          py::arg("overlap_tolerance") = py::none(), py::arg("pose_sigma") = py::none(), py::arg("strict") = false,
          "A scene document as text, read as Scene.load reads a file; errors name `source`.")
      .def_static(
          "from_dict",
          [](const py::object& doc, const LibraryPtr& library, const std::string& source,
             std::optional<double> overlap_tolerance, const py::object& pose_sigma, bool strict) {
            return make_scene(observed_scene(to_json(doc, source), source, library_or_builtin(library),
                                             {overlap_tolerance, strict, pose_sigma}));
          },
          py::arg("d"), py::arg("library") = py::none(), py::arg("source") = "<dict>", py::kw_only(),
          py::arg("overlap_tolerance") = py::none(), py::arg("pose_sigma") = py::none(), py::arg("strict") = false,
          "A scene document as a dict (numpy arrays allowed for poses and vertices); checked\n"
          "exactly as a scene file, and read as Scene.load reads one. Errors name `source`.")
      .def_static(
          "default",
          [] { return make_scene(io::parse_scene(io::default_scene_text(), "<default scene>", io::builtin_library())); },
          "The built-in default scene (data/scenes/default.json), as the CLI uses without --scene.")
      .def_static(
          "generate",
          [](const std::string& preset, const py::object& seed_value, const py::object& objects_value, const std::string& layout,
             std::int64_t clusters, const LibraryPtr& library) {
            // the checks of `mog scene generate`, named by the keywords.
            const bool table = preset == "paper-table";
            if (!table && preset != "paper-group") {
              throw InputError("preset", {}, "unknown preset \"" + preset + "\" (known: paper-table, paper-group)");
            }
            const std::uint64_t seed = seed_arg(seed_value);
            std::int64_t n = table ? 33 : 3;
            if (!objects_value.is_none()) {
              if (PyBool_Check(objects_value.ptr()) || !PyLong_Check(objects_value.ptr())) {
                throw InputError("objects", {}, "expected an integer or None, got " + py::repr(objects_value).cast<std::string>());
              }
              n = objects_value.cast<std::int64_t>();
            }
            if (table && (n < 1 || n > 33)) throw InputError("objects", {}, "a paper-table holds 1 to 33 objects, got " + std::to_string(n));
            if (!table && (n < 2 || n > 7)) throw InputError("objects", {}, "a paper-group holds 2 to 7 objects, got " + std::to_string(n));
            const std::optional<experiments::ClusterLayout> parsed_layout = experiments::parse_cluster_layout(layout);
            if (!parsed_layout) {
              throw InputError("layout", {}, "unknown layout \"" + layout + "\" (known: " + experiments::cluster_layout_names() + ")");
            }
            if (clusters < 0 || clusters > n) {
              throw InputError("clusters", {}, "at most one cluster per object, got " + std::to_string(clusters));
            }
            experiments::PaperTableOptions options;
            options.objects = static_cast<std::size_t>(n);
            options.layout = *parsed_layout;
            options.clusters = static_cast<std::size_t>(clusters);
            const model::ObjectLibrary& lib = library_or_builtin(library);
            py::gil_scoped_release release;
            return make_scene(table ? experiments::paper_table(lib, seed, options)
                                    : experiments::paper_group(lib, static_cast<std::size_t>(n), seed));
          },
          py::arg("preset") = "paper-table", py::arg("seed") = 0, py::arg("objects") = py::none(), py::arg("layout") = "rows",
          py::arg("clusters") = 0, py::arg("library") = py::none(),
          "A scene of the paper's experiments, as `mog scene generate`: preset 'paper-table' (objects\n"
          "1-33 of the paper's set, default 33, in clusters on the picking cell's 0.7 x 0.5 m table,\n"
          "sec. 7.4; layout 'rows', 'scatter' or 'mixed', clusters 0: one per 4.5 objects) or 'paper-group' (a\n"
          "row of 2-7 objects, default 3, of the protocol of sec. 7.2). Deterministic for a seed.")
      .def("to_dict", [](const model::Scene& s) { return to_python(io::scene_to_json(s)); },
           "The normalised scene document (`mog scene validate`): itself a valid scene.")
      .def("to_json", [](const model::Scene& s) { return io::to_pretty_json(io::scene_to_json(s)); },
           "to_dict() as pretty JSON text, as `mog scene validate` prints it.")
      .def("save",
           [](const model::Scene& s, const std::string& path) {
             io::write_file_atomic(path, io::to_pretty_json(io::scene_to_json(s)));
           },
           py::arg("path"), "Writes to_json() to `path` atomically (nothing half-written on failure).")
      .def_property_readonly("objects",
                             [](const model::Scene& s) {
                               return std::vector<model::SceneObject>(s.objects().begin(), s.objects().end());
                             },
                             "The objects, in scene order.")
      .def_property_readonly("ids",
                             [](const model::Scene& s) {
                               std::vector<std::string> v;
                               for (const model::SceneObject& o : s.objects()) v.push_back(o.id());
                               return v;
                             },
                             "Object ids in scene order.")
      .def_property_readonly("gripper", &model::Scene::gripper, "The Gripper that grasps in this scene.")
      .def("__len__", &model::Scene::size)
      .def("__getitem__",
           [](const model::Scene& s, const py::object& key) {
             if (PyUnicode_Check(key.ptr())) {
               const auto i = s.find(key.cast<std::string>());
               if (!i) throw py::key_error("no object \"" + key.cast<std::string>() + "\" in the scene");
               return s.object(*i);
             }
             auto i = key.cast<std::int64_t>();
             const auto n = static_cast<std::int64_t>(s.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("scene index out of range");
             return s.object(static_cast<std::size_t>(i));
           },
           "scene['id'] or scene[i]: a SceneObject.")
      .def("__repr__", [](const model::Scene& s) { return "<mog.Scene of " + std::to_string(s.size()) + " objects>"; });
}

}  // namespace mog::python
