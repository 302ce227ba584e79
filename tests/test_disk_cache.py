"""Compiled cores specialised into modules that numba caches on disk
(symtop_gen.propagators.specialise): the DOP853 kernels come from the generated file, a second
process reuses the specialisation file, and anything the machine code depends on (the package
source, the rhs source) gives a new file name.  No timings are asserted."""
import importlib
import inspect
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numba
import pytest

from symtop_gen.propagators import dop853
from symtop_gen.propagators import specialise as SP

ROOT = Path(__file__).resolve().parent.parent
TINY_BODY = "@numba.njit(cache=True)\ndef core(x):\n    return rhs(x)\n"


def test_runtime_reads_the_generated_kernels():
    """The step kernels are the text of generated/dop853_kernels.py (written by `make derive`),
    not source built at run time."""
    text = (ROOT / "generated" / "dop853_kernels.py").read_text()
    kernels = SP.generated_kernels()
    assert {"step_stages", "dense_stages", "step_stages_6", "step_stages_7"} <= set(kernels)
    for block in kernels.values():
        assert block.rstrip() in text
    for n, name in ((6, "step_stages_6"), (7, "step_stages_7"), (None, "step_stages"),
                    (40, "step_stages")):
        k = dop853._kernel_text(n)
        assert kernels[name] in k and kernels["dense_stages"] in k
    src = inspect.getsource(dop853)
    assert "exec(" not in src and "_kernel_source" not in src and "_lincomb" not in src


def _probe_module(dirpath, name, rate):
    (dirpath / (name + ".py")).write_text(textwrap.dedent(f"""\
        import math

        import numba

        @numba.njit(cache=True)
        def decay(t, y, p, out):
            out[0] = -{rate} * p[0] * y[0]

        @numba.njit(cache=True)
        def kepler(t, y, p, out):
            r = math.sqrt(y[0] * y[0] + y[1] * y[1])
            out[0] = y[2]
            out[1] = y[3]
            out[2] = -p[0] * y[0] / (r * r * r)
            out[3] = -p[0] * y[1] / (r * r * r)
        """))


def test_importable_functions_only(tmp_path, monkeypatch):
    """A local function (not importable by module and name) is built in memory, without a
    file; a module-level one gets a module file in SYMTOP_GEN_CACHE_DIR."""
    monkeypatch.setenv("SYMTOP_GEN_CACHE_DIR", str(tmp_path / "cache"))

    @numba.njit
    def local(x):
        return 2.0 * x

    assert SP.importable_name(local) is None
    ns = SP.specialise("probe", "", {"rhs": local}, {}, TINY_BODY)
    assert not hasattr(ns, "__file__") and ns.core(3.0) == 6.0
    assert not (tmp_path / "cache").exists() or not list((tmp_path / "cache").glob("*.py"))

    _probe_module(tmp_path, "probe_importable", 1.0)
    monkeypatch.syspath_prepend(str(tmp_path))
    mod = importlib.import_module("probe_importable")
    assert SP.importable_name(mod.decay) == ("probe_importable", "decay")
    ns = SP.specialise("probe", "", {"rhs": mod.decay}, {"n_fixed": 1}, TINY_BODY)
    assert Path(ns.__file__).parent == tmp_path / "cache"
    assert "from probe_importable import decay as rhs" in Path(ns.__file__).read_text()


