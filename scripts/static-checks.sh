#!/usr/bin/env bash
# clang-tidy (.clang-tidy) and cppcheck over mog's own sources; exits non-zero on any
# finding. Uses build/compile_commands.json (configured here if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-tidy >/dev/null || { echo "static-checks: clang-tidy is not installed (apt-get install clang-tidy)"; exit 2; }
command -v cppcheck >/dev/null || { echo "static-checks: cppcheck is not installed (apt-get install cppcheck)"; exit 2; }
[ -f build/compile_commands.json ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >/dev/null  # generated sources must exist

sources=$(git ls-files 'src/*.cpp' 'apps/*.cpp' 'fuzz/*.cpp' | grep -v '^fuzz/fuzz_scene.cpp$')
echo "static-checks: clang-tidy on $(echo "$sources" | wc -l) files"
printf '%s\n' $sources | xargs -P "$(nproc)" -n 4 clang-tidy -p build --quiet

echo "static-checks: cppcheck"
cppcheck --enable=warning,performance,portability --std=c++20 --language=c++ --inline-suppr \
  --suppressions-list=scripts/cppcheck-suppressions.txt --error-exitcode=1 --quiet \
  -I include -I src/physics -I apps/mog src apps
echo "static-checks: clean"
