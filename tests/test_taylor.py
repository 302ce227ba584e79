"""st.simulate_taylor and the generated Taylor recurrences.  Correctness only.

The recurrences (generated/taylor_scaled.py, from derive/taylor.py) are checked against the
Taylor series of generated rhs_scaled's own SymPy expressions computed independently: Picard
iteration on truncated power series in mpmath, walking the SymPy trees, with sin, cos and
1/x expanded as compositions with their power series (no recurrence shared with the kernel).
"""
import math

import mpmath
import numpy as np
import pytest
import sympy as sp

import symtop_gen as st
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.generated import taylor_unrolled as GU
from symtop_gen.models.shield import N_P, params_vector

ORDER = 8


# --------------------------------------------------------------------------------------------
# an independent truncated-power-series evaluation of SymPy expressions (mpmath)
# --------------------------------------------------------------------------------------------
def _mul(a, b):
    n = len(a)
    return [mpmath.fsum(a[j] * b[k - j] for j in range(k + 1)) for k in range(n)]


def _const(c, n):
    return [mpmath.mpf(c)] + [mpmath.mpf(0)] * (n - 1)


def _compose(a, coeffs):
    """sum_m coeffs[m] (a - a0)^m, truncated (coeffs: the outer function's series at a0)."""
    n = len(a)
    d = [mpmath.mpf(0)] + list(a[1:])
    out = _const(0, n)
    pw = _const(1, n)
    for m in range(n):
        out = [o + coeffs[m] * q for o, q in zip(out, pw)]
        pw = _mul(pw, d)
    return out


def _eval_series(e, env, n, memo):
    if e in memo:
        return memo[e]
    if e in env:
        r = env[e]
    elif e.is_Number:
        r = _const(mpmath.mpf(sp.Rational(e).p) / sp.Rational(e).q if e.is_Rational
                   else mpmath.mpf(str(e)), n)
    elif e.is_Add:
        args = [_eval_series(a, env, n, memo) for a in e.args]
        r = [mpmath.fsum(c) for c in zip(*args)]
    elif e.is_Mul:
        r = _const(1, n)
        for a in e.args:
            r = _mul(r, _eval_series(a, env, n, memo))
    elif e.is_Pow:
        b, k = e.as_base_exp()
        assert k.is_Integer, e
        s = _eval_series(b, env, n, memo)
        if int(k) < 0:     # 1/s = sum_m (-1)^m (s - s0)^m / s0^(m+1)
            s = _compose(s, [(-1) ** m / s[0] ** (m + 1) for m in range(n)])
        r = _const(1, n)
        for _ in range(abs(int(k))):
            r = _mul(r, s)
    elif isinstance(e, (sp.sin, sp.cos)):
        a = _eval_series(e.args[0], env, n, memo)
        # sin / cos (a0 + d) by their power series in d
        derivs = [mpmath.sin(a[0]), mpmath.cos(a[0]), -mpmath.sin(a[0]), -mpmath.cos(a[0])]
        off = 0 if isinstance(e, sp.sin) else 1
        r = _compose(a, [derivs[(m + off) % 4] / mpmath.factorial(m) for m in range(n)])
    else:
        raise NotImplementedError(e)
    memo[e] = r
    return r


def sympy_series(exprs, t, y, p, order):
    """Normalized Taylor coefficients (6, order + 1) of the solution of x' = exprs(t, x; p)
    through y at time t, by Picard iteration on truncated series (mpmath, 40 digits)."""
    from symtop_gen.derive.emit_scaled_state import SCALED_PARAMS
    from symtop_gen.derive.scaled_state import SCALED_STATE
    from symtop_gen.derive import symbols as S
    n = order + 1
    with mpmath.workdps(40):
        x = [_const(v, n) for v in y]
        pser = {s: _const(v, n) for s, v in zip(SCALED_PARAMS, p)}
        for _ in range(order + 1):
            env = dict(pser)
            env.update(zip(SCALED_STATE, x))
            env[S.t] = [mpmath.mpf(t), mpmath.mpf(1)] + [mpmath.mpf(0)] * (n - 2)
            memo = {}
            f = [_eval_series(sp.sympify(e), env, n, memo) for e in exprs]
            x = [[mpmath.mpf(v)] + [f[i][k] / (k + 1) for k in range(order)]
                 for i, v in enumerate(y)]
        return np.array([[float(c) for c in xi] for xi in x])


