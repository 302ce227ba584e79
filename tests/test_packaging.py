"""The package as others depend on it: dependency ranges (stated once, tested at both ends), the
version (one source), the metadata, the sdist and wheel `python -m build` makes, and the wheel
installed into a clean virtual environment passing its own `symtop check`."""
import email
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tomllib
import venv
import zipfile
from importlib import metadata
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.version import Version

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
#: the runtime dependencies whose range is stated (lowest and highest supported)
RANGED = ("numpy", "scipy", "numba", "llvmlite", "sympy")
URL_HOST = re.compile(r"https?://([^/]+)/")


def _lowest_constraints():
    spec = importlib.util.spec_from_file_location("lowest_constraints",
                                                  ROOT / ".ci" / "lowest_constraints.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _requirements():
    return {Requirement(r).name: Requirement(r) for r in PYPROJECT["project"]["dependencies"]}


# ------------------------------------------------------------------ ranges, not pins
def test_runtime_dependencies_are_ranges():
    """No == pin; each ranged dependency has a lower and an upper bound; every dependency has a
    lower bound (what the lowest-versions run installs)."""
    reqs = _requirements()
    for name, r in reqs.items():
        ops = {s.operator for s in r.specifier}
        assert "==" not in ops and "===" not in ops, f"{name} is pinned: {r}"
        assert ">=" in ops, f"{name} has no lower bound: {r}"
        if name in RANGED:
            assert "<" in ops, f"{name} has no highest supported version: {r}"


def test_installed_versions_are_within_the_ranges():
    for name, r in _requirements().items():
        if r.marker is not None and not r.marker.evaluate():
            continue
        v = metadata.version(name)
        assert Version(v) in r.specifier, f"{name} {v} is outside {r.specifier}"


def test_lowest_constraints_are_the_lower_bounds():
    """.ci/lowest_constraints.py pins each dependency at its >= bound, markers kept."""
    pins = _lowest_constraints().lowest_pins(ROOT / "pyproject.toml")
    reqs = _requirements()
    assert [p[0] for p in pins] == list(reqs)
    for name, low, marker in pins:
        (lower,) = [s.version for s in reqs[name].specifier if s.operator == ">="]
        assert low == lower
        assert (marker != "") == (reqs[name].marker is not None)


def test_lowest_constraints_refuse_a_dependency_without_a_lower_bound(tmp_path):
    p = tmp_path / "pyproject.toml"
    p.write_text('[project]\nname = "x"\ndependencies = ["numpy>=2.0", "scipy<2"]\n')
    with pytest.raises(ValueError, match="scipy<2"):
        _lowest_constraints().lowest_pins(p)


def test_readme_states_the_supported_ranges():
    """The README's table of supported versions says what pyproject.toml says."""
    text = (ROOT / "README.md").read_text()
    reqs = _requirements()
    for name in RANGED:
        spec = reqs[name].specifier
        low = next(s.version for s in spec if s.operator == ">=")
        cap = next(s.version for s in spec if s.operator == "<")
        m = re.search(rf"^\| {name} \| (\S+) \| (\S+) \| `([^`]+)` \|", text, re.M)
        assert m, f"README has no row for {name}"
        assert Version(m.group(1)) == Version(low), (name, m.group(1), low)
        assert Version(m.group(2)) < Version(cap), (name, m.group(2), cap)
        assert Requirement(m.group(3)) == reqs[name], (name, m.group(3), str(reqs[name]))


def test_ci_runs_both_ends():
    ci = (ROOT / ".ci" / "run").read_text()
    assert "make test-lowest" in ci and "make test" in ci and "make check" in ci


# ------------------------------------------------------------------ version
def test_version_is_single_sourced():
    import symtop_gen
    from symtop_gen._version import __version__
    assert symtop_gen.__version__ == __version__ == metadata.version("symtop-gen")
    assert PYPROJECT["project"]["dynamic"] == ["version"]
    assert "version" not in PYPROJECT["project"]
    assert (PYPROJECT["tool"]["setuptools"]["dynamic"]["version"]["attr"]
            == "symtop_gen._version.__version__")
    Version(__version__)                     # a valid version


def test_cli_version():
    from symtop_gen._version import __version__
    cli = Path(sys.executable).parent / "symtop"
    cmd = [str(cli)] if cli.exists() else [sys.executable, "-m", "symtop_gen.cli"]
    r = subprocess.run(cmd + ["--version"], capture_output=True, text=True, check=True)
    first, second = r.stdout.splitlines()
    assert first == f"symtop-gen {__version__}"
    for name in RANGED:
        assert f"{name} {metadata.version(name)}" in second


def test_import_stays_light():
    """`import symtop_gen` (hence __version__) loads neither SymPy nor the derivation; the
    timed figure is scripts/bench.py --cold-start's."""
    code = ("import sys, symtop_gen; print(symtop_gen.__version__); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'mpmath', "
            "'matplotlib') or m.startswith('symtop_gen.derive')))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.splitlines()[1] == "[]", r.stdout


# ------------------------------------------------------------------ metadata files
def test_license_is_bsd_3_clause():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License")
    assert "Neither the name of the copyright holder" in text
    assert PYPROJECT["project"]["license"] == "BSD-3-Clause"
    assert PYPROJECT["project"]["license-files"] == ["LICENSE"]


def test_classifiers_and_project_urls():
    proj = PYPROJECT["project"]
    cls = proj["classifiers"]
    assert "Intended Audience :: Science/Research" in cls
    assert any(c.startswith("Topic :: Scientific/Engineering") for c in cls)
    assert not any(c.startswith("License ::") for c in cls)     # the SPDX expression says it
    py = [c.rsplit(" ", 1)[1] for c in cls if re.fullmatch(r"Programming Language :: Python :: 3\.\d+", c)]
    low = proj["requires-python"].removeprefix(">=")
    assert py and py[0] == low, (py, low)
    urls = proj["urls"]
    assert {"Documentation", "Source", "Issues"} <= set(urls)
    for url in urls.values():
        host = URL_HOST.match(url + "/").group(1)
        assert "pypi" not in host and "pythonhosted" not in host, url


def test_citation_cff():
    yaml = pytest.importorskip("yaml")
    from symtop_gen._version import __version__
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    for key in ("message", "title", "authors", "version", "license", "repository-code"):
        assert cff.get(key), key
    assert cff["version"] == __version__
    assert cff["license"] == "BSD-3-Clause"
    assert cff["repository-code"] == PYPROJECT["project"]["urls"]["Source"]
    (memo,) = [r for r in cff["references"] if r["type"] == "report"]
    readme_title = re.search(r"Murison, \*([^*]+)\*", (ROOT / "README.md").read_text()).group(1)
    assert memo["title"] == readme_title
    assert memo["authors"][0]["family-names"] == "Murison" and memo["year"] == 1999
    assert memo["institution"]["name"] == "U.S. Naval Observatory"


def test_changelog_has_this_version():
    from symtop_gen._version import __version__
    text = (ROOT / "CHANGELOG.md").read_text()
    assert text.startswith("# Changelog")
    assert re.search(rf"^## \[?{re.escape(__version__)}\]? ", text, re.M), __version__


# ------------------------------------------------------------------ python -m build
def _copy_of_checkout(dst):
    """The files a clone holds (git's list when there is one), nothing built or cached."""
    try:
        files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others",
                                "--exclude-standard"], cwd=ROOT, capture_output=True,
                               check=True).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        files = [str(p.relative_to(ROOT)) for p in ROOT.rglob("*") if p.is_file()
                 and not set(p.relative_to(ROOT).parts) & {".git", ".venv", ".venv-lowest",
                                                            "build", "dist", "__pycache__"}]
    for f in filter(None, files):
        if (ROOT / f).is_file():
            (dst / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, dst / f)
    return dst


