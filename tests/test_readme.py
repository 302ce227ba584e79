"""The README's and the background pages' Python examples run: the README's in order in one
namespace, then the background pages (docs/background, the former docs/guide) in reading order in
another (they build on the first page's names).  The tutorial and how-to pages are executed by the
docs build itself (make docs, MyST-NB), not here."""
import os
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GUIDE_ORDER = ("using", "diffuse_reflection", "design_inversion", "speed_ensembles",
               "partly_lit", "fluctuations", "sunline", "general_body")


def _run_blocks(paths, tmp_path):
    ns = {}
    n = 0
    cwd = os.getcwd()
    os.chdir(tmp_path)          # examples that write files write them here
    try:
        for p in paths:
            for b in re.findall(r"```python\n(.*?)```", p.read_text(), flags=re.S):
                exec(compile(b, str(p.relative_to(ROOT)), "exec"), ns)
                n += 1
    finally:
        os.chdir(cwd)
    return n


def test_readme_examples_run(tmp_path):
    assert _run_blocks([ROOT / "README.md"], tmp_path) >= 1
    assert (tmp_path / "build" / "fame.csv").exists()


GUIDE_DIR = ROOT / "docs" / "background"


def test_guide_examples_run(tmp_path):
    pages = sorted(GUIDE_DIR.glob("*.md"))
    assert {p.stem for p in pages} >= set(GUIDE_ORDER)
    ordered = [GUIDE_DIR / f"{s}.md" for s in GUIDE_ORDER]
    assert _run_blocks(ordered, tmp_path) >= 8
