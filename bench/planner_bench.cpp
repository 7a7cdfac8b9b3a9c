// What a plan costs besides the physics steps, on scenes of the paper's protocol (2-7
// objects; the scenes of the verdict reference set: protocol_scenes(n, 10, 4, 2022 + n)):
//
//   BM_SetupOneShot/n   building the simulator in a fresh process: each iteration forks a
//                       child that builds one simulator and reports the time, so nothing a
//                       previous build left behind (compiled models in the process's
//                       cache, memory pages) can be reused, as long as the parent itself
//                       builds nothing: it runs first, or alone
//                       (--benchmark_filter=SetupOneShot)
//   BM_SetupRepeated/n  building simulators one after another in one process, as the
//                       experiments, the picking loop and the Python module do: the 40
//                       scenes are 10 shape draws of 4 placements, so a structure is
//                       compiled once and its other placements come from the cache
//   BM_Plan/n           GP's whole plan (plan_grasp) in-process: medians of the plan, its
//                       setup and its candidates, simulations per plan
//   BM_PlanNoGrasp/n    GP on the scenes of that set where no grasp exists: it simulates
//                       every admissible candidate
//
// Setup benchmarks report the median wall and CPU time (cpu_ms) of a build; the machine
// is shared, and wall times of short runs grow with its load. Targets (docs/physics.md,
// "Speed"): setup under 2 ms one-shot for 7 objects and under 0.3 ms amortised; a plan
// under 8 ms one-shot including setup.

#include <sys/wait.h>
#include <unistd.h>

#include <ctime>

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

// wall and CPU time of one build (s): on a shared machine the CPU time (user and
// system, page faults included) is the steadier figure.
struct BuildTime {
  double wall_s = -1.0;
  double cpu_s = -1.0;
};

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

BuildTime build_time(const SceneCase& c) {
  const double cpu0 = thread_cpu_seconds();
  const auto start = Clock::now();
  const auto sim = physics::make_mujoco_simulator(c.scene, {}, c.focus);
  benchmark::DoNotOptimize(sim.get());
  return {std::chrono::duration<double>(Clock::now() - start).count(), thread_cpu_seconds() - cpu0};
}

// the build in a child process; negative times when the child failed.
BuildTime build_time_in_child(const SceneCase& c) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return {};
  }
  if (pid == 0) {
    close(fds[0]);
    const BuildTime t = build_time(c);
    const ssize_t written = write(fds[1], &t, sizeof t);
    _exit(written == static_cast<ssize_t>(sizeof t) ? 0 : 1);
  }
  close(fds[1]);
  BuildTime t;
  if (read(fds[0], &t, sizeof t) != static_cast<ssize_t>(sizeof t)) t = {};
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? t : BuildTime{};
}

template <class Build>
void run_builds(benchmark::State& state, Build build) {
  const std::vector<SceneCase> cases = protocol_cases(static_cast<std::size_t>(state.range(0)));
  std::vector<double> wall, cpu;
  std::size_t i = 0;
  for (auto _ : state) {
    const BuildTime t = build(cases[i++ % cases.size()]);
    if (t.wall_s < 0.0) {
      state.SkipWithError("the child process failed");
      return;
    }
    state.SetIterationTime(t.wall_s);
    wall.push_back(t.wall_s);
    cpu.push_back(t.cpu_s);
  }
  state.counters["median_ms"] = 1e3 * median(wall);
  state.counters["cpu_ms"] = 1e3 * median(cpu);
}

void BM_SetupOneShot(benchmark::State& state) { run_builds(state, build_time_in_child); }
BENCHMARK(BM_SetupOneShot)->DenseRange(2, 7)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_SetupRepeated(benchmark::State& state) { run_builds(state, build_time); }
BENCHMARK(BM_SetupRepeated)->DenseRange(2, 7)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

// plans on `cases` in turn; counters from the plans' own timers.
void run_plans(benchmark::State& state, const std::vector<SceneCase>& cases) {
  std::vector<double> plan_s, setup_s, candidates_s, check_s;
  double simulations = 0;
  std::size_t found = 0, i = 0;
  for (auto _ : state) {
    const SceneCase& c = cases[i++ % cases.size()];
    const plan::PlanResult r = plan::plan_grasp(c.scene, c.group, plan::PlannerOptions{});
    plan_s.push_back(r.timing.planning_s);
    setup_s.push_back(r.timing.simulator_setup_s);
    candidates_s.push_back(r.timing.candidates_s);
    check_s.insert(check_s.end(), r.timing.simulations_s.begin(), r.timing.simulations_s.end());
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
