// One physics check (CheckGraspSuccess) on scenes of the paper's protocol, 2-7 objects:
// the candidates GP would simulate (admissible, best ranked first). Reports the median
// wall time per simulation besides Google Benchmark's mean (also of successes and of
// failures alone), steps per simulation and wall time per step.

#include <algorithm>
#include <cstdint>

#include <benchmark/benchmark.h>

#include "mog/experiments/protocol.hpp"
#include "mog/grasp/candidates.hpp"
#include "mog/io/library_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace {

using namespace mog;

struct Case {
  std::unique_ptr<physics::GraspSimulator> sim;
  std::vector<std::size_t> group;
  std::vector<grasp::Grasp> grasps;
};

// range(1): 0 the defaults; 1 the defaults before the kinematic lift and the line stop
// (servo lift of 60 ms and a 20 ms hold, closing to rest on a narrow gap), side by side.
physics::PhysicsOptions bench_options(std::int64_t variant) {
  physics::PhysicsOptions o;
  if (variant == 1) {
    o.kinematic_lift = false;
    o.lift_duration_s = 0.06;
    o.hold_duration_s = 0.02;
    o.line_stop_window_s = 0.0;
  }
  return o;
}

std::vector<Case> make_cases(std::size_t n, const physics::PhysicsOptions& options) {
  std::vector<Case> cases;
  const auto scenes = experiments::protocol_scenes(n, 5, 4, 4242 + n, io::builtin_library());
  for (const model::Scene& s : scenes) {
    Case c;
    for (std::size_t i = 0; i < s.size(); ++i) c.group.push_back(i);
    const grasp::GraspEvaluator ev(s, c.group);
    const grasp::CandidateSet set = grasp::generate_candidates(ev);
    for (const grasp::Candidate& k : set.ranked) {
      if (k.conditions.reason == grasp::Reason::admissible && c.grasps.size() < 5) c.grasps.push_back(k.grasp);
    }
    if (c.grasps.empty()) continue;
    std::vector<geom::Vec2> focus;
    for (const auto& o : s.objects()) focus.insert(focus.end(), o.footprint().vertices().begin(), o.footprint().vertices().end());
    c.sim = physics::make_mujoco_simulator(s, options, focus);
    cases.push_back(std::move(c));
  }
  return cases;
}

void BM_Simulate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<Case> cases = make_cases(n, bench_options(state.range(1)));
  std::vector<std::pair<std::size_t, std::size_t>> jobs;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (std::size_t g = 0; g < cases[c].grasps.size(); ++g) jobs.emplace_back(c, g);
  }
  if (jobs.empty()) {
    state.SkipWithError("no admissible candidates");
    return;
  }
  std::vector<double> wall, success_wall, failure_wall;
  double steps = 0;
  std::size_t success = 0, inconclusive = 0, i = 0;
  for (auto _ : state) {
    const auto& [c, g] = jobs[i++ % jobs.size()];
    const physics::SimulationResult r = cases[c].sim->simulate(cases[c].grasps[g], cases[c].group);
    wall.push_back(r.timing.wall_s);
    steps += static_cast<double>(r.steps);
    success += r.verdict == physics::Verdict::success ? 1 : 0;
    inconclusive += r.verdict == physics::Verdict::inconclusive ? 1 : 0;
    (r.verdict == physics::Verdict::success ? success_wall : failure_wall).push_back(r.timing.wall_s);
  }
  const auto median_ms = [](std::vector<double>& v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return 1e3 * v[v.size() / 2];
  };
  const auto count = static_cast<double>(wall.size());
  state.counters["median_ms"] = median_ms(wall);
  // a success lifts (70 more steps at the 1 ms lift step); a failure stops after closing.
  state.counters["success_ms"] = median_ms(success_wall);
  state.counters["failure_ms"] = median_ms(failure_wall);
  state.counters["steps"] = steps / count;
  state.counters["us_per_step"] = 1e6 * [&] { double s = 0; for (double w : wall) s += w; return s; }() / steps;
  state.counters["success"] = static_cast<double>(success) / count;
  state.counters["inconclusive"] = static_cast<double>(inconclusive) / count;
}
BENCHMARK(BM_Simulate)
    ->ArgsProduct({benchmark::CreateDenseRange(2, 7, 1), {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
