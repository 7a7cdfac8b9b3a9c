// The parts of building a simulator (make_mujoco_simulator), each alone, on the scenes of
// the verdict reference set (protocol_scenes(n, 10, 4, 2022 + n)), so a change to the
// setup knows what each part costs. Reads the physics module's private headers: this is
// its profile driver, not a user of the public API.
//
//   BM_MjcfText/n           the MJCF text and its structure key (build_mjcf_text)
//   BM_Compile/n            load_model: parse + compile from an in-memory file
//   BM_CompileNoExact/n     the same with exactmeshinertia off (MuJoCo's default inertia)
//   BM_CompileGripperOnly   the model without objects: the fixed part of every compile
//   BM_VirtualFileSystem    mj_defaultVFS + mj_deleteVFS of the 2 MB file table alone
//   BM_CopyModel/n          one mj_copyModel (a world makes three: its placed model and
//                           the two lift models)
//   BM_MakeData/n           mj_makeData + mj_deleteData (one per simulating thread); the
//                           arena's size (arena_MB) grows with njmax^2
//   BM_FirstCompile/n       load_model first in a fresh (forked) process: CPU time, page
//                           faults included
//   BM_FirstCompileVfs/n    the same through MuJoCo's 2 MB virtual file system (how
//                           load_model compiled before, and still does where the system
//                           has no in-memory files)
//   BM_PlaceObjects/n       reusing a cached structure for another placement of the same
//                           shapes: mj_copyModel and place_objects (new body poses,
//                           mj_setConst), as a world does on a cache hit
//   BM_WorldMiss/n          a whole simulator in a warm process whose cache does not
//                           hold the structure (cleared before each build)
//   BM_WorldHit/n           the same when it does (the other placements of the shapes)

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <ctime>
#include <memory>

#include <benchmark/benchmark.h>

#include "mjcf.hpp"
#include "model_cache.hpp"
#include "mog/experiments/protocol.hpp"
#include "mog/io/library_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"
#include "mujoco_runtime.hpp"

