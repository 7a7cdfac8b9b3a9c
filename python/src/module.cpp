// The Python module mog._mog, re-exported by the package mog (python/mog/__init__.py).

#include "bindings.hpp"

PYBIND11_MODULE(_mog, m) {
  m.doc() =
      "mog: multi-object push-grasp planning for convex objects in the plane (Agboh et al., ISRR\n"
      "2022). Scenes, the necessary conditions, candidates, the planner, MuJoCo simulations and the\n"
      "picking system clearing a table in a simulated cell;\n"
      "results carry the fields of the mog CLI's JSON and to_dict() gives that JSON. Units are SI:\n"
      "metres, radians, newtons, seconds.";
  m.attr("__version__") = MOG_VERSION;
  mog::python::bind_errors(m);
  mog::python::bind_scene(m);
  mog::python::bind_results(m);
  mog::python::bind_planning(m);
  mog::python::bind_picking(m);
  mog::python::bind_camera(m);
  mog::python::bind_perception(m);
  mog::python::bind_robot(m);
}
