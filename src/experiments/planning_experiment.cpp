#include "mog/experiments/planning_experiment.hpp"

#include <algorithm>
#include <functional>

#include "mog/experiments/records.hpp"

namespace mog::experiments {

namespace {

MethodSummary summarize_records(plan::Method m, std::size_t objects, const std::vector<PlanRecord>& records) {
  MethodSummary s;
  s.method = m;
  s.objects = objects;
  std::vector<double> times, sims, sim_times;
  for (const PlanRecord& r : records) {
    if (r.method != m || (objects != 0 && r.objects != objects)) continue;
    ++s.plans;
    s.found += r.found ? 1 : 0;
    times.push_back(r.planning_time_s);
    sims.push_back(static_cast<double>(r.simulated));
    sim_times.insert(sim_times.end(), r.simulation_times_s.begin(), r.simulation_times_s.end());
  }
  s.planning_time_s = summarize(times);
  s.simulations = summarize(sims);
  s.simulation_time_s = summarize(sim_times);
  return s;
}

// every method on one scene, in the order of o.methods.
io::Json plan_scene(const PlanningExperimentOptions& o, const model::Scene& scene, std::size_t n, std::size_t k) {
  std::vector<std::size_t> group(scene.size());
  for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
  io::Json plans = io::Json::array();
  for (const plan::Method m : o.methods) {
    plan::PlannerOptions po;
    po.method = m;
    po.candidates = o.run.candidates;
    po.seed = o.run.seed + 7919 * (k + 1) + n;  // the random order differs per scene
    po.threads = o.run.threads;
    po.ranking = o.ranking;
    const plan::PlanResult r = plan::plan_grasp(scene, group, po, o.run.physics);
    plans.push_back(plan_record_to_json({n, k, m, r.found, r.collision_free, r.filtered, r.simulated, r.inconclusive,
                                         r.timing.planning_s, r.timing.simulations_s}));
  }
  return plans;
}

}  // namespace

SceneExperiment planning_scene_experiment(const PlanningExperimentOptions& o, const model::ObjectLibrary& library) {
  return protocol_scene_experiment("planning", planning_options_to_json(o, library), o.run, library,
                                   std::bind_front(plan_scene, o));
}

PlanningExperimentResult planning_from_records(const PlanningExperimentOptions& o, std::span<const SceneRecords> scenes) {
  PlanningExperimentResult result;
  result.options = o;
  for (const SceneRecords& s : scenes) {
    const std::string path = "scene " + std::to_string(s.scene) + ".records";
    const io::Json& plans = io::require_array(s.records, path);
    bool gp_found = false, rand_found = false, gp_ran = false, rand_ran = false;
    for (std::size_t i = 0; i < plans.size(); ++i) {
      PlanRecord r = plan_record_from_json(plans[i], io::path_index(path, i));
      if (r.method == plan::Method::gp) {
        gp_ran = true;
        gp_found = r.found;
      }
      if (r.method == plan::Method::rand_phys) {
        rand_ran = true;
        rand_found = r.found;
      }
      result.records.push_back(std::move(r));
    }
    if (gp_ran && rand_ran && rand_found && !gp_found) ++result.missed_by_gp;
  }
  for (const plan::Method m : o.methods) {
    result.by_method.push_back(summarize_records(m, 0, result.records));
    for (const std::size_t n : o.run.object_counts) result.by_method_and_objects.push_back(summarize_records(m, n, result.records));
  }
  const auto gp = std::ranges::find(result.by_method, plan::Method::gp, &MethodSummary::method);
  const auto rp = std::ranges::find(result.by_method, plan::Method::rand_phys, &MethodSummary::method);
  if (gp != result.by_method.end() && rp != result.by_method.end() && gp->planning_time_s.mean > 0.0) {
    result.speedup_gp_over_rand_phys = rp->planning_time_s.mean / gp->planning_time_s.mean;
  }
  return result;
}

PlanningExperimentResult run_planning_experiment(const PlanningExperimentOptions& o, const model::ObjectLibrary& library,
                                                 const std::function<void(std::size_t, std::size_t)>& progress) {
  const SceneExperiment e = planning_scene_experiment(o, library);
  return planning_from_records(o, run_scenes(e, {.progress = progress}).scenes);
}

}  // namespace mog::experiments
