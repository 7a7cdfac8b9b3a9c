// The cell's camera: wall time of one 640 x 480 RGB-D frame of the paper's 33-object table
// in software OpenGL, with the renderer's context and compiled model reused (the steady
// state), for the exact pinhole (rendered at K) and for distortion (rendered as a pinhole
// and resampled), noise on and off; and the first frame of a new renderer (context,
// compile, shader compile). docs/perception.md quotes these numbers.

#include <benchmark/benchmark.h>

#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/physics/camera_renderer.hpp"

namespace {

using namespace mog;

model::Scene paper_table() { return io::parse_scene(io::default_table_text(), "<default table>", io::builtin_library()); }

// range(0): 0 the default camera, 1 tilted with distortion; range(1): noise off / on.
model::CameraModel bench_camera(std::int64_t kind) {
  if (kind == 0) return model::overhead_camera();
  model::CameraModel c = model::tilted(model::overhead_camera(0.8), 0.14, 0.5);
  c.D = {0.05, -0.1, 0.0005, -0.0003, 0.0};
  return c;
}

void BM_Frame(benchmark::State& state) {
  physics::CameraRenderOptions o;
  o.noise = state.range(1) != 0;
  physics::CameraRenderer r(o);
  const model::Scene table = paper_table();
  const model::CameraModel camera = bench_camera(state.range(0));
  r.render(table, camera, 0);  // context, compile, shaders
  double render_s = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.render(table, camera, seed++));
    render_s += r.last_stats().render_s;
  }
  state.counters["mujoco_render_ms"] = 1e3 * render_s / static_cast<double>(state.iterations());
  state.SetLabel(std::string(physics::to_string(r.backend())) + ", " + (r.last_stats().resampled ? "resampled" : "direct"));
}
BENCHMARK(BM_Frame)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FirstFrame(benchmark::State& state) {
  const model::Scene table = paper_table();
  for (auto _ : state) {
    physics::CameraRenderer r{physics::CameraRenderOptions{}};
    benchmark::DoNotOptimize(r.render(table, model::overhead_camera(), 0));
  }
}
BENCHMARK(BM_FirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
