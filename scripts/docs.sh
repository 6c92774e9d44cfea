#!/usr/bin/env bash
# The documentation: the guide (Sphinx with myst-parser over docs/, the Python API by autodoc of
# the installed package) and the C++ reference (Doxygen over the headers), both with warnings as
# errors. Writes build/docs/site/index.html and build/docs/cpp/html/index.html.
# Needs what scripts/install.sh installs (doxygen, and sphinx, myst-parser and furo in .venv).
set -euo pipefail
cd "$(dirname "$0")/.."
out="$PWD/build/docs"
mkdir -p "$out"
(cd docs/api && UNICYCLE_DOCS_OUT="$out" doxygen Doxyfile)
.venv/bin/python -m sphinx -W --keep-going -q -b html docs "$out/site"
echo "documentation: $out/site/index.html (the C++ reference: $out/cpp/html/index.html)"
