#!/usr/bin/env bash
# Runs a mog experiment on a Slurm cluster: a job array with one shard per task, each
# task writing its own results folder, and a merge job that starts once every task has
# succeeded (--dependency=afterok) and writes the outputs of the whole run.
#
# Submit by running this file on a login node (it calls sbatch itself, twice):
#
#   scripts/slurm/experiment.sbatch [OPTIONS] RESULTS EXPERIMENT [MOG FLAGS...]
#
#   -n N        shards, i.e. array tasks (default 8)
#   -a LIST     submit only these tasks, e.g. 3,5 or 0-3 (default 0-(N-1)); the merge
#               still reads all N folders
#   -m PATH     the mog binary (default: this repository's build/mog, else mog on PATH)
#   -s OPTIONS  more sbatch options for every job, one string: "--partition=short
#               --time=2:00:00 --cpus-per-task=2"
#
# RESULTS must be a folder every node sees (a shared file system). Task I runs
#   mog experiment EXPERIMENT FLAGS --shard I/N --results RESULTS/shard-I-of-N
# and the merge job runs
#   mog experiment merge RESULTS/shard-0-of-N ... --out RESULTS/EXPERIMENT.json
#       --csv RESULTS/EXPERIMENT.csv --plot RESULTS/EXPERIMENT.svg
# Logs go to RESULTS/logs/. A task that fails or times out is simply submitted again
# (the same command, or -a with its number): its finished scenes are kept and skipped.
#
# Example, Fig. 8 in 16 shards of 2 threads:
#   scripts/slurm/experiment.sbatch -n 16 -s "--cpus-per-task=2 --time=1:00:00" \
#       /shared/fig8 conditions --threads 2
set -euo pipefail

usage() {
  sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | grep '^#' | sed 's/^# \{0,1\}//' >&2
  exit 2
}

stage=submit
case "${1:-}" in
  --task | --merge) stage=${1#--}; shift ;;
esac

if [ "$stage" = submit ]; then
  shards=8
  array=""
  mog=""
  sbatch_options=""
  while getopts "n:a:m:s:h" opt; do
    case "$opt" in
      n) shards=$OPTARG ;;
      a) array=$OPTARG ;;
      m) mog=$OPTARG ;;
      s) sbatch_options=$OPTARG ;;
      *) usage ;;
    esac
  done
  shift $((OPTIND - 1))
  [ $# -ge 2 ] || usage
  results=$1
  experiment=$2
  shift 2
  case "$shards" in '' | *[!0-9]* | 0) echo "experiment.sbatch: -n must be a positive integer, got '$shards'" >&2; exit 2 ;; esac
  if [ -z "$mog" ]; then
    here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
    if [ -x "$here/../../build/mog" ]; then mog="$here/../../build/mog"; else mog=$(command -v mog || true); fi
  fi
  [ -n "$mog" ] && [ -x "$mog" ] || { echo "experiment.sbatch: no mog binary (build it, or give -m PATH)" >&2; exit 2; }
  command -v sbatch >/dev/null || { echo "experiment.sbatch: sbatch not found: is this a Slurm login node?" >&2; exit 2; }
  mog=$(cd "$(dirname "$mog")" && pwd)/$(basename "$mog")
  mkdir -p "$results/logs"
  results=$(cd "$results" && pwd)
  [ -n "$array" ] || array="0-$((shards - 1))"
  self=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")
  # shellcheck disable=SC2086  # sbatch_options is a list of options
  job=$(sbatch --parsable --array="$array" --job-name="mog-$experiment" --output="$results/logs/shard-%a.out" \
    $sbatch_options "$self" --task "$mog" "$shards" "$results" "$experiment" "$@")
  job=${job%%;*}
  # shellcheck disable=SC2086
  merge=$(sbatch --parsable --dependency="afterok:$job" --kill-on-invalid-dep=yes --job-name="mog-$experiment-merge" \
    --output="$results/logs/merge.out" $sbatch_options "$self" --merge "$mog" "$shards" "$results" "$experiment")
  merge=${merge%%;*}
  echo "experiment.sbatch: array job $job (tasks $array of $shards shards), merge job $merge; outputs in $results"
  echo "$job $merge" >"$results/logs/jobs"
  exit 0
fi

# inside a job: --task|--merge MOG SHARDS RESULTS EXPERIMENT [FLAGS...]
mog=$1
shards=$2
results=$3
experiment=$4
shift 4
if [ "$stage" = task ]; then
  i=${SLURM_ARRAY_TASK_ID:?"experiment.sbatch --task runs as a Slurm array task"}
  echo "experiment.sbatch: shard $i/$shards of $experiment on $(uname -n)"
  exec "$mog" experiment "$experiment" "$@" --quiet --shard "$i/$shards" --results "$results/shard-$i-of-$shards"
fi
dirs=()
for ((i = 0; i < shards; i++)); do dirs+=("$results/shard-$i-of-$shards"); done
exec "$mog" experiment merge "${dirs[@]}" --quiet --out "$results/$experiment.json" --csv "$results/$experiment.csv" \
  --plot "$results/$experiment.svg"
