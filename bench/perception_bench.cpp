// Perception's time per 640 x 480 frame on one thread: a noisy ray-cast frame of a paper
// table (33 objects) and of an empty table, with a Perceiver kept between frames (the
// rays and the rasterised footprints are reused) and with one made per frame (the
// `perceive` call of `mog perceive`). The paper's budget: 0.5 s per frame, aim 0.1 s.

#include <benchmark/benchmark.h>

#include "mog/experiments/paper_table.hpp"
#include "mog/io/library_json.hpp"
#include "mog/perception/perceive.hpp"
#include "synthetic_frames.hpp"

namespace {

using namespace mog;

model::RgbdFrame table_frame(std::size_t objects) {
  const model::ObjectLibrary& lib = io::builtin_library();
  experiments::PaperTableOptions o;
  o.objects = objects;
  const model::Scene table = objects == 0 ? model::Scene::make({}) : experiments::paper_table(lib, 1, o);
  perception::testing::SyntheticOptions so;
  so.noise = true;
  return perception::testing::render_synthetic(table, model::overhead_camera(0.85), so);
}

void BM_PerceiveKeptPerceiver(benchmark::State& state) {
  const model::RgbdFrame frame = table_frame(static_cast<std::size_t>(state.range(0)));
  const perception::Perceiver perceiver(frame.camera, io::builtin_library());
  for (auto _ : state) benchmark::DoNotOptimize(perceiver.perceive(frame));
}
BENCHMARK(BM_PerceiveKeptPerceiver)->Arg(0)->Arg(33)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PerceiveNewPerceiver(benchmark::State& state) {
  const model::RgbdFrame frame = table_frame(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(perception::perceive(frame, io::builtin_library()));
}
BENCHMARK(BM_PerceiveNewPerceiver)->Arg(33)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
