#!/usr/bin/env bash
# Times one-shot `mog next` processes on a table against one-shot `mog plan` processes on
# the same table's largest object group, and prints the medians over RUNS runs of
#   process  the whole process's wall time (ms)
#   cpu      its CPU time, user + system (ms; steadier than wall time on a loaded machine;
#            0 without /usr/bin/time)
#   plan     the planning time the command reports (ms): mog next's over every group it
#            planned for its step, mog plan's of its one group
# for: mog next (no state file), mog next writing a fresh state file, mog plan on the
# largest group (the first group Alg. 1 plans), and mog plan on the group whose grasp
# mog next returned (when the largest has none, mog next plans the next groups too).
# Runs are interleaved, so that a change in the machine's load hits every command alike.
#
# Usage: scripts/next-timing.sh [MOG_BINARY] [TABLE.json]
#        (default build/mog and data/scenes/paper_table.json, the 33-object default table)
# Environment: RUNS (21).
# The machine is shared: compare numbers from one run only.
set -euo pipefail
cd "$(dirname "$0")/.."
mog=$(realpath "${1:-build/mog}")
table=$(realpath "${2:-data/scenes/paper_table.json}")
runs=${RUNS:-21}
[ -x "$mog" ] || { echo "next-timing: no mog binary at $mog (build first)" >&2; exit 2; }
command -v jq >/dev/null || { echo "next-timing: needs jq" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$mog" next --scene "$table" --groups >"$tmp/first.json"
largest=$(jq -r '.groups[0] | join(",")' "$tmp/first.json")
found=$(jq -r '.step.group | join(",")' "$tmp/first.json")
planned=$(jq -r '.step.groups_planned' "$tmp/first.json")

# one line per run and command: name, process us, plan us, cpu us.
run() {
  local name=$1 field=$2
  shift 2
  local t0 t1 cpu=0
  t0=$(date +%s%N)
  if [ -x /usr/bin/time ]; then
    /usr/bin/time -f "%U %S" -o "$tmp/time" "$@" >"$tmp/out.json"
    cpu=$(awk '{ printf "%d", ($1 + $2) * 1e6 }' "$tmp/time")
  else
    "$@" >"$tmp/out.json"
  fi
  t1=$(date +%s%N)
  echo "$name $(( (t1 - t0) / 1000 )) $(jq "$field * 1e6 | round" "$tmp/out.json") $cpu" >>"$tmp/rows"
}
: >"$tmp/rows"
for i in $(seq "$runs"); do
  run next '.step.planning_time_s' "$mog" next --scene "$table"
  rm -f "$tmp/state.json"
  run next_state '.step.planning_time_s' "$mog" next --scene "$table" --state "$tmp/state.json"
  run plan_largest '.planning_time_s' "$mog" plan --scene "$table" --group "$largest"
  run plan_found '.planning_time_s' "$mog" plan --scene "$table" --group "$found"
done

echo "one-shot processes on $(basename "$table"), $runs runs each, $(nproc) cores, $(date -u +%Y-%m-%d)"
echo "largest group: $largest (mog next planned $planned groups; its grasp is for $found)"
printf '%-36s %12s %8s %10s\n' command process_ms cpu_ms plan_ms
jq -Rrs '
  def med: sort | if length % 2 == 1 then .[length / 2 | floor] else (.[length / 2 - 1] + .[length / 2]) / 2 end;
  split("\n") | map(select(length > 0) | split(" ")) | group_by(.[0])[]
  | [.[0][0], (map(.[1] | tonumber) | med / 1000 * 100 | round / 100), (map(.[2] | tonumber) | med / 1000 * 100 | round / 100),
     (map(.[3] | tonumber) | med / 1000 * 100 | round / 100)]
  | @tsv' "$tmp/rows" | while IFS=$'\t' read -r name process plan cpu; do
  case $name in
    next) label="mog next" ;;
    next_state) label="mog next --state (fresh file)" ;;
    plan_largest) label="mog plan --group <largest>" ;;
    plan_found) label="mog plan --group <next's group>" ;;
  esac
  printf '%-36s %12s %8s %10s\n' "$label" "$process" "$cpu" "$plan"
done
