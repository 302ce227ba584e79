"""The README's and the background pages' Python examples run: the README's in order in one
namespace, then the background pages (docs/background, the former docs/guide) in reading order in
another (they build on the first page's names).  The tutorial and how-to pages are executed by the
docs build itself (make docs, MyST-NB), not here."""
import contextlib
import io
import math
import os
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GUIDE_ORDER = ("using", "diffuse_reflection", "design_inversion", "speed_ensembles",
               "partly_lit", "fluctuations", "sunline", "general_body")


def _run_blocks(paths, tmp_path, checks=None):
    """Execute the pages' python blocks in order in one namespace; after each page, call
    checks[page stem](namespace, what the page printed) if given."""
    ns = {}
    n = 0
    cwd = os.getcwd()
    os.chdir(tmp_path)          # examples that write files write them here
    try:
        for p in paths:
            buf = io.StringIO()
            with contextlib.redirect_stdout(buf):
                for b in re.findall(r"```python\n(.*?)```", p.read_text(), flags=re.S):
                    exec(compile(b, str(p.relative_to(ROOT)), "exec"), ns)
                    n += 1
            if checks and p.stem in checks:
                checks[p.stem](ns, buf.getvalue())
    finally:
        os.chdir(cwd)
    return n


def _readme_numbers(ns, out):
    """The numbers the README's comments print: 10.00 d precession (eq. 57); the exact
    solution's nutation period 901.1 s and precession period 10.0001 d."""
    assert "10.00 day precession" in out, out
    assert round(ns["ex"].nutation_period, 1) == 901.1
    assert round(2 * math.pi / ns["ex"].mean_precession_rate / 86400, 4) == 10.0001
    assert ns["r"].status == 0 and ns["r"].drift["axial_rate"] < 1e-10


def test_readme_examples_run(tmp_path):
    assert _run_blocks([ROOT / "README.md"], tmp_path, {"README": _readme_numbers}) >= 1
    assert (tmp_path / "build" / "fame.csv").exists()


GUIDE_DIR = ROOT / "docs" / "background"


def test_guide_examples_run(tmp_path):
    pages = sorted(GUIDE_DIR.glob("*.md"))
    assert {p.stem for p in pages} >= set(GUIDE_ORDER)
    ordered = [GUIDE_DIR / f"{s}.md" for s in GUIDE_ORDER]
    assert _run_blocks(ordered, tmp_path, GUIDE_NUMBERS) >= 8


def _using(ns, out):                          # "~10.0" day precession (eq. 57)
    assert round(2 * math.pi / ns["rate"] / 86400, 1) == 10.0
    assert "day precession" in out


def _design_inversion(ns, out):               # a 20-day period needs alpha ~74.8 deg
    assert round(math.degrees(ns["alpha"]), 1) == 74.8


def _partly_lit(ns, out):                     # gd = 34.46 deg, 80.9 % lit; 8 crossings at ...
    assert round(math.degrees(ns["gd"]), 2) == 34.46 and round(100 * ns["lit"], 1) == 80.9
    assert ns["r"].message.startswith("reached t_end=3600.0; crossed the lit / partly-lit "
                                      "boundary 8 times; default DOP853(rtol=1e-10, atol=1e-12)")
    (t0, k0), (t1, k1) = ns["r"].crossings[:2]
    trunc = lambda x, d: math.floor(x * 10 ** d) / 10 ** d   # noqa: E731  (the page's "8.8434...")
    assert (trunc(t0, 4), k0, trunc(t1, 2), k1) == (8.8434, "partly_lit", 839.07, "fully_lit")


def _speed_ensembles(ns, out):                # (100, 6, 31); order 16, ~2e5 steps, ~1e-13
    assert ns["ens"].y.shape == (100, 6, 31) and ns["ens"].stop_reason[:3] == [None] * 3
    r = ns["r"]
    assert r.order == 16 and 1e5 < r.n_steps < 4e5 and r.stop_reason is None
    assert r.drift["axial_rate"] < 1e-12


GUIDE_NUMBERS = {"using": _using, "design_inversion": _design_inversion,
                 "partly_lit": _partly_lit, "speed_ensembles": _speed_ensembles}
