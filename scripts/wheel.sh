#!/usr/bin/env bash
# The binary wheel and the source distribution, and the wheel checked where nothing can build:
#   1. `pip wheel` builds the wheel (from build/release when the test command has built it there,
#      so the module is not compiled twice); auditwheel repairs it to a manylinux tag in dist/;
#   2. the sdist is built into dist/;
#   3. the repaired wheel is installed into a fresh virtual environment, and `unicycle reproduce
#      square` runs from it with a PATH that holds no compiler and no include path to Eigen;
#      its figures and summary must be written.
# Needs what scripts/install.sh installs (build, auditwheel and patchelf in .venv).
set -euo pipefail
cd "$(dirname "$0")/.."
out="$PWD/dist"
rm -rf "$out" build/wheel-check
mkdir -p "$out" build/wheel-check
config=()
if [ -f build/release/CMakeCache.txt ]; then
  # The test command's tree, with the same definitions as its install, so nothing reconfigures.
  for define in UNICYCLE_BUILD_TESTS=ON UNICYCLE_BUILD_EXAMPLES=ON UNICYCLE_INSTALL=ON UNICYCLE_TEST_DOUBLE_ONLY=OFF \
                UNICYCLE_BUILD_BENCHMARKS=OFF; do
    config+=(-C "cmake.define.$define")
  done
  config+=(-C "build-dir=build/release" -C build.targets=all)
fi
.venv/bin/python -m pip wheel -q --no-deps --no-build-isolation -w build/wheel-check/raw . "${config[@]}"
wheel=$(ls build/wheel-check/raw/unicycle-*.whl)
PATH="$PWD/.venv/bin:$PATH" .venv/bin/python -m auditwheel repair -w "$out" "$wheel" > build/wheel-check/auditwheel.log
repaired=$(ls "$out"/unicycle-*manylinux*.whl)
echo "wheel: $(basename "$repaired")"
.venv/bin/python -m build -q --sdist --no-isolation -o "$out" . > /dev/null 2>&1
echo "sdist: $(basename "$(ls "$out"/unicycle-*.tar.gz)")"

# A fresh environment, its PATH without the machine's compilers: a directory of links to the
# tools the check needs, none of them a compiler.
python3 -m venv build/wheel-check/venv
build/wheel-check/venv/bin/python -m pip install -q "$repaired"
tools=build/wheel-check/bin
mkdir -p "$tools"
for t in sh env ls; do ln -sf "$(command -v "$t")" "$tools/$t"; done
(
  cd build/wheel-check
  env -i HOME="$PWD" PATH="$PWD/venv/bin:$PWD/bin" MPLBACKEND=Agg \
    venv/bin/unicycle reproduce square --out figures > reproduce.log
  if env -i PATH="$PWD/venv/bin:$PWD/bin" sh -c 'command -v c++ || command -v g++ || command -v cc' > /dev/null; then
    echo "a compiler is on the check's PATH" >&2
    exit 1
  fi
)
for f in square.csv square.npz square_path.png square_tracking_error.png summary.json; do
  test -s "build/wheel-check/figures/$f" || { echo "unicycle reproduce square from the wheel wrote no $f" >&2; exit 1; }
done
echo "the wheel runs unicycle reproduce square in a fresh environment without a compiler"
