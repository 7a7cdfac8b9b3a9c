// Perception: an RGB-D frame as numpy arrays in, the observed scene out.

#include <cmath>

#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "mog/io/camera_json.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/perception_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/perception/perceive.hpp"

namespace mog::python {

namespace {

// camera=: a dict of the camera file's fields, or an object with to_dict() (mog.Camera).
model::CameraModel camera_arg(const py::object& camera) {
  if (py::hasattr(camera, "to_dict") && !py::isinstance<py::dict>(camera)) {
    return io::camera_from_json(to_json(camera.attr("to_dict")(), "camera"), "camera");
  }
  return io::camera_from_json(to_json(camera, "camera"), "camera");
}

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i > 0 ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

void bind_perception(py::module_& m) {
  m.def(
      "perceive",
      [](const py::array& color, const py::array& depth, const py::object& camera,
         const std::shared_ptr<model::ObjectLibrary>& library, const std::shared_ptr<model::Scene>& expect,
         bool report) -> py::object {
        const model::CameraModel cam = camera_arg(camera);
        const auto w = static_cast<py::ssize_t>(cam.width);
        const auto h = static_cast<py::ssize_t>(cam.height);
        if (color.ndim() != 3 || color.shape(0) != h || color.shape(1) != w || color.shape(2) != 3) {
          throw InputError("color", "shape",
                           "must be H x W x 3 = (" + std::to_string(h) + ", " + std::to_string(w) + ", 3), got " +
                               shape_text(color));
        }
        if (!py::isinstance<py::array_t<std::uint8_t>>(color)) throw InputError("color", "dtype", "must be uint8");
        if (depth.ndim() != 2 || depth.shape(0) != h || depth.shape(1) != w) {
          throw InputError("depth", "shape",
                           "must be H x W = (" + std::to_string(h) + ", " + std::to_string(w) + "), got " + shape_text(depth));
        }
        model::RgbdFrame frame;
        frame.camera = cam;
        const auto rgb = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(color);
        frame.color.assign(rgb.data(), rgb.data() + rgb.size());
        const std::size_t n = frame.pixels();
        frame.depth.resize(n);
        if (py::isinstance<py::array_t<std::uint16_t>>(depth)) {
          const auto d = py::array_t<std::uint16_t, py::array::c_style | py::array::forcecast>::ensure(depth);
          std::copy(d.data(), d.data() + n, frame.depth.begin());
        } else if (py::isinstance<py::array_t<float>>(depth)) {
          // metres; no reading (0, NaN, negative) is 0
          const auto d = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(depth);
          for (std::size_t i = 0; i < n; ++i) {
            const double z = d.data()[i];
            const double units = std::isfinite(z) && z > 0.0 ? std::round(z / cam.depth_scale) : 0.0;
            frame.depth[i] = static_cast<std::uint16_t>(std::min(units, 65535.0));
          }
        } else {
          throw InputError("depth", "dtype", "must be uint16 (depth_scale units) or float32 (metres)");
        }
        const model::ObjectLibrary& lib = library ? *library : io::builtin_library();
        perception::PerceptionResult r;
        {
          py::gil_scoped_release release;
          r = perception::perceive(frame, lib, {}, expect.get(), {});
        }
        py::object scene = py::cast(std::make_shared<model::Scene>(r.perception.scene));
        if (!report) return scene;
        return py::make_tuple(scene, to_python(io::perception_to_json(r)["perception"]));
      },
      py::arg("color"), py::arg("depth"), py::arg("camera"), py::arg("library") = py::none(),
      py::arg("expect") = py::none(), py::kw_only(), py::arg("report") = false,
      "The scene seen in an RGB-D frame (the CLI's `mog perceive`): color an H x W x 3 uint8\n"
      "array (RGB), depth an H x W array registered to it, uint16 in the camera's depth_scale\n"
      "units or float32 in metres (0 or NaN: no reading), camera a dict of the camera file's\n"
      "fields (or a mog.Camera). With expect (a Scene) only its objects' shapes and counts are\n"
      "sought first and found objects take their ids. Each object carries its pose_sigma and\n"
      "confidence (Scene.to_dict()). With report=True returns (scene, report): report is the\n"
      "CLI's \"perception\" block as a dict (the table plane, the objects missing and unexpected,\n"
      "the unexplained pixels, the time). Raises InputError for inconsistent or unusable frames.");
}

}  // namespace mog::python
