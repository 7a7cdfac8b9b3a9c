#!/usr/bin/env bash
# Rebuilds every figure docs/ shows, from full-size runs of the paper's experiments:
#   docs/figures/fig8_conditions.svg  mog experiment conditions  (Fig. 8: 1200 scenes,
#                                     172 671 simulations; about 70 core-minutes)
#   docs/figures/fig9_planning.svg    mog experiment planning    (Fig. 9: 1200 scenes x
#                                     4 methods; about 13 core-minutes)
#   docs/figures/robustness.svg       mog experiment robustness  (1200 scenes x 3 noise
#                                     levels x 3 planners; about 20 core-minutes; one
#                                     process with --threads JOBS, not resumable)
#   docs/figures/table1_camera.svg    mog experiment picking --perception rgbd  (Table 1
#                                     through the cell's RGB-D camera: 20 tables x 2
#                                     modes; about 6.5 core-minutes; resumable)
# Fig. 8 and Fig. 9 run in 8 shards on every core with GNU parallel (scripts/parallel-experiment.sh).
# The results folders (build/figures/RUN/) are kept: run the script again after an
# interruption and it resumes where it stopped; delete them to start over.
#
#   scripts/figures.sh [--small] [--out DIR] [-j JOBS]
#
#   --small   a few scenes per experiment, to check the script in a minute; writes to
#             build/figures-small/ (not to docs/figures/) unless --out is given.
#             MOG_FIGURES_SMALL=1 does the same.
#   --out     where the figures go (default docs/figures)
#   -j        shards at once (default: the number of cores)
set -euo pipefail
cd "$(dirname "$0")/.."

usage() {
  sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//' >&2
  exit 2
}

small=${MOG_FIGURES_SMALL:-0}
out=""
jobs=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --small) small=1 ;;
    --out) out=${2:?--out needs a folder}; shift ;;
    -j) jobs=${2:?-j needs a number}; shift ;;
    *) usage ;;
  esac
  shift
done
mog=${MOG_BINARY:-build/mog}
[ -x "$mog" ] || { echo "figures: no $mog: build first (scripts/setup.sh)" >&2; exit 2; }

if [ "$small" = 1 ]; then
  size=(--objects "2,5" --combinations 1 --scenes 2)
  tables=(--tables 1 --objects 6)
  runs=build/figures-small
  out=${out:-build/figures-small}
else
  size=()  # the paper's: objects 2-7, 20 shape draws x 10 placements
  tables=(--tables 20)  # Table 1's 20 tables of 33 objects
  runs=build/figures
  out=${out:-docs/figures}
fi
mkdir -p "$out" "$runs"

# figure file, experiment, flags: the commands docs/experiments.md shows.
figure() {
  local file=$1 experiment=$2
  shift 2
  echo "figures: $file from mog experiment $experiment ${size[*]} $*" >&2
  scripts/parallel-experiment.sh -n 8 -j "$jobs" -m "$mog" "$runs/$experiment" "$experiment" "${size[@]}" "$@" \
    >"$runs/$experiment.summary.json"
  cp "$runs/$experiment/$experiment.svg" "$out/$file"
}

figure fig8_conditions.svg conditions
figure fig9_planning.svg planning
echo "figures: robustness.svg from mog experiment robustness ${size[*]}" >&2
"$mog" experiment robustness "${size[@]}" --threads "$jobs" --quiet --out "$runs/robustness.json" \
  --plot "$out/robustness.svg" >"$runs/robustness.summary.json"
echo "figures: table1_camera.svg from mog experiment picking ${tables[*]} --perception rgbd" >&2
"$mog" experiment picking "${tables[@]}" --perception rgbd --threads "$(( jobs < 2 ? jobs : 2 ))" --quiet \
  --results "$runs/table1_camera" --plot "$out/table1_camera.svg" >"$runs/table1_camera.summary.json"
echo "figures: wrote $out/fig8_conditions.svg, $out/fig9_planning.svg, $out/robustness.svg and $out/table1_camera.svg (runs and their JSON in $runs)" >&2
