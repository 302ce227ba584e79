"""Cores compiled ahead of time (symtop_gen/precompile.py, ``symtop cache --precompile``, run by
``make check``): a later process's first run of a precompiled model loads its core from the
cache and compiles nothing.  No timings are asserted: what is checked is that no compiled file
is written or rewritten."""
import hashlib
import os
import subprocess
import sys

import numba
import pytest

from symtop_gen import precompile as PC


def _compiled_files(d):
    """{path: sha256} of every numba cache file (index and machine code) under d."""
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            if f.endswith((".nbi", ".nbc")):
                p = os.path.join(root, f)
                with open(p, "rb") as fh:
                    out[p] = hashlib.sha256(fh.read()).hexdigest()
    return out


def _run(args, cache):
    env = dict(os.environ, SYMTOP_GEN_CACHE_DIR=str(cache))
    p = subprocess.run([sys.executable] + args, capture_output=True, text=True, env=env,
                       timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_a_precompiled_core_is_loaded_by_the_next_process(tmp_path):
    if tuple(int(v) for v in numba.__version__.split(".")[:2]) < (0, 68):
        pytest.skip(f"numba {numba.__version__} compiles the specialised core again in a second "
                    "process (numba >= 0.68 loads it from its cache): precompiling saves "
                    "nothing there")
    out = _run(["-m", "symtop_gen.cli", "cache", "--precompile", "--only", "FAME, fixed Sun"],
               tmp_path)
    assert "FAME, fixed Sun:" in out
    before = _compiled_files(tmp_path)
    assert any(p.endswith(".nbc") for p in before)
    _run(["-c", "import math, symtop_gen as st; st.simulate(st.FAME, [0.0, st.FAME_SUN_ANGLE, "
          "0.0, 0.0, 0.0, 2 * math.pi / st.FAME_SPIN_PERIOD], 30 * 86400.0, [0, 0, -1.0], "
          "4.5e-6)"], tmp_path)
    assert _compiled_files(tmp_path) == before


def test_the_catalogue_and_bad_names():
    assert len(PC.CATALOGUE) == len(set(PC.CATALOGUE)) >= 10
    with pytest.raises(ValueError, match="only: unknown runs .*valid names"):
        PC.precompile(only=["no such run"], echo=None)
    from symtop_gen.cli import main
    assert main(["cache", "--only", "FAME, fixed Sun"]) != 0
