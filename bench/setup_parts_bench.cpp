// The parts of building a simulator (make_mujoco_simulator), each alone, on the scenes of
// the verdict reference set (protocol_scenes(n, 10, 4, 2022 + n)), so a change to the
// setup knows what each part costs. Reads the physics module's private headers: this is
// its profile driver, not a user of the public API.
//
//   BM_MjcfText/n           the MJCF text
//   BM_Compile/n            mj_loadXML through the virtual file system: parse + compile
//   BM_CompileNoExact/n     the same with exactmeshinertia off (MuJoCo's default inertia)
//   BM_CompileGripperOnly   the model without objects: the fixed part of every compile
//   BM_VirtualFileSystem    mj_defaultVFS + mj_deleteVFS of the 2 MB file table alone
//   BM_CopyModel/n          one mj_copyModel (the simulator makes two: the lift models)
//   BM_MakeData/n           mj_makeData + mj_deleteData (one per simulating thread); the
//                           arena's size (arena_MB) grows with njmax^2
//   BM_FirstCompile/n       the compile as load_model does it, first in a fresh (forked)
//                           process: CPU time, page faults included
//   BM_FirstCompileMemfd/n  the same read from an in-memory file (memfd) by path, without
//                           MuJoCo's 2 MB virtual file system
//   BM_MovedModel/n         reusing a compiled model for another placement of the same
//                           shapes: mj_copyModel, new body poses, mj_setConst

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <memory>

#include <benchmark/benchmark.h>

#include "mjcf.hpp"
#include "mog/experiments/protocol.hpp"
#include "mog/io/library_json.hpp"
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
    const std::string x = physics::detail::build_mjcf(scenes[i++ % scenes.size()], all, {});
    benchmark::DoNotOptimize(x.data());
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

void BM_FirstCompileMemfd(benchmark::State& state) {
  first_in_process(state, [](const std::string& text) {
    const int fd = memfd_create("mog_grasp.xml", 0);
    if (fd < 0 || write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) return false;
    const std::string path = "/proc/self/fd/" + std::to_string(fd);
    char error[1024] = "";
    const ModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
    close(fd);
    return m != nullptr;
  });
}
BENCHMARK(BM_FirstCompileMemfd)->DenseRange(2, 7, 5)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_MovedModel(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  // placements 0 and 1 of the first shape draw: the same shapes in the same order.
  const auto scenes = experiments::protocol_scenes(n, 1, 2, 2022 + n, io::builtin_library());
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  const ModelPtr base = compile(physics::detail::build_mjcf(scenes[0], all, {}), state);
  if (!base) return;
  const physics::detail::DataPtr d(mj_makeData(base.get()));
  for (auto _ : state) {
    const ModelPtr m(mj_copyModel(nullptr, base.get()));
    for (std::size_t k = 0; k < n; ++k) {
      const int b = mj_name2id(m.get(), mjOBJ_BODY, physics::detail::object_body_name(k).c_str());
      const geom::Pose2& p = scenes[1].object(k).pose();
      mjtNum* pos = m->body_pos + 3 * b;
      mjtNum* quat = m->body_quat + 4 * b;
      pos[0] = p.x;
      pos[1] = p.y;
      quat[0] = std::cos(0.5 * p.theta);
      quat[1] = quat[2] = 0.0;
      quat[3] = std::sin(0.5 * p.theta);
    }
    mj_setConst(m.get(), d.get());
    benchmark::DoNotOptimize(m.get());
  }
}
BENCHMARK(BM_MovedModel)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
