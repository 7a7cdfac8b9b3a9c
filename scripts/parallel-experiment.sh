#!/usr/bin/env bash
# Runs a mog experiment in shards on one machine with GNU parallel, then merges them: the
# way to use every core (or several machines over ssh, with parallel's own -S) without a
# scheduler. The same folders as scripts/slurm/experiment.sbatch, so either can resume
# the other's run.
#
#   scripts/parallel-experiment.sh [OPTIONS] RESULTS EXPERIMENT [MOG FLAGS...]
#
#   -n N      shards (default: the number of cores)
#   -j J      shards at once (default: the number of cores)
#   -m PATH   the mog binary (default: this repository's build/mog, else mog on PATH)
#
# Shard I runs  mog experiment EXPERIMENT FLAGS --shard I/N --results RESULTS/shard-I-of-N,
# then  mog experiment merge RESULTS/shard-*-of-N --out RESULTS/EXPERIMENT.json
#       --csv RESULTS/EXPERIMENT.csv --plot RESULTS/EXPERIMENT.svg
# prints the summary. Interrupted, the same command resumes: finished scenes are kept.
#
# Example, Fig. 8 on every core:
#   scripts/parallel-experiment.sh results/fig8 conditions
set -euo pipefail

usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | grep '^#' | sed 's/^# \{0,1\}//' >&2
  exit 2
}

shards=$(nproc)
jobs=$(nproc)
mog=""
while getopts "n:j:m:h" opt; do
  case "$opt" in
    n) shards=$OPTARG ;;
    j) jobs=$OPTARG ;;
    m) mog=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || usage
results=$1
experiment=$2
shift 2
case "$shards" in '' | *[!0-9]* | 0) echo "parallel-experiment: -n must be a positive integer, got '$shards'" >&2; exit 2 ;; esac
case "$jobs" in '' | *[!0-9]* | 0) echo "parallel-experiment: -j must be a positive integer, got '$jobs'" >&2; exit 2 ;; esac
if [ -z "$mog" ]; then
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  if [ -x "$here/../build/mog" ]; then mog="$here/../build/mog"; else mog=$(command -v mog || true); fi
fi
[ -n "$mog" ] && [ -x "$mog" ] || { echo "parallel-experiment: no mog binary (build it, or give -m PATH)" >&2; exit 2; }
command -v parallel >/dev/null || { echo "parallel-experiment: GNU parallel is not installed (apt-get install parallel)" >&2; exit 2; }

mkdir -p "$results/logs"
start=$(date +%s)
# -q: the command's words are passed as they are, whatever spaces they hold.
parallel --will-cite --halt now,fail=1 -j "$jobs" --joblog "$results/logs/joblog" -q \
  "$mog" experiment "$experiment" "$@" --quiet --shard "{}/$shards" --results "$results/shard-{}-of-$shards" \
  ::: $(seq 0 $((shards - 1))) >/dev/null
dirs=()
for ((i = 0; i < shards; i++)); do dirs+=("$results/shard-$i-of-$shards"); done
"$mog" experiment merge "${dirs[@]}" --quiet --out "$results/$experiment.json" --csv "$results/$experiment.csv" \
  --plot "$results/$experiment.svg"
echo "parallel-experiment: $experiment in $shards shards, $jobs at once: $(($(date +%s) - start)) s; outputs in $results" >&2
