// The picking cell's RGB-D camera: Camera (the camera file's fields), CameraRenderer and
// render_rgbd (as `mog camera render`), frames as numpy arrays. Rendering goes without the
// GIL.

#include <mutex>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mog/io/camera_json.hpp"
#include "mog/model/color.hpp"
#include "mog/model/input_error.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace mog::python {

namespace {

// a renderer and the lock that keeps it to one thread at a time.
struct Renderer {
  explicit Renderer(const physics::CameraRenderOptions& o) : renderer(o) {}
  physics::CameraRenderer renderer;
  std::mutex mutex;
};

physics::CameraRenderOptions render_options(const std::string& lighting, const py::object& table_color, bool noise,
                                            const std::string& gl) {
  physics::CameraRenderOptions o;
  const std::optional<physics::Lighting> l = physics::lighting_preset(lighting);
  if (!l) {
    std::string names;
    for (const std::string_view n : physics::lighting_preset_names()) names += (names.empty() ? "" : ", ") + std::string(n);
    throw InputError("lighting", {}, "must be one of " + names + ", got \"" + lighting + "\"");
  }
  o.lighting = *l;
  if (!table_color.is_none()) {
    const std::string text = py::cast<std::string>(table_color);
    const std::optional<model::Rgb> c = model::parse_color(text);
    if (!c) {
      throw InputError("table_color", {}, "must be #rrggbb or one of " + std::string(model::color_names()) + ", got \"" + text + "\"");
    }
    o.table_color = *c;
  }
  o.noise = noise;
  const std::optional<physics::GlBackend> b = physics::parse_gl_backend(gl);
  if (!b) throw InputError("gl", {}, "must be auto, egl or osmesa, got \"" + gl + "\"");
  o.backend = *b;
  return o;
}

std::shared_ptr<Renderer> make_renderer(const std::string& lighting, const py::object& table_color, bool noise, const std::string& gl) {
  const physics::CameraRenderOptions o = render_options(lighting, table_color, noise, gl);
  py::gil_scoped_release release;
  return std::make_shared<Renderer>(o);
}

// (color H x W x 3 uint8, depth H x W uint16, camera).
py::tuple render(Renderer& r, const model::Scene& scene, const py::object& camera_arg, const py::handle& seed_value) {
  model::CameraModel camera = model::overhead_camera();
  if (py::isinstance<model::CameraModel>(camera_arg)) {
    camera = py::cast<model::CameraModel>(camera_arg);
  } else if (py::isinstance<py::dict>(camera_arg)) {
    camera = io::camera_from_json(to_json(camera_arg, "camera"), "camera");
  } else if (!camera_arg.is_none()) {
    throw InputError("camera", {}, "must be a mog.Camera, a dict of the camera file's fields or None, got " +
                                       py::cast<std::string>(py::str(py::type::of(camera_arg).attr("__name__"))));
  }
  const std::uint64_t seed = seed_arg(seed_value);
  model::RgbdFrame frame;
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(r.mutex);
    frame = r.renderer.render(scene, camera, seed);
  }
  const auto h = static_cast<py::ssize_t>(camera.height);
  const auto w = static_cast<py::ssize_t>(camera.width);
  py::array_t<std::uint8_t> color({h, w, py::ssize_t{3}});
  std::copy(frame.color.begin(), frame.color.end(), color.mutable_data());
  py::array_t<std::uint16_t> depth({h, w});
  std::copy(frame.depth.begin(), frame.depth.end(), depth.mutable_data());
  return py::make_tuple(color, depth, camera);
}

void ranged(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(name, {}, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + format_number(value));
  }
}

py::array_t<double> matrix(const double* data, py::ssize_t rows, py::ssize_t cols) {
  py::array_t<double> a({rows, cols});
  std::copy(data, data + rows * cols, a.mutable_data());
  return a;
}

}  // namespace

