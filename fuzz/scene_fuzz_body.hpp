#pragma once
// The body of the fuzz_scene target, shared with the regression test that replays every
// input the fuzzer ever found a fault with (tests/data/fuzz_regressions).

#include <cstddef>
#include <cstdint>

namespace mog::fuzz {

/// Feeds arbitrary bytes through scene parsing and validation, the conditions at grasps
/// taken from the bytes, and candidate generation. Rejected input (mog::InputError) is
/// the expected outcome for most bytes; anything else escaping is a bug. Returns 1 when
/// the bytes made a valid scene.
int run_scene_input(const std::uint8_t* data, std::size_t size);

}  // namespace mog::fuzz