def test_changed_sources_give_new_files(tmp_path, monkeypatch):
    """The specialisation file's name covers the package source and the rhs's own source."""
    monkeypatch.setenv("SYMTOP_GEN_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.syspath_prepend(str(tmp_path))
    _probe_module(tmp_path, "probe_changing", 1.0)
    mod = importlib.import_module("probe_changing")
    first = SP.specialise("probe", "", {"rhs": mod.decay}, {}, TINY_BODY).__file__
    assert SP.specialise("probe", "", {"rhs": mod.decay}, {}, TINY_BODY).__file__ == first

    real = SP.package_hash
    monkeypatch.setattr(SP, "package_hash", lambda: "0" * 16 if real() != "0" * 16 else "1" * 16)
    other_package = SP.specialise("probe", "", {"rhs": mod.decay}, {}, TINY_BODY).__file__
    monkeypatch.setattr(SP, "package_hash", real)
    assert other_package != first

    _probe_module(tmp_path, "probe_changing", 2.0)            # the rhs edited
    importlib.invalidate_caches()
    mod = importlib.reload(mod)
    edited = SP.specialise("probe", "", {"rhs": mod.decay}, {}, TINY_BODY).__file__
    assert edited not in (first, other_package)
    assert len(list((tmp_path / "cache").glob("probe_*.py"))) == 3


def test_cache_dir_choice(tmp_path, monkeypatch):
    monkeypatch.setenv("SYMTOP_GEN_CACHE_DIR", str(tmp_path / "a"))
    assert SP.cache_dir() == tmp_path / "a"
    monkeypatch.delenv("SYMTOP_GEN_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert SP.cache_dir() == tmp_path / "xdg" / "symtop_gen"


def test_package_hash_is_stable_and_covers_generated():
    files = set(SP._package_files().values())
    assert "symtop_gen.generated/dop853_kernels.py" in files
    assert "symtop_gen.derive/dop853_kernels.py" in files
    assert "symtop_gen/propagators/dop853.py" in files
    assert SP.package_hash() == SP.package_hash() and len(SP.package_hash()) == 16


_RUN = """\
import hashlib
import math
import numpy as np
import symtop_gen as st
from symtop_gen.models.shield import fully_lit_functions
from symtop_gen.propagators.dop853 import make_solver
te = np.linspace(0.0, 30 * 86400.0, 1001)
r = st.simulate(st.FAME, [0, math.radians(35), 0, 0, 0, 2 * math.pi / 1200], 30 * 86400.0,
                [0, 0, -1.0], 4.514e-6, t_eval=te)
core = make_solver(*fully_lit_functions(np.array([0, 0, -1.0])), 3, 6)
print(core.py_func.__globals__["__file__"])
print(sum(core.stats.cache_hits.values()))
print(hashlib.sha256(r.y.tobytes() + r.y_final.tobytes()).hexdigest(), r.n_steps)
"""


def test_second_process_reuses_the_specialisation(tmp_path):
    """A fresh process finds the specialisation file the first one wrote, and numba loads the
    core from its cache instead of compiling it; the loaded core gives, bit for bit, what the
    freshly compiled one gave at every dense-output point (the FAME case: with the core's own
    copies of the step kernels, a few points differed in the last bit)."""
    env = dict(os.environ, SYMTOP_GEN_CACHE_DIR=str(tmp_path / "cache"))
    runs = []
    for _ in range(2):
        out = subprocess.run([sys.executable, "-c", _RUN], env=env, capture_output=True,
                             text=True, check=True, cwd=tmp_path).stdout.split()
        runs.append(out)
    (file1, hits1, y1, n1), (file2, hits2, y2, n2) = runs
    assert Path(file1).parent == tmp_path / "cache" and file1 == file2
    assert int(hits1) == 0
    assert (y1, n1) == (y2, n2)
    assert len(list((tmp_path / "cache").glob("dop853_*.py"))) == 1
    if tuple(int(v) for v in numba.__version__.split(".")[:2]) < (0, 68):
        pytest.skip(f"numba {numba.__version__} compiles the specialised core again in a second "
                    "process (numba >= 0.68 loads it from its cache); the results are "
                    "bit-identical all the same (asserted above)")
    assert int(hits2) >= 1


def test_bad_n_state_still_raises():
    @numba.njit
    def f(t, y, p, out):
        out[0] = 0.0

    with pytest.raises(ValueError, match="n_state"):
        dop853.make_solver(f, n_state=65)


def test_unused_cores_are_pruned_when_a_new_one_is_written(tmp_path, monkeypatch):
    """Modules not loaded for MAX_AGE_DAYS go, with their numba files; a loaded one is touched
    (kept); the cache's own report and clear_cache agree."""
    import time
    cache = tmp_path / "cache"
    monkeypatch.setenv("SYMTOP_GEN_CACHE_DIR", str(cache))
    monkeypatch.syspath_prepend(str(tmp_path))
    _probe_module(tmp_path, "probe_prune", 1.0)
    mod = importlib.import_module("probe_prune")
    used = Path(SP.specialise("probe", "", {"rhs": mod.decay}, {}, TINY_BODY).__file__)
    (cache / "__pycache__").mkdir(exist_ok=True)
    old = cache / "probe_0123456789abcdef0123.py"
    old.write_text("# an old specialisation\n")
    old_numba = cache / "__pycache__" / (old.stem + ".core-2.py311.nbi")
    old_numba.write_bytes(b"x" * 100)
    stale = time.time() - (SP.MAX_AGE_DAYS + 1) * 86400
    for p in (old, old_numba, used):
        os.utime(p, (stale, stale))
    # loading an existing module refreshes it
    sys.modules.pop(next(k for k in sys.modules if k.endswith(used.stem)), None)
    assert Path(SP.specialise("probe", "", {"rhs": mod.decay}, {}, TINY_BODY).__file__) == used
    assert used.stat().st_mtime > stale + 86400
    assert old.exists()                          # nothing written yet: nothing pruned
    # writing a new one prunes the unused
    SP.specialise("probe", "", {"rhs": mod.decay}, {"n_new": 2}, TINY_BODY)
    assert not old.exists() and not old_numba.exists() and used.exists()
    info = SP.cache_info()
    assert info["dir"] == str(cache) and info["modules"] == 2 and info["bytes"] > 0
    assert SP.prune_cache(max_age_days=SP.MAX_AGE_DAYS) == (0, 0)
    n, b = SP.clear_cache()
    assert n == 2 and b > 0 and SP.cache_info()["modules"] == 0
    with pytest.raises(ValueError, match="max_age_days"):
        SP.prune_cache(max_age_days=-1)


def test_cli_cache_command(tmp_path, monkeypatch, capsys):
    from symtop_gen.cli import main
    cache = tmp_path / "c"
    cache.mkdir()
    (cache / "dop853_x.py").write_text("# core\n")
    monkeypatch.setenv("SYMTOP_GEN_CACHE_DIR", str(cache))
    assert main(["cache"]) == 0
    assert "1 cores" in capsys.readouterr().out
    assert main(["cache", "--prune", "0"]) == 0
    assert "removed 1 cached cores" in capsys.readouterr().out
    assert main(["cache", "--prune", "-2"]) == 2
    assert "--prune" in capsys.readouterr().err
    (cache / "dop853_y.py").write_text("# core\n")
    assert main(["cache", "--clear"]) == 0
    assert "removed 1 cached cores" in capsys.readouterr().out and not list(cache.glob("*.py"))