namespace {

using namespace mog;
using physics::detail::ModelPtr;

std::vector<std::string> mjcf_texts(std::size_t n) {
  std::vector<std::string> texts;
  for (const model::Scene& s : experiments::protocol_scenes(n, 10, 4, 2022 + n, io::builtin_library())) {
    std::vector<std::size_t> all(s.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    texts.push_back(physics::detail::build_mjcf(s, all, {}));
  }
  return texts;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t p = text.find(from);
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

ModelPtr compile(const std::string& mjcf, benchmark::State& state) {
  std::string error;
  ModelPtr m = physics::detail::load_model(mjcf, error);
  if (!m) state.SkipWithError(error.c_str());
  return m;
}

void compile_all(benchmark::State& state, const std::vector<std::string>& texts) {
  std::size_t i = 0;
  for (auto _ : state) {
    ModelPtr m = compile(texts[i++ % texts.size()], state);
    if (!m) return;
    benchmark::DoNotOptimize(m.get());
  }
}

void BM_MjcfText(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto scenes = experiments::protocol_scenes(n, 10, 4, 2022 + n, io::builtin_library());
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  std::size_t i = 0;
  for (auto _ : state) {
    const physics::detail::MjcfText x = physics::detail::build_mjcf_text(scenes[i++ % scenes.size()], all, {});
    benchmark::DoNotOptimize(x.text.data());
  }
}
BENCHMARK(BM_MjcfText)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

void BM_Compile(benchmark::State& state) { compile_all(state, mjcf_texts(static_cast<std::size_t>(state.range(0)))); }
BENCHMARK(BM_Compile)->DenseRange(2, 7)->Unit(benchmark::kMillisecond);

void BM_CompileNoExact(benchmark::State& state) {
  std::vector<std::string> texts = mjcf_texts(static_cast<std::size_t>(state.range(0)));
  for (std::string& t : texts) t = replaced(t, "exactmeshinertia=\"true\"", "exactmeshinertia=\"false\"");
  compile_all(state, texts);
}
BENCHMARK(BM_CompileNoExact)->DenseRange(2, 7)->Unit(benchmark::kMillisecond);

void BM_CompileGripperOnly(benchmark::State& state) {
  const auto scenes = experiments::protocol_scenes(2, 1, 1, 2024, io::builtin_library());
  const std::string text = physics::detail::build_mjcf(scenes.front(), {}, {});
  compile_all(state, {text});
}
BENCHMARK(BM_CompileGripperOnly)->Unit(benchmark::kMillisecond);

void BM_VirtualFileSystem(benchmark::State& state) {
  for (auto _ : state) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    benchmark::DoNotOptimize(vfs.get());
    mj_deleteVFS(vfs.get());
  }
}
BENCHMARK(BM_VirtualFileSystem)->Unit(benchmark::kMicrosecond);

std::vector<ModelPtr> models(std::size_t n, benchmark::State& state) {
  std::vector<ModelPtr> ms;
  for (const std::string& t : mjcf_texts(n)) {
    ModelPtr m = compile(t, state);
    if (!m) return {};
    ms.push_back(std::move(m));
  }
  return ms;
}

void BM_CopyModel(benchmark::State& state) {
  const std::vector<ModelPtr> ms = models(static_cast<std::size_t>(state.range(0)), state);
  if (ms.empty()) return;
  std::size_t i = 0;
  for (auto _ : state) {
    const ModelPtr copy(mj_copyModel(nullptr, ms[i++ % ms.size()].get()));
    benchmark::DoNotOptimize(copy.get());
  }
}
BENCHMARK(BM_CopyModel)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

void BM_MakeData(benchmark::State& state) {
  const std::vector<ModelPtr> ms = models(static_cast<std::size_t>(state.range(0)), state);
  if (ms.empty()) return;
  std::size_t i = 0;
  for (auto _ : state) {
    const physics::detail::DataPtr d(mj_makeData(ms[i++ % ms.size()].get()));
    benchmark::DoNotOptimize(d.get());
  }
  double arena = 0;
  for (const ModelPtr& m : ms) arena += static_cast<double>(m->nstack) * sizeof(mjtNum);
  state.counters["arena_MB"] = 1e-6 * arena / static_cast<double>(ms.size());
}
BENCHMARK(BM_MakeData)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds of `work` in a forked child (negative when the child failed).
template <class Work>
double cpu_seconds_in_child(Work work) {
  int fds[2];
  if (pipe(fds) != 0) return -1.0;
  const pid_t pid = fork();
  if (pid < 0) return -1.0;
  if (pid == 0) {
    close(fds[0]);
    const double t0 = thread_cpu_seconds();
    const bool ok = work();
    const double t = ok ? thread_cpu_seconds() - t0 : -1.0;
    _exit(write(fds[1], &t, sizeof t) == static_cast<ssize_t>(sizeof t) ? 0 : 1);
  }
  close(fds[1]);
  double t = -1.0;
  if (read(fds[0], &t, sizeof t) != static_cast<ssize_t>(sizeof t)) t = -1.0;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return t;
}

template <class Work>
void first_in_process(benchmark::State& state, Work work) {
  const std::vector<std::string> texts = mjcf_texts(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::string& text = texts[i++ % texts.size()];
    const double t = cpu_seconds_in_child([&] { return work(text); });
    if (t < 0.0) {
      state.SkipWithError("the child process failed");
      return;
    }
    state.SetIterationTime(t);
  }
}

void BM_FirstCompile(benchmark::State& state) {
  first_in_process(state, [](const std::string& text) {
    std::string error;
    return physics::detail::load_model(text, error) != nullptr;
  });
}
BENCHMARK(BM_FirstCompile)->DenseRange(2, 7, 5)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_FirstCompileVfs(benchmark::State& state) {
  first_in_process(state, [](const std::string& text) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const char* name = "mog_grasp.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0) return false;
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
    char error[1024] = "";
    const ModelPtr m(mj_loadXML(name, vfs.get(), error, sizeof error));
    mj_deleteVFS(vfs.get());
    return m != nullptr;
  });
}
BENCHMARK(BM_FirstCompileVfs)->DenseRange(2, 7, 5)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_PlaceObjects(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  // placements 0 and 1 of the first shape draw: the same shapes in the same order.
  const auto scenes = experiments::protocol_scenes(n, 1, 2, 2022 + n, io::builtin_library());
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  const ModelPtr base = compile(physics::detail::build_mjcf(scenes[0], all, {}), state);
  if (!base) return;
  const physics::detail::DataPtr d(mj_makeData(base.get()));
  std::vector<int> bodies;
  std::vector<geom::Pose2> poses;
  for (std::size_t k = 0; k < n; ++k) {
    bodies.push_back(mj_name2id(base.get(), mjOBJ_BODY, physics::detail::object_body_name(k).c_str()));
    poses.push_back(scenes[1].object(k).pose());
  }
  for (auto _ : state) {
    const ModelPtr m(mj_copyModel(nullptr, base.get()));
    physics::detail::place_objects(m.get(), bodies, poses, d.get());
    benchmark::DoNotOptimize(m.get());
  }
}
BENCHMARK(BM_PlaceObjects)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

struct WorldCase {
  model::Scene scene;
  std::vector<geom::Vec2> focus;
};

std::vector<WorldCase> world_cases(std::size_t n) {
  std::vector<WorldCase> cases;
  for (model::Scene& s : experiments::protocol_scenes(n, 10, 4, 2022 + n, io::builtin_library())) {
    WorldCase c{std::move(s), {}};
    for (const model::SceneObject& o : c.scene.objects()) {
      const auto v = o.footprint().vertices();
      c.focus.insert(c.focus.end(), v.begin(), v.end());
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

void BM_WorldMiss(benchmark::State& state) {
  const std::vector<WorldCase> cases = world_cases(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    physics::detail::model_cache().clear();
    state.ResumeTiming();
    const WorldCase& c = cases[i++ % cases.size()];
    const auto sim = physics::make_mujoco_simulator(c.scene, {}, c.focus);
    benchmark::DoNotOptimize(sim.get());
  }
}
BENCHMARK(BM_WorldMiss)->DenseRange(2, 7, 5)->Unit(benchmark::kMicrosecond);

void BM_WorldHit(benchmark::State& state) {
  const std::vector<WorldCase> cases = world_cases(static_cast<std::size_t>(state.range(0)));
  for (const WorldCase& c : cases) (void)physics::make_mujoco_simulator(c.scene, {}, c.focus);  // every structure cached
  std::size_t i = 0;
  for (auto _ : state) {
    const WorldCase& c = cases[i++ % cases.size()];
    const auto sim = physics::make_mujoco_simulator(c.scene, {}, c.focus);
    benchmark::DoNotOptimize(sim.get());
  }
}
BENCHMARK(BM_WorldHit)->DenseRange(2, 7, 5)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
