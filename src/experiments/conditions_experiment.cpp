#include "mog/experiments/conditions_experiment.hpp"

#include <thread>

#include "mog/physics/mujoco_simulator.hpp"

namespace mog::experiments {

namespace {

void add(ConditionCounts& to, const ConditionCounts& c) {
  to.scenes += c.scenes;
  to.candidates += c.candidates;
  to.inconclusive += c.inconclusive;
  to.successes += c.successes;
  to.negatives += c.negatives;
  to.area_predicted += c.area_predicted;
  to.diameter_predicted += c.diameter_predicted;
  to.either_predicted += c.either_predicted;
  to.both_predicted += c.both_predicted;
  to.false_negatives += c.false_negatives;
  to.area_false_negatives += c.area_false_negatives;
  to.diameter_false_negatives += c.diameter_false_negatives;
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

}  // namespace

ConditionsExperimentResult run_conditions_experiment(const ConditionsExperimentOptions& o,
                                                     const model::ObjectLibrary& library,
                                                     const std::function<void(std::size_t, std::size_t)>& progress) {
  ConditionsExperimentResult result;
  result.options = o;
  const std::size_t total = o.combinations * o.scenes_per_combination * o.object_counts.size();
  std::size_t done = 0;
  const std::size_t threads = std::max<std::size_t>(1, o.threads);
  for (const std::size_t n : o.object_counts) {
    ConditionCounts counts;
    counts.objects = n;
    const std::vector<model::Scene> scenes =
        protocol_scenes(n, o.combinations, o.scenes_per_combination, o.seed + n, library, o.protocol);
    for (const model::Scene& scene : scenes) {
      std::vector<std::size_t> group(scene.size());
      for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
      const grasp::GraspEvaluator ev(scene, group);
      grasp::CandidateSet set = grasp::generate_candidates(ev, o.candidates);
      if (o.admissible_only) {
        std::erase_if(set.ranked, [](const grasp::Candidate& c) { return c.conditions.reason != grasp::Reason::admissible; });
      }
      std::vector<geom::Vec2> focus;
      for (const model::SceneObject& obj : scene.objects()) {
        focus.insert(focus.end(), obj.footprint().vertices().begin(), obj.footprint().vertices().end());
      }
      const auto sim = physics::make_mujoco_simulator(scene, o.physics, focus);
      const std::vector<physics::Verdict> verdicts = simulate_all(*sim, set.ranked, group, threads);
      ++counts.scenes;
      const grasp::FeatureExtractor extractor(ev);
      for (std::size_t i = 0; i < set.ranked.size(); ++i) {
        const grasp::ConditionResult& c = set.ranked[i].conditions;
        if (o.record_candidates) {
          result.candidates.push_back({n, counts.scenes - 1, set.ranked[i].index,
                                       c.reason == grasp::Reason::admissible, extractor.features(set, set.ranked[i]),
                                       verdicts[i]});
        }
        ++counts.candidates;
        const bool area_fails = !c.area_ok;
        const bool diameter_fails = !c.diameter_ok;  // too_wide groups fail it everywhere
        if (verdicts[i] == physics::Verdict::inconclusive) {
          ++counts.inconclusive;
        } else if (verdicts[i] == physics::Verdict::success) {
          ++counts.successes;
          counts.false_negatives += (area_fails || diameter_fails) ? 1 : 0;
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
      ++done;
      if (progress) progress(done, total);
    }
    add(result.overall, counts);
    result.by_objects.push_back(counts);
  }
  return result;
}

}  // namespace mog::experiments
