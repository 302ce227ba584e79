"""Correctness tests for symtop_gen.propagators.dop853 (DOP853) against SciPy and exact solutions.

Generic ODEs only.  No timings are asserted.
"""
import math

import numpy as np
import pytest
from numba import njit
from scipy.integrate import solve_ivp
from scipy.integrate._ivp import dop853_coefficients as scipy_coeffs
from scipy.optimize import brentq

from symtop_gen.propagators import dop853 as I
from symtop_gen.propagators.dop853 import integrate, make_solver

RTOL, ATOL = 1e-10, 1e-12


# --------------------------------------------------------------------------
# Test right-hand sides (generic ODEs).  Each SciPy twin uses the same
# arithmetic so that only summation order differs.
# --------------------------------------------------------------------------
@njit
def osc(t, y, p, out):
    """Harmonic oscillator x'' = -w^2 x, p = [w]."""
    out[0] = y[1]
    out[1] = -p[0] * p[0] * y[0]


def osc_py(w):
    return lambda t, y: [y[1], -w * w * y[0]]


@njit
def vdp(t, y, p, out):
    """Van der Pol, p = [mu]."""
    out[0] = y[1]
    out[1] = p[0] * (1.0 - y[0] ** 2) * y[1] - y[0]


def vdp_py(mu):
    return lambda t, y: [y[1], mu * (1.0 - y[0] ** 2) * y[1] - y[0]]


@njit
def kepler(t, y, p, out):
    """Planar Kepler problem, y = [x, y, vx, vy], p = [GM]."""
    r3 = (y[0] * y[0] + y[1] * y[1]) ** 1.5
    out[0] = y[2]
    out[1] = y[3]
    out[2] = -p[0] * y[0] / r3
    out[3] = -p[0] * y[1] / r3


def kepler_py(gm):
    def f(t, y):
        r3 = (y[0] * y[0] + y[1] * y[1]) ** 1.5
        return [y[2], y[3], -gm * y[0] / r3, -gm * y[1] / r3]
    return f


@njit
def decay(t, y, p, out):
    """y' = -k y, p = [k, threshold]."""
    out[0] = -p[0] * y[0]


@njit
def decay_threshold(t, y, p, out):
    out[0] = y[0] - p[1]


@njit
def osc_events(t, y, p, out):
    out[0] = y[0] + 2.0   # never crosses (x >= -1)
    out[1] = y[0] - 0.5   # x = cos(w t) falls through 0.5 at w t = pi/3
    out[2] = y[0]         # ... and through 0 at w t = pi/2
    out[3] = -y[0] - 0.5  # starts negative: its first fall is at w t = 4 pi/3


@njit
def ramp(t, y, p, out):
    out[0] = 1.0


@njit
def ramp_event(t, y, p, out):
    out[0] = p[0] - y[0]


@njit
def blowup(t, y, p, out):
    """y' = y^2, y(0) = 1: y = 1/(1 - t), singular at t = 1."""
    out[0] = y[0] * y[0]


@njit
def nan_after(t, y, p, out):
    """y' = -y until t = p[0], NaN afterwards."""
    out[0] = -y[0] if t < p[0] else np.nan


@njit
def nan_beyond(t, y, p, out):
    """y' = p[0] while y <= 1, NaN beyond: a model used past its validity with no event."""
    out[0] = p[0] if y[0] <= 1.0 else np.nan


def scipy_dop853(fun, t_span, y0, rtol=RTOL, atol=ATOL, **kw):
    sol = solve_ivp(fun, t_span, y0, method="DOP853", rtol=rtol, atol=atol, **kw)
    assert sol.success
    return sol


def kepler_exact(t, e, gm=1.0, a=1.0):
    """Exact Kepler orbit starting at periapsis on the +x axis (t array)."""
    n = math.sqrt(gm / a ** 3)
    out = np.empty((4, len(t)))
    for k, tk in enumerate(t):
        M = n * tk
        E = brentq(lambda E: E - e * math.sin(E) - M, M - 1.0 - e, M + 1.0 + e, xtol=1e-15)
        cE, sE = math.cos(E), math.sin(E)
        b = a * math.sqrt(1 - e * e)
        Edot = n / (1 - e * cE)
        out[:, k] = [a * (cE - e), b * sE, -a * sE * Edot, b * cE * Edot]
    return out


