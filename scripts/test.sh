#!/usr/bin/env bash
# The whole test suite: installs what is missing, then builds and runs the GoogleTest suite
# (including the installed-package consumer), the same suite under AddressSanitizer and
# UndefinedBehaviorSanitizer, the pytest suite against the compiled module, the guide with the
# API reference and, beside it, the wheel. Prints the time of each stage at the end.
#
# UNICYCLE_LONG=1 runs the long profiles of the randomised and property-based tests as well.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache (when installed) keyed on paths relative to the repository, so that another clone of
# the same sources hits the same cache.
export CCACHE_BASEDIR="$PWD"

stages=()
stage_start=$SECONDS
stage() {  # stage NAME: closes the stage that ran since the last call
  stages+=("$(printf '%-34s %4d s' "$1" $((SECONDS - stage_start)))")
  stage_start=$SECONDS
}
report() {
  echo
  echo "stage times:"
  for s in "${stages[@]}"; do echo "  $s"; done
  echo "  $(printf '%-34s %4d s' total "$SECONDS")"
}
trap report EXIT

jobs=$(nproc)
# The Python module, the GoogleTest suite, the examples and the library are built in one tree
# (build/release) by the package install itself. The benchmarks are not built here (they are run
# by hand, docs/performance.md): the suite is the tests.
UNICYCLE_BUILD_TREE=build/release bash scripts/install.sh
stage "install and build (release)"
ctest --test-dir build/release --output-on-failure -j "$jobs"
stage "GoogleTest (release)"

# The same GoogleTest suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (UNICYCLE_SANITIZE=0 skips it). The tests compile at -O0 without debug information and the
# library at -O1, where the simulations the tests run spend their time; its typed tests run for
# double alone (the release build runs them for float too: the same code at another width).
if [ "${UNICYCLE_SANITIZE:-1}" = 1 ]; then
  cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O0 -DUNICYCLE_SANITIZE=ON \
    -DUNICYCLE_LIBRARY_OPTIONS=-O1 -DUNICYCLE_TEST_DOUBLE_ONLY=ON -DUNICYCLE_INSTALL=OFF -DUNICYCLE_BUILD_EXAMPLES=OFF
  cmake --build build/sanitize -j "$jobs" --target unicycle_tests unicycle_allocation_tests
  stage "build (sanitizers)"
  # A quarter of the random cases (UNICYCLE_TEST_CASE_SCALE): this run looks for memory errors and
  # undefined behaviour; the release run holds every claim on all of them.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 UNICYCLE_TEST_CASE_SCALE=0.25 \
    ctest --test-dir build/sanitize --output-on-failure -j "$jobs"
  stage "GoogleTest (sanitizers)"
fi

# The report's tests write the comparison study they run into build/study, and the guide's
# region-of-attraction maps are drawn from it (tests/python/conftest.py, scripts/figures.py).
rm -rf build/study
export UNICYCLE_STUDY="$PWD/build/study"
.venv/bin/python -m pytest tests/python -q -n "$jobs"
stage "pytest"

# The guide and the API reference build with warnings as errors (Sphinx and Doxygen), and beside
# them (each stage mostly on one core) the wheel, repaired to a manylinux tag, and the sdist, with
# the wheel run where nothing can compile (UNICYCLE_WHEEL=0 skips it).
mkdir -p build
bash scripts/docs.sh > build/docs.log 2>&1 &
docs=$!
if [ "${UNICYCLE_WHEEL:-1}" = 1 ]; then
  bash scripts/wheel.sh
fi
if ! wait "$docs"; then
  cat build/docs.log
  echo "the guide or the API reference did not build (build/docs.log)" >&2
  exit 1
fi
tail -n 1 build/docs.log
stage "guide, API reference, wheel and sdist"
