#!/usr/bin/env bash
# Runs mog's whole test suite: installs and builds first when needed (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
ctest --test-dir "${MOG_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