@pytest.fixture(scope="module")
def scaled_exprs():
    from symtop_gen.derive.emit_scaled_state import scaled_rhs_outputs
    return scaled_rhs_outputs()


def _random_case(fame, rng, general):
    sc, y0, p_hat, P, w = fame
    if general:
        p_hat = np.array([rng.normal(scale=0.2), rng.normal(scale=0.2), -1.0])
        p_hat /= np.linalg.norm(p_hat)
    pv = params_vector(sc, p_hat, P * rng.uniform(1e3, 1e5))   # large P: torque terms count
    W = np.array([rng.normal(scale=1e-5), w * rng.uniform(0.8, 1.2)])
    p = np.concatenate([pv[:N_P], W])
    ys = np.array([rng.normal(), rng.uniform(0.4, 0.9), rng.normal(), 1e-4 * rng.normal(),
                   1e-4 * rng.normal(), 1e-4 * rng.normal()])
    return rng.uniform(0, 3e7), ys, p, p_hat


@pytest.mark.parametrize("kernel,general", [("taylor_scaled", True), ("taylor_scaled_z", False)])
def test_kernel_reproduces_the_sympy_series(fame, scaled_exprs, kernel, general):
    rng = np.random.default_rng(11 if general else 12)
    for _ in range(2):
        t, ys, p, p_hat = _random_case(fame, rng, general)
        C = np.full((GT.N_ROWS, ORDER + 1), np.nan)
        getattr(GT, kernel)(t, ys, p, ORDER, C)
        ref = sympy_series(scaled_exprs, t, ys, p, ORDER)
        # relative to each coefficient (floored at 1e-3 of its row's largest, for near-zeros)
        scale = np.max(np.abs(ref), axis=1, keepdims=True)
        rel = np.abs(C[:6] - ref) / np.maximum(np.abs(ref), 1e-3 * scale)
        assert np.all(np.isfinite(C[:6]))
        assert rel.max() < 1e-12, (kernel, rel.max(), np.unravel_index(rel.argmax(), rel.shape))


@pytest.mark.parametrize("kernel,general", [("taylor_scaled", True), ("taylor_scaled_z", False)])
def test_first_coefficients_are_rhs_scaled(fame, kernel, general):
    rng = np.random.default_rng(5)
    for _ in range(20):
        t, ys, p, _ = _random_case(fame, rng, general)
        C = np.empty((GT.N_ROWS, 3))
        getattr(GT, kernel)(t, ys, p, 2, C)
        f = np.empty(6)
        GX.rhs_scaled(t, ys, p, f)
        np.testing.assert_array_equal(C[:6, 0], ys)
        np.testing.assert_allclose(C[:6, 1], f, rtol=1e-13, atol=0)


def test_agrees_with_simulate_scaled(fame):
    sc, y0, p, P, w = fame
    T = 3 * 86400.0
    te = np.linspace(0, T, 7)
    a = st.simulate_scaled(sc, y0, T, p, P, rtol=1e-14, atol=1e-16, t_eval=te)
    b = st.simulate_taylor(sc, y0, T, p, P, t_eval=te)
    assert b.status == 0 and b.method == "taylor-scaled" and b.stop_reason is None
    assert b.order == 20
    np.testing.assert_array_equal(b.y[:, 0], y0)
    np.testing.assert_allclose(b.y, a.y, rtol=0, atol=3e-11)
    np.testing.assert_allclose(b.y_final, a.y_final, rtol=0, atol=3e-11)
    assert b.mean_rates == a.mean_rates


def test_general_p_hat_agrees_with_simulate_scaled(fame):
    sc, y0, _, P, w = fame
    p = np.array([0.05, -0.03, -1.0])
    p /= np.linalg.norm(p)
    T = 86400.0
    a = st.simulate_scaled(sc, y0, T, p, P, rtol=1e-14, atol=1e-16)
    b = st.simulate_taylor(sc, y0, T, p, P)
    assert b.status == 0
    np.testing.assert_allclose(b.y_final, a.y_final, rtol=0, atol=1e-11)


def test_axial_integral_is_conserved(fame):
    sc, y0, p, P, w = fame
    r = st.simulate_taylor(sc, y0, 30 * 86400.0, p, P)
    assert r.status == 0
    assert r.drift["axial_rate"] <= 1e-14


