#!/usr/bin/env bash
# Runs mog's whole test suite in two passes and prints the time it took.
#
# 1. scripts/setup.sh (installs the packages when any is missing, builds in Release with
#    gcc into build/, installs), then every test there. As root this includes the Slurm
#    smoke test (ctest label "slurm": installs slurm-wlm and munge when missing and runs a
#    one-node cluster for a minute).
# 2. A second build with clang under AddressSanitizer and UndefinedBehaviorSanitizer, with
#    the libFuzzer target (build-asan/), and its tests: every test that exercises memory,
#    that is all but the golden replays (label "replay": whole runs compared with
#    committed results, which pass 1 ran; under the sanitizers they would only repeat the
#    same code paths at many times the cost) and the Slurm smoke test; and the fuzz
#    target for a few seconds on its seed corpus and every saved regression (label
#    "fuzz"). Both compilers thus build everything with -Werror.
#
# env: MOG_SKIP_SANITIZE=1 skips pass 2; MOG_BUILD_DIR as in scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
start=$(date +%s)
passed=0
report() {
  local cpu
  cpu=$(times | tail -n 1)  # user and system CPU time of every command run here
  if [ $passed = 1 ]; then
    echo "test: all passed in $(( $(date +%s) - start )) s (CPU: user ${cpu% *}, system ${cpu#* })"
  else
    echo "test: FAILED after $(( $(date +%s) - start )) s (CPU: user ${cpu% *}, system ${cpu#* })"
  fi
}
trap report EXIT

./scripts/setup.sh
ctest --test-dir "${MOG_BUILD_DIR:-build}" --output-on-failure -j"$jobs"
if [ "${MOG_SKIP_SANITIZE:-0}" != "1" ]; then
  command -v clang++ >/dev/null || { echo "test: clang++ is missing (scripts/setup.sh installs it)"; exit 2; }
  # the compiler named, not only in CC/CXX: a build-asan/ configured with gcc is then
  # configured afresh.
  cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOG_SANITIZE=ON \
    -DMOG_FUZZ=ON -DMOG_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "slurm|replay|gl"
  # the cases that render with OpenGL: without the leak checker (tests/CMakeLists.txt).
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L gl -LE "slurm|replay"
fi
passed=1
