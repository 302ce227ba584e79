"""Every run that worked before models compiled to one System gives the same results: the
models x propagators x formulations of scripts/system_baseline.py, recorded by the former
per-model drivers (the commit and CPU are in the file), run again through st.simulate.

Bit for bit where the arithmetic is unchanged (every case: the same generated functions, the same
integrator calls) and the machine code can be (the numba version and CPU model of the file);
with another numba or CPU, which may compile other instructions, within the runs' tolerance.  The only intended difference: pressure-field runs now report the drift
of their axial rate (memo eq. 20), which they did not before.  The Taylor run with p_hat off Z
is recorded on the fully lit form in the reference frame, which is now
Taylor(partly_lit="stop"); with "continue" such a run goes through p_hat's pole frame.
"""
import sys
from pathlib import Path

import numba
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import system_baseline as B  # noqa: E402

BASELINE = np.load(ROOT / "tests" / "data" / "system_baseline.npz")
#: the same machine code is expected only from the same numba on the same CPU model, as LLVM
#: names it (the file's own record, "AMD EPYC", predates that name and spans CPU generations
#: that compile differently -- a znver5 machine differs from it in the last bit -- so with this
#: file the comparison is always the tolerant one)
SAME_BUILD = (str(BASELINE["_meta/cpu"]) == B.cpu_model()
              and str(BASELINE["_meta/numba"]) == numba.__version__)
#: keys a case reports now that the former drivers did not
NEW_KEYS = {"fields": {"drift.axial_rate"}, "fields_noeval": {"drift.axial_rate"}}
#: cases whose machine code depends on how numba compiled their callees in this process: the
#: pressure-field interpolation (environment.pressure.pressure_at) is inlined into rhs_fields,
#: and a fresh compile inside the full suite forms its multiply-adds differently from a
#: process that loads it from the cache.  Run alone they are bit for bit; in the suite they
#: differ by up to 5.7e-12 relative after 2.5 days (measured), so they are held to 1e-9.
COMPILE_ORDER_DEPENDENT = {"fields", "fields_noeval"}


def _keys(name):
    return {k.split("/", 1)[1] for k in BASELINE.files if k.startswith(name + "/")}


@pytest.mark.parametrize("name", list(B.cases()))
def test_same_results_as_the_former_drivers(name):
    new = B.record(B.run(name))
    old = _keys(name)
    assert set(new) - old == NEW_KEYS.get(name, set())
    assert old <= set(new)
    for k in sorted(old):
        a, b = BASELINE[f"{name}/{k}"], new[k]
        if a.dtype.kind in "US":
            assert str(a) == str(b), k
        elif SAME_BUILD and name not in COMPILE_ORDER_DEPENDENT:
            np.testing.assert_array_equal(b, a, err_msg=k)
        elif SAME_BUILD:
            np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-15, err_msg=k)
        else:     # another numba or CPU: operations may be fused differently
            np.testing.assert_allclose(b, a, rtol=1e-7, atol=1e-9, err_msg=k)


def test_the_matrix_covers_every_environment_propagator_and_formulation():
    import symtop_gen as st
    from symtop_gen.models.model import Environment
    seen = set()
    for name, (args, kw) in B.cases().items():
        env = type(args[3]).__name__ if isinstance(args[3], Environment) else "FixedSun"
        prop = type(kw.get("propagator", st.DOP853())).__name__
        if kw.get("method") == "scipy":
            prop = "SciPy"
        seen.add((env, prop, kw.get("formulation", "euler")))
    for env in ("FixedSun", "SunLine", "PressureFields"):
        assert (env, "DOP853", "euler") in seen
    for prop in ("SciPy", "Taylor", "Exact"):
        assert ("FixedSun", prop, "euler") in seen
    for f in ("quaternion", "auto"):
        assert ("FixedSun", "DOP853", f) in seen