def tol_scale(y, rtol=RTOL, atol=ATOL):
    """Componentwise tolerance scale atol + rtol*|y|."""
    return atol + rtol * np.abs(y)


def amp_scale(y, rtol=RTOL, atol=ATOL):
    """Tolerance scale of each component's amplitude (rows of a (n, k) array):
    global errors of oscillatory solutions do not vanish at zero crossings."""
    return atol + rtol * np.max(np.abs(y), axis=1, keepdims=True)


# --------------------------------------------------------------------------
# Tableau
# --------------------------------------------------------------------------
def test_coefficients_identical_to_scipy():
    n_st = scipy_coeffs.N_STAGES
    np.testing.assert_array_equal(I._A, scipy_coeffs.A)
    np.testing.assert_array_equal(I._B, scipy_coeffs.B)
    np.testing.assert_array_equal(I._C, scipy_coeffs.C)
    np.testing.assert_array_equal(I._E3, scipy_coeffs.E3)
    np.testing.assert_array_equal(I._E5, scipy_coeffs.E5)
    np.testing.assert_array_equal(I._D, scipy_coeffs.D)
    assert I._N_STAGES == n_st == 12
    assert I._ERROR_EXPONENT == -1.0 / 8.0


# --------------------------------------------------------------------------
# Agreement with SciPy and exact solutions
# --------------------------------------------------------------------------
def test_harmonic_oscillator_matches_scipy_and_exact():
    w, T = 1.3, 10.0
    te = np.linspace(0.0, T, 101)
    r = integrate(osc, [1.0, 0.0], (0.0, T), [w], t_eval=te, keep_steps=True)
    s = scipy_dop853(osc_py(w), (0.0, T), [1.0, 0.0], t_eval=te)
    s_steps = scipy_dop853(osc_py(w), (0.0, T), [1.0, 0.0])
    assert r.status == 0 and r.success and r.t_final == T
    # same steps, same rhs count (dense-output stages included)
    assert r.n_steps == len(s_steps.t) - 1
    assert r.n_rhs == s.nfev
    np.testing.assert_allclose(r.t_steps, s_steps.t, rtol=0, atol=1e-6)
    assert r.t_steps[0] == 0.0 and r.t_steps[-1] == T
    np.testing.assert_array_equal(r.y_steps[:, -1], r.y_final)
    # final state: SciPy and exact
    exact_T = np.array([math.cos(w * T), -w * math.sin(w * T)])
    amp = np.array([1.0, w])
    assert np.all(np.abs(r.y_final - s.y[:, -1]) <= 3 * tol_scale(amp))
    assert np.all(np.abs(r.y_final - exact_T) <= 5 * tol_scale(amp))
    # dense output at t_eval: SciPy's dense output and the exact solution
    exact = np.array([np.cos(w * te), -w * np.sin(w * te)])
    np.testing.assert_array_equal(r.t, te)
    assert r.y.shape == (2, te.size)
    assert np.all(np.abs(r.y - s.y) <= 3 * amp_scale(exact))
    assert np.all(np.abs(r.y - exact) <= 5 * amp_scale(exact))
    # t_eval[0] == t0 returns y0 exactly (interpolant at x = 0)
    np.testing.assert_array_equal(r.y[:, 0], [1.0, 0.0])


@pytest.mark.parametrize("rtol,atol", [(1e-6, 1e-9), (1e-10, 1e-12)])
def test_van_der_pol_matches_scipy(rtol, atol):
    mu, T = 5.0, 30.0
    y0 = [2.0, 0.0]
    te = np.linspace(0.0, T, 301)
    r = integrate(vdp, y0, (0.0, T), [mu], rtol=rtol, atol=atol, t_eval=te)
    s = scipy_dop853(vdp_py(mu), (0.0, T), y0, rtol=rtol, atol=atol, t_eval=te)
    s_steps = scipy_dop853(vdp_py(mu), (0.0, T), y0, rtol=rtol, atol=atol)
    n_scipy = len(s_steps.t) - 1
    assert r.status == 0
    assert abs(r.n_steps - n_scipy) <= max(1, 0.01 * n_scipy)
    assert abs(r.n_rhs - s.nfev) <= 0.01 * s.nfev
    sc = tol_scale(s.y[:, -1], rtol, atol)
    assert np.all(np.abs(r.y_final - s.y[:, -1]) <= 5 * sc)
    assert np.all(np.abs(r.y - s.y) <= 5 * amp_scale(s.y, rtol, atol))


