#!/usr/bin/env bash
# The API reference: Doxygen over the C++ headers and Sphinx autodoc over the Python package,
# both with warnings as errors. Writes build/docs/cpp/html/index.html and build/docs/python/index.html.
# Needs what scripts/install.sh installs (doxygen, and sphinx in .venv).
set -euo pipefail
cd "$(dirname "$0")/.."
out="$PWD/build/docs"
mkdir -p "$out"
(cd docs/api && UNICYCLE_DOCS_OUT="$out" doxygen Doxyfile)
.venv/bin/python -m sphinx -W --keep-going -q -b html docs/api "$out/python"
echo "API reference: $out/cpp/html/index.html and $out/python/index.html"
