"""Sphinx configuration of the symtop-gen documentation site (``make docs``).

Tool choices (see docs/README.md): MyST-markdown pages; the tutorial and the how-to guides are
MyST-NB text notebooks (``file_format: mystnb``) executed at every build, so a broken example
fails the build; autodoc + napoleon for the reference; the furo theme.
"""
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("PYTHONHASHSEED", "0")
os.environ.setdefault("MPLBACKEND", "Agg")

project = "symtop-gen"
author = "symtop-gen developers"
copyright = "2026, symtop-gen developers"
try:
    from importlib.metadata import version as _v
    release = _v("symtop-gen")
except Exception:  # pragma: no cover
    release = "0.1.0"

extensions = [
    "myst_nb",                  # MyST markdown + executed MyST notebooks
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
]

exclude_patterns = ["_build", "README.md", "guide", "**.ipynb_checkpoints"]
source_suffix = {".md": "myst-nb", ".rst": "restructuredtext"}

# --- MyST
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# --- MyST-NB: execute every notebook page at build time, fail on any error
nb_execution_mode = "force"
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_execution_in_temp = False        # run in the page's folder: docs/<section>/
nb_merge_streams = True

# --- autodoc
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
napoleon_google_docstring = True
napoleon_numpy_docstring = True

# the docstrings are plain-text/rST hybrids written for readers of the source; a reference
# target they name that is not in the site (e.g. a private helper) is not an error
nitpicky = False
suppress_warnings = []

# --- HTML
html_theme = "furo"
html_title = f"symtop-gen {release}"
html_static_path = []
html_show_sourcelink = True
