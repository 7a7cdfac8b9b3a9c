#!/usr/bin/env bash
# Runs mog's whole test suite: installs and builds first when needed (scripts/setup.sh),
# runs the tests, then builds and runs them again under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-asan/). MOG_SKIP_SANITIZE=1 skips the second pass.
# The first pass includes the Slurm smoke test (ctest label "slurm", as root: it installs
# slurm-wlm and munge when missing and runs a one-node cluster for a minute); the second
# leaves it out, as it would only repeat the same daemons with a slower binary.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
./scripts/setup.sh
ctest --test-dir "${MOG_BUILD_DIR:-build}" --output-on-failure -j"$jobs"
if [ "${MOG_SKIP_SANITIZE:-0}" != "1" ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOG_SANITIZE=ON -DMOG_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE slurm
fi
echo "test: all passed"
