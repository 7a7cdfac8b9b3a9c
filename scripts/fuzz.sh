#!/usr/bin/env bash
# Builds the libFuzzer target fuzz_scene with clang (build-fuzz/) and runs it for
# ${1:-600} seconds on a copy of the seed corpus. Inputs that make it fail land in
# build-fuzz/artifacts/; add each to tests/data/fuzz_regressions/ with the fix.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (apt-get install clang libclang-rt-14-dev)"; exit 2; }
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOG_FUZZ=ON \
  -DMOG_BUILD_TESTS=OFF -DMOG_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_scene
mkdir -p build-fuzz/corpus build-fuzz/artifacts
cp -n tests/data/fuzz_corpus/* build-fuzz/corpus/
build-fuzz/fuzz/fuzz_scene -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus
