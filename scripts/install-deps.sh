#!/usr/bin/env bash
# Installs the Debian 12 packages raycast builds, tests and benchmarks with (run as root).
# Skips apt entirely when everything is already there, so repeated runs are quick.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libfmt-dev libtbb-dev libpng-dev libjpeg62-turbo-dev libcli11-dev
  libstb-dev                    # TGA and PPM image maps (stb_image, compiled into image/read_stb.cpp)
  libgtest-dev libbenchmark-dev libembree-dev
  gemmi-dev tao-pegtl-dev zlib1g-dev  # PDB and mmCIF: gemmi is header-only and needs PEGTL and zlib, which it does not declare
  libopenexr-dev python3-imath        # EXR output and input; libimath-dev's CMake files name a library python3-imath ships
  python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module and its tests
  libsdl2-dev xvfb xauth        # the viewer (raycast view) and its tests on a virtual display
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri  # the GPU renderer: GL loader, EGL, Mesa's llvmpipe for its tests
  libopenmpi-dev openmpi-bin    # rendering across MPI ranks (src/cluster/) and its tests with mpirun
  clang libclang-rt-14-dev llvm  # the fuzz build: clang, libFuzzer and the sanitizer runtimes, llvm-symbolizer
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
