// The picking system one step at a time and in a robot's frame: Robot, Step, Picker
// (pick::Picker), SimulatedCell (the simulated cell behind its camera, as a cell of
// mog.pick(cell=...)), and the loop of mog.pick(cell=...) on a Python object.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/picker_json.hpp"
#include "mog/io/robot_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/pick/cell.hpp"
#include "mog/pick/picker.hpp"
#include "mog/pick/simulated_cell.hpp"

namespace mog::python {

namespace {

using SceneArg = std::shared_ptr<model::Scene>;

// the JSON of `value` read by `read`, errors naming `source` when they name none.
template <class F>
auto read_as(const py::handle& value, const std::string& source, F read) {
  try {
    return read(to_json(value, source));
  } catch (const InputError& e) {
    throw e.source().empty() ? e.with_source(source) : e;
  }
}

// an observation: a mog.Scene, or a scene document as a dict (resolved as an observation;
// no objects: a clear table).
model::Scene scene_of(const py::handle& seen, const std::string& source, const model::ObservationOptions& resolve) {
  if (py::isinstance<model::Scene>(seen)) return seen.cast<model::Scene>();
  if (!py::isinstance<py::dict>(seen)) {
    throw InputError(source, {}, "expected a mog.Scene or a scene dict, got " + py::repr(seen).cast<std::string>());
  }
  return read_as(seen, source,
                 [&](const io::Json& j) { return io::table_observation_from_json(j, source, io::builtin_library(), resolve).scene; });
}

// a step: a mog.Step or its dict.
pick::Step step_of(const py::handle& step) {
  if (py::isinstance<pick::Step>(step)) return step.cast<pick::Step>();
  return read_as(step, "step", [](const io::Json& j) { return io::step_from_json(j); });
}

// what a robot says a step did: True / False, "picked" / "failed" / "picked:a,b", the ids
// that reached the bin, an execution's dict; None: it cannot tell.
std::optional<pick::StepReport> report_of(const py::handle& outcome, const std::string& source) {
  if (outcome.is_none()) return std::nullopt;
  if (PyBool_Check(outcome.ptr())) {
    return outcome.cast<bool>() ? pick::StepReport::success() : pick::StepReport::failed();
  }
  if (py::isinstance<py::str>(outcome)) return io::parse_report(outcome.cast<std::string>(), source);
  if (py::isinstance<py::dict>(outcome)) {
    pick::StepReport r;
    r.execution = read_as(outcome, source, [](const io::Json& j) { return io::execution_from_json(j, {}); });
    return r;
  }
  if (py::isinstance<py::list>(outcome) || py::isinstance<py::tuple>(outcome)) {
    std::vector<std::string> ids;
    for (const py::handle id : outcome) {
      if (!py::isinstance<py::str>(id)) {
        throw InputError(source, {}, "the ids that reached the bin must be strings, got " + py::repr(id).cast<std::string>());
      }
      ids.push_back(id.cast<std::string>());
    }
    return pick::StepReport::picked(std::move(ids));
  }
  throw InputError(source, {},
                   "expected True/False, 'picked'/'failed', a list of the ids picked, an execution's dict or None, got " +
                       py::repr(outcome).cast<std::string>());
}

// a Python object's observe() and execute(step) as a picking cell. Errors of the object's
// answers are raised as Python errors, so that the loop does not take them for the
// camera's.
class PythonCell final : public pick::Cell {
 public:
  PythonCell(py::object cell, model::ObservationOptions resolve) : cell_(std::move(cell)), resolve_(resolve) {}
  model::ResolvedObservation observe() override {
    const py::gil_scoped_acquire gil;
    const py::object seen = cell_.attr("observe")();
    try {
      return {scene_of(seen, "observe()", resolve_), {}, {}, 0.0, 0};
    } catch (const InputError& e) {
      raise_input_error(e);
    }
  }
  std::optional<pick::StepReport> execute(const pick::Step& step) override {
    const py::gil_scoped_acquire gil;
    const py::object outcome = cell_.attr("execute")(step);
    try {
      return report_of(outcome, "execute()");
    } catch (const InputError& e) {
      raise_input_error(e);
    }
  }

