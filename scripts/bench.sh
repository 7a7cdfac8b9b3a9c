#!/usr/bin/env bash
# Builds mog (Release) and runs its benchmarks; extra arguments go to every benchmark
# binary (e.g. --benchmark_filter=GenerateAndRank). After bench_candidates, a table of the
# analytic stage per scene with both rankings side by side (CPU time): the geometry with
# the paper's area ranking, with the predicted one, the predicted ranking alone and its
# share of the geometry, and the released implementation's 260-380 ms per scene over
# mog's with the predicted ranking (docs/design.md, "Ranking").
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh -DMOG_BUILD_BENCH=ON >/dev/null
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  if [ "$(basename "$b")" = bench_candidates ]; then
    "$b" --benchmark_out="$out" --benchmark_out_format=json "$@"
    python3 - "$out" <<'PY'
import json, sys
# CPU time per scene (us) by benchmark and object count (names BM_<what>/<objects>); the
# median when there are repetitions.
t = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    what, _, n = b["run_name"].partition("/")
    if b["run_type"] == "iteration" or b.get("aggregate_name") == "median":
        t.setdefault((what, n), {})[b["run_type"]] = b["cpu_time"]
t = {k: v.get("aggregate", v.get("iteration")) for k, v in t.items()}
rows = []
for n in map(str, range(2, 8)):
    a, p, r = (t.get((w, n)) for w in ("BM_GenerateAndRank", "BM_GenerateAndRankPredicted", "BM_RankPredicted"))
    if None not in (a, p, r):
        rows.append(f"{n:>7} {a:>10.0f} {p:>15.0f} {r:>13.0f} {100 * r / a:>16.0f}% {260e3 / p:>10.0f}-{380e3 / p:.0f}x")
if rows:
    print(f"{'objects':>7} {'area (us)':>10} {'predicted (us)':>15} {'ranking (us)':>13} {'ranking/geometry':>17} {'released/predicted':>19}")
    print("\n".join(rows))
PY
  else
    "$b" "$@"
  fi
done
