"""Sphinx configuration of the Python API reference (autodoc of the installed package)."""

import unicycle

project = "unicycle"
version = release = unicycle.__version__
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon"]
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_typehints = "none"  # the compiled module's signatures carry their own types
html_theme = "alabaster"
exclude_patterns = ["Doxyfile"]
suppress_warnings = []
