#!/usr/bin/env bash
# The documentation: the guide (Sphinx with myst-parser over docs/, the Python API by autodoc of
# the installed package, the examples of examples/ run into a gallery by sphinx-gallery, the
# figures of docs/figures written first by scripts/figures.py) and the C++ reference (Doxygen
# over the headers), both with warnings as errors. Writes build/docs/site/index.html and
# build/docs/cpp/html/index.html.
# Needs what scripts/install.sh installs (doxygen, and sphinx, myst-parser and furo in .venv).
set -euo pipefail
cd "$(dirname "$0")/.."
out="$PWD/build/docs"
mkdir -p "$out"
(cd docs/api && UNICYCLE_DOCS_OUT="$out" doxygen Doxyfile)
.venv/bin/python scripts/figures.py >/dev/null  # docs/figures from fresh runs
.venv/bin/python -m sphinx -W --keep-going -q -b html docs "$out/site"
# An example that exits the interpreter ends the build early with status 0: each example must
# have its gallery page.
for example in examples/*.py; do
  page="$out/site/gallery/$(basename "${example%.py}").html"
  [ -f "$page" ] || { echo "the gallery has no page for $example" >&2; exit 1; }
done
echo "documentation: $out/site/index.html (the C++ reference: $out/cpp/html/index.html)"