def test_kepler_e05_matches_scipy_and_exact():
    e, gm = 0.5, 1.0
    y0 = [1.0 - e, 0.0, 0.0, math.sqrt(gm * (1 + e) / (1 - e))]
    T = 2 * math.pi  # period for a = 1, GM = 1
    te = np.linspace(0.0, 3 * T, 97)
    r = integrate(kepler, y0, (0.0, 3 * T), [gm], t_eval=te, keep_steps=True)
    s = scipy_dop853(kepler_py(gm), (0.0, 3 * T), y0, t_eval=te)
    s_steps = scipy_dop853(kepler_py(gm), (0.0, 3 * T), y0)
    assert r.status == 0
    n_scipy = len(s_steps.t) - 1
    assert abs(r.n_steps - n_scipy) <= max(1, 0.01 * n_scipy)
    # against SciPy: a few x the tolerance (both carry the same truncation error)
    assert np.all(np.abs(r.y_final - s.y[:, -1]) <= 5 * tol_scale(np.array(y0)))
    assert np.all(np.abs(r.y - s.y) <= 5 * amp_scale(s.y))
    # against the exact orbit: the *global* error after three revolutions grows
    # to ~1e2 x rtol (phase drift); bound it at 1e-7 and check it is not worse
    # than SciPy's own by more than a few tolerance units.
    exact = kepler_exact(te, e, gm)
    err = np.abs(r.y - exact).max()
    err_scipy = np.abs(s.y - exact).max()
    assert err < 1e-7
    assert err <= err_scipy + 5 * RTOL
    # first orbit, where the global error is still near the tolerance
    first = te <= T
    assert np.abs(r.y[:, first] - exact[:, first]).max() < 50 * RTOL
    # invariants
    x, yy, vx, vy = r.y
    energy = 0.5 * (vx ** 2 + vy ** 2) - gm / np.hypot(x, yy)
    ang = x * vy - yy * vx
    assert np.abs(energy - energy[0]).max() < 1e-8
    assert np.abs(ang - ang[0]).max() < 1e-8


def test_vector_atol_t0_nonzero_and_first_step_match_scipy():
    mu, t0, T = 5.0, 1.5, 12.0
    y0 = [1.0, -1.0]
    atol = np.array([1e-12, 1e-9])
    r = integrate(vdp, y0, (t0, T), [mu], atol=atol, first_step=1e-3, keep_steps=True)
    s = scipy_dop853(vdp_py(mu), (t0, T), y0, atol=atol, first_step=1e-3)
    assert r.n_steps == len(s.t) - 1
    assert r.n_rhs == s.nfev
    assert r.t_steps[0] == t0 and r.t_steps[1] == t0 + 1e-3 == s.t[1]
    assert np.all(np.abs(r.y_final - s.y[:, -1]) <= 5 * (atol + RTOL * np.abs(s.y[:, -1])))


def test_initial_step_matches_scipy():
    import inspect

    from scipy.integrate._ivp.common import select_initial_step
    # SciPy's private helper: t_bound and max_step came in with SciPy 1.14 (1.13 has neither)
    bounds = ((5.0, np.inf) if "t_bound" in inspect.signature(select_initial_step).parameters
              else ())
    for mu, y0 in [(5.0, [2.0, 0.0]), (0.3, [1e-3, 4.0])]:
        r = integrate(vdp, y0, (0.0, 5.0), [mu], keep_steps=True, max_steps=1)
        f = vdp_py(mu)
        y0a = np.array(y0)
        h = select_initial_step(lambda t, y: np.asarray(f(t, y)), 0.0, y0a, *bounds,
                                np.asarray(f(0.0, y0a)), 1, 7, RTOL, ATOL)
        s = scipy_dop853(f, (0.0, 5.0), y0)
        # the first step is h (not rejected) or a 0.2..1 multiple after rejections
        assert r.t_steps[1] == pytest.approx(s.t[1], rel=1e-12)
        assert r.t_steps[1] <= h * (1 + 1e-12)


