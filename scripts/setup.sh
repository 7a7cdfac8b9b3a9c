#!/usr/bin/env bash
# Installs mog's dependencies from Debian packages (when any is missing) and builds mog
# in Release into ./build. Run as root on Debian 12. Safe to run again: it only rebuilds.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config      # toolchain
  libmujoco-dev                         # physics check (MuJoCo 2.2)
  libgl-dev libglx-dev libopengl-dev    # OpenGL headers: MuJoCo's CMake package asks for them
  nlohmann-json3-dev libcli11-dev       # JSON, command line
  libgtest-dev libgmock-dev             # tests
  libbenchmark-dev                      # benchmarks
  libboost-dev libxml2-dev              # test oracles: Boost.Geometry, an XML parser
  libxgboost-dev                        # fitting the predicted ranking's model (experiment fit-ranking)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi

build_dir=${MOG_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir" -j"$(nproc)"
echo "setup: built $build_dir/mog"
