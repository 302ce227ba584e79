"""Sphinx configuration of the symtop-gen documentation site (``make docs``).

Tool choices (see docs/README.md): MyST-markdown pages; the tutorial and the how-to guides are
MyST-NB text notebooks (``file_format: mystnb``) executed at every build, so a broken example
fails the build; autodoc + napoleon for the reference; the furo theme; MathJax served by the
site itself (docs/_ext/offline_mathjax.py copies MathJax 3 into _static/mathjax), never from a
CDN.
"""
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "docs" / "_ext"))
os.environ.setdefault("PYTHONHASHSEED", "0")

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
    "offline_mathjax",          # docs/_ext: MathJax 3 copied into _static/mathjax (no CDN)
    "sphinx.ext.viewcode",
]

exclude_patterns = ["_build", "README.md", "guide", "**.ipynb_checkpoints"]
source_suffix = {".md": "myst-nb", ".rst": "restructuredtext"}

# --- MathJax: a file of the site (docs/_ext/offline_mathjax.py puts it there), not a CDN URL
mathjax_path = "mathjax/tex-chtml.js"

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
autodoc_typehints = "signature"
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
napoleon_google_docstring = True
napoleon_numpy_docstring = True

# the docstrings are plain-text/rST hybrids written for readers of the source; a reference
# target they name that is not in the site (e.g. a private helper) is not an error
nitpicky = False
# an ambiguous short name in a docstring (p_hat is a field of several classes) links to the first
suppress_warnings = ["ref.python"]

# --- HTML
html_theme = "furo"
html_title = f"symtop-gen {release}"
html_static_path = []
html_show_sourcelink = True


# --- the docstrings' own layout
# The project's docstrings are plain text written for readers of the source: "name  description"
# columns for parameters (continuation lines indented under the description), |x| for norms.
# Render those columns as preformatted blocks (they keep their alignment) and |x| literally,
# instead of letting reStructuredText misread them (the docstrings themselves are not changed:
# generated/ is emitted and hashed).
import re as _re

_COLUMN = _re.compile(r"^(\s*)[\w*][\w\s,/=()'\".*+-]*?\S\s{2,}\S")


_TABLE = _re.compile(r"^\s*=+(\s+=+)+\s*$")


def _layout(app, what, name, obj, options, lines):
    if any(_TABLE.match(s) for s in lines):        # already an rST table: leave it as it is
        return
    out, i, n = [], 0, len(lines)
    while i < n:
        line = lines[i]
        m = _COLUMN.match(line)
        if m and not line.lstrip().startswith((">>>", "..", ":")):
            base = len(m.group(1))
            col = m.end() - 1                  # where the descriptions start
            block = [line]
            i += 1

            def aligned(s):                    # "name description" with one space, aligned
                return len(s) > col and s[col - 1] == " " and s[col] != " "

            while i < n and lines[i].strip() and (
                    len(lines[i]) - len(lines[i].lstrip()) > base or _COLUMN.match(lines[i])
                    or aligned(lines[i])):
                block.append(lines[i])
                i += 1
            if out and out[-1].strip():
                out.append("")
            out.append(" " * base + "::")
            out.append("")
            out.extend("    " + b for b in block)
            out.append("")
            continue
        out.append(_re.sub(r"(?<!\\)\|", r"\\|", line))
        i += 1
    lines[:] = out


def setup(app):
    app.connect("autodoc-process-docstring", _layout)
