"""MathJax served by the site itself, never from a CDN: the equations render offline.

Sphinx's mathjax extension loads ``mathjax_path`` (conf.py sets it to ``mathjax/tex-chtml.js``,
a path inside ``_static``); this extension copies MathJax 3 into ``_static/mathjax`` when the
build succeeds.  The files come from the ``sphinx-mathjax-offline`` distribution (the docs
extra), whose own Sphinx hook is not used: it does not declare itself safe for parallel builds.
"""
import importlib.util
from pathlib import Path

from sphinx.errors import ExtensionError
from sphinx.util.fileutil import copy_asset

DISTRIBUTION = "sphinx-mathjax-offline"


def mathjax_source():
    """The folder holding MathJax's tex-chtml.js, as installed with the docs extra."""
    spec = importlib.util.find_spec(DISTRIBUTION)
    if spec is None or not spec.submodule_search_locations:
        raise ExtensionError(f"{DISTRIBUTION} is not installed: pip install -e '.[docs]'")
    src = Path(list(spec.submodule_search_locations)[0]) / "static" / "mathjax"
    if not (src / "tex-chtml.js").is_file():
        raise ExtensionError(f"no tex-chtml.js in {src}")
    return src


def _copy(app, exc):
    if exc is None and app.builder.format == "html":
        copy_asset(str(mathjax_source()), str(Path(app.outdir) / "_static" / "mathjax"))


def setup(app):
    mathjax_source()                     # fail at the start of the build, not at its end
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
