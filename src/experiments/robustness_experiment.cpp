#include "mog/experiments/robustness_experiment.hpp"

#include "mog/model/input_error.hpp"
#include "mog/model/observation.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::experiments {

std::string RobustnessPlanner::name() const {
  return std::string(grasp::to_string(ranking)) + (verify ? "+verify" : "");
}

namespace {

RobustnessSummary summarize_records(std::size_t noise, std::size_t planner, const std::vector<RobustnessRecord>& records) {
  RobustnessSummary s;
  s.noise = noise;
  s.planner = planner;
  std::vector<double> sims, times;
  for (const RobustnessRecord& r : records) {
    if (r.noise != noise || r.planner != planner) continue;
    ++s.observations;
    if (!r.planned) continue;
    ++s.planned;
    s.found += r.found ? 1u : 0u;
    s.held += r.held ? 1u : 0u;
    sims.push_back(static_cast<double>(r.simulated));
    times.push_back(r.planning_time_s);
  }
  s.simulations = summarize(sims);
  s.planning_time_s = summarize(times);
  return s;
}

}  // namespace

RobustnessExperimentResult run_robustness_experiment(const RobustnessExperimentOptions& o,
                                                     const model::ObjectLibrary& library,
                                                     const std::function<void(std::size_t, std::size_t)>& progress) {
  RobustnessExperimentResult result;
  result.options = o;
  const std::size_t total = o.run.combinations * o.run.scenes_per_combination * o.run.object_counts.size();
  std::size_t done = 0;
  for (const std::size_t n : o.run.object_counts) {
    const std::vector<model::Scene> scenes = protocol_scenes(o.run, n, library);
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const model::Scene& truth = scenes[k];
      std::vector<std::size_t> group(truth.size());
      for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
      std::vector<geom::Vec2> focus;
      for (const model::SceneObject& obj : truth.objects()) {
        focus.insert(focus.end(), obj.footprint().vertices().begin(), obj.footprint().vertices().end());
      }
      const auto truth_sim = physics::make_mujoco_simulator(truth, o.run.physics, focus);
      for (std::size_t level = 0; level < o.noise.size(); ++level) {
        const model::PoseSigma& sigma = o.noise[level];
        // one observation per scene and level, the same for every planner.
        model::Rng rng(o.run.seed ^ (0x9e3779b97f4a7c15ull * (1000003 * n + 1009 * k + level + 1)));
        std::optional<model::ResolvedObservation> observed;
        try {
          observed = model::resolve_observation(model::perturb_objects(truth.objects(), sigma, rng), truth.gripper(),
                                                {.overlap_tolerance_m = model::overlap_tolerance_for(sigma)});
        } catch (const InputError&) {
          // beyond the tolerance: this observation is rejected, by every planner.
        }
        for (std::size_t p = 0; p < o.planners.size(); ++p) {
          RobustnessRecord rec{.objects = n, .scene = k, .noise = level, .planner = p};
          if (observed) {
            rec.planned = true;
            rec.max_adjustment_m = observed->max_adjustment_m;
            plan::PlannerOptions po;
            po.candidates = o.run.candidates;
            po.threads = o.run.threads;
            po.ranking = o.planners[p].ranking;
            if (o.planners[p].verify && !sigma.exact()) {
              po.pose_sigma = sigma;
              po.verify_seed = o.run.seed + 31 * k + n;
            }
            const plan::PlanResult r = plan::plan_grasp(observed->scene, group, po, o.run.physics);
            rec.found = r.found;
            rec.simulated = r.simulated;
            rec.verification_simulations = r.verification_simulations;
            rec.planning_time_s = r.timing.planning_s;
            rec.held = r.found && truth_sim->simulate(*r.grasp, group).verdict == physics::Verdict::success;
          }
          result.records.push_back(rec);
        }
      }
      ++done;
      if (progress) progress(done, total);
    }
  }
  for (std::size_t level = 0; level < o.noise.size(); ++level) {
    for (std::size_t p = 0; p < o.planners.size(); ++p) result.summaries.push_back(summarize_records(level, p, result.records));
  }
  return result;
}

}  // namespace mog::experiments
