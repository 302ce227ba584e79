"""The bad-input contract of the public functions: any hostile value for any one argument gives
a ValueError or TypeError whose message names that argument, or a finite result; never another
exception, and never a silent NaN."""
import math

import numpy as np
import pytest

import symtop_gen as st

P = 4.514e-6
W = 2 * math.pi / 1200.0
Y0 = [0.0, math.radians(35.0), 0.0, 0.0, 0.0, W]
PH = [0.0, 0.0, -1.0]

HOSTILE = [None, "x", float("nan"), float("inf"), -float("inf"), -1.0, 0.0, 1e308, -1e308,
           True, 1j, [], [float("nan")] * 6, np.zeros((2, 2, 2)), object()]

# (function, valid keyword arguments, names that may appear for each argument)
CALLS = [
    (st.simulate, dict(model=st.FAME, y0=Y0, t_end=600.0, p_hat=PH, P=P)),
    (st.torque, dict(sc=st.FAME, phi=0.0, theta=0.6, psi=0.0, p_hat=PH, P=P)),
    (st.rhs, dict(t=0.0, y=Y0, sc=st.FAME, p_hat=PH, P=P)),
    (st.precession_rate, dict(sc=st.FAME, theta=0.6, spin_rate=W, p_hat=PH, P=P)),
    (st.cone_angle_for, dict(sc=st.FAME, precession_period=20 * 86400.0, theta=0.6,
                             spin_rate=W, p_hat=PH, P=P)),
    (st.nulling_angle, dict(sc=st.FAME)),
    (st.invariants, dict(sc=st.FAME, y=Y0)),
    (st.body_direction, dict(phi=0.0, theta=0.6, psi=0.0, p_hat=PH)),
    (st.orbit_state, dict(t=0.0)),
    (st.FixedSun, dict(p_hat=PH, P=P)),
    (st.SunLine, dict(p_hat=PH, P=P, orbit="kepler")),
    (st.DOP853, dict(rtol=1e-10, atol=1e-12)),
    (st.SciPy, dict(rtol=1e-10, atol=1e-12)),
    (st.Taylor, dict(tol=1e-15)),
    (st.Spacecraft, st.FAME.as_dict()),
    (st.simulate_taylor, dict(sc=st.FAME, y0=Y0, t_end=600.0, p_hat=PH, P=P)),
    (st.simulate_scaled, dict(sc=st.FAME, y0=Y0, t_end=600.0, p_hat=PH, P=P)),
    (st.simulate_sunline, dict(sc=st.FAME, y0=Y0, t_end=600.0, p_hat=PH, P=P)),
]

# arguments whose alias in messages differs from the Python name
ALIASES = {"model": ("sc", "model", "spacecraft"), "y0": ("y0", "y ", "y must", "theta"),
           "y": ("y ", "y must", "y0", "theta"), "sc": ("sc",), "precession_period": ("precession_period",)}


def _cases():
    for fn, kw in CALLS:
        for name in kw:
            for i, bad in enumerate(HOSTILE):
                yield pytest.param(fn, kw, name, bad, id=f"{fn.__name__}-{name}-{i}")


def _finite(out):
    if isinstance(out, (float, int, np.ndarray, list, tuple)):
        return bool(np.all(np.isfinite(np.asarray(out, dtype=float))))
    y = getattr(out, "y", None)
    if y is not None:
        ok = getattr(out, "status", 0)
        return np.asarray(y).size == 0 or bool(np.all(np.isfinite(out.y_final))) or ok != 0
    return True


@pytest.mark.parametrize("fn, kw, name, bad", list(_cases()))
def test_hostile_argument(fn, kw, name, bad):
    args = dict(kw)
    args[name] = bad
    try:
        out = fn(**args)
    except (ValueError, TypeError) as e:
        names = ALIASES.get(name, (name,))
        assert any(n in str(e) for n in names), f"{fn.__name__}({name}={bad!r}): {e}"
        return
    assert _finite(out), f"{fn.__name__}({name}={bad!r}) returned a non-finite result: {out!r}"


# ------------------------------------------------------------------ searched by Hypothesis
from hypothesis import given  # noqa: E402
from hypothesis import strategies as hs  # noqa: E402

ANY_VALUE = hs.one_of(
    hs.none(), hs.booleans(), hs.integers(-10 ** 20, 10 ** 20), hs.text(max_size=5),
    hs.floats(allow_nan=True, allow_infinity=True), hs.complex_numbers(),
    hs.lists(hs.floats(allow_nan=True, allow_infinity=True), max_size=8),
    hs.lists(hs.integers(-3, 3), min_size=6, max_size=6),
    hs.lists(hs.floats(-1e3, 1e3), min_size=3, max_size=3))
FAST_CALLS = [(fn, kw) for fn, kw in CALLS
              if fn not in (st.simulate_taylor, st.simulate_scaled, st.simulate_sunline)]


@given(hs.sampled_from(FAST_CALLS), hs.data())
def test_any_value_for_any_argument(call, data):
    fn, kw = call
    name = data.draw(hs.sampled_from(sorted(kw)))
    test_hostile_argument(fn, kw, name, data.draw(ANY_VALUE))
