"""generated/ must be what the derivation produces, byte for byte, with the SymPy version that
wrote it; with another SymPy, its headers' source hashes must match the derivation sources."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

ROOT = Path(__file__).resolve().parent.parent


def _written_by():
    from symtop_gen.derive.__main__ import written_by
    return sorted(set(written_by(ROOT / "generated").values()))


def test_generated_is_current(tmp_path):
    """Regenerated under another hash seed than `make derive`'s (0): the derivation is current
    and deterministic (no set or dict order leaks into what it writes).  Only with the SymPy
    version the headers name: another may print the same expressions differently."""
    if _written_by() != [sympy.__version__]:
        pytest.skip(f"generated/ written by SymPy {' and '.join(_written_by())}, running SymPy "
                    f"{sympy.__version__}: byte comparison not applicable "
                    "(test_source_hashes_are_current still runs)")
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


def test_headers_name_one_sympy_version():
    """Every module was written by one SymPy, a release the package supports."""
    from importlib.metadata import requires

    from packaging.requirements import Requirement
    from packaging.version import Version
    versions = _written_by()
    assert len(versions) == 1, versions
    spec = next(Requirement(r).specifier for r in requires("symtop-gen")
                if Requirement(r).name == "sympy")
    assert Version(versions[0]) in spec, (versions[0], str(spec))


def test_source_hashes_are_current():
    """With any SymPy: each header's source hash is the hash of the sources it lists now, and
    generated/ has exactly the registered modules."""
    from symtop_gen.derive.__main__ import source_hash_problems
    assert source_hash_problems(ROOT / "generated") == []


def test_a_changed_derivation_source_is_caught_without_regenerating(tmp_path):
    """A derive/ file edited after generated/ was written is found by the source hashes, and
    only the modules built from it are named."""
    from symtop_gen.derive.__main__ import read_header, source_hash_problems
    shutil.copytree(ROOT / "derive", tmp_path / "derive")
    f = tmp_path / "derive" / "precession.py"
    f.write_text(f.read_text() + "\n# an edit\n")
    problems = source_hash_problems(ROOT / "generated", derive_dir=tmp_path / "derive")
    users = sorted(p.name for p in (ROOT / "generated").glob("*.py")
                   if (h := read_header(p)) and "derive/precession.py" in h[1])
    assert users and len(problems) == len(users)
    for name, line in zip(users, problems):
        assert line.startswith(f"generated/{name}: derivation source hash"), line


def _other_sympy_copy(tmp_path, fake="0.0.1"):
    """A copy of generated/ whose headers say SymPy ``fake`` wrote it (whatever SymPy did)."""
    import re
    g = tmp_path / "g"
    shutil.copytree(ROOT / "generated", g)
    for p in g.glob("*.py"):
        p.write_text(re.sub(r"^# SymPy \S+;", f"# SymPy {fake};", p.read_text(), count=1,
                            flags=re.M))
    return g


def test_another_sympy_is_said_and_is_no_failure(tmp_path):
    """Headers naming another SymPy: the check says so, compares source hashes instead of
    bytes, and passes."""
    from symtop_gen.derive.__main__ import staleness
    st = staleness(_other_sympy_copy(tmp_path))
    assert st.ok and st.comparison == "source hashes", st
    assert f"written by SymPy 0.0.1, running SymPy {sympy.__version__}" in st.message
    assert "byte comparison not applicable" in st.message


def test_another_sympy_still_fails_a_changed_source_hash(tmp_path):
    """... but a source hash that does not match the derivation is still stale, and a module
    missing from generated/ too."""
    from symtop_gen.derive.__main__ import staleness
    g = _other_sympy_copy(tmp_path)
    f = g / "precession.py"
    text = f.read_text()
    h = text.splitlines()[3].rsplit(" ", 1)[1]
    f.write_text(text.replace(h, "0" * len(h), 1))
    (g / "sunline.py").unlink()
    st = staleness(g)
    assert not st.ok and st.comparison == "source hashes"
    assert "generated/ is stale" in st.message and "SymPy 0.0.1" in st.message
    assert "generated/precession.py: derivation source hash" in st.detail
    assert "generated/sunline.py is missing" in st.detail


def test_check_command_with_another_sympy(tmp_path):
    """`python -m symtop_gen.derive --check` on such a copy: exit 0 and the message; exit 1
    after an edit of a source hash."""
    g = _other_sympy_copy(tmp_path)
    cmd = [sys.executable, "-m", "symtop_gen.derive", "--check", "--out", str(g)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0 and "byte comparison not applicable" in r.stdout, r
    f = g / "invariants.py"
    f.write_text(f.read_text().replace("# Derivation source hash: ", "# Derivation source hash: f", 1))
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 1 and "generated/invariants.py: derivation source hash" in r.stdout, r


def test_stale_detection(tmp_path):
    """A hand edit in a copy of generated/ is reported as a diff."""
    from symtop_gen.derive.__main__ import stale_diff
    shutil.copytree(ROOT / "generated", tmp_path / "g")
    f = tmp_path / "g" / "symtop_rhs.py"
    f.write_text(f.read_text().replace("out[0] =", "out[0] = 2.0 *", 1))
    d = stale_diff(tmp_path / "g")
    assert "symtop_rhs.py" in d and "out[0] = 2.0 *" in d
