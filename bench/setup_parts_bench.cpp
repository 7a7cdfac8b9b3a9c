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
//   BM_MakeData/n           mj_makeData + mj_deleteData (one per simulating thread)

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
}
BENCHMARK(BM_MakeData)->DenseRange(2, 7)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
