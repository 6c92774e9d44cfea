#!/usr/bin/env bash
# Installs everything unicycle needs on Debian 12, as root: the system packages (compiler, CMake,
# Ninja, ccache, Eigen, GoogleTest, Google Benchmark, clang-format, Doxygen) and the Python
# package with its test extras into the virtual environment .venv at the top of the repository.
# Safe to run again. The cross toolchains and QEMU are installed by the scripts that use them
# (scripts/firmware.sh, scripts/aarch64.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake ninja-build pkg-config ccache libeigen3-dev libgtest-dev libbenchmark-dev clang-format doxygen)
if ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then
  packages+=(python3 python3-dev python3-venv)
fi
source scripts/debian-packages.sh
install_missing_packages "${packages[@]}"

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
# UNICYCLE_BUILD_TREE=DIR (the test command): the module is built in DIR together with the C++
# tests, the examples and the library for float and double, one build for both suites instead of
# two that compile the library twice. The firmware is built and checked by scripts/firmware.sh.
config=()
if [ -n "${UNICYCLE_BUILD_TREE:-}" ]; then
  for define in UNICYCLE_BUILD_TESTS=ON UNICYCLE_BUILD_EXAMPLES=ON UNICYCLE_INSTALL=ON UNICYCLE_TEST_DOUBLE_ONLY=OFF \
                UNICYCLE_BUILD_BENCHMARKS=OFF UNICYCLE_BUILD_FIRMWARE=OFF; do
    config+=(-C "cmake.define.$define")
  done
  config+=(-C "build-dir=$UNICYCLE_BUILD_TREE" -C build.targets=all)
fi
# One compile job per core: Ninja's default (two more than the cores) ran each of the heavy
# template units at half speed and, with the memory they take, made the build slower overall.
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"
# The build backend in .venv itself (no isolated build environment): the wheel build of
# scripts/wheel.sh then finds the same pybind11 and reuses the tree instead of rebuilding it.
.venv/bin/python -m pip install -q "scikit-build-core>=0.10" "pybind11>=3.0"
# The package's dependencies and test extras install beside its build (mostly unpacking, on one
# core, while the compiler takes both): what `pip install ".[test]"` installs, in two processes.
mkdir -p build
mapfile -t requirements < <(.venv/bin/python -c '
import tomllib
project = tomllib.load(open("pyproject.toml", "rb"))["project"]
print("\n".join(project["dependencies"] + project["optional-dependencies"]["test"]))')
.venv/bin/python -m pip install -q "${requirements[@]}" > build/requirements.log 2>&1 &
requirements_pid=$!
.venv/bin/python -m pip install -q --no-build-isolation --no-deps . "${config[@]}"
if ! wait "$requirements_pid"; then
  cat build/requirements.log
  echo "the package's requirements did not install (build/requirements.log)" >&2
  exit 1
fi
echo "installed: $(.venv/bin/python -c 'import unicycle; print("unicycle", unicycle.__version__)')"