void bind_camera(py::module_& m) {
  py::class_<model::CameraModel>(m, "Camera",
                                 "An RGB-D frame's camera, as its camera file says (docs/perception.md): width and\n"
                                 "height (pixels), K (3 x 3, pixels; OpenCV's optical axes, pixel (0, 0) the centre of\n"
                                 "the top-left pixel), D (OpenCV's k1, k2, p1, p2, k3), depth_scale (m per unit of the\n"
                                 "16-bit depth image) and table_from_camera (4 x 4, the camera's pose in the table\n"
                                 "frame, m). Immutable.")
      .def_static(
          "default",
          [](double height, double x, double y, double tilt, double yaw) {
            // the ranges of `mog camera default`'s flags.
            ranged("height", height, 0.1, 10.0);
            ranged("x", x, -10.0, 10.0);
            ranged("y", y, -10.0, 10.0);
            ranged("tilt", tilt, -1.2, 1.2);
            ranged("yaw", yaw, -7.0, 7.0);
            model::CameraModel c = model::overhead_camera(height, x, y);
            if (tilt != 0.0 || yaw != 0.0) c = model::tilted(c, tilt, yaw);
            return c;
          },
          py::arg("height") = 0.85, py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("tilt") = 0.0, py::arg("yaw") = 0.0,
          "The cell's camera (`mog camera default`): an Astra-like 640 x 480 camera, f = 570 px,\n"
          "`height` m above the table point (x, y) looking straight down, then tilted by `tilt` rad\n"
          "about its x axis and turned by `yaw` rad about its optical axis, still aimed at that point.")
      .def_static(
          "from_dict", [](const py::handle& d, const std::string& source) { return io::camera_from_json(to_json(d, source), source); },
          py::arg("d"), py::arg("source") = "<dict>",
          "A camera from a dict of the camera file's fields, checked as the file is (mog.InputError\n"
          "naming `source` and the field).")
      .def_static("load", &io::load_camera, py::arg("path"), "Reads a camera file.")
      .def("to_dict", [](const model::CameraModel& c) { return to_python(io::camera_to_json(c)); },
           "The camera file's fields as a dict.")
      .def_property_readonly("width", [](const model::CameraModel& c) { return c.width; }, "Image width (pixels).")
      .def_property_readonly("height", [](const model::CameraModel& c) { return c.height; }, "Image height (pixels).")
      .def_property_readonly("K", [](const model::CameraModel& c) { return matrix(c.K.data(), 3, 3); },
                             "The intrinsic matrix, 3 x 3 (pixels).")
      .def_property_readonly("D", [](const model::CameraModel& c) { return std::vector<double>(c.D.begin(), c.D.end()); },
                             "OpenCV's distortion coefficients k1, k2, p1, p2, k3 (all zero: none).")
      .def_property_readonly("depth_scale", [](const model::CameraModel& c) { return c.depth_scale; },
                             "Metres per unit of the 16-bit depth image.")
      .def_property_readonly("table_from_camera", [](const model::CameraModel& c) { return matrix(c.table_from_camera.data(), 4, 4); },
                             "The camera's pose in the table frame, 4 x 4 (translation in m).")
      .def("__eq__", [](const model::CameraModel& a, const model::CameraModel& b) { return a == b; })
      .def("__repr__", [](const model::CameraModel& c) {
        return "<mog.Camera " + std::to_string(c.width) + " x " + std::to_string(c.height) + ", fx " + format_number(c.fx()) +
               " px, " + format_number(c.table_from_camera[11]) + " m above the table>";
      });

  py::class_<Renderer, std::shared_ptr<Renderer>>(
      m, "CameraRenderer",
      "The picking cell's RGB-D camera (MuJoCo's renderer, offscreen, in software), as `mog camera\n"
      "render`: keeps its OpenGL context and the compiled model of the last table between frames.\n"
      "lighting: 'overhead', 'window', 'dim' or 'flat'; table_color: '#rrggbb' or a colour name\n"
      "(None: the default); noise=False gives ideal images; gl: 'auto', 'egl' or 'osmesa'. Raises\n"
      "RuntimeError when no OpenGL context can be made.")
      .def(py::init(&make_renderer), py::arg("lighting") = "overhead", py::arg("table_color") = py::none(),
           py::arg("noise") = true, py::arg("gl") = "auto")
      .def(
          "render",
          [](Renderer& r, const std::shared_ptr<model::Scene>& scene, const py::object& camera, const py::handle& seed) {
            return render(r, *scene, camera, seed);
          },
          py::arg("scene"), py::arg("camera") = py::none(), py::arg("seed") = 0,
          "The frame `camera` (a Camera, a dict of its fields, or None: Camera.default()) takes of\n"
          "the table `scene` (true poses):\n"
          "(color, depth, camera) with color an H x W x 3 uint8 array (R, G, B) and depth an H x W\n"
          "uint16 array in units of camera.depth_scale (0: no reading). The same seed, the same frame.")
      .def_property_readonly("backend", [](const Renderer& r) { return std::string(physics::to_string(r.renderer.backend())); },
                             "The OpenGL backend in use: 'egl' or 'osmesa'.")
      .def_property_readonly("gl_renderer", [](const Renderer& r) { return r.renderer.gl_renderer(); },
                             "OpenGL's renderer string, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'.");

  m.def(
      "render_rgbd",
      [](const std::shared_ptr<model::Scene>& scene, const py::object& camera, const py::handle& seed, const std::string& lighting,
         const py::object& table_color, bool noise, const std::string& gl) {
        const std::shared_ptr<Renderer> r = make_renderer(lighting, table_color, noise, gl);
        return render(*r, *scene, camera, seed);
      },
      py::arg("scene"), py::arg("camera") = py::none(), py::arg("seed") = 0, py::arg("lighting") = "overhead",
      py::arg("table_color") = py::none(), py::arg("noise") = true, py::arg("gl") = "auto",
      "One frame of the cell's camera, as `mog camera render`: (color, depth, camera), see\n"
      "CameraRenderer.render. A CameraRenderer is faster for many frames.");
}

}  // namespace mog::python
