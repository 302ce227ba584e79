"""The built documentation site renders: the tutorial page in headless Chromium gives a
non-trivial screenshot, and every <img> figure the page references exists as a file.

Needs ``make docs`` (build/docs) and a ``chromium`` binary; skips, saying which is missing,
otherwise."""
import re
import shutil
import subprocess
import tempfile
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

ROOT = Path(__file__).resolve().parent.parent
SITE = ROOT / "build" / "docs"
TUTORIAL = SITE / "tutorial.html"


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        path = shutil.which(name)
        if path:
            return path
    return None


class _Images(HTMLParser):
    def __init__(self):
        super().__init__()
        self.srcs = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            src = dict(attrs).get("src")
            if src:
                self.srcs.append(src)


def _page_images(page):
    parser = _Images()
    parser.feed(page.read_text(encoding="utf-8"))
    return parser.srcs


def _require_site():
    if not TUTORIAL.exists():
        pytest.skip(f"{TUTORIAL.relative_to(ROOT)} not built: run `make docs` first")


def test_tutorial_figures_exist():
    _require_site()
    srcs = _page_images(TUTORIAL)
    figures = [s for s in srcs if not s.startswith("data:") and urlparse(s).scheme == ""]
    # the tutorial's executed cells draw two figures (result.plot() and the one by hand)
    assert len(figures) >= 2, f"expected >= 2 figures on the tutorial page, found {srcs}"
    for s in figures:
        f = (TUTORIAL.parent / unquote(urlparse(s).path)).resolve()
        assert f.is_file() and f.stat().st_size > 5000, f"figure {s} missing or empty ({f})"
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" or f.suffix != ".png", s


def test_tutorial_renders_in_chromium(tmp_path):
    _require_site()
    exe = _chromium()
    if exe is None:
        pytest.skip("chromium is not installed (Debian: apt-get install chromium)")
    png = tmp_path / "tutorial.png"
    profile = tempfile.mkdtemp(prefix="chromium-profile-")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
           "--no-first-run", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--hide-scrollbars", f"--user-data-dir={profile}",
           f"--screenshot={png}", "--window-size=1280,2000", TUTORIAL.as_uri()]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    assert png.exists(), f"chromium wrote no screenshot (exit {p.returncode}): {p.stderr[-2000:]}"
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (width, height) == (1280, 2000), (width, height)
    # a blank or error page compresses to a few kB; the rendered tutorial (text, code, a
    # figure) is far larger
    assert len(data) > 60_000, f"screenshot only {len(data)} bytes: blank page?"
    # and the page is the tutorial, not an error page
    html = TUTORIAL.read_text(encoding="utf-8")
    assert re.search(r"<h1>Tutorial", html)


class _Scripts(HTMLParser):
    def __init__(self):
        super().__init__()
        self.srcs = []

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            src = dict(attrs).get("src")
            if src:
                self.srcs.append(src)


MATH_PAGE = SITE / "background" / "axisymmetric_shapes.html"


def test_mathjax_is_served_by_the_site_itself():
    """Every page's MathJax script is a file of the site (_static/mathjax), never a CDN URL:
    the equations render offline."""
    _require_site()
    mathjax_pages = 0
    for page in SITE.rglob("*.html"):
        parser = _Scripts()
        parser.feed(page.read_text(encoding="utf-8"))
        for src in parser.srcs:
            url = urlparse(src)
            assert url.scheme in ("", "file") and not url.netloc, f"{page.name} loads {src}"
            if "mathjax" in src.lower():
                mathjax_pages += 1
                f = (page.parent / unquote(url.path)).resolve()
                assert f.is_file() and f.stat().st_size > 100_000, f"{src} of {page.name}: {f}"
    assert mathjax_pages >= 3, f"only {mathjax_pages} pages load MathJax"


def test_equations_render_offline_in_chromium():
    """The background page on shapes, opened from disk in headless Chromium with every host
    name unresolvable: MathJax typesets its equations (mjx-container elements in the DOM)."""
    _require_site()
    exe = _chromium()
    if exe is None:
        pytest.skip("chromium is not installed (Debian: apt-get install chromium)")
    assert "$$" in (ROOT / "docs" / "background" / "axisymmetric_shapes.md").read_text()
    profile = tempfile.mkdtemp(prefix="chromium-profile-")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
           "--no-first-run", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND", f"--user-data-dir={profile}",
           "--virtual-time-budget=20000", "--dump-dom", MATH_PAGE.as_uri()]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    n = p.stdout.count("<mjx-container")
    assert n >= 3, f"{n} typeset equations (exit {p.returncode}): {p.stderr[-1500:]}"
