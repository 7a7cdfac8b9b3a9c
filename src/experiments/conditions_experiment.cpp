#include "mog/experiments/conditions_experiment.hpp"

#include <functional>
#include <thread>

#include "mog/experiments/records.hpp"
#include "mog/grasp/features.hpp"
#include "mog/physics/mujoco_simulator.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::experiments {

namespace {

void add(ConditionCounts& to, const ConditionCounts& c) {
  to.scenes += c.scenes;
  for (const ConditionCounter& k : kConditionCounters) to.*k.member += c.*k.member;
}

// simulates candidates [0, n) with `threads` workers taking every threads-th one.
std::vector<physics::Verdict> simulate_all(const physics::GraspSimulator& sim, const std::vector<grasp::Candidate>& cs,
                                           std::span<const std::size_t> group, std::size_t threads) {
  std::vector<physics::Verdict> verdicts(cs.size(), physics::Verdict::inconclusive);
  const auto work = [&](std::size_t first) {
    for (std::size_t i = first; i < cs.size(); i += threads) verdicts[i] = sim.simulate(cs[i].grasp, group).verdict;
  };
  std::vector<std::jthread> workers;
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(work, t);
  work(0);
  return verdicts;
}

// every collision-free candidate of one scene (only the admissible ones with
// admissible_only), simulated and checked by both conditions; with record_candidates
// also each one's features and verdict.
SceneConditionCounts count_scene(const model::Scene& scene, std::size_t objects, std::size_t position,
                                 const ConditionsExperimentOptions& o) {
  SceneConditionCounts record{.objects = objects, .scene = position};
  ConditionCounts& counts = record.counts;
  counts.objects = objects;
  std::vector<std::size_t> group(scene.size());
  for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
  const grasp::GraspEvaluator ev(scene, group, plan::condition_set(o.run.physics));
  grasp::CandidateSet set = grasp::generate_candidates(ev, o.run.candidates);
  if (o.admissible_only) {
    std::erase_if(set.ranked, [](const grasp::Candidate& c) { return c.conditions.reason != grasp::Reason::admissible; });
  }
  std::vector<geom::Vec2> focus;
  for (const model::SceneObject& obj : scene.objects()) {
    focus.insert(focus.end(), obj.footprint().vertices().begin(), obj.footprint().vertices().end());
  }
  const auto sim = physics::make_mujoco_simulator(scene, o.run.physics, focus);
  const std::vector<physics::Verdict> verdicts = simulate_all(*sim, set.ranked, group, std::max<std::size_t>(1, o.run.threads));
  counts.scenes = 1;
  const grasp::FeatureExtractor extractor(ev);
  for (std::size_t i = 0; i < set.ranked.size(); ++i) {
    const grasp::ConditionResult& c = set.ranked[i].conditions;
    if (o.record_candidates) {
      record.candidates.push_back({objects, position, set.ranked[i].index, c.reason == grasp::Reason::admissible,
                                   extractor.features(set, set.ranked[i]), verdicts[i]});
    }
    ++counts.candidates;
    const bool area_fails = !c.area_ok;
    const bool diameter_fails = !c.diameter_ok;  // too_wide groups fail it everywhere
    if (verdicts[i] == physics::Verdict::inconclusive) {
      ++counts.inconclusive;
    } else if (verdicts[i] == physics::Verdict::success) {
      ++counts.successes;
      // the filter's: the conditions of the criterion's set (plan::condition_set).
      const bool filtered = area_fails || (ev.conditions() == grasp::ConditionSet::frictionless && diameter_fails);
      counts.false_negatives += filtered ? 1 : 0;
      counts.area_false_negatives += area_fails ? 1 : 0;
      counts.diameter_false_negatives += diameter_fails ? 1 : 0;
    } else {
      ++counts.negatives;
      counts.area_predicted += area_fails ? 1 : 0;
      counts.diameter_predicted += diameter_fails ? 1 : 0;
      counts.either_predicted += (area_fails || diameter_fails) ? 1 : 0;
      counts.both_predicted += (area_fails && diameter_fails) ? 1 : 0;
    }
  }
  return record;
}

// the records of one scene.
io::Json scene_record(const ConditionsExperimentOptions& o, const model::Scene& scene, std::size_t objects,
                      std::size_t position) {
  return scene_conditions_to_json(count_scene(scene, objects, position, o));
}

}  // namespace

SceneExperiment conditions_scene_experiment(const ConditionsExperimentOptions& o, const model::ObjectLibrary& library) {
  return protocol_scene_experiment("conditions", conditions_options_to_json(o, library), o.run, library,
                                   std::bind_front(scene_record, o));
}

ConditionsExperimentResult conditions_from_records(const ConditionsExperimentOptions& o,
                                                   std::span<const SceneRecords> scenes) {
  ConditionsExperimentResult result;
  result.options = o;
  for (const std::size_t n : o.run.object_counts) result.by_objects.push_back(ConditionCounts{.objects = n});
  for (const SceneRecords& s : scenes) {
    const SceneConditionCounts c = scene_conditions_from_json(s.records, "scene " + std::to_string(s.scene) + ".records");
    for (ConditionCounts& k : result.by_objects) {
      if (k.objects == c.objects) add(k, c.counts);
    }
    add(result.overall, c.counts);
    result.candidates.insert(result.candidates.end(), c.candidates.begin(), c.candidates.end());
    result.scenes.push_back(c);
  }
  return result;
}

ConditionsExperimentResult run_conditions_experiment(const ConditionsExperimentOptions& o,
                                                     const model::ObjectLibrary& library,
                                                     const std::function<void(std::size_t, std::size_t)>& progress) {
  const SceneExperiment e = conditions_scene_experiment(o, library);
  return conditions_from_records(o, run_scenes(e, {.progress = progress}).scenes);
}

}  // namespace mog::experiments
