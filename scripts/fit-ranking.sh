#!/usr/bin/env bash
# Regenerates the predicted ranking's built-in model, data/models/success_model.txt:
# labels every admissible candidate of the protocol scenes of seeds 7 and 11 by
# simulating it (mog experiment conditions --admissible-only, 2 x 1200 scenes, about
# 15 minutes each on one core), then fits the model to them (mog experiment
# fit-ranking). The Fig. 9 scenes (seed 2022) are not among them. Rebuild afterwards:
# the model is compiled into mog. THREADS (default 2) simulations run at once.
set -euo pipefail
cd "$(dirname "$0")/.."
mog=$(pwd)/${MOG_BUILD_DIR:-build}/mog
model=$(pwd)/data/models/success_model.txt
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
for seed in 7 11; do
  "$mog" experiment conditions --admissible-only --seed "$seed" --threads "${THREADS:-2}" --quiet \
    --candidates-csv "seed$seed.csv" > /dev/null
done
"$mog" experiment fit-ranking --data seed7.csv,seed11.csv --out "$model"
