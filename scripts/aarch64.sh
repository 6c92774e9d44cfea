#!/usr/bin/env bash
# The library and the whole GoogleTest suite cross-compiled for aarch64 Linux and run under
# qemu-user: installs the cross compiler and QEMU when missing (Debian, as root), builds in
# build/aarch64 (the toolchain file cmake/toolchains/aarch64-linux-gnu.cmake) and runs ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD"

packages=(g++-aarch64-linux-gnu qemu-user cmake ninja-build libeigen3-dev libgtest-dev)
source scripts/debian-packages.sh
install_missing_packages "${packages[@]}"

jobs=$(nproc)
cmake -S . -B build/aarch64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake \
  -DCMAKE_BUILD_TYPE=Release -DUNICYCLE_GTEST_SOURCE_DIR=/usr/src/googletest \
  -DUNICYCLE_BUILD_TESTS=ON -DUNICYCLE_BUILD_EXAMPLES=OFF -DUNICYCLE_INSTALL=OFF
cmake --build build/aarch64 -j "$jobs"
ctest --test-dir build/aarch64 --output-on-failure -j "$jobs"
