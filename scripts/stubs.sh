#!/usr/bin/env bash
# Regenerates python/unicycle/_core.pyi from the installed module (a maintainer's step after
# the binding changes; the test suite checks that the stubs cover the module).
set -euo pipefail
cd "$(dirname "$0")/.."
.venv/bin/python -m pip install -q pybind11-stubgen
out=$(mktemp -d)
.venv/bin/pybind11-stubgen unicycle._core -o "$out"
cp "$out/unicycle/_core.pyi" python/unicycle/_core.pyi
rm -r "$out"
