"""generated/ must be what the derivation produces, byte for byte."""
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_generated_is_current(tmp_path):
    """Regenerated under another hash seed than `make derive`'s (0): the derivation is current
    and deterministic (no set or dict order leaks into what it writes)."""
    env = dict(os.environ, PYTHONHASHSEED="1")
    subprocess.run([sys.executable, "-m", "symtop_gen.derive", "--out", str(tmp_path)], cwd=ROOT, env=env,
                   check=True, capture_output=True)
    committed = sorted(p.name for p in (ROOT / "generated").glob("*.py"))
    fresh = sorted(p.name for p in tmp_path.glob("*.py"))
    assert committed == fresh
    import difflib
    for name in fresh:
        a = (ROOT / "generated" / name).read_text()
        b = (tmp_path / name).read_text()
        assert a == b, "generated/%s is stale; run `make derive`:\n%s" % (
            name, "".join(difflib.unified_diff(a.splitlines(True), b.splitlines(True))))


def test_headers_say_what_produced_them():
    for p in (ROOT / "generated").glob("*.py"):
        if p.name == "__init__.py":
            continue
        head = p.read_text().splitlines()[:4]
        assert head[0] == "# GENERATED FILE -- DO NOT EDIT."
        assert "make derive" in head[1] and "derive/" in head[1]
        assert head[2].startswith("# SymPy ") and "operation count" in head[2]
        assert head[3].startswith("# Derivation source hash: ")


def test_stale_detection(tmp_path):
    """A hand edit in a copy of generated/ is reported as a diff."""
    import shutil
    from symtop_gen.derive.__main__ import stale_diff
    shutil.copytree(ROOT / "generated", tmp_path / "g")
    f = tmp_path / "g" / "symtop_rhs.py"
    f.write_text(f.read_text().replace("out[0] =", "out[0] = 2.0 *", 1))
    d = stale_diff(tmp_path / "g")
    assert "symtop_rhs.py" in d and "out[0] = 2.0 *" in d
