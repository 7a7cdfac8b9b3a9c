// The analytic stage of the planner (GenGraspCands + RankGraspCands with the two
// conditions) on scenes of the paper's protocol, 2-7 objects. One iteration is one
// scene: generate the 70 x 7 candidates, reject collisions, check both conditions and
// rank. The paper's released Python code takes about 260-380 ms for this per scene.

#include <benchmark/benchmark.h>

#include "mog/experiments/protocol.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/grasp/ranking.hpp"
#include "mog/io/library_json.hpp"

namespace {

using namespace mog;

// an evaluator of every object of each scene; they refer to `scenes`, which must outlive them.
std::vector<grasp::GraspEvaluator> whole_scene_evaluators(const std::vector<model::Scene>& scenes) {
  std::vector<grasp::GraspEvaluator> evaluators;
  for (const model::Scene& s : scenes) {
    std::vector<std::size_t> group(s.size());
    for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
    evaluators.emplace_back(s, group);
  }
  return evaluators;
}

void BM_GenerateAndRank(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<model::Scene> scenes = experiments::protocol_scenes(n, 10, 10, 2022 + n, io::builtin_library());
  const std::vector<grasp::GraspEvaluator> evaluators = whole_scene_evaluators(scenes);
  std::size_t i = 0;
  double collision_free = 0;
  double admissible = 0;
  for (auto _ : state) {
    const grasp::CandidateSet set = grasp::generate_candidates(evaluators[i % evaluators.size()]);
    benchmark::DoNotOptimize(set.ranked.data());
    collision_free += static_cast<double>(set.ranked.size());
    for (const auto& c : set.ranked) admissible += c.conditions.reason == grasp::Reason::admissible ? 1 : 0;
    ++i;
  }
  state.counters["collision_free"] = benchmark::Counter(collision_free / static_cast<double>(i));
  state.counters["admissible"] = benchmark::Counter(admissible / static_cast<double>(i));
  state.counters["scenes_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateAndRank)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

// mog's default ranking on top: the features and the success model of every admissible
// candidate, then the sort (grasp::rank_candidates). Compare with BM_GenerateAndRank.
void BM_GenerateAndRankPredicted(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<model::Scene> scenes = experiments::protocol_scenes(n, 10, 10, 2022 + n, io::builtin_library());
  const std::vector<grasp::GraspEvaluator> evaluators = whole_scene_evaluators(scenes);
  (void)grasp::builtin_success_model();  // parsed once, outside the timing
  std::size_t i = 0;
  for (auto _ : state) {
    const grasp::GraspEvaluator& ev = evaluators[i % evaluators.size()];
    grasp::CandidateSet set = grasp::generate_candidates(ev);
    grasp::rank_candidates(ev, set);
    benchmark::DoNotOptimize(set.ranked.data());
    ++i;
  }
  state.counters["scenes_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GenerateAndRankPredicted)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

// the predicted ranking alone: the scene's candidates put back in A_T order (as
// generate_candidates leaves them: a copy of 100-200 candidates, about 1 us, part of each
// iteration), then rank_candidates. Compare with BM_GenerateAndRank.
void BM_RankPredicted(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<model::Scene> scenes = experiments::protocol_scenes(n, 10, 10, 2022 + n, io::builtin_library());
  const std::vector<grasp::GraspEvaluator> evaluators = whole_scene_evaluators(scenes);
  std::vector<std::vector<grasp::Candidate>> by_area;
  std::vector<grasp::CandidateSet> sets;
  for (const grasp::GraspEvaluator& ev : evaluators) {
    sets.push_back(grasp::generate_candidates(ev));
    by_area.push_back(sets.back().ranked);
  }
  (void)grasp::builtin_success_model();
  std::size_t i = 0;
  double admissible = 0;  // the candidates predicted
  for (auto _ : state) {
    const std::size_t k = i % evaluators.size();
    grasp::CandidateSet& set = sets[k];
    set.ranked.assign(by_area[k].begin(), by_area[k].end());
    grasp::rank_candidates(evaluators[k], set);
    benchmark::DoNotOptimize(set.ranked.data());
    for (const auto& c : set.ranked) admissible += c.predicted_success ? 1 : 0;
    ++i;
  }
  // named as BM_GenerateAndRank's: the CSV reporter takes only counters its first run has.
  state.counters["admissible"] = benchmark::Counter(admissible / static_cast<double>(i));
}
BENCHMARK(BM_RankPredicted)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