@pytest.fixture(scope="module")
def dist(tmp_path_factory):
    """`python -m build` on a copy of the checkout: an sdist, and a wheel built from it."""
    src = _copy_of_checkout(tmp_path_factory.mktemp("src"))
    out = tmp_path_factory.mktemp("dist")
    r = subprocess.run([sys.executable, "-m", "build", "--outdir", str(out), str(src)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    (sdist,) = out.glob("*.tar.gz")
    (wheel,) = out.glob("*.whl")
    return sdist, wheel


def test_sdist_holds_what_a_rebuild_needs(dist):
    from symtop_gen._version import __version__
    sdist, _ = dist
    assert sdist.name == f"symtop_gen-{__version__}.tar.gz"
    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    tracked = lambda d: {str(p.relative_to(ROOT)) for p in (ROOT / d).glob("*.py")}
    for d in ("derive", "generated", "tests"):
        assert tracked(d) <= names, (d, sorted(tracked(d) - names))
    for f in ("LICENSE", "CITATION.cff", "CHANGELOG.md", "README.md", "pyproject.toml",
              "Makefile", "MANIFEST.in", ".ci/run", ".ci/lowest_constraints.py",
              "docs/tutorial.md", "scripts/bench.py"):
        assert f in names, f
    assert not [n for n in names if "__pycache__" in n or n.endswith((".pyc", ".nbi", ".nbc"))]


def test_wheel_contents_and_metadata(dist):
    from symtop_gen._version import __version__
    _, wheel = dist
    z = zipfile.ZipFile(wheel)
    names = z.namelist()
    info = f"symtop_gen-{__version__}.dist-info"
    assert f"{info}/licenses/LICENSE" in names
    assert {n.split("/")[0] for n in names} == {"symtop_gen", info}
    for d in ("derive", "generated"):
        assert {f"symtop_gen/{d}/{p.name}" for p in (ROOT / d).glob("*.py")} <= set(names)
    meta = email.message_from_bytes(z.read(f"{info}/METADATA"))
    assert meta["Version"] == __version__
    assert meta["License-Expression"] == "BSD-3-Clause"
    reqs = {Requirement(r).name: Requirement(r) for r in meta.get_all("Requires-Dist")}
    for name, r in _requirements().items():
        assert reqs[name].specifier == r.specifier, name
    assert set(meta.get_all("Classifier")) == set(PYPROJECT["project"]["classifiers"])
    urls = dict(u.split(", ", 1) for u in meta.get_all("Project-URL"))
    assert urls == PYPROJECT["project"]["urls"]
    assert "symtop = symtop_gen.cli:main" in z.read(f"{info}/entry_points.txt").decode()


_RUN_TOML = """\
[spacecraft]
preset = "FAME"

[initial]
theta_deg = 35.0
spin_period = 1200.0

[pressure]
p_hat = [0.0, 0.0, -1.0]
P = 4.514e-6
"""


@pytest.mark.built_wheel
def test_built_wheel_passes_its_own_check(dist, tmp_path):
    """The wheel (not the checkout) in a clean virtual environment, run from a folder outside
    the checkout: `symtop --version`, `symtop check --out DIR` and `symtop simulate`."""
    from symtop_gen._version import __version__
    _, wheel = dist
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    py, symtop = env_dir / "bin" / "python", env_dir / "bin" / "symtop"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env.update(SYMTOP_GEN_CACHE_DIR=str(tmp_path / "symtop-cache"),
               NUMBA_CACHE_DIR=str(tmp_path / "numba-cache"))
    work = tmp_path / "work"
    work.mkdir()

    def run(*cmd, timeout=1800):
        r = subprocess.run([str(c) for c in cmd], cwd=work, env=env, capture_output=True,
                           text=True, timeout=timeout)
        assert r.returncode == 0, f"{cmd}:\n{r.stdout[-4000:]}\n{r.stderr[-4000:]}"
        return r.stdout

    run(py, "-m", "pip", "install", "-q", "--disable-pip-version-check", wheel)
    where = run(py, "-c", "import symtop_gen, symtop_gen.derive, symtop_gen.generated as g; "
                "print(symtop_gen.__file__); print(g.__file__)").split()
    assert all(Path(w).is_relative_to(env_dir) for w in where), where
    assert run(symtop, "--version").splitlines()[0] == f"symtop-gen {__version__}"
    out = run(symtop, "check", "--out", tmp_path / "report")
    report = (tmp_path / "report" / "check_report.md").read_text()
    assert "check passed" in out
    # the clean environment has the newest SymPy: the headers' one (bytes compared), or a newer
    # release (source hashes compared, and said)
    assert re.search(r"^generated/ (is current \(SymPy [^:]+: regenerated|written by SymPy .* byte "
                     r"comparison not applicable)", report, re.M), report[:600]
    assert "STALE" not in report
    assert re.search(r"^\d+ rows: \d+ agree, \d+ errata", report, re.M)
    (work / "run.toml").write_text(_RUN_TOML)
    run(symtop, "simulate", "--config", "run.toml", "--days", "30", "--out", "run.csv")
    lines = (work / "run.csv").read_text().splitlines()
    assert lines[0].startswith("t [s],phi [rad],theta [rad]"), lines[0]
    last = [float(v) for v in lines[-1].split(",")]
    assert len(lines) > 10 and len(last) == 7 and last[0] == pytest.approx(30 * 86400.0)
