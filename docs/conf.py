"""Sphinx configuration of the guide: the Markdown pages of docs/ (myst-parser), the Python API
from the installed package (autodoc), the furo theme. scripts/docs.sh builds it with warnings as
errors; the C++ reference is Doxygen's, built beside it."""

import unicycle

project = "unicycle"
version = release = unicycle.__version__
extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx.ext.napoleon"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_typehints = "none"  # the compiled module's signatures carry their own types
html_theme = "furo"
html_title = f"unicycle {release}"
exclude_patterns = ["api/Doxyfile", "api/mainpage.md", "_build"]