def test_no_t_eval_without_keep_steps_returns_endpoints():
    r = integrate(osc, [1.0, 0.0], (0.0, 2.0), [1.0])
    assert r.t_steps is None and r.y_steps is None
    np.testing.assert_array_equal(r.t, [0.0, 2.0])
    np.testing.assert_array_equal(r.y[:, 0], [1.0, 0.0])
    np.testing.assert_array_equal(r.y[:, 1], r.y_final)


def test_dense_output_accuracy_many_points():
    w = 2.0
    te = np.sort(np.random.default_rng(1).uniform(0.0, 20.0, 2000))
    r = integrate(osc, [0.0, w], (0.0, 20.0), [w], t_eval=te)
    exact = np.array([np.sin(w * te), w * np.cos(w * te)])
    assert r.y.shape == (2, 2000)
    assert np.abs(r.y - exact).max() < 20 * RTOL * w


def test_make_solver_is_cached():
    assert make_solver(osc) is make_solver(osc)
    assert make_solver(decay, decay_threshold, 1) is make_solver(decay, decay_threshold, 1)
    assert make_solver(decay, decay_threshold, 1) is not make_solver(decay)


def test_unrolled_kernel_matches_looped_one():
    """make_solver(n_state=n) unrolls the step kernel over the state: same steps and results as
    the looped kernel (the same operations in the same order), and other sizes are refused."""
    y0 = np.array([1.0, 0.5, -0.3, 0.8])
    p = np.array([1.0])
    te = np.linspace(0.0, 6.0, 7)
    outs = []
    for n_state in (None, 4):
        core = make_solver(kepler, n_state=n_state)
        y_eval = np.empty((4, te.size))
        y_final = np.empty(4)
        r = core(y0, 0.0, 6.0, p, te, 1e-11, np.full(4, 1e-13), np.int64(10 ** 6), 0.0, False,
                 y_eval, y_final)
        assert r[0] == 0
        outs.append((r[3], r[4], y_eval.copy(), y_final.copy()))
    (s0, f0, e0, y0f), (s1, f1, e1, y1f) = outs
    assert abs(s0 - s1) <= 1 and abs(f0 - f1) <= 16
    assert np.allclose(e0, e1, rtol=1e-9, atol=1e-12) and np.allclose(y0f, y1f, rtol=1e-9)
    core = make_solver(kepler, n_state=4)
    with pytest.raises(ValueError, match="wrong size"):
        core(np.zeros(2), 0.0, 1.0, p, np.empty(0), 1e-8, np.full(2, 1e-10), np.int64(10),
             0.0, False, np.empty((2, 0)), np.empty(2))
    with pytest.raises(ValueError, match="n_state must be None or an integer"):
        make_solver(kepler, n_state=0)


# --------------------------------------------------------------------------
# Events
# --------------------------------------------------------------------------
def test_event_threshold_located_to_1e10():
    k, thr = 0.7, 0.25
    te = np.linspace(0.0, 10.0, 11)
    r = integrate(decay, [1.0], (0.0, 10.0), [k, thr], t_eval=te,
                  events=decay_threshold, n_events=1, event_names=["threshold"])
    t_exact = math.log(1.0 / thr) / k
    assert r.status == 1 and r.success
    assert r.event_index == 0 and r.event_name == "threshold"
    assert abs(r.t_event - t_exact) < 1e-10
    assert r.t_final == r.t_event
    assert abs(r.y_final[0] - thr) < 1e-10
    assert "event 'threshold' at t=" in r.message
    # only t_eval points before the event are reported
    np.testing.assert_array_equal(r.t, te[te <= r.t_event])
    np.testing.assert_allclose(r.y[0], np.exp(-k * r.t), rtol=1e-9)


