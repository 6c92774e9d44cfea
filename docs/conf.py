"""Sphinx configuration of the guide: the Markdown pages of docs/ (myst-parser), the Python API
from the installed package (autodoc), the examples of examples/ run into a gallery with their
output and figures (sphinx-gallery), the furo theme. scripts/docs.sh builds it with warnings as
errors; the C++ reference is Doxygen's, built beside it."""

import unicycle

project = "unicycle"
version = release = unicycle.__version__
extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx_gallery.gen_gallery"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_typehints = "none"  # the compiled module's signatures carry their own types
html_theme = "furo"
html_title = f"unicycle {release}"
exclude_patterns = ["api/Doxyfile", "api/mainpage.md", "_build"]
sphinx_gallery_conf = {
    "examples_dirs": "../examples",
    "gallery_dirs": "gallery",
    "filename_pattern": r".*\.py$",  # every example runs, and a failing one fails the build
    "within_subsection_order": "FileNameSortKey",
    "write_computation_times": False,
    "download_all_examples": False,
    "remove_config_comments": True,
}
