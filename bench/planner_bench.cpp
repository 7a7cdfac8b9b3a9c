// What a plan costs besides the physics steps, on scenes of the paper's protocol (2-7
// objects; the scenes of the verdict reference set: protocol_scenes(n, 10, 4, 2022 + n)):
//
//   BM_SetupOneShot/n   building the simulator in a fresh process: each iteration forks a
//                       child that builds one simulator and reports the time, so nothing a
//                       previous build left behind (compiled models, assets) can be reused
//   BM_SetupRepeated/n  building simulators one after another in one process, as the
//                       experiments, the picking loop and the Python module do
//   BM_Plan/n           GP's whole plan (plan_grasp) in-process: medians of the plan, its
//                       setup and its candidates, simulations per plan
//   BM_PlanNoGrasp/n    GP on the scenes of that set where no grasp exists: it simulates
//                       every admissible candidate
//
// Targets (docs/physics.md, "Speed"): setup under 2 ms one-shot for 7 objects and under
// 0.3 ms amortised; a plan under 8 ms one-shot including setup.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>

#include <benchmark/benchmark.h>

#include "mog/experiments/protocol.hpp"
#include "mog/io/library_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace {

using namespace mog;
using Clock = std::chrono::steady_clock;

struct SceneCase {
  model::Scene scene;
  std::vector<std::size_t> group;
  std::vector<geom::Vec2> focus;  // the group's vertices, as plan_grasp focuses the simulator
};

std::vector<SceneCase> protocol_cases(std::size_t n) {
  std::vector<SceneCase> cases;
  for (model::Scene& s : experiments::protocol_scenes(n, 10, 4, 2022 + n, io::builtin_library())) {
    SceneCase c{std::move(s), {}, {}};
    for (std::size_t i = 0; i < c.scene.size(); ++i) {
      c.group.push_back(i);
      const auto v = c.scene.object(i).footprint().vertices();
      c.focus.insert(c.focus.end(), v.begin(), v.end());
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double build_seconds(const SceneCase& c) {
  const auto start = Clock::now();
  const auto sim = physics::make_mujoco_simulator(c.scene, {}, c.focus);
  benchmark::DoNotOptimize(sim.get());
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// the build in a child process; its time in seconds, or a negative value when the child failed.
double build_seconds_in_child(const SceneCase& c) {
  int fds[2];
  if (pipe(fds) != 0) return -1.0;
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return -1.0;
  }
  if (pid == 0) {
    close(fds[0]);
    const double t = build_seconds(c);
    const ssize_t written = write(fds[1], &t, sizeof t);
    _exit(written == static_cast<ssize_t>(sizeof t) ? 0 : 1);
  }
  close(fds[1]);
  double t = -1.0;
  if (read(fds[0], &t, sizeof t) != static_cast<ssize_t>(sizeof t)) t = -1.0;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? t : -1.0;
}

void BM_SetupOneShot(benchmark::State& state) {
  const std::vector<SceneCase> cases = protocol_cases(static_cast<std::size_t>(state.range(0)));
  std::vector<double> times;
  std::size_t i = 0;
  for (auto _ : state) {
    const double t = build_seconds_in_child(cases[i++ % cases.size()]);
    if (t < 0.0) {
      state.SkipWithError("the child process failed");
      return;
    }
    state.SetIterationTime(t);
    times.push_back(t);
  }
  state.counters["median_ms"] = 1e3 * median(times);
}
BENCHMARK(BM_SetupOneShot)->DenseRange(2, 7)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_SetupRepeated(benchmark::State& state) {
  const std::vector<SceneCase> cases = protocol_cases(static_cast<std::size_t>(state.range(0)));
  std::vector<double> times;
  std::size_t i = 0;
  for (auto _ : state) {
    const double t = build_seconds(cases[i++ % cases.size()]);
    state.SetIterationTime(t);
    times.push_back(t);
  }
  state.counters["median_ms"] = 1e3 * median(times);
}
BENCHMARK(BM_SetupRepeated)->DenseRange(2, 7)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

// plans on `cases` in turn; counters from the plans' own timers.
void run_plans(benchmark::State& state, const std::vector<SceneCase>& cases) {
  std::vector<double> plan_s, setup_s, candidates_s, check_s;
  double simulations = 0;
  std::size_t found = 0, i = 0;
  for (auto _ : state) {
    const SceneCase& c = cases[i++ % cases.size()];
    const plan::PlanResult r = plan::plan_grasp(c.scene, c.group, plan::PlannerOptions{});
    plan_s.push_back(r.planning_time_s);
    setup_s.push_back(r.simulator_setup_time_s);
    candidates_s.push_back(r.candidates_time_s);
    check_s.insert(check_s.end(), r.simulation_times_s.begin(), r.simulation_times_s.end());
    simulations += static_cast<double>(r.simulated);
    found += r.found ? 1 : 0;
  }
  const auto plans = static_cast<double>(plan_s.size());
  state.counters["median_ms"] = 1e3 * median(plan_s);
  state.counters["setup_ms"] = 1e3 * median(setup_s);
  state.counters["candidates_ms"] = 1e3 * median(candidates_s);
  state.counters["check_ms"] = 1e3 * median(check_s);
  state.counters["sims"] = simulations / plans;
  state.counters["found"] = static_cast<double>(found) / plans;
  state.counters["scenes"] = static_cast<double>(cases.size());
}

void BM_Plan(benchmark::State& state) {
  run_plans(state, protocol_cases(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_Plan)->DenseRange(2, 7)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PlanNoGrasp(benchmark::State& state) {
  std::vector<SceneCase> cases;
  for (SceneCase& c : protocol_cases(static_cast<std::size_t>(state.range(0)))) {
    if (!plan::plan_grasp(c.scene, c.group, plan::PlannerOptions{}).found) cases.push_back(std::move(c));
  }
  if (cases.empty()) {
    state.SkipWithError("every scene of this count has a grasp");
    return;
  }
  run_plans(state, cases);
}
BENCHMARK(BM_PlanNoGrasp)->DenseRange(2, 7)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