def test_event_index_and_earliest_root():
    w = 1.0
    # rtol=1e-12 so that the solution itself is accurate enough for a 1e-10
    # check on the event time (|dt| ~ |dx| / |x'|).
    r = integrate(osc, [1.0, 0.0], (0.0, 10.0), [w], rtol=1e-12, atol=1e-14,
                  events=osc_events, n_events=4,
                  event_names=["never", "half", "zero", "neg"], keep_steps=True)
    assert r.status == 1 and r.event_index == 1 and r.event_name == "half"
    assert abs(r.t_event - math.pi / 3) < 1e-10
    assert r.t_steps[-1] == r.t_event
    np.testing.assert_array_equal(r.y_steps[:, -1], r.y_final)
    # loose tolerance: big steps, so several events can fall in one step;
    # the earliest must win.
    r2 = integrate(osc, [1.0, 0.0], (0.0, 10.0), [w], rtol=1e-3, atol=1e-3,
                   events=osc_events, n_events=4, keep_steps=True)
    assert r2.event_index == 1
    assert abs(r2.t_event - math.pi / 3) < 1e-2
    # the located time is a root of the interpolated event function
    assert abs(r2.y_final[0] - 0.5) < 1e-12


def test_event_that_starts_nonpositive_does_not_fire_at_start():
    # start at x = -1: "half" (x - 0.5) and "zero" (x) start <= 0; "neg" (-x - 0.5) > 0
    # falls first when x rises through -0.5 at w t = pi/3.
    r = integrate(osc, [-1.0, 0.0], (0.0, 10.0), [1.0], rtol=1e-12, atol=1e-14,
                  events=osc_events, n_events=4)
    assert r.event_index == 3
    assert abs(r.t_event - math.pi / 3) < 1e-10


def test_event_precision_at_large_t():
    # y = t - 1000 is reproduced exactly by the interpolant; the event must be
    # located to |dt| <= 1e-12 * max(1, |t|).
    t0, tc = 1000.0, 1005.5
    r = integrate(ramp, [0.0], (t0, 1010.0), [tc - t0], events=ramp_event, n_events=1)
    assert r.status == 1
    assert abs(r.t_event - tc) <= 1e-12 * tc + 4 * np.spacing(tc)


def test_no_event_reaches_end():
    r = integrate(decay, [1.0], (0.0, 1.0), [0.7, 0.01], events=decay_threshold, n_events=1)
    assert r.status == 0 and r.event_name is None and r.event_index == -1
    assert math.isnan(r.t_event)
    assert abs(r.y_final[0] - math.exp(-0.7)) < 1e-11


# --------------------------------------------------------------------------
# Failure statuses
# --------------------------------------------------------------------------
def test_max_steps_status():
    r = integrate(vdp, [2.0, 0.0], (0.0, 30.0), [5.0], max_steps=5, t_eval=[0.0, 29.0])
    assert r.status == -2 and not r.success
    assert r.n_steps == 5
    assert 0.0 < r.t_final < 30.0
    assert "max_steps=5" in r.message
    np.testing.assert_array_equal(r.t, [0.0])  # second point not reached


def test_step_too_small_status_at_singularity():
    r = integrate(blowup, [1.0], (0.0, 2.0), None)
    s = solve_ivp(lambda t, y: y * y, (0.0, 2.0), [1.0], method="DOP853", rtol=RTOL, atol=ATOL)
    assert r.status == -1 and not r.success and s.status == -1
    assert abs(r.t_final - 1.0) < 1e-9
    assert abs(r.n_steps - (len(s.t) - 1)) <= 1
    assert "step size" in r.message


def test_non_finite_status():
    r = integrate(nan_after, [1.0], (0.0, 2.0), [1.0])
    assert r.status == -3 and not r.success
    assert r.t_final < 1.0 and abs(r.t_final - 1.0) < 1e-9
    assert np.all(np.isfinite(r.y_final))
    assert "non-finite" in r.message
    # derivative already non-finite at t0
    r0 = integrate(nan_after, [1.0], (0.0, 2.0), [-1.0])
    assert r0.status == -3 and r0.n_steps == 0 and r0.t_final == 0.0


