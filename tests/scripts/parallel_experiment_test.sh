#!/usr/bin/env bash
# scripts/parallel-experiment.sh at a small size: 3 shards, 2 at once, merged, give byte
# for byte the outputs of one process; run again, it resumes every scene and changes
# nothing.   usage: parallel_experiment_test.sh MOG_BINARY
set -euo pipefail
mog=$1
project=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/mog-parallel-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
flags=(--objects "2,6" --combinations 1 --scenes 2)
"$mog" experiment conditions "${flags[@]}" --quiet --out "$tmp/single.json" --csv "$tmp/single.csv" \
  --plot "$tmp/single.svg" >"$tmp/single.stdout"
"$project/scripts/parallel-experiment.sh" -n 3 -j 2 -m "$mog" "$tmp/run" conditions "${flags[@]}" >"$tmp/merged.stdout"
for f in single.stdout:merged.stdout single.json:run/conditions.json single.csv:run/conditions.csv \
  single.svg:run/conditions.svg; do
  cmp "$tmp/${f%%:*}" "$tmp/${f#*:}" || { echo "parallel_experiment_test: ${f#*:} differs from ${f%%:*}" >&2; exit 1; }
done
# a second run resumes: every scene is already in its folder.
"$project/scripts/parallel-experiment.sh" -n 3 -j 2 -m "$mog" "$tmp/run" conditions "${flags[@]}" >"$tmp/again.stdout"
cmp "$tmp/single.stdout" "$tmp/again.stdout"
for i in 0 1 2; do
  [ "$(wc -l <"$tmp/run/shard-$i-of-3/records.jsonl")" -eq "$(( i < 1 ? 2 : 1 ))" ] ||
    { echo "parallel_experiment_test: shard $i holds $(wc -l <"$tmp/run/shard-$i-of-3/records.jsonl") records" >&2; exit 1; }
done
echo "parallel_experiment_test: passed"
