// The picking system: pick (Alg. 1 or the single-object baseline in the simulated cell,
// as `mog pick`) and its results Picking, Attempt, Execution. Arguments are checked with
// the GIL held; the run goes without it.

#include <cmath>
#include <span>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/pick_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/io/camera_json.hpp"
#include "mog/model/camera.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/pick/simulated_cell.hpp"

namespace mog::python {

namespace {

// one attempt of a run, and what the cell did in it.
struct AttemptRef {
  PickingPtr run;
  std::size_t position = 0;  // in run->result.attempts
  [[nodiscard]] const pick::AttemptRecord& get() const { return run->result.attempts[position]; }
};
struct ExecutionRef {
  PickingPtr run;
  std::size_t position = 0;
  [[nodiscard]] const physics::Execution& get() const { return run->result.attempts[position].execution; }
};

std::optional<model::Scene> maybe_scene(const std::optional<model::Scene>& s) { return s; }

// a number argument within the range of the CLI's flag.
double ranged(const char* name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throw InputError(name, {}, "must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " +
                                   format_number(value));
  }
  return value;
}

std::size_t ranged_count(const char* name, std::int64_t value, std::int64_t lo, std::int64_t hi) {
  if (value < lo || value > hi) {
    throw InputError(name, {}, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(value));
  }
  return static_cast<std::size_t>(value);
}

model::PoseSigma pose_noise_arg(const py::handle& noise) {
  const std::vector<double> v = numbers_arg(noise, "pose_noise", {"sigma_xy", "sigma_theta"}, "metres, radians", false);
  const model::PoseSigma sigma{v[0], v[1]};
  model::validate_pose_sigma(sigma, "pose_noise");
  return sigma;
}

// the keyword friction_model: None (the mode's), "frictionless" or "frictional".
std::optional<physics::FrictionModel> friction_model_arg(const py::object& model) {
  if (model.is_none()) return std::nullopt;
  const std::string name = py::str(model).cast<std::string>();
  const std::optional<physics::FrictionModel> m = physics::parse_friction_model(name);
  if (!m) {
    throw InputError("friction_model", {},
                     "unknown friction model \"" + name + "\" (known: " + physics::friction_model_names() + ")");
  }
  return m;
}

}  // namespace

pick::PickingOptions picking_options_arg(const std::string& mode, const py::object& seed, const py::object& pose_noise,
                                         double motion_time, std::int64_t max_attempts, double time_limit, std::int64_t threads,
                                         std::int64_t positions, std::int64_t orientations, const std::string& scheme,
                                         const std::string& criterion, const std::string& ranking, const py::object& pose_sigma,
                                         const py::object& friction_model, bool object_orientations) {
  pick::PickingOptions o;
  const auto parsed = pick::parse_pick_mode(mode);
  if (!parsed) throw InputError("mode", {}, "unknown mode \"" + mode + "\" (known: " + pick::pick_mode_names() + ")");
  o.mode = *parsed;
  o.planner.candidates = candidate_options_arg(positions, orientations, scheme, seed, object_orientations);
  o.planner.seed = o.planner.candidates.seed;
  o.planner.threads = ranged_count("threads", threads, 1, 256);
  o.planner.ranking = ranking_arg(ranking);
  o.planner.pose_sigma = pose_sigma_arg(pose_sigma);
  o.planner_physics.criterion = criterion_arg(criterion);
  o.seed = o.planner.candidates.seed;
  o.camera.noise = pose_noise_arg(pose_noise);
  o.camera.resolve = pick::camera_observation_options(o.camera.noise);
  o.motion_time_s = ranged("motion_time", motion_time, 0.0, 3600.0);
  o.max_attempts = ranged_count("max_attempts", max_attempts, 1, 100000);
  o.time_limit_s = ranged("time_limit", time_limit, 0.0, 1e7);
  o.friction_model = friction_model_arg(friction_model);
  if (criterion != "lift") {
    pick::check_criterion_given(o, std::span<const pick::PickMode>(&o.mode, 1), "criterion", "friction_model=\"frictionless\"");
  }
  return o;
}

