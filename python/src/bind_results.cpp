// Result types: Frame, Simulation, Check, Candidate, Candidates, Plan. Each has the
// fields of the CLI's JSON as attributes, and to_dict() gives that JSON, made by the same
// io functions the CLI prints with.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/io/timing_json.hpp"

namespace mog::python {

namespace {

// a read-only numpy view of `data` that keeps `owner` alive.
py::array view(const py::object& owner, const std::vector<double>& data, std::vector<py::ssize_t> shape) {
  py::array a(py::dtype::of<double>(), std::move(shape), {}, data.data(), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::dict poses_by_id(const model::Scene& scene, const std::vector<geom::Pose2>& poses) {
  py::dict d;
  for (std::size_t i = 0; i < poses.size() && i < scene.size(); ++i) {
    d[py::str(scene.object(i).id())] = py::make_tuple(poses[i].x, poses[i].y, poses[i].theta);
  }
  return d;
}

py::dict areas_by_id(const model::Scene& scene, std::span<const std::size_t> group, std::span<const double> areas) {
  py::dict d;
  for (std::size_t k = 0; k < group.size(); ++k) d[py::str(scene.object(group[k]).id())] = areas[k];
  return d;
}

/// One candidate of a Candidates set.
struct CandidateRef {
  std::shared_ptr<const Candidates> set;
  std::size_t position = 0;  // in set->order
  [[nodiscard]] const grasp::Candidate& get() const { return *set->order[position]; }
};

}  // namespace

void bind_results(py::module_& m) {
  m.def(
      "timing_keys",
      [] {
        std::vector<std::string> keys;
        for (const std::string_view k : io::timing_keys()) keys.emplace_back(k);
        return keys;
      },
      "The names under which to_dict() (and the CLI's JSON) write measured times and values\n"
      "computed from them (pph adds the measured planning time): two results of the same\n"
      "inputs and seed agree once these are left out, at any depth.");
  py::class_<physics::Frame>(m, "Frame", "The table at one instant of a simulated grasp or of a picking attempt.")
      .def_property_readonly("time_s", [](const physics::Frame& f) { return f.time_s; }, "Since the grasp began (s).")
      .def_property_readonly("phase", [](const physics::Frame& f) { return f.phase; },
                             "'close', 'lift'; in the picking cell also 'carry' and 'settle'.")
      .def_property_readonly("poses",
                             [](const physics::Frame& f) {
                               py::array_t<double> a({static_cast<py::ssize_t>(f.poses.size()), py::ssize_t{3}});
                               auto w = a.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < f.poses.size(); ++i) {
                                 const auto r = static_cast<py::ssize_t>(i);
                                 w(r, 0) = f.poses[i].x;
                                 w(r, 1) = f.poses[i].y;
                                 w(r, 2) = f.poses[i].theta;
                               }
                               return a;
                             },
                             "(N, 3): x, y, theta of every scene object, scene order (m, m, rad).")
      .def_property_readonly("heights",
                             [](const physics::Frame& f) { return py::array_t<double>(static_cast<py::ssize_t>(f.heights_m.size()), f.heights_m.data()); },
                             "(N,): each object's rise above the table (m).")
      .def_property_readonly("left_jaw_travel", [](const physics::Frame& f) { return f.left_jaw_travel_m; },
                             "How far the left jaw has moved in from the open position (m).")
      .def_property_readonly("right_jaw_travel", [](const physics::Frame& f) { return f.right_jaw_travel_m; },
                             "How far the right jaw has moved in (m).")
      .def_property_readonly("lift", [](const physics::Frame& f) { return f.lift_m; }, "Gripper rise (m).")
      .def_property_readonly("gripper_offset",
                             [](const physics::Frame& f) { return py::make_tuple(f.gripper_offset_m.x, f.gripper_offset_m.y); },
                             "(dx, dy): how far the gripper has moved horizontally from the grasp (m): the picking\n"
                             "cell's carry to the bin; (0, 0) in a simulated grasp.")
      .def("__repr__", [](const physics::Frame& f) {
        return "<mog.Frame t=" + std::to_string(f.time_s) + " s " + f.phase + ">";
      });

  py::class_<Simulation>(m, "Simulation",
                         "One simulated grasp (MuJoCo): the verdict and the state it ended in. The\n"
                         "attributes are the fields of the CLI's 'simulation' JSON.")
      .def_property_readonly("verdict", [](const Simulation& s) { return std::string(physics::to_string(s.result.verdict)); },
                             "'success', 'failure' or 'inconclusive' (the simulation itself went wrong).")
      .def_property_readonly("success", [](const Simulation& s) { return s.result.verdict == physics::Verdict::success; }, "verdict == 'success'.")
      .def_property_readonly("criterion", [](const Simulation& s) { return std::string(physics::to_string(s.result.criterion)); }, "What success means: 'lift', 'gap', 'lift-frictionless' or 'lift-frictional'.")
      .def_property_readonly("failure", [](const Simulation& s) { return std::string(physics::to_string(s.result.failure.kind)); },
                             "Why it failed or was inconclusive, as a kind: 'escaped', 'not_in_line', 'not_lifted',\n"
                             "'jaws_land', ... (docs/physics.md); 'none' on success.")
      .def_property_readonly("reason", [](const Simulation& s) { return s.result.reason; },
                             "Why it failed or was inconclusive, in words; '' on success.")
      .def_property_readonly("held", [](const Simulation& s) { return ids(*s.scene, s.result.held); },
                             "Ids of the objects lifted with the gripper.")
      .def_property_readonly("final_gap", [](const Simulation& s) { return s.result.final_gap_m; },
                             "Between the inner jaw faces once at rest (m).")
      .def_property_readonly("h_fmin", [](const Simulation& s) { return s.result.h_fmin_m; }, "m")
      .def_property_readonly("gap_criterion_met", [](const Simulation& s) { return s.result.gap_criterion_met; },
                             "Whether the paper's released code would call it a success.")
      .def_property_readonly("steps", [](const Simulation& s) { return s.result.steps; }, "Physics steps simulated.")
      .def_property_readonly("sim_time_s", [](const Simulation& s) { return s.result.sim_time_s; }, "Simulated time (s).")
      .def_property_readonly("wall_time_s", [](const Simulation& s) { return s.result.timing.wall_s; }, "Wall time (s).")
      .def_property_readonly("final_poses", [](const Simulation& s) { return poses_by_id(*s.scene, s.result.final_poses); },
                             "{id: (x, y, theta)} of every scene object at the end.")
      .def_property_readonly("grasp", [](const Simulation& s) { return grasp_tuple(s.grasp); }, "The simulated grasp.")
      .def_property_readonly("group", [](const Simulation& s) { return ids(*s.scene, s.group); }, "Ids of the objects the grasp aims at.")
      .def_property_readonly("frames", [](const Simulation& s) { return s.result.frames; },
                             "Frames every 10 ms when simulate(..., frames=True); else [].")
      .def("to_dict", [](const Simulation& s) { return to_python(io::simulation_to_json(*s.scene, s.result)); },
           "The CLI's 'simulation' JSON.")
      .def("__repr__", [](const Simulation& s) {
        return "<mog.Simulation " + std::string(physics::to_string(s.result.verdict)) + ">";
      });

  py::class_<Check>(m, "Check", "The two necessary conditions (and collisions) at one grasp: `mog check`.")
      .def_property_readonly("grasp", [](const Check& c) { return grasp_tuple(c.grasp); }, "(x, y, theta) in the table frame (m, m, rad).")
      .def_property_readonly("group", [](const Check& c) { return ids(*c.scene, c.group); }, "Ids of the objects to grasp.")
      .def_property_readonly("collision", [](const Check& c) { return c.conditions.collision; },
                             "Whether a jaw of the open gripper overlaps an object.")
      .def_property_readonly("colliding", [](const Check& c) { return ids(*c.scene, c.colliding); }, "Ids of the objects a jaw of the open gripper overlaps.")
      .def_property_readonly("h0", [](const Check& c) { return c.conditions.h0; },
                             "Initial multi-object diameter, eq. 4 (m).")
      .def_property_readonly("h_fmin", [](const Check& c) { return c.h_fmin; },
                             "Sum of the group's minimum final diameters (m).")
      .def_property_readonly("diameter_ok", [](const Check& c) { return c.conditions.diameter_ok; }, "h0 >= h_fmin (eq. 8).")
      .def_property_readonly("areas", [](const Check& c) { return areas_by_id(*c.scene, c.group, c.areas); },
                             "{id: A_i}: each group object's intersection area with S (m^2).")
      .def_property_readonly("total_area", [](const Check& c) { return c.conditions.total_area; }, "A_T (m^2).")
      .def_property_readonly("area_ok", [](const Check& c) { return c.conditions.area_ok; }, "Every group object reaches into S (eq. 10).")
      .def_property_readonly("admissible", [](const Check& c) { return c.conditions.reason == grasp::Reason::admissible; }, "Collision-free and both conditions hold.")
      .def_property_readonly("reason", [](const Check& c) { return std::string(grasp::to_string(c.conditions.reason)); },
                             "'admissible', 'collision', 'too_wide', 'area' or 'diameter'.")
      .def_property_readonly("simulation", [](const Check& c) { return c.simulation; },
                             "The Simulation when check(..., simulate=True); else None.")
      .def_property_readonly("landing_risk", [](const Check& c) { return c.landing_risk; },
                             "With pose_sigma (or objects' own sigmas): the probability that an open jaw lands\n"
                             "on an object; else None.")
      .def("to_dict",
           [](const Check& c) {
             const grasp::GraspEvaluator ev(*c.scene, c.group);
             std::optional<grasp::LandingRisk> landing;
             if (c.landing_risk) landing.emplace(*c.scene, c.pose_sigma);
             io::Json j = io::check_to_json(ev, c.grasp, landing ? &*landing : nullptr);
             if (c.simulation) j["simulation"] = io::simulation_to_json(*c.scene, c.simulation->result);
             return to_python(j);
           },
           "The CLI's `mog check` JSON ('simulation' only when simulated, 'landing_risk' and\n"
           "'landing_objects' with a pose sigma).")
      .def("__repr__", [](const Check& c) { return "<mog.Check " + std::string(grasp::to_string(c.conditions.reason)) + ">"; });

  py::class_<CandidateRef>(m, "Candidate", "One grasp candidate: its grasp and conditions.")
      .def_property_readonly("grasp", [](const CandidateRef& c) { return grasp_tuple(c.get().grasp); }, "(x, y, theta) in the table frame (m, m, rad).")
      .def_property_readonly("total_area", [](const CandidateRef& c) { return c.get().conditions.total_area; }, "A_T (m^2).")
      .def_property_readonly("h0", [](const CandidateRef& c) { return c.get().conditions.h0; }, "m")
      .def_property_readonly("areas",
                             [](const CandidateRef& c) {
                               return areas_by_id(*c.set->scene, c.set->evaluator->group(), c.set->set.areas(c.get()));
                             },
                             "{id: A_i} (m^2).")
      .def_property_readonly("reason", [](const CandidateRef& c) { return std::string(grasp::to_string(c.get().conditions.reason)); }, "'admissible', 'collision', 'too_wide', 'area' or 'diameter'.")
      .def_property_readonly("predicted_success", [](const CandidateRef& c) { return c.get().predicted_success; },
                             "Success probability the ranking's model predicts (ranking 'predicted', admissible\n"
                             "candidates), else None.")
      .def_property_readonly("landing_risk", [](const CandidateRef& c) { return c.get().landing_risk; },
                             "With pose_sigma (or objects' own sigmas): the probability that an open jaw lands\n"
                             "on an object; else None.")
      .def_property_readonly("index", [](const CandidateRef& c) { return c.get().index; },
                             "Place in generation order (position-major, then orientation).")
      .def("to_dict",
           [](const CandidateRef& c) { return to_python(io::candidate_to_json(*c.set->evaluator, c.set->set, c.get())); },
           "One entry of the CLI's 'candidates' list.")
      .def("__repr__", [](const CandidateRef& c) { return "<mog.Candidate " + std::string(grasp::to_string(c.get().conditions.reason)) + ">"; });

  py::class_<Candidates, std::shared_ptr<Candidates>>(
      m, "Candidates",
      "Grasp candidates over the group's hull, as `mog candidates` lists them: the collision-free\n"
      "ones ranked by total area A_T, then the colliding ones in generation order. The arrays\n"
      "are read-only numpy views in that order.")
      .def_property_readonly("grasps",
                             [](const py::object& self) {
                               const auto& c = self.cast<const Candidates&>();
                               return view(self, c.grasps, {static_cast<py::ssize_t>(c.order.size()), 3});
                             },
                             "(N, 3): x, y, theta of each candidate (m, m, rad).")
      .def_property_readonly("total_area",
                             [](const py::object& self) {
                               const auto& c = self.cast<const Candidates&>();
                               return view(self, c.total_area, {static_cast<py::ssize_t>(c.order.size())});
                             },
                             "(N,): A_T (m^2).")
      .def_property_readonly("h0",
                             [](const py::object& self) {
                               const auto& c = self.cast<const Candidates&>();
                               return view(self, c.h0, {static_cast<py::ssize_t>(c.order.size())});
                             },
                             "(N,): initial multi-object diameter (m).")
      .def_property_readonly("area_table",
                             [](const py::object& self) {
                               const auto& c = self.cast<const Candidates&>();
                               return view(self, c.areas, {static_cast<py::ssize_t>(c.order.size()),
                                                           static_cast<py::ssize_t>(c.evaluator->group().size())});
                             },
                             "(N, G): A_i of each group object (group order, m^2).")
      .def_property_readonly("reasons",
                             [](const Candidates& c) {
                               py::list r;
                               for (const grasp::Candidate* k : c.order) r.append(std::string(grasp::to_string(k->conditions.reason)));
                               return r;
                             },
                             "N strings: 'admissible', 'collision', 'too_wide', 'area', 'diameter'.")
      .def_property_readonly("group", [](const Candidates& c) {
        return ids(*c.scene, {c.evaluator->group().begin(), c.evaluator->group().end()});
      }, "Ids of the group the candidates grasp.")
      .def_property_readonly("h_fmin", [](const Candidates& c) { return c.set.h_fmin; }, "m")
      .def_property_readonly("time_s", [](const Candidates& c) { return c.time_s; }, "Time to generate them (s).")
      .def_property_readonly("scheme", [](const Candidates& c) { return std::string(grasp::to_string(c.options.scheme)); }, "'grid' or 'random'.")
      .def_property_readonly("ranking", [](const Candidates& c) { return c.ranking; }, "'predicted' or 'area': the order of the collision-free candidates.")
      .def_property_readonly("positions", [](const Candidates& c) { return c.set.positions; }, "Position samples kept.")
      .def_property_readonly("orientations", [](const Candidates& c) { return c.options.num_orientations; }, "N_theta: orientations evenly over [0, pi).")
      .def_property_readonly("object_orientations", [](const Candidates& c) { return c.options.object_orientations; }, "Whether each object's narrowest direction and the group's line were added to the N_theta.")
      .def_property_readonly("generated", [](const Candidates& c) { return c.set.generated(); }, "How many were generated (collision-free and colliding).")
      .def_property_readonly("collision_free", [](const Candidates& c) { return c.set.ranked.size(); }, "How many are collision-free: the first collision_free entries.")
      .def_property_readonly("admissible",
                             [](const Candidates& c) {
                               return std::count_if(c.set.ranked.begin(), c.set.ranked.end(), [](const grasp::Candidate& k) {
                                 return k.conditions.reason == grasp::Reason::admissible;
                               });
                             },
                             "How many pass both conditions.")
      .def_property_readonly("candidates",
                             [](const std::shared_ptr<Candidates>& c) {
                               py::list list;
                               for (std::size_t i = 0; i < c->order.size(); ++i) list.append(CandidateRef{c, i});
                               return list;
                             },
                             "Every candidate as a Candidate, in order.")
      .def("__len__", [](const Candidates& c) { return c.order.size(); })
      .def("__getitem__",
           [](const std::shared_ptr<Candidates>& c, std::int64_t i) {
             const auto n = static_cast<std::int64_t>(c->order.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("candidate index out of range");
             return CandidateRef{c, static_cast<std::size_t>(i)};
           })
      .def("to_dict",
           [](const Candidates& c) {
             io::Json j = io::candidates_to_json(*c.evaluator, c.set, c.options, c.time_s);
             j["ranking"] = c.ranking;
             return to_python(j);
           },
           "The CLI's `mog candidates` JSON.")
      .def("__repr__", [](const Candidates& c) { return "<mog.Candidates " + std::to_string(c.order.size()) + ">"; });

  py::class_<Plan>(m, "Plan", "What the planner found and what it cost: `mog plan`.")
      .def_property_readonly("method", [](const Plan& p) { return std::string(plan::to_string(p.result.method)); }, "'gp', 'rand-phys', 'rank-phys' or 'rand-fil-phys'.")
      .def_property_readonly("found", [](const Plan& p) { return p.result.found; }, "Whether a simulated grasp succeeded.")
      .def_property_readonly("grasp",
                             [](const Plan& p) -> py::object {
                               if (!p.result.grasp) return py::none();
                               return grasp_tuple(*p.result.grasp);
                             },
                             "(x, y, theta) of the first grasp that succeeded in simulation, or None.")
      .def_property_readonly("group", [](const Plan& p) { return ids(*p.scene, p.result.group); }, "Ids of the objects to grasp.")
      .def_property_readonly("candidates",
                             [](const Plan& p) {
                               py::dict d;
                               d["generated"] = p.result.generated;
                               d["collision_free"] = p.result.collision_free;
                               return d;
                             },
                             "{'generated': n, 'collision_free': n}.")
      .def_property_readonly("filtered", [](const Plan& p) { return p.result.filtered; },
                             "Candidates skipped by the conditions before the answer.")
      .def_property_readonly("simulated", [](const Plan& p) { return p.result.simulated; },
                             "Candidates simulated, up to and including the answer.")
      .def_property_readonly("inconclusive", [](const Plan& p) { return p.result.inconclusive; }, "Of the simulated candidates, how many were inconclusive.")
      .def_property_readonly("rank", [](const Plan& p) { return p.result.rank; },
                             "Place of the answer among the collision-free candidates, or None.")
      .def_property_readonly("planning_time_s", [](const Plan& p) { return p.result.timing.planning_s; },
                             "Everything the planner did (s).")
      .def_property_readonly("candidates_time_s", [](const Plan& p) { return p.result.timing.candidates_s; }, "Generating, checking and ranking the candidates (s).")
      .def_property_readonly("simulator_setup_time_s", [](const Plan& p) { return p.result.timing.simulator_setup_s; }, "Building the physics model (s).")
      .def_property_readonly("h_fmin", [](const Plan& p) { return p.result.h_fmin; }, "m")
      .def_property_readonly("criterion", [](const Plan& p) { return std::string(physics::to_string(p.criterion)); }, "What success meant: 'lift', 'gap', 'lift-frictionless' or 'lift-frictional'.")
      .def_property_readonly("ranking", [](const Plan& p) -> std::optional<std::string> {
             if (p.ranking.empty()) return std::nullopt;
             return p.ranking;
           }, "'predicted' or 'area' for the ranking methods (gp, rank-phys), else None.")
      .def_property_readonly("predicted_success", [](const Plan& p) { return p.result.predicted_success; },
                             "The returned grasp's predicted success (ranking 'predicted'), else None.")
      .def_property_readonly("landing_risk", [](const Plan& p) { return p.result.landing_risk; },
                             "With pose_sigma (or objects' own sigmas): the returned grasp's probability that an\n"
                             "open jaw lands on an object; else None.")
      .def_property_readonly("least_landing_risk", [](const Plan& p) { return p.result.least_landing_risk; },
                             "With pose_sigma: the smallest landing risk of an admissible candidate, else None.")
      .def_property_readonly("landing_filtered", [](const Plan& p) { return p.result.landing_filtered; },
                             "Of `filtered`, admissible candidates skipped for their landing risk.")
      .def_property_readonly("verification", [](const Plan& p) -> py::object {
             if (!p.result.copies_held) return py::none();
             py::dict d;
             d["verified"] = p.result.verified;
             d["simulations"] = p.result.verification_simulations;
             d["copies_held"] = *p.result.copies_held;
             return d;
           }, "With pose_sigma: {'verified': candidates verified, 'simulations': their simulations,\n"
              "'copies_held': perturbed copies the returned grasp held on}, else None.")
      .def_property_readonly("simulation",
                             [](const Plan& p) -> std::optional<Simulation> {
                               if (!p.result.simulation || !p.result.grasp) return std::nullopt;
                               return Simulation{p.scene, *p.result.grasp, p.result.group, *p.result.simulation};
                             },
                             "The Simulation of the answer, or None.")
      .def_property_readonly("simulation_times_s", [](const Plan& p) { return p.result.timing.simulations_s; },
                             "Wall time of each simulation counted in `simulated` (s).")
      .def("to_dict",
           [](const Plan& p) {
             io::Json j = io::plan_to_json(*p.scene, p.result, p.criterion);
             if (!p.ranking.empty()) j["ranking"] = p.ranking;
             return to_python(j);
           },
           "The CLI's `mog plan` JSON.")
      .def("__repr__", [](const Plan& p) {
        return std::string("<mog.Plan ") + (p.result.found ? "found" : "not found") + ">";
      });
}

}  // namespace mog::python
