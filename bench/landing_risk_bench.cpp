// What the landing risk costs (grasp/landing_risk.hpp), on the picking experiment's
// tables (paper_table, seeds 2022-2026, 33 objects) observed by a camera of 1 mm / 1
// degree error:
//
//   BM_LandingRisk/s     the risk of every collision-free candidate of every object group
//                        of the tables (the groups of Alg. 1), one candidate per
//                        iteration, at s = 1 (1 mm / 1 degree) or 2 (2 mm / 2 degrees)
//   BM_FirstAttempt/t    an attempt's planning as the picking loop does it: the groups of
//                        an observed table planned largest first until one has a grasp,
//                        without (t = 0) or with (t = 1) the planner told 1 mm / 1 degree,
//                        so with the landing risk; reports the median per attempt
//
// Target (docs/design.md, "Landing risk"): the risk of a candidate in a few microseconds,
// and with it planning per attempt within a 0.15 s median; the picking experiment's
// attempt_planning_time_s is the measurement over whole runs.

#include <algorithm>
#include <chrono>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "mog/experiments/paper_table.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/grasp/landing_risk.hpp"
#include "mog/io/library_json.hpp"
#include "mog/pick/object_groups.hpp"
#include "mog/pick/observation.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace {

using namespace mog;

constexpr double kDeg = std::numbers::pi / 180.0;

// the tables as a camera of 1 mm / 1 degree sees them.
std::vector<model::Scene> observed_tables() {
  std::vector<model::Scene> tables;
  pick::CameraOptions camera;
  camera.noise = model::kCameraPoseSigma;
  camera.resolve = pick::camera_observation_options(camera.noise);
  for (std::uint64_t seed = 2022; seed < 2027; ++seed) {
    model::Rng rng(seed);
    tables.push_back(pick::observe_poses(experiments::paper_table(io::builtin_library(), seed), camera, rng).scene);
  }
  return tables;
}

void BM_LandingRisk(benchmark::State& state) {
  const double s = static_cast<double>(state.range(0));
  const std::vector<model::Scene> tables = observed_tables();
  std::vector<std::pair<const model::Scene*, grasp::Grasp>> grasps;
  for (const model::Scene& t : tables) {
    for (const pick::ObjectGroup& g : pick::create_object_groups(t, pick::group_radius(t.gripper()))) {
      const grasp::GraspEvaluator ev(t, g);
      for (const grasp::Candidate& c : grasp::generate_candidates(ev).ranked) grasps.emplace_back(&t, c.grasp);
    }
  }
  std::vector<grasp::LandingRisk> risks;
  for (const model::Scene& t : tables) risks.emplace_back(t, model::PoseSigma{0.001 * s, s * kDeg});
  std::size_t i = 0;
  double nonzero = 0.0;
  for (auto _ : state) {
    const auto& [table, g] = grasps[i % grasps.size()];
    const double p = risks[static_cast<std::size_t>(table - tables.data())].risk(g);
    benchmark::DoNotOptimize(p);
    nonzero += p > 0.0 ? 1.0 : 0.0;
    ++i;
  }
  state.counters["candidates"] = static_cast<double>(grasps.size());
  state.counters["nonzero_share"] = nonzero / static_cast<double>(i);
}
BENCHMARK(BM_LandingRisk)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_FirstAttempt(benchmark::State& state) {
  const bool told = state.range(0) != 0;
  const std::vector<model::Scene> tables = observed_tables();
  plan::PlannerOptions o;
  if (told) o.pose_sigma = model::kCameraPoseSigma;
  std::vector<double> times;
  std::size_t i = 0;
  double groups = 0.0;
  for (auto _ : state) {
    const model::Scene& t = tables[i % tables.size()];
    const auto start = std::chrono::steady_clock::now();
    std::vector<pick::ObjectGroup> order = pick::create_object_groups(t, pick::group_radius(t.gripper()));
    pick::rank_object_groups(order);
    for (const pick::ObjectGroup& g : order) {
      ++groups;
      if (plan::plan_grasp(t, g, o).found) break;
    }
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    ++i;
  }
  std::sort(times.begin(), times.end());
  state.counters["median_s"] = times[times.size() / 2];
  state.counters["groups_per_attempt"] = groups / static_cast<double>(i);
}
BENCHMARK(BM_FirstAttempt)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
