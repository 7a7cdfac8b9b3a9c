#!/usr/bin/env bash
# scripts/figures.sh --small: every figure docs/ shows is rebuilt (into a temporary
# folder here), as SVG with the figure's bars.   usage: figures_test.sh MOG_BINARY
set -euo pipefail
mog=$1
project=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/mog-figures-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cp -r "$project/scripts" "$tmp/"  # the script works in its checkout: give it one of its own
mkdir -p "$tmp/build"
MOG_BINARY="$mog" "$tmp/scripts/figures.sh" --small -j 2 --out "$tmp/figures"
for figure in $(grep -o 'figures/[a-z0-9_]*\.svg' "$project/docs/experiments.md" | sort -u); do
  file=$tmp/$figure
  [ -s "$file" ] || { echo "figures_test: docs/experiments.md shows $figure, which figures.sh did not write" >&2; exit 1; }
  grep -q '<svg' "$file" && grep -q '<rect' "$file" || { echo "figures_test: $figure is not a bar chart" >&2; exit 1; }
done
echo "figures_test: passed"
