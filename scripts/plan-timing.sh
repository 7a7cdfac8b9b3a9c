#!/usr/bin/env bash
# Times one-shot `mog plan` processes (GP, default settings) on protocol scenes and prints,
# per object count, the median over its scenes of
#   process  the whole process's wall time (hyperfine's median of RUNS runs; a shell loop
#            when hyperfine is missing) and its CPU time (user + system, hyperfine's mean;
#            steadier than wall time on a loaded machine)
#   plan     the plan's own planning_time_s, and its parts: setup (simulator_setup_time_s),
#            candidates (candidates_time_s) and the rest (the simulations), each the median
#            of RUNS runs of that scene
#   sims     simulations per plan, listed per scene
# The scenes come from `mog experiment scenes` (seed SEED, the first placement of the
# first PER_COUNT shape draws of each object count), written to a temporary folder.
#
# Usage: scripts/plan-timing.sh [MOG_BINARY]   (default build/mog)
# Environment: RUNS (10), SEED (2022), PER_COUNT (4), OBJECTS (2,3,4,5,6,7).
# The machine is shared: compare numbers from one run only.
set -euo pipefail
cd "$(dirname "$0")/.."
mog=$(realpath "${1:-build/mog}")
runs=${RUNS:-10}
seed=${SEED:-2022}
per_count=${PER_COUNT:-4}
objects=${OBJECTS:-2,3,4,5,6,7}
[ -x "$mog" ] || { echo "plan-timing: no mog binary at $mog (build first)" >&2; exit 2; }
command -v jq >/dev/null || { echo "plan-timing: needs jq" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$mog" experiment scenes --out "$tmp/scenes" --objects "$objects" --combinations "$per_count" --scenes 1 \
  --seed "$seed" >"$tmp/files.json"

# one line per scene: objects, process ms, plan ms, setup ms, candidates ms, simulations, process CPU ms.
: >"$tmp/rows"
jq -r '.files[] | "\(.objects) \(.file)"' "$tmp/files.json" | while read -r n file; do
  if command -v hyperfine >/dev/null; then
    hyperfine --shell=none --warmup 2 --runs "$runs" --style none --export-json "$tmp/h.json" \
      "$mog plan --scene $file" >/dev/null
    process_ms=$(jq '.results[0].median * 1000' "$tmp/h.json")
    cpu_ms=$(jq '(.results[0].user + .results[0].system) * 1000' "$tmp/h.json")
  else
    : >"$tmp/t"
    for _ in $(seq "$runs"); do
      t0=$(date +%s%N)
      "$mog" plan --scene "$file" >/dev/null
      echo $(( ($(date +%s%N) - t0) )) >>"$tmp/t"
    done
    process_ms=$(sort -n "$tmp/t" | jq -s 'sort | .[length / 2 | floor] / 1e6')
    cpu_ms=0
  fi
  : >"$tmp/plans"
  for _ in $(seq "$runs"); do "$mog" plan --scene "$file" | jq -c '[.planning_time_s, .simulator_setup_time_s, .candidates_time_s, .simulated]' >>"$tmp/plans"; done
  jq -rs --arg n "$n" --arg p "$process_ms" --arg c "$cpu_ms" '
    def med: sort | .[length / 2 | floor];
    "\($n) \($p) \(map(.[0]) | med * 1000) \(map(.[1]) | med * 1000) \(map(.[2]) | med * 1000) \(.[0][3]) \($c)"' \
    "$tmp/plans" >>"$tmp/rows"
done

echo "mog plan, one process per run, $runs runs per scene, seed $seed, $(nproc) cores, $(date -u +%Y-%m-%d)"
printf '%-8s %7s %11s %8s %8s %9s %14s %12s  %s\n' objects scenes process_ms cpu_ms plan_ms setup_ms candidates_ms simulate_ms sims
jq -Rrs '
  def med: sort | if length % 2 == 1 then .[length / 2 | floor] else (.[length / 2 - 1] + .[length / 2]) / 2 end;
  def f: . * 100 | round / 100;
  split("\n") | map(select(length > 0) | split(" ") | map(tonumber))
  | group_by(.[0])[]
  | [ .[0][0], length, (map(.[1]) | med | f), (map(.[6]) | med | f), (map(.[2]) | med | f), (map(.[3]) | med | f), (map(.[4]) | med | f),
      (map(.[2] - .[3] - .[4]) | med | f), (map(.[5] | tostring) | join(", ")) ]
  | @tsv' "$tmp/rows" | while IFS=$'\t' read -r n k p cpu plan setup cand simul sims; do
  printf '%-8s %7s %11s %8s %8s %9s %14s %12s  %s\n' "$n" "$k" "$p" "$cpu" "$plan" "$setup" "$cand" "$simul" "$sims"
done
