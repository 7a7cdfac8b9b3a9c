#pragma once
// What the binding files share: the Python <-> JSON conversion, argument checking with
// the CLI's messages, and the result types held by Python objects. The logic stays in
// the C++ library; these files only translate.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "mog/grasp/candidates.hpp"
#include "mog/grasp/ranking.hpp"
#include "mog/io/json_read.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"
#include "mog/physics/picking_cell.hpp"
#include "mog/model/input_error.hpp"
#include "mog/pick/picking.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::python {

namespace py = pybind11;

/// Scenes are immutable once made, so Python objects and results share them.
using ScenePtr = std::shared_ptr<const model::Scene>;

/// A Python value (dict, list, tuple, str, int, float, bool, None, numpy arrays and
/// scalars) as JSON. Throws InputError naming `source`, the JSON path and the value for
/// anything JSON cannot hold (a NaN, a non-string key, another type, nesting deeper than
/// io::kMaxJsonDepth). `path` is the value's JSON path in messages ("" for a document).
io::Json to_json(py::handle value, const std::string& source, const std::string& path = {});

/// JSON as plain Python values: dict (in field order), list, str, int, float, bool, None.
py::object to_python(const io::Json& value);

/// `group=`: None (every object), "a,b" (as the CLI's --group) or a sequence of ids.
/// Errors name "group" where the CLI names "--group".
std::vector<std::size_t> group_arg(const model::Scene& scene, const py::object& group);

/// `grasp=`: (x, y, theta) in m, m, rad, checked as the CLI checks --grasp.
grasp::Grasp grasp_arg(const py::handle& grasp);

/// A sequence of `names.size()` numbers, e.g. `pose=` (x, y, theta) in `units` "metres,
/// metres, radians"; with `finite`, NaN and infinities are refused too. Errors name `arg`.
std::vector<double> numbers_arg(const py::handle& value, const char* arg, const std::vector<std::string>& names,
                                const std::string& units, bool finite);

/// `criterion=`: "lift", "gap" or "lift-frictionless".
physics::SuccessCriterion criterion_arg(const std::string& criterion);

/// `seed=`: a non-negative integer below 2^64.
std::uint64_t seed_arg(const py::handle& seed);

/// Candidate options from the keyword arguments, checked.
grasp::CandidateOptions candidate_options_arg(std::int64_t positions, std::int64_t orientations,
                                              const std::string& scheme, const py::handle& seed, bool object_orientations = false);

/// `ranking=`: "predicted" (mog's default) or "area" (the paper's).
grasp::Ranking ranking_arg(const std::string& ranking);

/// `pose_sigma=`: None, or (sxy, stheta) in m and rad, checked as the CLI's --pose-sigma.
std::optional<model::PoseSigma> pose_sigma_arg(const py::object& sigma);

/// How Scene.load, from_json and from_dict read a scene: as a camera's observation
/// (overlaps up to `overlap_tolerance` m, default from `pose_sigma` or the built-in one,
/// separated) unless `strict`.
struct ObservationArgs {
  std::optional<double> overlap_tolerance;
  bool strict = false;
  py::object pose_sigma = py::none();
};

/// The scene an observation resolves to; each object moved apart is reported with a
/// Python UserWarning, as the CLI notes it on stderr.
model::Scene observed_scene(const io::Json& doc, const std::string& source, const model::ObjectLibrary& library,
                            const ObservationArgs& args);

/// (x, y, theta) as a Python tuple.
py::tuple grasp_tuple(const grasp::Grasp& g);

/// Ids of scene objects by index, as a list.
py::list ids(const model::Scene& scene, const std::vector<std::size_t>& indices);

/// One simulated grasp: the scene, what was simulated, what came of it.
struct Simulation {
  ScenePtr scene;
  grasp::Grasp grasp;
  std::vector<std::size_t> group;
  physics::SimulationResult result;
};

/// The conditions at one grasp, and its simulation when asked for.
struct Check {
  ScenePtr scene;
  grasp::Grasp grasp;
  std::vector<std::size_t> group;
  grasp::ConditionResult conditions;
  std::vector<double> areas;           ///< A_i, group order (m^2)
  std::vector<std::size_t> colliding;  ///< scene indices
  double h_fmin = 0.0;
  std::optional<Simulation> simulation;
  /// The scene-wide pose sigma given (objects' own sigmas override it).
  std::optional<model::PoseSigma> pose_sigma;
  /// When some pose is uncertain: the landing risk at the grasp.
  std::optional<double> landing_risk;
};

/// Generated candidates in the CLI's order (ranked collision-free ones, then colliding
/// ones), with flat arrays for numpy views.
struct Candidates {
  ScenePtr scene;
  std::unique_ptr<grasp::GraspEvaluator> evaluator;  // refers to *scene
  grasp::CandidateSet set;
  grasp::CandidateOptions options;
  double time_s = 0.0;
  std::string ranking;  ///< as given to mog.candidates
  std::vector<const grasp::Candidate*> order;
  std::vector<double> grasps;      ///< N x 3
  std::vector<double> total_area;  ///< N
  std::vector<double> h0;          ///< N
  std::vector<double> areas;       ///< N x group size
};

/// A plan and the criterion its simulations used.
struct Plan {
  ScenePtr scene;
  plan::PlanResult result;
  physics::SuccessCriterion criterion = physics::SuccessCriterion::lift;
  std::string ranking;  ///< of a ranking method, as given to mog.plan; empty otherwise
};

/// A picking run: what happened, the options it ran with (for to_dict) and the cell's layout
/// (for the replay page). Shared by the Python objects of its attempts.
struct Picking {
  pick::PickingResult result;
  pick::PickingOptions options;
  physics::CellLayout layout;
};
using PickingPtr = std::shared_ptr<const Picking>;

/// The picking options of mog.pick's and mog.Picker's keywords, checked as `mog pick`
/// checks its flags (errors name the keywords).
pick::PickingOptions picking_options_arg(const std::string& mode, const py::object& seed, const py::object& pose_noise,
                                         double motion_time, std::int64_t max_attempts, double time_limit, std::int64_t threads,
                                         std::int64_t positions, std::int64_t orientations, const std::string& scheme,
                                         const std::string& criterion, const std::string& ranking, const py::object& pose_sigma,
                                         const py::object& friction_model, bool object_orientations = false);

/// The simulated cell's options of the keywords plant_*_friction and arm_speed (m/s),
/// checked as `mog pick` checks its flags.
physics::CellOptions cell_options_arg(double object_friction, double table_friction, double jaw_friction, double arm_speed);

/// mog.pick(cell=...): the picking loop (pick::run_picking) on a Python object's observe()
/// and execute(step). Called with the GIL held; releases it while planning.
pick::PickingResult run_on_cell(const py::object& cell, const pick::PickingOptions& options);

/// Raises `e` as mog.InputError in Python (py::error_already_set), so that it passes
/// through C++ code that would take an InputError for its own.
[[noreturn]] void raise_input_error(const InputError& e);

void bind_errors(py::module_& m);
void bind_scene(py::module_& m);
void bind_results(py::module_& m);
void bind_perception(py::module_& m);
void bind_planning(py::module_& m);
void bind_picking(py::module_& m);
void bind_camera(py::module_& m);
void bind_robot(py::module_& m);

}  // namespace mog::python
