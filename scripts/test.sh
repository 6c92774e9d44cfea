#!/usr/bin/env bash
# The whole test suite: installs what is missing, then builds and runs the GoogleTest suite
# (including the installed-package consumer), and the pytest suite against the compiled module.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install.sh

jobs=$(nproc)
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DUNICYCLE_BUILD_BENCHMARKS=ON
cmake --build build/release -j "$jobs"
ctest --test-dir build/release --output-on-failure -j "$jobs"

# The same GoogleTest suite under AddressSanitizer and UndefinedBehaviorSanitizer.
# -O1 without debug information keeps this build short; the sanitizers need neither.
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 -DUNICYCLE_SANITIZE=ON \
  -DUNICYCLE_INSTALL=OFF -DUNICYCLE_BUILD_EXAMPLES=OFF
cmake --build build/sanitize -j "$jobs" --target unicycle_tests unicycle_allocation_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/sanitize --output-on-failure -j "$jobs"

.venv/bin/python -m pytest tests/python -q
