#!/usr/bin/env bash
# Installs a build of mog into a temporary prefix, configures and builds the standalone
# consumer project examples/cpp against it with find_package(mog), runs it, and (when the
# Python module is built) imports mog from the prefix's site-packages.
#
# usage: install_test.sh BUILD_DIR SOURCE_DIR PYTHON PYTHON_INSTALL_DIR
#   PYTHON_INSTALL_DIR: where the package goes under the prefix; empty without the module.
set -euo pipefail
build=$1
source=$2
python=$3
pydir=${4:-}

fail() { echo "install_test: $*" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/mog-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install failed"; }
for f in include/mog/plan/grasp_planner.hpp include/mog/io/plan_json.hpp lib/cmake/mog/mogConfig.cmake \
         lib/cmake/mog/mogConfigVersion.cmake lib/cmake/mog/mogTargets.cmake lib/libmog_plan.a bin/mog \
         share/mog/objects/paper_objects.json; do
  [ -e "$prefix/$f" ] || fail "$f was not installed (prefix $prefix)"
done

# the public API only (docs/architecture.md): no research harness or drawing code, every
# installed header's includes installed too, and JSON only behind io.
for d in experiments viz; do
  [ ! -e "$prefix/include/mog/$d" ] || fail "include/mog/$d was installed: it is not part of the public API"
  [ ! -e "$prefix/lib/libmog_$d.a" ] || fail "lib/libmog_$d.a was installed: it is not part of the public API"
done
while IFS= read -r inc; do
  [ -e "$prefix/include/$inc" ] || fail "an installed header includes $inc, which is not installed"
done < <(grep -rhoE '#include "mog/[^"]+"' "$prefix/include/mog" | sed -E 's/#include "(.*)"/\1/' | sort -u)
json=$(grep -rlE 'nlohmann|mog/io/json_read.hpp' "$prefix/include/mog" | grep -v "^$prefix/include/mog/io/" || true)
[ -z "$json" ] || fail "headers outside io expose JSON: $json"

# the consumer sees only the prefix: no package registry, nothing from the build tree.
cmake -S "$source/examples/cpp" -B "$tmp/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF \
  >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configuring examples/cpp failed"; }
found=$(sed -n 's/^mog_DIR:PATH=//p' "$tmp/consumer/CMakeCache.txt")
[ "$found" = "$prefix/lib/cmake/mog" ] || fail "find_package(mog) found '$found', not the temporary prefix"
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "building examples/cpp failed"; }

out=$("$tmp/consumer/plan_grasp" "$source/data/scenes/default.json") || fail "examples/cpp/plan_grasp failed"
echo "$out"
grep -q '"found": true' <<<"$out" || fail "the consumer found no grasp on the default scene"
grep -q '"method": "gp"' <<<"$out" || fail "the consumer did not print a plan"
# bad input: the library's InputError, exit code 2.
set +e
"$tmp/consumer/plan_grasp" "$tmp/no-such-scene.json" >/dev/null 2>"$tmp/err.txt"
rc=$?
set -e
[ $rc -eq 2 ] || fail "a missing scene file gave exit code $rc, not 2"
grep -q "no-such-scene.json" "$tmp/err.txt" || fail "the error does not name the file: $(cat "$tmp/err.txt")"

if [ -n "$pydir" ]; then
  [ -f "$prefix/$pydir/mog/__init__.pyi" ] || fail "the type stubs were not installed into $prefix/$pydir/mog"
  [ -f "$prefix/$pydir/mog/py.typed" ] || fail "py.typed was not installed"
  (cd "$tmp" && PYTHONPATH="$prefix/$pydir" PYTHONDONTWRITEBYTECODE=1 "$python" -c "
import mog, sys
assert mog.__file__.startswith('$prefix/'), mog.__file__
p = mog.plan(mog.Scene.default())
assert p.found, p.to_dict()
print('installed python module:', mog.__file__, 'grasp', p.grasp)
") || fail "importing mog from $prefix/$pydir failed"
fi
echo "install_test: passed"
