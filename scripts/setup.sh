#!/usr/bin/env bash
# Installs mog's dependencies from Debian packages (when any is missing), builds mog in
# Release into ./build (the CLI, the libraries and the Python module) and installs it into
# /usr/local: the mog command, headers, libraries and CMake package, and the Python module
# into /usr/local/lib/python3.X/dist-packages, where Debian's python3 finds it. Run as root
# on Debian 12. Safe to run again: it only rebuilds and reinstalls.
#
# env: MOG_BUILD_DIR (default build), MOG_INSTALL_PREFIX (default /usr/local; "none" skips
# installing). Extra arguments go to CMake's configure step.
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
  pybind11-dev python3-dev python3-numpy  # the Python module
  python3-pytest python3-matplotlib     # its tests, the example's drawing
  python3-pil                           # reading the browser test's screenshots
  chromium fonts-dejavu-core            # the replay page's test in a headless browser
  parallel                              # GNU parallel: experiments in shards on every core
  libxgboost-dev                        # fitting the predicted ranking's model (experiment fit-ranking)
  libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-calib3d-dev  # perception: images, contours, undistortion
  libpng-dev                            # RGB-D frames' PNG files
  libegl-dev libosmesa6-dev libgl1-mesa-dri  # the cell's camera: MuJoCo's renderer offscreen, in software
  ccache                                # compiler cache for repeated builds
  clang libclang-rt-dev                 # the tests' second build: clang's sanitizers and libFuzzer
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

prefix=${MOG_INSTALL_PREFIX:-/usr/local}
if [ "$prefix" = none ]; then
  echo "setup: not installing (MOG_INSTALL_PREFIX=none); PYTHONPATH=$build_dir/python imports the build"
elif mkdir -p "$prefix" 2>/dev/null && [ -w "$prefix" ]; then
  cmake --install "$build_dir" --prefix "$prefix" >/dev/null
  echo "setup: installed into $prefix (mog, headers, libraries, CMake package, Python module)"
else
  echo "setup: $prefix is not writable, not installing; run as root, or set MOG_INSTALL_PREFIX"
fi
