// libFuzzer entry point: cmake -DMOG_FUZZ=ON with CC=clang CXX=clang++, then
//   build/fuzz/fuzz_scene -max_total_time=600 -timeout=10 tests/data/fuzz_corpus
// Any input that crashes goes into tests/data/fuzz_regressions (replayed by the tests).

#include <cstddef>
#include <cstdint>

#include "scene_fuzz_body.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)mog::fuzz::run_scene_input(data, size);
  return 0;
}