physics::CellOptions cell_options_arg(double object_friction, double table_friction, double jaw_friction, double arm_speed) {
  physics::CellOptions c = physics::default_cell_options();
  c.physics.object_friction = ranged("plant_object_friction", object_friction, 0.0, 5.0);
  c.physics.object_lift_friction = c.physics.object_friction;
  c.physics.table_friction = ranged("plant_table_friction", table_friction, 0.0, 5.0);
  c.physics.jaw_friction = ranged("plant_jaw_friction", jaw_friction, 0.0, 5.0);
  c.arm_speed_mps = ranged("arm_speed", arm_speed, 0.01, 5.0);
  return c;
}

void bind_picking(py::module_& m) {
  py::class_<ExecutionRef>(m, "Execution", "What the picking cell did with one grasp: the 'execution' of an attempt.")
      .def_property_readonly("outcome", [](const ExecutionRef& e) { return std::string(physics::to_string(e.get().outcome)); },
                             "'picked' (something reached the bin), 'missed', 'jaws_landed' (the open jaws came\n"
                             "down on an object: nothing moved) or 'inconclusive' (the simulation broke).")
      .def_property_readonly("failure", [](const ExecutionRef& e) { return std::string(physics::to_string(e.get().failure.kind)); },
                             "Why nothing was picked, as a kind: 'jaws_land', 'nothing_lifted', 'dropped', ...; 'none' otherwise.")
      .def_property_readonly("reason", [](const ExecutionRef& e) { return e.get().reason; }, "Why nothing was picked, in words; '' otherwise.")
      .def_property_readonly("picked", [](const ExecutionRef& e) { return e.get().picked; }, "Ids into the bin.")
      .def_property_readonly("dropped", [](const ExecutionRef& e) { return e.get().dropped; },
                             "Ids lifted that fell back onto the table on the way.")
      .def_property_readonly("fell_off", [](const ExecutionRef& e) { return e.get().fell_off; }, "Ids that left the table (lost).")
      .def_property_readonly("moved", [](const ExecutionRef& e) { return e.get().moved; },
                             "Ids still on the table that moved by more than 1 mm or 1 degree.")
      .def_property_readonly("adjusted", [](const ExecutionRef& e) { return e.get().adjusted; },
                             "Ids whose resting pose was separated from another object afterwards.")
      .def_property_readonly("max_adjustment", [](const ExecutionRef& e) { return e.get().max_adjustment_m; },
                             "The largest of those adjustments (m).")
      .def_property_readonly("simulated_objects", [](const ExecutionRef& e) { return e.get().simulated_objects; },
                             "Objects in the cell's physics model for this attempt (those near the grasp).")
      .def_property_readonly("steps", [](const ExecutionRef& e) { return e.get().steps; }, "Physics steps simulated.")
      .def_property_readonly("sim_time_s", [](const ExecutionRef& e) { return e.get().sim_time_s; }, "Simulated time (s).")
      .def_property_readonly("wall_time_s", [](const ExecutionRef& e) { return e.get().timing.wall_s; }, "Wall time (s).")
      .def_property_readonly("frames", [](const ExecutionRef& e) { return e.get().frames; },
                             "The attempt seen from above every 10 ms (indices of the table before it,\n"
                             "Frame.gripper_offset follows the carry) when pick(..., record=True); else [].")
      .def("to_dict", [](const ExecutionRef& e) { return to_python(io::execution_to_json(e.get())); },
           "The 'execution' JSON of an entry of `mog pick`'s attempts_log.")
      .def("__repr__", [](const ExecutionRef& e) {
        return "<mog.Execution " + std::string(physics::to_string(e.get().outcome)) + ">";
      });

  py::class_<AttemptRef>(m, "Attempt", "One attempt of a picking run: a grasp planned on the observed table and executed.")
      .def_property_readonly("attempt", [](const AttemptRef& a) { return a.get().index; }, "Its number, from 1.")
      .def_property_readonly("group", [](const AttemptRef& a) { return a.get().group; },
                             "Ids of the object group the grasp was planned for (sorted).")
      .def_property_readonly("grasp", [](const AttemptRef& a) { return grasp_tuple(a.get().grasp); },
                             "(x, y, theta) in the table frame (m, m, rad).")
      .def_property_readonly("push",
                             [](const AttemptRef& a) {
                               return a.get().push ? to_python(io::push_to_json(*a.get().push)) : py::object(py::none());
                             },
                             "mode 'multi+push': the push made instead of a grasp ({'start', 'direction', 'length'},\n"
                             "table frame); else None.")
      .def_property_readonly("pushed", [](const AttemptRef& a) { return a.get().push ? py::cast(a.get().pushed) : py::none(); },
                             "The id of the object pushed; None for a grasp.")
      .def_property_readonly("objects_picked", [](const AttemptRef& a) { return a.get().execution.picked.size(); },
                             "How many objects reached the bin.")
      .def_property_readonly("picked", [](const AttemptRef& a) { return a.get().execution.picked; }, "Their ids.")
      .def_property_readonly("outcome", [](const AttemptRef& a) { return std::string(physics::to_string(a.get().execution.outcome)); },
                             "'picked', 'missed', 'jaws_landed' or 'inconclusive'.")
      .def_property_readonly("failure", [](const AttemptRef& a) { return std::string(physics::to_string(a.get().execution.failure.kind)); },
                             "Why nothing was picked, as a kind: 'jaws_land', 'nothing_lifted', 'dropped', ...; 'none' otherwise.")
      .def_property_readonly("reason", [](const AttemptRef& a) { return a.get().execution.reason; }, "Why nothing was picked, in words; '' otherwise.")
      .def_property_readonly("planning_time_s", [](const AttemptRef& a) { return a.get().planning_time_s; },
                             "Planning of every group tried in this attempt (s).")
      .def_property_readonly("landing_risk", [](const AttemptRef& a) { return a.get().landing_risk; },
                             "With pose_sigma: the planner's probability that the grasp's open jaws land on an\n"
                             "object; else None.")
      .def_property_readonly("landing_limit_lifted", [](const AttemptRef& a) { return a.get().landing_limit_lifted; },
                             "Whether no group had a grasp within the landing limit, so the grasp is that of the\n"
                             "group closest to free space, planned without it.")
      .def_property_readonly("motion_time_s", [](const AttemptRef& a) { return a.get().motion_time_s; },
                             "The arm's motion time counted for it (s).")
      .def_property_readonly("groups_planned", [](const AttemptRef& a) { return a.get().groups_planned; },
                             "Groups (or objects) the planner tried in this attempt.")
      .def_property_readonly("simulations", [](const AttemptRef& a) { return a.get().simulations; },
                             "Planner simulations over those.")
      .def_property_readonly("objects_before", [](const AttemptRef& a) { return a.get().objects_before; },
                             "Objects on the table when it was planned.")
      .def_property_readonly("objects_after", [](const AttemptRef& a) { return a.get().objects_after; }, "Objects on the table after it.")
      .def_property_readonly("observation_adjustment", [](const AttemptRef& a) { return a.get().observation_adjustment_m; },
                             "Largest pose change resolving the camera's overlapping observation (m).")
      .def_property_readonly("execution", [](const AttemptRef& a) { return ExecutionRef{a.run, a.position}; },
                             "What the cell did: an Execution.")
      .def_property_readonly("table", [](const AttemptRef& a) { return maybe_scene(a.get().table); },
                             "The true table before the attempt (a Scene) with record=True; else None.")
      .def_property_readonly("observed", [](const AttemptRef& a) { return maybe_scene(a.get().observed); },
                             "The camera's observation the grasp was planned on with record=True; else None.")
      .def("to_dict", [](const AttemptRef& a) { return to_python(io::attempt_to_json(a.get())); },
           "An entry of `mog pick`'s attempts_log.")
      .def("__repr__", [](const AttemptRef& a) {
        return "<mog.Attempt " + std::to_string(a.get().index) + " " + std::string(physics::to_string(a.get().execution.outcome)) + ">";
      });

  // the run's metrics, by the name of their JSON field.
  const auto metric = [](const char* key) {
    return [key](const Picking& p) { return to_python(io::metrics_to_json(pick::compute_metrics(p.result))[key]); };
  };
  py::class_<Picking, std::shared_ptr<Picking>>(
      m, "Picking",
      "A picking run (`mog pick`): the paper's metrics, the attempts, why it stopped. The attributes\n"
      "are the fields of the CLI's JSON; attempts_log lists the attempts as Attempt objects.")
      .def_property_readonly("mode", [](const Picking& p) { return std::string(pick::to_string(p.result.mode)); }, "'multi', 'single' or 'multi+push'.")
      .def_property_readonly("attempts", metric("attempts"), "How many grasps were attempted (pushes apart).")
      .def_property_readonly("pushes", metric("pushes"), "How many pushes were made (mode 'multi+push').")
      .def_property_readonly("push_time_s", metric("push_time_s"), "Planning plus motion time of the pushes (s).")
      .def_property_readonly("successful_attempts", metric("successful_attempts"),
                             "Attempts that moved at least one object into the bin.")
      .def_property_readonly("success_rate_percent", metric("success_rate_percent"), "Successful attempts over attempts (%).")
      .def_property_readonly("objects_total", metric("objects_total"), "Objects on the table at the start.")
      .def_property_readonly("objects_picked", metric("objects_picked"), "Objects in the bin at the end.")
      .def_property_readonly("picked_percent", metric("picked_percent"), "Objects picked over objects at the start (%).")
      .def_property_readonly("pph", metric("pph"), "Picks per hour: objects picked over the attempts' planning and motion time.")
      .def_property_readonly("objects_per_successful_attempt", metric("objects_per_successful_attempt"),
                             "Objects picked over successful attempts.")
      .def_property_readonly("attempt_time_s", metric("attempt_time_s"), "Planning plus motion time of the attempts (s).")
      .def_property_readonly("planning_time_s", metric("planning_time_s"),
                             "{'mean', 'max', 'total'}: planning time per attempt and in all (s).")
      .def_property_readonly("objects_left", [](const Picking& p) { return p.result.objects_left; }, "Ids still on the table.")
      .def_property_readonly("fell_off", [](const Picking& p) { return p.result.fell_off; }, "Ids lost off the table.")
      .def_property_readonly("stop",
                             [](const Picking& p) {
                               py::dict d;
                               d["reason"] = std::string(pick::to_string(p.result.stop));
                               d["detail"] = p.result.stop_detail;
                               return d;
                             },
                             "{'reason', 'detail'}: 'table_clear', 'no_grasp', 'attempt_limit', 'time_limit' or\n"
                             "'observation', and in words with the objects left.")
      .def_property_readonly("final_planning_time_s", [](const Picking& p) { return p.result.final_planning_time_s; },
                             "Planning after the last attempt that found nothing to grasp (s).")
      .def_property_readonly("wall_time_s", [](const Picking& p) { return p.result.wall_time_s; }, "Wall time of the run (s).")
      .def_property_readonly("attempts_log",
                             [](const std::shared_ptr<Picking>& p) {
                               py::list list;
                               for (std::size_t i = 0; i < p->result.attempts.size(); ++i) list.append(AttemptRef{p, i});
                               return list;
                             },
                             "Every attempt as an Attempt, in order.")
      .def_property_readonly("options", [](const Picking& p) { return to_python(io::picking_options_to_json(p.options)); },
                             "The options of the run, as `mog pick` prints them.")
      .def_property_readonly("picked", [](const Picking& p) { return p.result.picked; }, "Ids in the order they reached the bin.")
      .def_property_readonly("final_table", [](const Picking& p) { return maybe_scene(p.result.final_table); },
                             "The table at the end (a Scene) with record=True; else None.")
      .def("to_dict",
           [](const Picking& p) {
             io::Json j = io::picking_to_json(p.result);
             j["options"] = io::picking_options_to_json(p.options);
             return to_python(j);
           },
           "The CLI's `mog pick` JSON.")
      .def("__repr__", [](const Picking& p) {
        const pick::PickingMetrics mm = pick::compute_metrics(p.result);
        return "<mog.Picking " + std::string(pick::to_string(p.result.mode)) + ": " + std::to_string(mm.objects_picked) + " of " +
               std::to_string(mm.objects_total) + " picked in " + std::to_string(mm.attempts) + " attempts>";
      });

  m.def(
      "pick",
      [](const std::shared_ptr<model::Scene>& scene_arg, const std::string& mode, const py::object& seed,
         const py::object& pose_noise, double motion_time, std::int64_t max_attempts, double time_limit, std::int64_t threads,
         std::int64_t positions, std::int64_t orientations, const std::string& scheme, const std::string& criterion_name,
         double object_friction, double table_friction, double jaw_friction, double arm_speed, bool record,
         const std::string& ranking, const py::object& pose_sigma, double landing_risk, const py::object& cell, const py::object& robot,
         const std::string& perception, const py::object& camera, const py::object& friction_model, bool object_orientations) {
        // the checks and ranges of `mog pick`'s flags, named by the keywords.
        auto p = std::make_shared<Picking>();
        pick::PickingOptions& o = p->options;
        o = picking_options_arg(mode, seed, pose_noise, motion_time, max_attempts, time_limit, threads, positions, orientations,
                                scheme, criterion_name, ranking, pose_sigma, friction_model, object_orientations);
        o.planner.max_landing_risk = ranged("landing_risk", landing_risk, 0.0, 1.0);
        const std::optional<pick::CameraKind> kind = pick::parse_camera_kind(perception);
        if (!kind) throw InputError("perception", {}, "must be \"pose-noise\" or \"rgbd\", got \"" + perception + "\"");
        o.camera.kind = *kind;
        if (*kind == pick::CameraKind::rgbd) {
          if (!o.camera.noise.exact()) throw InputError("pose_noise", {}, "is the other camera model: not with perception=\"rgbd\"");
          if (py::isinstance<model::CameraModel>(camera)) {
            o.camera.rgbd.camera = camera.cast<model::CameraModel>();
          } else if (!camera.is_none()) {
            o.camera.rgbd.camera = io::camera_from_json(to_json(camera, "camera"), "camera");
          }
        } else if (!camera.is_none()) {
          throw InputError("camera", {}, "is the RGB-D camera's: give it with perception=\"rgbd\"");
        }
        if (!robot.is_none()) o.robot = robot.cast<pick::Robot>();
        const physics::CellOptions cell_options = cell_options_arg(object_friction, table_friction, jaw_friction, arm_speed);
        p->layout = cell_options.layout;
        if (!cell.is_none()) {
          // a user's camera and arm: the simulated cell's settings are not theirs.
          if (scene_arg) throw InputError("scene", {}, "cannot be combined with cell= (the cell holds the table)");
          if (record) throw InputError("record", {}, "needs the simulated cell's true table: not with cell=");
          const physics::CellOptions defaults = physics::default_cell_options();
          if (cell_options.physics.object_friction != defaults.physics.object_friction ||
              cell_options.physics.table_friction != defaults.physics.table_friction ||
              cell_options.physics.jaw_friction != defaults.physics.jaw_friction ||
              cell_options.arm_speed_mps != defaults.arm_speed_mps) {
            throw InputError("cell", {}, "plant_*_friction and arm_speed set the simulated cell: give them to mog.SimulatedCell");
          }
          p->result = run_on_cell(cell, o);
          return p;
        }
        const ScenePtr table = scene_arg ? ScenePtr(scene_arg)
                                         : std::make_shared<const model::Scene>(io::parse_scene(
                                               io::default_table_text(), "<default table>", io::builtin_library()));
        if (o.robot) pick::validate_drop_over_bin(*o.robot, cell_options.layout, "robot");
        o.record = record;
        {
          py::gil_scoped_release release;
          const std::unique_ptr<physics::PickingCell> plant = physics::make_mujoco_cell(*table, cell_options);
          p->result = pick::run_picking(*plant, o);
        }
        return p;
      },
      py::arg("scene") = py::none(), py::arg("mode") = "multi", py::arg("seed") = 0, py::arg("pose_noise") = py::make_tuple(0.0, 0.0),
      py::arg("motion_time") = pick::PickingOptions{}.motion_time_s,
      py::arg("max_attempts") = pick::PickingOptions{}.max_attempts, py::arg("time_limit") = 0.0, py::arg("threads") = 1,
      py::arg("positions") = 70, py::arg("orientations") = 7, py::arg("scheme") = "grid", py::arg("criterion") = "lift",
      py::arg("plant_object_friction") = 0.3, py::arg("plant_table_friction") = 0.3, py::arg("plant_jaw_friction") = 0.8,
      py::arg("arm_speed") = 0.5, py::arg("record") = false, py::arg("ranking") = "predicted",
      py::arg("pose_sigma") = py::none(), py::arg("landing_risk") = plan::kDefaultMaxLandingRisk, py::arg("cell") = py::none(), py::arg("robot") = py::none(),
      py::arg("perception") = "pose-noise", py::arg("camera") = py::none(), py::arg("friction_model") = py::none(),
      py::arg("object_orientations") = false,
      "Clears the table `scene` (None: the built-in 33-object paper table) in the simulated picking\n"
      "cell, as `mog pick`: mode 'multi' (the paper's picking system, Alg. 1: the largest object\n"
      "groups first), 'single' (the baseline) or 'multi+push' (multi with a cluster's sub-groups and\n"
      "pushes that gather it, docs/picking.md). seed: the camera's noise, the baseline's draws and\n"
      "the planner; pose_noise: (sigma_xy, sigma_theta) of the camera (m, rad); motion_time: the arm's\n"
      "time per attempt for PPH (s); max_attempts, time_limit (s, 0: none); threads: planner\n"
      "simulations at once (the run does not change); positions, orientations, scheme, criterion: the\n"
      "planner's; object_orientations: also close along each object's narrowest direction and the\n"
      "group's line (multi+push always does); ranking: the planner's 'predicted' (mog's) or 'area'\n"
      "(the paper's); pose_sigma:\n"
      "(sxy, stheta) told to the planner (m, rad), which then skips grasps whose jaws land on an\n"
      "object with a probability above landing_risk and ranks and verifies on perturbed copies; plant_*_friction, arm_speed (m/s): the cell's. record=True keeps each attempt's\n"
      "table, observation and frames (for replay_html). robot: a mog.Robot; each attempt then\n"
      "also gives its grasp in the robot's base frame, and the cell executes that. cell: your own\n"
      "camera and arm instead of the simulated cell, an object with observe() -> Scene (or a scene\n"
      "dict) and execute(step: Step) -> outcome (True/False, 'picked'/'failed', a list of the ids\n"
      "that reached the bin, a dict like Execution.to_dict(), or None: the next observation\n"
      "tells); the same loop and metrics run on it. perception: 'pose-noise' (the true poses plus\n"
      "pose_noise) or 'rgbd' (each attempt a frame of the true table rendered by the cell's camera,\n"
      "camera a mog.Camera or dict, default 0.85 m overhead, and perceived). The GIL is released\n"
      "while planning.");
}

}  // namespace mog::python
