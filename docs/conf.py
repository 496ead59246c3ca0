"""Sphinx configuration of the turboflutter documentation (built by scripts/docs.sh)."""

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

project = "turboflutter"
author = "turboflutter developers"
copyright = "turboflutter developers"
release = (ROOT / "VERSION").read_text().strip()
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
master_doc = "index"
exclude_patterns = ["_build", "build", "Thumbs.db", ".DS_Store"]
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3

# The API reference documents the installed package (or the one on PYTHONPATH).
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "none"
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_xref_param_type = False

html_theme = "alabaster"
html_static_path = []
html_title = f"turboflutter {release}"
nitpicky = False
suppress_warnings = ["myst.header"]
