#!/usr/bin/env bash
# Builds mog (Release) and runs its benchmarks; extra arguments go to every benchmark
# binary (e.g. --benchmark_filter=GenerateAndRank).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh -DMOG_BUILD_BENCH=ON >/dev/null
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" "$@"
done