 private:
  py::object cell_;
  model::ObservationOptions resolve_;
};

// the simulated cell and its plant, owned together.
struct SimulatedCellHolder {
  std::unique_ptr<physics::PickingCell> plant;
  std::unique_ptr<pick::SimulatedCell> cell;
};

py::object maybe(const io::Json& j, const char* key) { return j.contains(key) ? to_python(j[key]) : py::none(); }

py::dict stop_dict(const pick::PickingResult& r) {
  py::dict d;
  d["reason"] = std::string(pick::to_string(r.stop));
  d["detail"] = r.stop_detail;
  return d;
}

}  // namespace

pick::PickingResult run_on_cell(const py::object& cell, const pick::PickingOptions& options) {
  for (const char* method : {"observe", "execute"}) {
    if (!py::hasattr(cell, method)) {
      throw InputError("cell", {}, std::string("must have observe() and execute(step), and has no ") + method + "()");
    }
  }
  PythonCell adapter(cell, options.camera.resolve);
  const py::gil_scoped_release release;
  return pick::run_picking(adapter, options);
}

void bind_robot(py::module_& m) {
  const pick::Robot defaults;
  py::class_<pick::Robot>(
      m, "Robot",
      "The robot that executes the grasps: base_from_table (X_BT, the table's pose in its base frame,\n"
      "4x4 row-major, m), the TCP's offset from the flange along the tool's z (m), the approach and\n"
      "lift distances (m), the bin's drop point in the table frame (m), the wrist's neutral yaw\n"
      "(rad), the reach (m) and the frame names. Checked as the CLI's --robot file (docs/robot.md).")
      .def(py::init([](const py::object& base_from_table, double tcp_offset, double approach_distance, double lift_height,
                       const py::object& bin_drop, double neutral_yaw, double reach, const std::string& base_frame,
                       const std::string& tool_frame) {
             py::dict block;
             block["base_from_table"] = base_from_table;
             block["tcp_offset"] = tcp_offset;
             block["approach_distance"] = approach_distance;
             block["lift_height"] = lift_height;
             block["bin_drop"] = bin_drop;
             block["neutral_yaw"] = neutral_yaw;
             block["reach"] = reach;
             block["base_frame"] = base_frame;
             block["tool_frame"] = tool_frame;
             return read_as(block, "robot", [](const io::Json& j) { return io::robot_from_json(j); });
           }),
           py::arg("base_from_table"), py::kw_only(), py::arg("tcp_offset") = defaults.tcp_offset_m,
           py::arg("approach_distance") = defaults.approach_distance_m, py::arg("lift_height") = defaults.lift_height_m,
           py::arg("bin_drop") = py::make_tuple(defaults.bin_drop_T.x, defaults.bin_drop_T.y, defaults.bin_drop_T.z),
           py::arg("neutral_yaw") = defaults.neutral_yaw_rad, py::arg("reach") = defaults.reach_m,
           py::arg("base_frame") = defaults.base_frame, py::arg("tool_frame") = defaults.tool_frame)
      .def_property_readonly("base_from_table", [](const pick::Robot& r) { return to_python(io::robot_to_json(r)["base_from_table"]); },
                             "X_BT as 4 rows of 4 numbers.")
      .def_property_readonly("tcp_offset", [](const pick::Robot& r) { return r.tcp_offset_m; }, "Flange to TCP (m).")
      .def_property_readonly("approach_distance", [](const pick::Robot& r) { return r.approach_distance_m; },
                             "The TCP's straight descent onto the grasp (m).")
      .def_property_readonly("lift_height", [](const pick::Robot& r) { return r.lift_height_m; },
                             "The loaded TCP's straight rise after closing (m).")
      .def_property_readonly("bin_drop", [](const pick::Robot& r) { return py::make_tuple(r.bin_drop_T.x, r.bin_drop_T.y, r.bin_drop_T.z); },
                             "Where the TCP releases the load, in the table frame (m).")
      .def_property_readonly("neutral_yaw", [](const pick::Robot& r) { return r.neutral_yaw_rad; },
                             "The wrist's preferred yaw in the base frame (rad).")
      .def_property_readonly("reach", [](const pick::Robot& r) { return r.reach_m; }, "How far the TCP can go (m).")
      .def_property_readonly("base_frame", [](const pick::Robot& r) { return r.base_frame; }, "The base frame's name.")
      .def_property_readonly("tool_frame", [](const pick::Robot& r) { return r.tool_frame; }, "The flange frame's name.")
      .def("to_dict", [](const pick::Robot& r) { return to_python(io::robot_to_json(r)); }, "The robot block (JSON).")
      .def_static("from_dict", [](const py::object& d) { return read_as(d, "<dict>", [](const io::Json& j) { return io::robot_from_json(j); }); },
                  py::arg("d"), "A robot block as a dict, checked as a --robot file.")
      .def_static("load", &io::load_robot, py::arg("path"), "A robot block file (errors name it).")
      .def(
          "table_grasp",
          [](const pick::Robot& r, const py::object& pose) {
            const pick::Pose3 p =
                py::isinstance<pick::Step>(pose)
                    ? [&] {
                        const pick::Step s = pose.cast<pick::Step>();
                        if (!s.robot) throw InputError("grasp_pose", {}, "the step has no robot-frame poses");
                        return s.robot->grasp_pose;
                      }()
                    : read_as(pose, "grasp_pose", [](const io::Json& j) { return io::pose_stamped_from_json(j, {}); });
            return grasp_tuple(pick::from_robot_frame(p, r));
          },
          py::arg("grasp_pose"),
          "(x, y, theta) in the table frame (m, m, rad, theta in [0, pi)) of a grasp_pose: a\n"
          "PoseStamped dict of the flange in the base frame, or a Step (its grasp_pose).")
      .def("__repr__", [](const pick::Robot& r) { return "<mog.Robot " + r.base_frame + ">"; });

  // the robot-frame fields of a step, by their JSON name: None without a robot.
  static constexpr const char* kRobotFields[][2] = {
      {"id", "\"attempt N\": moveit_msgs/Grasp's id."},
      {"grasp_pose", "Where the jaws close: the flange's PoseStamped in the base frame (m, quaternion x y z w)."},
      {"pre_grasp_approach", "GripperTranslation: the straight descent onto the grasp, along the tool's z."},
      {"post_grasp_retreat", "GripperTranslation: the straight rise after closing, along the table's up."},
      {"pre_grasp_posture", "{'width' (m) between the plates before closing, 'effort' (N)}."},
      {"grasp_posture", "{'width': 0 (m), 'effort' (N per plate)}: close until the force stops the jaws."},
      {"max_contact_force", "The gripper's force per plate (N)."},
      {"allowed_touch_objects", "The group's ids."},
      {"pre_grasp_pose", "The flange above the grasp by the approach distance (PoseStamped)."},
      {"post_grasp_retreat_pose", "The flange above the grasp by the lift height (PoseStamped)."},
      {"drop_pose", "The flange over the bin, at the neutral yaw (PoseStamped)."},
      {"tcp_grasp_pose", "The TCP at grasp_pose (PoseStamped)."},
      {"wrist_yaw", "The tool x axis' yaw in the base frame (rad)."},
      {"robot_grasp", "[x, y, theta] in the table frame as the wrist turns (theta or theta + pi)."},
  };
  py::class_<pick::Step> step_class(m, "Step",
                              "One step of the picking system: the grasp of one attempt, planned on an observation. Its\n"
                              "attributes are the fields of `mog next`'s step JSON; with a robot, the robot-frame ones\n"
                              "are named after moveit_msgs/Grasp (docs/robot.md), else they are None.");
  step_class.def_property_readonly("attempt", [](const pick::Step& s) { return s.attempt; }, "Its number, from 1.")
      .def_property_readonly("group", [](const pick::Step& s) { return s.group; }, "Ids of the group planned for (sorted).")
      .def_property_readonly("grasp", [](const pick::Step& s) { return grasp_tuple(s.grasp); },
                             "(x, y, theta) in the table frame (m, m, rad), as planned.")
      .def_property_readonly("planning_time_s", [](const pick::Step& s) { return s.planning_time_s; },
                             "Planning of every group tried for it (s).")
      .def_property_readonly("groups_planned", [](const pick::Step& s) { return s.groups_planned; }, "Groups tried for it.")
      .def_property_readonly("simulations", [](const pick::Step& s) { return s.simulations; }, "Planner simulations.")
      .def_property_readonly("objects_seen", [](const pick::Step& s) { return s.objects_seen; },
                             "Objects in the observation it was planned on.")
      .def_property_readonly("push", [](const pick::Step& s) { return maybe(io::step_to_json(s), "push"); },
                             "mode 'multi+push': a push to make instead of a grasp, {'start': [x, y], 'direction': rad,\n"
                             "'length': m} in the table frame (docs/picking.md); else None. group is what it gathers.")
      .def_property_readonly("pushed", [](const pick::Step& s) { return s.push ? py::cast(s.pushed) : py::none(); },
                             "The id of the object a push pushes; None for a grasp.")
      .def_property_readonly("robot_push",
                             [](const pick::Step& s) -> py::object {
                               if (!s.robot_push) return py::none();
                               io::Json j = io::Json::object();
                               io::write_robot_push(j, *s.robot_push);
                               return to_python(j);
                             },
                             "With a robot, a push's poses in its base frame: pre_push_pose, push_start_pose,\n"
                             "push_end_pose, post_push_retreat_pose (PoseStamped dicts), pre_push_approach,\n"
                             "push_move, post_push_retreat, push_posture, wrist_yaw (docs/robot.md); else None.");
  for (const auto& [name, doc] : kRobotFields) {
    const std::string key = name;
    step_class.def_property_readonly(name, [key](const pick::Step& s) { return maybe(io::step_to_json(s), key.c_str()); }, doc);
  }
  step_class.def("to_dict", [](const pick::Step& s) { return to_python(io::step_to_json(s)); }, "`mog next`'s step JSON.")
      .def_static("from_dict", &step_of, py::arg("d"), "A step from its dict (to_dict(), or `mog next`'s \"step\").")
      .def("__repr__", [](const pick::Step& s) { return "<mog.Step " + std::to_string(s.attempt) + ">"; });

  py::class_<pick::Picker>(
      m, "Picker",
      "The picking system one step at a time (Alg. 1), for your own camera and robot: next(scene)\n"
      "gives the grasp to execute (a Step) or None; report(step, outcome) says what it did (optional:\n"
      "the next observation also tells); its state round-trips through JSON (state(), from_state).")
      .def(py::init([](const std::string& mode, const py::object& seed, const py::object& pose_noise, double motion_time,
                       std::int64_t max_attempts, double time_limit, std::int64_t threads, std::int64_t positions,
                       std::int64_t orientations, const std::string& scheme, const std::string& criterion,
                       const std::string& ranking, const py::object& pose_sigma, const py::object& robot,
                       const py::object& friction_model, bool object_orientations) {
             pick::PickingOptions o = picking_options_arg(mode, seed, pose_noise, motion_time, max_attempts, time_limit, threads,
                                                          positions, orientations, scheme, criterion, ranking, pose_sigma,
                                                          friction_model, object_orientations);
             if (!robot.is_none()) o.robot = robot.cast<pick::Robot>();
             return pick::Picker(o);
           }),
           py::arg("mode") = "multi", py::kw_only(), py::arg("seed") = 0, py::arg("pose_noise") = py::make_tuple(0.0, 0.0),
           py::arg("motion_time") = pick::PickingOptions{}.motion_time_s,
           py::arg("max_attempts") = pick::PickingOptions{}.max_attempts, py::arg("time_limit") = 0.0, py::arg("threads") = 1,
           py::arg("positions") = 70, py::arg("orientations") = 7, py::arg("scheme") = "grid", py::arg("criterion") = "lift",
           py::arg("ranking") = "predicted", py::arg("pose_sigma") = py::none(), py::arg("robot") = py::none(),
           py::arg("friction_model") = py::none(), py::arg("object_orientations") = false,
           "The options of mog.pick: mode 'multi', 'single' or 'multi+push', seed, pose_noise (sxy, stheta): the\n"
           "camera's error (m, rad), which decides when the table changed; robot: a mog.Robot for\n"
           "robot-frame steps. Fixed for the run (and kept in its state).")
      .def(
          "next",
          [](pick::Picker& p, const py::object& seen) -> std::optional<pick::Step> {
            const model::Scene scene = scene_of(seen, "scene", p.options().camera.resolve);
            const py::gil_scoped_release release;
            return p.next(scene);
          },
          py::arg("scene"),
          "The next step on this observation (a mog.Scene or a scene dict, table frame), or None\n"
          "when there is none (stop says why). A step not reported is settled first by what the\n"
          "observation shows: the objects gone were picked; none gone, it failed.")
      .def(
          "report",
          [](pick::Picker& p, const py::object& step, const py::object& outcome) {
            if (const std::optional<pick::StepReport> r = report_of(outcome, "outcome")) p.report(step_of(step), *r);
          },
          py::arg("step"), py::arg("outcome"),
          "What the waiting step did: True / False, 'picked' / 'failed', the ids that reached the bin,\n"
          "an execution's dict (SimulatedCell.execute), or None (the next observation tells).")
      .def_property_readonly("pending", &pick::Picker::pending, "The step waiting for its outcome, or None.")
      .def_property_readonly("stop",
                             [](const pick::Picker& p) -> py::object {
                               if (!p.state().stopped) return py::none();
                               return stop_dict(p.result());
                             },
                             "{'reason', 'detail'} when the last next() gave no step; else None.")
      .def_property_readonly("metrics", [](const pick::Picker& p) { return to_python(io::metrics_to_json(p.metrics())); },
                             "The paper's metrics of the attempts settled so far (as `mog pick`'s).")
      .def_property_readonly("attempts_log",
                             [](const pick::Picker& p) {
                               py::list l;
                               for (const pick::AttemptRecord& a : p.attempts()) l.append(to_python(io::attempt_to_json(a)));
                               return l;
                             },
                             "The attempts settled so far, as entries of `mog pick`'s attempts_log.")
      .def(
          "result",
          [](const pick::Picker& p) {
            auto r = std::make_shared<Picking>();
            r->result = p.result();
            r->options = p.options();
            r->layout = physics::CellLayout{};
            return r;
          },
          "The run so far as a mog.Picking (its metrics, attempts, stop).")
      .def("state", [](const pick::Picker& p) { return to_python(io::picker_state_to_json(p.state())); },
           "Everything the picker knows, as JSON (dict): what `mog next --state` keeps.")
      .def("to_json", [](const pick::Picker& p) { return io::to_pretty_json(io::picker_state_to_json(p.state())); },
           "state() as text.")
      .def_static(
          "from_state",
          [](const py::object& state) {
            const io::Json j = py::isinstance<py::str>(state) ? io::parse_json(state.cast<std::string>(), "state")
                                                              : read_as(state, "state", [](const io::Json& d) { return d; });
            try {
              return pick::Picker::from_state(io::picker_state_from_json(j));
            } catch (const InputError& e) {
              throw e.source().empty() ? e.with_source("state") : e;
            }
          },
          py::arg("state"), "The picker of a state() dict or to_json() text (or a `mog next` state file's text).")
      .def("__repr__", [](const pick::Picker& p) {
        return "<mog.Picker " + std::string(pick::to_string(p.options().mode)) + ": " + std::to_string(p.attempts().size()) +
               " attempts>";
      });

  py::class_<SimulatedCellHolder>(
      m, "SimulatedCell",
      "The simulated picking cell behind its camera, as a cell for mog.pick(cell=...) and a stand-in\n"
      "for a robot: observe() gives the camera's Scene, execute(step) runs a Step (with a robot, what\n"
      "the robot is sent: its grasp_pose mapped back, its retreat, its drop pose) and gives the\n"
      "execution's dict.")
      .def(py::init([](const SceneArg& scene, const py::object& seed, const py::object& pose_noise, const py::object& robot,
                       double object_friction, double table_friction, double jaw_friction, double arm_speed) {
             const pick::PickingOptions o = picking_options_arg("multi", seed, pose_noise, pick::PickingOptions{}.motion_time_s,
                                                                static_cast<std::int64_t>(pick::PickingOptions{}.max_attempts), 0.0, 1, 70, 7, "grid", "lift",
                                                                "predicted", py::none(), py::none());
             pick::PickingOptions with_robot = o;
             if (!robot.is_none()) with_robot.robot = robot.cast<pick::Robot>();
             const physics::CellOptions c = cell_options_arg(object_friction, table_friction, jaw_friction, arm_speed);
             const model::Scene table = scene ? *scene
                                              : io::parse_scene(io::default_table_text(), "<default table>", io::builtin_library());
             SimulatedCellHolder h;
             try {
               h.plant = physics::make_mujoco_cell(table, c);
             } catch (const std::invalid_argument& e) {
               throw InputError("SimulatedCell", {}, e.what());
             }
             h.cell = std::make_unique<pick::SimulatedCell>(*h.plant, with_robot);
             return h;
           }),
           py::arg("scene") = py::none(), py::kw_only(), py::arg("seed") = 0, py::arg("pose_noise") = py::make_tuple(0.0, 0.0),
           py::arg("robot") = py::none(), py::arg("plant_object_friction") = 0.3, py::arg("plant_table_friction") = 0.3,
           py::arg("plant_jaw_friction") = 0.8, py::arg("arm_speed") = 0.5,
           "The cell holding `scene` (None: the built-in 33-object table); its camera's error\n"
           "pose_noise (sxy, stheta) is drawn from `seed`, as mog.pick's; robot: the mog.Robot whose\n"
           "steps it executes.")
      .def("observe", [](SimulatedCellHolder& h) { return std::make_shared<model::Scene>(h.cell->observe().scene); },
           "The camera's observation of the table now (a Scene).")
      .def(
          "execute",
          [](SimulatedCellHolder& h, const py::object& step) {
            const pick::Step s = step_of(step);
            physics::Execution e;
            {
              const py::gil_scoped_release release;
              e = h.cell->execute(s)->execution;
            }
            return to_python(io::execution_to_json(e));
          },
          py::arg("step"), "Executes a Step (or its dict); what it did, as Execution.to_dict().")
      .def_property_readonly("table", [](const SimulatedCellHolder& h) { return std::make_shared<model::Scene>(h.plant->table()); },
                             "The true table now.");
}

}  // namespace mog::python