def test_non_finite_ahead_of_the_state_stops_the_run():
    """The right-hand side is NaN just beyond y = 1 (a state, not a time, limit): near it the
    accepted steps shrink until y no longer moves in floating point while t creeps on, and the
    run would take ~1e12 steps.  It stops with NON_FINITE after MAX_NONFINITE_TRIALS
    rejected trials instead (measured: 1381 steps), where y reaches 1."""
    r = integrate(nan_beyond, [1.0 - 1e-9], (0.0, 1.0), [2e-4])
    assert r.status == -3 and "non-finite" in r.message
    assert r.n_rejected > I.MAX_NONFINITE_TRIALS and r.n_steps < 100_000
    assert abs(r.t_final - 5e-6) < 1e-9 and r.y_final[0] <= 1.0    # measured 3.8e-10 past it


# --------------------------------------------------------------------------
# Input validation
# --------------------------------------------------------------------------
def _call(**kw):
    args = dict(rhs=osc, y0=[1.0, 0.0], t_span=(0.0, 1.0), params=[1.0])
    args.update(kw)
    return integrate(**args)


@pytest.mark.parametrize("kw,match", [
    (dict(rtol=0.0), r"rtol must be in the open interval \(0, 1\)"),
    (dict(rtol=1.0), r"rtol must be in the open interval \(0, 1\)"),
    (dict(rtol=-1e-6), r"rtol"),
    (dict(atol=0.0), r"atol must be finite and > 0"),
    (dict(atol=-1.0), r"atol must be finite and > 0"),
    (dict(atol=[1e-9, 1e-9, 1e-9]), r"atol must be a scalar or have shape \(2,\)"),
    (dict(y0=[1.0, np.nan]), r"y0 must contain only finite values"),
    (dict(y0=[[1.0, 0.0]]), r"y0 must be a 1-D array"),
    (dict(y0=[]), r"y0 must have at least one component"),
    (dict(t_span=(1.0, 0.0)), r"t_span must be increasing.*backward integration is not supported"),
    (dict(t_span=(0.0, 0.0)), r"t_span must be increasing"),
    (dict(t_span=(0.0, np.inf)), r"t_span must be finite"),
    (dict(t_span=(0.0,)), r"t_span must be a pair"),
    (dict(t_eval=[0.5, 0.2]), r"t_eval must be sorted"),
    (dict(t_eval=[0.5, 0.5]), r"t_eval must be sorted"),
    (dict(t_eval=[0.5, 2.0]), r"t_eval values must lie within t_span"),
    (dict(t_eval=[-0.1]), r"t_eval values must lie within t_span"),
    (dict(params=[np.inf]), r"params must contain only finite values"),
    (dict(params=[[1.0]]), r"params must be a 1-D array"),
    (dict(params="abc"), r"params must be a 1-D array of real numbers"),
    (dict(max_steps=0), r"max_steps must be an integer >= 1"),
    (dict(first_step=0.0), r"first_step must be in \(0, t_end - t0\]"),
    (dict(first_step=2.0), r"first_step must be in \(0, t_end - t0\]"),
    (dict(events=decay_threshold), r"n_events must be >= 1"),
    (dict(n_events=2), r"n_events must be 0 when events is None"),
    (dict(events=osc_events, n_events=4, event_names=["a"]), r"event_names must have n_events=4"),
])
def test_validation_messages(kw, match):
    with pytest.raises(ValueError, match=match):
        _call(**kw)


def test_rhs_must_be_jitted():
    with pytest.raises(TypeError, match="rhs must be a numba.njit-compiled function"):
        _call(rhs=lambda t, y, p, out: None)
    with pytest.raises(TypeError, match="events must be a numba.njit-compiled function"):
        _call(events=lambda t, y, p, out: None, n_events=1)


def test_params_none_means_empty():
    r = integrate(blowup, [0.5], (0.0, 1.0), None)
    assert r.status == 0
    assert abs(r.y_final[0] - 1.0) < 1e-10  # y = 1/(2 - t)