def test_t_eval_agrees_with_runs_ending_there(fame):
    sc, y0, p, P, w = fame
    te = np.array([0.0, 1234.5, 86400.0 / 3, 86400.0])
    r = st.simulate_taylor(sc, y0, 86400.0, p, P, t_eval=te)
    np.testing.assert_array_equal(r.t, te)
    for j, t in enumerate(te[1:], 1):
        s = st.simulate_taylor(sc, y0, t, p, P)
        assert s.t_final == t
        np.testing.assert_allclose(r.y[:, j], s.y_final, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.y[:, -1], r.y_final, rtol=0, atol=1e-12)


def test_time_unit_changes_only_the_steps(fame):
    sc, y0, p, P, w = fame
    a = st.simulate_taylor(sc, y0, 86400.0, p, P)
    b = st.simulate_taylor(sc, y0, 86400.0, p, P, time_unit=st.FAME_SPIN_PERIOD / (2 * math.pi))
    assert a.n_steps != b.n_steps
    np.testing.assert_allclose(a.y_final, b.y_final, rtol=0, atol=1e-11)


def test_event_stops_partly_lit(fame):
    sc, y0, p, P, w = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y = y0.copy()
    y[4] = 1e-5
    a = st.simulate_scaled(sc2, y, 3600.0, p, P)
    b = st.simulate_taylor(sc2, y, 3600.0, p, P, t_eval=np.linspace(0, 3600.0, 61))
    assert a.stop_reason == "shield_partly_lit"
    assert b.status == 1 and b.stop_reason == "shield_partly_lit"
    assert "shield_partly_lit" in b.message
    assert abs(b.t_final - a.t_final) < 1e-6
    assert b.t[-1] <= b.t_final and b.y.shape[1] == len(b.t) < 61


def test_max_steps_stops(fame):
    sc, y0, p, P, w = fame
    r = st.simulate_taylor(sc, y0, 86400.0, p, P, max_steps=10)
    assert r.status == -2 and r.n_steps == 10 and r.t_final < 86400.0


@pytest.mark.parametrize("kw,match", [
    (dict(tol=0.0), "tol must be in"),
    (dict(tol=0.5), "tol must be in"),
    (dict(tol=float("nan")), "tol must be finite"),
    (dict(time_unit=0.0), "time_unit must be > 0"),
    (dict(time_unit="x"), "time_unit must be a real number"),
    (dict(mean_rates=(1.0,)), "mean_rates must be"),
    (dict(mean_rates=(0.0, float("inf"))), "W_psi"),
    (dict(max_steps=0), "max_steps must be an integer >= 1"),
    (dict(t_end=-1.0), "t_end must be > 0"),
    (dict(P=-1.0), "P must be >= 0"),
    (dict(p_hat=[0.0, 0.0, -2.0]), "p_hat"),
    (dict(y0=[0.0, 0.6, 0.0]), r"must have shape \(6,\)"),
    (dict(sc="FAME"), "sc must be"),
])
def test_validation(fame, kw, match):
    sc, y0, p, P, w = fame
    args = dict(sc=sc, y0=y0, t_end=100.0, p_hat=p, P=P)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        st.simulate_taylor(**args)


@pytest.mark.parametrize("order", sorted(GU.UNROLLED["taylor_scaled_z"]))
def test_unrolled_kernels_are_the_looped_ones(fame, order):
    rng = np.random.default_rng(order)
    t, ys, p, _ = _random_case(fame, rng, False)
    a = np.full((GT.N_ROWS, order + 1), np.nan)
    b = np.full((GT.N_ROWS, order + 1), np.nan)
    GT.taylor_scaled_z(t, ys, p, order, a)
    getattr(GU, f"taylor_scaled_z_{order}")(t, ys, p, order, b)
    np.testing.assert_allclose(b[:6], a[:6], rtol=1e-13, atol=0)


def test_static_state_reaches_t_end(fame):
    """No torque, no motion: every coefficient beyond order 0 vanishes (h = inf)."""
    sc, y0, p, P, w = fame
    r = st.simulate_taylor(sc, [0.0, 0.6, 0.0, 0.0, 0.0, 0.0], 1000.0, p, 0.0)
    assert r.status == 0 and r.t_final == 1000.0
    np.testing.assert_array_equal(r.y_final, [0.0, 0.6, 0.0, 0.0, 0.0, 0.0])
