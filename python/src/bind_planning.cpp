// The calls: check, candidates, plan, simulate, replay_html (pick is in bind_picking.cpp). Arguments are checked with
// the GIL held; the work runs without it, so Python threads run in parallel.

#include <algorithm>
#include <array>
#include <chrono>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mog/grasp/landing_risk.hpp"
#include "mog/model/input_error.hpp"
#include "mog/physics/mujoco_simulator.hpp"
#include "mog/viz/picking_replay.hpp"
#include "mog/viz/replay_page.hpp"

namespace mog::python {

namespace {

using SceneArg = std::shared_ptr<model::Scene>;

ScenePtr shared(const SceneArg& scene) {
  if (!scene) throw InputError("scene", {}, "expected a mog.Scene, got None");
  return scene;
}

// what check and simulate share: a scene, a grasp, a group and a success criterion.
struct GraspArgs {
  ScenePtr scene;
  grasp::Grasp grasp;
  std::vector<std::size_t> group;
  physics::SuccessCriterion criterion;
};

GraspArgs grasp_args(const SceneArg& scene_arg, const py::object& grasp_value, const py::object& group_value,
                     const std::string& criterion_name) {
  const ScenePtr scene = shared(scene_arg);
  const grasp::Grasp g = grasp_arg(grasp_value);
  std::vector<std::size_t> group = group_arg(*scene, group_value);
  return {scene, g, std::move(group), criterion_arg(criterion_name)};
}

// the grasp simulated as `mog check --simulate` does it; call without the GIL.
Simulation run_simulation(const GraspArgs& a, bool frames) {
  physics::PhysicsOptions options;
  options.criterion = a.criterion;
  const std::array<geom::Vec2, 1> focus{geom::Vec2{a.grasp.x, a.grasp.y}};
  const auto sim = physics::make_mujoco_simulator(*a.scene, options, focus);
  return {a.scene, a.grasp, a.group, sim->simulate(a.grasp, a.group, frames)};
}

// the replay's object for scene object `o`: an earlier one with the same id, footprint
// and colour, or a new one.
std::size_t replay_object(viz::Replay& replay, const viz::ReplayObject& o) {
  const auto same = [&](const viz::ReplayObject& r) {
    return r.id == o.id && r.color == o.color && r.vertices_O == o.vertices_O && r.height_m == o.height_m;
  };
  const auto it = std::find_if(replay.objects.begin(), replay.objects.end(), same);
  if (it != replay.objects.end()) return static_cast<std::size_t>(it - replay.objects.begin());
  replay.objects.push_back(o);
  return replay.objects.size() - 1;
}

}  // namespace

void bind_planning(py::module_& m) {
  m.def(
      "check",
      [](const SceneArg& scene_arg, const py::object& grasp_value, const py::object& group_value, bool simulate,
         const std::string& criterion_name, const py::object& pose_sigma) {
        const GraspArgs a = grasp_args(scene_arg, grasp_value, group_value, criterion_name);
        Check c{.scene = a.scene, .grasp = a.grasp, .group = a.group};
        c.pose_sigma = pose_sigma_arg(pose_sigma);
        {
          py::gil_scoped_release release;
          const grasp::GraspEvaluator ev(*a.scene, a.group);
          c.areas.resize(a.group.size());
          c.conditions = ev.evaluate(a.grasp, c.areas);
          c.colliding = ev.colliding_objects(a.grasp);
          c.h_fmin = ev.h_fmin();
          if (grasp::has_pose_uncertainty(*a.scene, c.pose_sigma)) {
            c.landing_risk = grasp::LandingRisk(*a.scene, c.pose_sigma).risk(a.grasp);
          }
          if (simulate) c.simulation = run_simulation(a, false);
        }
        return c;
      },
      py::arg("scene"), py::arg("grasp"), py::arg("group") = py::none(), py::arg("simulate") = false,
      py::arg("criterion") = "lift", py::arg("pose_sigma") = py::none(),
      "The two necessary conditions and the collision check at grasp (x, y, theta) for group\n"
      "(None: every object; or ids), as `mog check`; simulate=True also simulates it in MuJoCo\n"
      "(criterion 'lift', 'gap', 'lift-frictionless' or 'lift-frictional'). pose_sigma: (sxy, stheta) of the poses'\n"
      "error (m, rad; objects' own sigmas override it): then also the landing risk.");

  m.def(
      "candidates",
      [](const SceneArg& scene_arg, const py::object& group_value, std::int64_t positions, std::int64_t orientations,
         const std::string& scheme, const py::object& seed, const std::string& ranking_name,
         const py::object& pose_sigma, bool object_orientations) {
        const ScenePtr scene = shared(scene_arg);
        const std::vector<std::size_t> group = group_arg(*scene, group_value);
        auto c = std::make_shared<Candidates>();
        c->scene = scene;
        c->options = candidate_options_arg(positions, orientations, scheme, seed, object_orientations);
        c->ranking = ranking_name;
        grasp::RankingOptions ranking{ranking_arg(ranking_name), nullptr, std::nullopt};
        const std::optional<model::PoseSigma> sigma = pose_sigma_arg(pose_sigma);
        const bool uncertain = grasp::has_pose_uncertainty(*scene, sigma);
        if (uncertain) {
          ranking.robustness =
              grasp::RobustnessOptions{.sigma = sigma.value_or(model::PoseSigma{}), .samples = 32, .seed = c->options.seed};
        }
        {
          py::gil_scoped_release release;
          const auto start = std::chrono::steady_clock::now();
          c->evaluator = std::make_unique<grasp::GraspEvaluator>(*scene, group);
          c->set = grasp::generate_candidates(*c->evaluator, c->options);
          // as `mog candidates`: every candidate's landing risk, the colliding ones' too.
          if (uncertain) grasp::set_landing_risks(grasp::LandingRisk(*scene, sigma), c->set, false, true);
          grasp::rank_candidates(*c->evaluator, c->set, ranking);
          c->time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          for (const grasp::Candidate& k : c->set.ranked) c->order.push_back(&k);
          for (const grasp::Candidate& k : c->set.colliding) c->order.push_back(&k);
          for (const grasp::Candidate* k : c->order) {
            c->grasps.insert(c->grasps.end(), {k->grasp.x, k->grasp.y, k->grasp.theta});
            c->total_area.push_back(k->conditions.total_area);
            c->h0.push_back(k->conditions.h0);
            const std::span<const double> a = c->set.areas(*k);
            c->areas.insert(c->areas.end(), a.begin(), a.end());
          }
        }
        return c;
      },
      py::arg("scene"), py::arg("group") = py::none(), py::arg("positions") = 70, py::arg("orientations") = 7,
      py::arg("scheme") = "grid", py::arg("seed") = 0, py::arg("ranking") = "predicted",
      py::arg("pose_sigma") = py::none(), py::arg("object_orientations") = false,
      "Grasp candidates for group over its convex hull, checked and ranked, as `mog candidates`:\n"
      "positions N_p (grid cells or random points, scheme 'grid' or 'random'), orientations\n"
      "N_theta evenly over [0, pi) (object_orientations: also each object's narrowest direction\n"
      "and the group's line, as multi+push), seed for the random scheme. ranking: 'predicted' (admissible\n"
      "candidates by the success a fitted model predicts; with pose_sigma (sxy, stheta) in m and\n"
      "rad, averaged over 32 perturbed copies of the scene and weighed by the landing risk) or\n"
      "'area' (the paper's). With pose_sigma (or objects' own sigmas) every candidate has its\n"
      "landing_risk.");

  m.def(
      "plan",
      [](const SceneArg& scene_arg, const py::object& group_value, const std::string& method, const py::object& seed,
         std::int64_t threads, std::int64_t positions, std::int64_t orientations, const std::string& scheme,
         const std::string& criterion_name, const std::string& ranking_name, const py::object& pose_sigma,
         double landing_risk, bool object_orientations) {
        const ScenePtr scene = shared(scene_arg);
        std::vector<std::size_t> group = group_arg(*scene, group_value);
        plan::PlannerOptions options;
        const auto parsed = plan::parse_method(method);
        if (!parsed) {
          throw InputError("method", {}, "unknown method \"" + method + "\" (known: gp, rand-phys, rank-phys, rand-fil-phys)");
        }
        options.method = *parsed;
        options.candidates = candidate_options_arg(positions, orientations, scheme, seed, object_orientations);
        options.seed = options.candidates.seed;  // as the CLI: one seed for every random choice
        if (threads < 1 || threads > 256) {
          throw InputError("threads", {}, "must be in [1, 256], got " + std::to_string(threads));
        }
        options.threads = static_cast<std::size_t>(threads);
        options.ranking = ranking_arg(ranking_name);
        options.pose_sigma = pose_sigma_arg(pose_sigma);
        if (!(landing_risk >= 0.0 && landing_risk <= 1.0)) {
          throw InputError("landing_risk", {}, "must be a probability in [0, 1], got " + format_number(landing_risk));
        }
        options.max_landing_risk = landing_risk;
        physics::PhysicsOptions physics;
        physics.criterion = criterion_arg(criterion_name);
        Plan p{.scene = scene, .result = {}, .criterion = physics.criterion,
               .ranking = plan::ranks(options.method) ? ranking_name : std::string()};
        {
          py::gil_scoped_release release;
          p.result = plan::plan_grasp(*scene, std::move(group), options, physics);
        }
        return p;
      },
      py::arg("scene"), py::arg("group") = py::none(), py::arg("method") = "gp", py::arg("seed") = 0,
      py::arg("threads") = 1, py::arg("positions") = 70, py::arg("orientations") = 7, py::arg("scheme") = "grid",
      py::arg("criterion") = "lift", py::arg("ranking") = "predicted", py::arg("pose_sigma") = py::none(),
      py::arg("landing_risk") = plan::kDefaultMaxLandingRisk, py::arg("object_orientations") = false,
      "A push-grasp of group by the paper's planner (method 'gp', Alg. 2) or a baseline\n"
      "('rand-phys', 'rank-phys', 'rand-fil-phys'), as `mog plan`. threads: simulate that many\n"
      "candidates at once (the answer does not change). ranking: 'predicted' (mog's default) or\n"
      "'area' (the paper's). pose_sigma: (sxy, stheta) of the scene's pose error (m, rad; objects'\n"
      "own sigmas override it); the planner then skips candidates whose jaws land on an object\n"
      "with a probability above landing_risk, ranks on perturbed copies and verifies its grasp on\n"
      "a few. object_orientations: also close along each object's narrowest direction and the\n"
      "group's line (as multi+push). The GIL is released while planning.");

  m.def(
      "simulate",
      [](const SceneArg& scene_arg, const py::object& grasp_value, const py::object& group_value, bool frames,
         const std::string& criterion_name) {
        const GraspArgs a = grasp_args(scene_arg, grasp_value, group_value, criterion_name);
        py::gil_scoped_release release;
        return run_simulation(a, frames);
      },
      py::arg("scene"), py::arg("grasp"), py::arg("group") = py::none(), py::arg("frames") = false,
      py::arg("criterion") = "lift",
      "Simulates grasp (x, y, theta) of group in MuJoCo: close, then (criterion 'lift') lift.\n"
      "frames=True records the table every 10 ms (Simulation.frames). The GIL is released.");

  m.def(
      "replay_html",
      [](const py::object& simulations, const std::string& title) {
        if (py::isinstance<Picking>(simulations)) {
          const auto& run = simulations.cast<const Picking&>();
          if (run.result.attempts.empty()) throw InputError("simulations", {}, "the picking run made no attempt");
          if (!run.result.attempts.front().table) {
            throw InputError("simulations", {}, "the picking run was not recorded; run mog.pick(..., record=True)");
          }
          viz::PickingReplayOptions options;
          options.title = title.empty() ? std::string(pick::to_string(run.result.mode)) + "-object picking" : title;
          py::gil_scoped_release release;
          return viz::render_replay_html(viz::picking_replay(run.result, run.layout, options));
        }
        std::vector<const Simulation*> list;
        if (py::isinstance<Simulation>(simulations)) {
          list.push_back(&simulations.cast<const Simulation&>());
        } else {
          for (const py::handle s : simulations) list.push_back(&s.cast<const Simulation&>());
        }
        if (list.empty()) throw InputError("simulations", {}, "is empty; give at least one Simulation");
        viz::Replay replay;
        replay.title = title;
        replay.gripper = list.front()->scene->gripper();
        replay.fates = viz::grasp_fates();
        for (std::size_t k = 0; k < list.size(); ++k) {
          const Simulation& s = *list[k];
          viz::ReplayEpisode ep =
              viz::simulation_episode(*s.scene, s.grasp, s.group, s.result, "grasp " + std::to_string(k + 1));
          const std::vector<viz::ReplayObject> objects = viz::replay_objects(*s.scene);
          for (std::size_t i = 0; i < objects.size(); ++i) ep.objects[i] = replay_object(replay, objects[i]);
          replay.episodes.push_back(std::move(ep));
        }
        return viz::render_replay_html(replay);
      },
      py::arg("simulations"), py::arg("title") = "",
      "The replay page (one self-contained HTML file, as `mog render --simulate --html`) of one\n"
      "Simulation or a sequence of them, one episode each (record frames with\n"
      "simulate(..., frames=True)), or of a Picking run made with pick(..., record=True), one episode\n"
      "per attempt over the cell's table and bin, as `mog pick --html`.");
}

}  // namespace mog::python
