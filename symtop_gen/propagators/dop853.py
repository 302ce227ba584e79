"""Generic compiled adaptive ODE integrator: Dormand–Prince 8(5,3) (DOP853).

This module is physics-free.  It integrates ``dy/dt = f(t, y; p)`` for a
numba-jitted right-hand side with the explicit Runge–Kutta method of order 8
of Dormand & Prince with the 5th- and 3rd-order embedded error estimators
("8(5,3)") and the 7th-order continuous extension (dense output), exactly as
in Hairer's Fortran code DOP853 and SciPy's ``solve_ivp(method="DOP853")``.

Method (all of it compiled with ``numba.njit``; there is no Python per step)
--------------------------------------------------------------------------
* Tableau: the 12-stage DOP853 tableau ``A, B, C``; after an accepted step the
  first-same-as-last evaluation ``f(t+h, y_new)`` is stage 13, and three extra
  stages (14-16) are evaluated *only* when the dense output of that step is
  needed (a ``t_eval`` point or an event lies in the step).  The coefficient
  values are copied verbatim from SciPy's ``dop853_coefficients.py`` (itself
  from Hairer's ``dop853.f``); a test checks they are identical.
* Error norm (SciPy / Hairer): with ``sc_i = atol_i + rtol*max(|y_i|,
  |y_new_i|)``, ``e5 = (K^T E5)/sc`` and ``e3 = (K^T E3)/sc``,
  ``err = |h| * ||e5||^2 / sqrt(n * (||e5||^2 + 0.01*||e3||^2))``, an RMS
  measure of the estimated local error relative to the tolerance.  The step is
  accepted when ``err < 1``.
* Step-size controller (SciPy's ``RungeKutta._step_impl``): new
  ``|h| *= min(10, 0.9 * err**(-1/8))`` after an accepted step (``10`` when
  ``err == 0``; not larger than 1 right after a rejection) and
  ``|h| *= max(0.2, 0.9 * err**(-1/8))`` after a rejection.  A step may not
  be smaller than ``10*ulp(t)``; the last step is clipped to hit ``t_end``.
  A trial step whose state or error estimate is not finite is rejected and the
  step shrunk by the minimum factor 0.2 (which is what SciPy ends up doing
  implicitly, since ``max(0.2, nan) == 0.2``).  After ``MAX_NONFINITE_TRIALS``
  such rejections in one run the run stops with ``NON_FINITE``: a right-hand side
  that is NaN just ahead of the state (a model used beyond its validity with no
  event to stop it) is otherwise approached by ever smaller accepted steps whose
  end the floating-point state cannot move past -- a run that never ends.
* Initial step: SciPy's ``select_initial_step`` (Hairer, Nørsett & Wanner,
  Sec. II.4) with error-estimator order 7, unless ``first_step`` is given.
* Dense output: SciPy's ``Dop853DenseOutput`` (7th-order polynomial in
  nested form).
* Events: ``events(t, y, p, out)`` writes ``n_events`` values; event ``k``
  fires when ``g_k`` goes from ``> 0`` at the start of an accepted step to
  ``<= 0`` at its end.  The crossing is located on the dense output with
  Brent's method (SciPy's ``brentq`` algorithm) to
  ``|dt| <= 1e-12*max(1, |t|)``.  Events are terminal: the run stops at the
  earliest crossing and reports which event fired.  (A function that changes
  sign twice within one step is not seen, as in every step-end detector.)

With the same problem and options, the integrator therefore takes the same
steps as ``scipy.integrate.solve_ivp(method="DOP853")`` up to floating-point
round-off (SciPy sums with BLAS ``dot``; here each stage's sum is a balanced tree over its
nonzero tableau entries, written into the compiled step kernel as literals).
The error estimate is dominated by cancellation, so its round-off is far above
``eps`` and step sizes typically agree to ~1e-6 relative; an accept/reject
decision very close to ``err == 1`` can occasionally flip, after which the
step sequences differ by a step or so.
Differences from SciPy: scalar ``rtol`` only (``atol`` may be a vector);
``rtol`` is not silently raised to ``100*eps``; no ``max_step``; forward
integration only (``t_end > t0``).

References
----------
E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary Differential Equations
I: Nonstiff Problems*, 2nd ed., Springer 1993: Sec. II.4 (error norm, step
size control, initial step), II.5 (DOP853), II.6 (dense output); Hairer's
Fortran code ``dop853.f``.
SciPy, ``scipy/integrate/_ivp/rk.py`` (``DOP853``, ``RungeKutta``),
``common.py`` (``select_initial_step``) and ``dop853_coefficients.py``.
R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 4
(root finder, as in SciPy's ``brentq``).

Public API
----------
``make_solver(rhs, events=None, n_events=0, n_state=None)`` -> compiled core
(cached per ``(rhs, events, n_events, n_state)``, in the process and on disk;
``n_state`` selects the step kernel unrolled over a fixed state size);
``integrate(...)`` -> :class:`IntegrationResult`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
from numba import njit
from numba.core.dispatcher import Dispatcher

# The DOP853 coefficients (SciPy's dop853_coefficients.py) have their own module: the
# derivation of the step kernels (derive/dop853_kernels.py) reads them too.
from symtop_gen.propagators.dop853_tableau import (  # noqa: F401  (_B, _E3, ... re-exported)
    _A, _B, _C, _D, _E3, _E5, _INTERPOLATOR_POWER, _N_STAGES, _N_STAGES_EXTENDED)

__all__ = [
    "IntegrationResult",
    "STATUS_MESSAGES",
    "make_solver",
    "integrate",
    "SUCCESS",
    "EVENT",
    "STEP_TOO_SMALL",
    "MAX_STEPS",
    "NON_FINITE",
]

# Status codes returned by the compiled core.
SUCCESS = 0          # reached t_end
EVENT = 1            # a terminal event fired
STEP_TOO_SMALL = -1  # step size fell below 10*ulp(t)
MAX_STEPS = -2       # max_steps accepted steps taken before t_end
NON_FINITE = -3      # rhs kept producing NaN/inf; step could not be reduced

STATUS_MESSAGES = {
    SUCCESS: "reached t_end",
    EVENT: "terminated by an event",
    STEP_TOO_SMALL: "step size too small",
    MAX_STEPS: "max_steps exceeded",
    NON_FINITE: "non-finite state",
}

#: non-finite trial steps allowed in one run before it stops with NON_FINITE (module docstring)
MAX_NONFINITE_TRIALS = 1000

# Step-size controller constants (SciPy rk.py).
_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0
_ERROR_ESTIMATOR_ORDER = 7
_ERROR_EXPONENT = -1.0 / (_ERROR_ESTIMATOR_ORDER + 1)
assert _ERROR_EXPONENT == -0.125   # _err_power computes err ** _ERROR_EXPONENT with square roots

# Event location: Brent's method to |dt| <= _EVENT_XTOL * max(1, |t|).
_EVENT_XTOL = 1e-12
_EVENT_MAXITER = 200


# ---------------------------------------------------------------------------
# Physics-free compiled kernels (cached to disk: they do not call user code).
# ---------------------------------------------------------------------------
@njit(cache=True)
def _all_finite(x):
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return False
    return True


@njit(cache=True)
def _dense_eval(F, y_old, t_old, h, t, out):
    """Evaluate the step's interpolant at ``t`` (SciPy's ``Dop853DenseOutput``)."""
    x = (t - t_old) / h
    n = y_old.shape[0]
    for i in range(n):
        acc = 0.0
        for m in range(_INTERPOLATOR_POWER):
            acc += F[_INTERPOLATOR_POWER - 1 - m, i]
            if m % 2 == 0:
                acc *= x
            else:
                acc *= 1.0 - x
        out[i] = acc + y_old[i]


@njit(cache=True)
def _err_power(err):
    """``err ** (-1/8)`` (the controller's exponent -1/(7+1)) as three square roots: within an
    ulp or two of ``pow``, at a fraction of its cost."""
    return 1.0 / math.sqrt(math.sqrt(math.sqrt(err)))


@njit(cache=True)
def _rms_scaled(v, w, y, rtol, atol):
    """``norm((v - w) / (atol + |y| rtol))`` with SciPy's RMS ``norm``."""
    n = y.shape[0]
    ss = 0.0
    for i in range(n):
        q = (v[i] - w[i]) / (atol[i] + abs(y[i]) * rtol)
        ss += q * q
    return math.sqrt(ss) / math.sqrt(n)


@njit(cache=True)
def _append_step(ts, ys, n_kept, t, y):
    """Append ``(t, y)`` to growable step storage; returns the (new) arrays."""
    if n_kept == ts.shape[0]:
        cap = max(2 * ts.shape[0], 64)
        ts2 = np.empty(cap)
        ys2 = np.empty((cap, y.shape[0]))
        ts2[:n_kept] = ts[:n_kept]
        ys2[:n_kept, :] = ys[:n_kept, :]
        ts = ts2
        ys = ys2
    ts[n_kept] = t
    ys[n_kept, :] = y
    return ts, ys, n_kept + 1


@njit(cache=True)
def _no_events(t, y, p, out):  # pragma: no cover - placeholder, never called
    pass


# ---------------------------------------------------------------------------
# The compiled solver.  The step kernels (generated/dop853_kernels.py, written by `make derive`
# from derive/dop853_kernels.py: the tableau as literals) and the core below are specialised
# per (rhs, events, n_events, n_state) by symtop_gen.propagators.specialise into a module that
# numba caches on disk.  The core reads its configuration as module globals: rhs, events,
# step_stages, dense_stages, has_events (n_events > 0), n_events, n_ev = max(n_events, 1) (the
# size of the event buffers) and n_fixed (the fixed state size, -1 for any).
# ---------------------------------------------------------------------------
_SOLVER_CACHE: dict = {}

_CORE_PROLOGUE = """\
from symtop_gen.propagators.dop853 import (
    EVENT, MAX_NONFINITE_TRIALS, MAX_STEPS, NON_FINITE, STEP_TOO_SMALL, SUCCESS, _ERROR_ESTIMATOR_ORDER, _EVENT_MAXITER,
    _EVENT_XTOL, _INTERPOLATOR_POWER, _MAX_FACTOR, _MIN_FACTOR, _N_STAGES, _N_STAGES_EXTENDED,
    _SAFETY, _all_finite, _append_step, _dense_eval, _err_power, _rms_scaled)
"""

_CORE_TEMPLATE = '''\
@numba.njit(cache=True)
def locate_event(k, ta, tb, fa, fb, t_old, h, y_old, F, p, ybuf, gbuf):
    """Root of event ``k`` on the dense output in ``[ta, tb]``.

    Brent's method in the form of SciPy's ``brentq`` (``zeros.c``) with
    ``xtol = 1e-12*max(1, |t|)`` and ``rtol = 0``: on return the root of
    the interpolated event function is within ``xtol`` of the result.
    Requires ``fa > 0 >= fb``.
    """
    if fb == 0.0:
        return tb
    if ta <= 0.0 <= tb:
        xtol = _EVENT_XTOL
    else:
        xtol = _EVENT_XTOL * max(1.0, min(abs(ta), abs(tb)))
    xpre = ta
    xcur = tb
    fpre = fa
    fcur = fb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    for _ in range(_EVENT_MAXITER):
        if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = 0.5 * xtol
        sbis = 0.5 * (xblk - xcur)
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = (-fcur * (fblk * dblk - fpre * dpre)
                        / (dblk * dpre * (fblk - fpre)))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        _dense_eval(F, y_old, t_old, h, xcur, ybuf)
        events(xcur, ybuf, p, gbuf)
        fcur = gbuf[k]
    return xcur

@numba.njit(cache=True)
def core(y0, t0, t_end, p, t_eval, rtol, atol, max_steps, first_step,
         keep_steps, y_eval, y_final):
    """Integrate from ``t0`` to ``t_end`` (> t0) with DOP853.

    Arguments: ``y0`` float64[n]; ``p`` float64[m]; ``t_eval`` sorted
    float64[k] in ``[t0, t_end]``; ``rtol`` float; ``atol`` float64[n];
    ``max_steps`` int (accepted steps); ``first_step`` float (``<= 0``:
    SciPy's automatic choice); ``keep_steps`` bool; outputs
    ``y_eval`` float64[n, k] (columns ``< n_filled`` are written) and
    ``y_final`` float64[n].

    Returns ``(status, t_final, n_filled, n_steps, n_rhs, n_rejected,
    event_index, t_event, t_steps, y_steps)``; ``t_steps``/``y_steps``
    (shape ``(s,)``/``(s, n)``, including ``t0`` and the final point) are
    empty unless ``keep_steps``.
    """
    n = y0.shape[0]
    if n_fixed >= 0 and n != n_fixed:
        raise ValueError("y0 has the wrong size for this solver (built for a fixed state size)")
    n_eval = t_eval.shape[0]
    k0 = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    k5 = np.empty(n)
    k6 = np.empty(n)
    k7 = np.empty(n)
    k8 = np.empty(n)
    k9 = np.empty(n)
    k10 = np.empty(n)
    k11 = np.empty(n)
    k12 = np.empty(n)
    k13 = np.empty(n)
    k14 = np.empty(n)
    k15 = np.empty(n)
    F = np.empty((_INTERPOLATOR_POWER, n))
    y = y0.copy()
    y_new = np.empty(n)
    ytmp = np.empty(n)
    zeros = np.zeros(n)
    g_old = np.empty(n_ev)
    g_new = np.empty(n_ev)
    gbuf = np.empty(n_ev)
    ts = np.empty(0)
    ys = np.empty((0, n))
    n_kept = 0
    if keep_steps:
        ts, ys, n_kept = _append_step(ts, ys, n_kept, t0, y0)

    n_steps = 0
    n_rhs = 0
    n_rejected = 0
    n_nonfinite = 0
    j_eval = 0
    event_index = -1
    t_event = np.nan
    status = SUCCESS
    t = t0
    h_abs = 0.0

    rhs(t, y, p, k0)          # f(t, y): stage 0 of the next step (first same as last)
    n_rhs += 1
    if not _all_finite(k0):
        status = NON_FINITE
    elif first_step > 0.0:
        h_abs = first_step
    else:
        # SciPy's select_initial_step (direction +1, order 7).
        interval = abs(t_end - t0)
        d0 = _rms_scaled(y, zeros, y, rtol, atol)
        d1 = _rms_scaled(k0, zeros, y, rtol, atol)
        if d0 < 1e-5 or d1 < 1e-5:
            h0 = 1e-6
        else:
            h0 = 0.01 * d0 / d1
        h0 = min(h0, interval)
        for i in range(n):
            ytmp[i] = y[i] + h0 * k0[i]
        rhs(t + h0, ytmp, p, k1)
        n_rhs += 1
        d2 = _rms_scaled(k1, k0, y, rtol, atol) / h0
        if d1 <= 1e-15 and d2 <= 1e-15:
            h1 = max(1e-6, h0 * 1e-3)
        else:
            h1 = (0.01 / max(d1, d2)) ** (1.0 / (_ERROR_ESTIMATOR_ORDER + 1))
        h_abs = min(100.0 * h0, h1, interval)
        if not math.isfinite(h_abs):
            status = NON_FINITE

    if has_events:
        events(t, y, p, g_old)

    while status == SUCCESS and t < t_end:
        if n_steps >= max_steps:
            status = MAX_STEPS
            break
        min_step = 10.0 * abs(math.nextafter(t, math.inf) - t)
        if h_abs < min_step:
            h_abs = min_step
        rejected = False
        nonfinite = False
        accepted = False
        h = 0.0
        t_new = t
        while h_abs >= min_step:
            h = h_abs
            t_new = t + h
            if t_new > t_end:
                t_new = t_end
            h = t_new - t
            h_abs = abs(h)

            err = step_stages(t, h, y, p, rtol, atol, k0, k1, k2, k3, k4, k5, k6, k7,
                              k8, k9, k10, k11, k12, k13, k14, k15, ytmp, y_new)
            n_rhs += _N_STAGES

            if not (math.isfinite(err) and _all_finite(y_new)
                    and _all_finite(k12)):
                nonfinite = True
                rejected = True
                n_rejected += 1
                n_nonfinite += 1
                if n_nonfinite > MAX_NONFINITE_TRIALS:
                    break
                h_abs *= _MIN_FACTOR
                continue
            nonfinite = False
            if err < 1.0:
                if err == 0.0:
                    factor = _MAX_FACTOR
                else:
                    factor = min(_MAX_FACTOR, _SAFETY * _err_power(err))
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                accepted = True
                break
            h_abs *= max(_MIN_FACTOR, _SAFETY * _err_power(err))
            rejected = True
            n_rejected += 1

        if not accepted:
            status = NON_FINITE if nonfinite else STEP_TOO_SMALL
            break
        n_steps += 1

        # --- events, dense output, t_eval -------------------------------
        have_dense = False
        t_stop = t_new
        fired = -1
        if has_events:
            events(t_new, y_new, p, g_new)
            for k in range(n_events):
                if g_old[k] > 0.0 and g_new[k] <= 0.0:
                    if not have_dense:
                        dense_stages(t, h, y, y_new, p, k0, k1, k2, k3, k4, k5, k6, k7,
                                     k8, k9, k10, k11, k12, k13, k14, k15, ytmp, F)
                        n_rhs += _N_STAGES_EXTENDED - _N_STAGES - 1
                        have_dense = True
                    tr = locate_event(k, t, t_new, g_old[k], g_new[k],
                                      t, h, y, F, p, ytmp, gbuf)
                    if fired < 0 or tr < t_stop:
                        fired = k
                        t_stop = tr

        while j_eval < n_eval and t_eval[j_eval] <= t_stop:
            if not have_dense:
                dense_stages(t, h, y, y_new, p, k0, k1, k2, k3, k4, k5, k6, k7,
                             k8, k9, k10, k11, k12, k13, k14, k15, ytmp, F)
                n_rhs += _N_STAGES_EXTENDED - _N_STAGES - 1
                have_dense = True
            _dense_eval(F, y, t, h, t_eval[j_eval], ytmp)
            for i in range(n):
                y_eval[i, j_eval] = ytmp[i]
            j_eval += 1

        if fired >= 0:
            _dense_eval(F, y, t, h, t_stop, ytmp)
            y[:] = ytmp
            t = t_stop
            event_index = fired
            t_event = t_stop
            status = EVENT
            if keep_steps:
                ts, ys, n_kept = _append_step(ts, ys, n_kept, t, y)
            break

        tmp = y
        y = y_new
        y_new = tmp
        tmp = k0              # f(t_new, y_new) is the next step's stage 0
        k0 = k12
        k12 = tmp
        t = t_new
        if has_events:
            tmp = g_old
            g_old = g_new
            g_new = tmp
        if keep_steps:
            ts, ys, n_kept = _append_step(ts, ys, n_kept, t, y)

    y_final[:] = y
    return (status, t, j_eval, n_steps, n_rhs, n_rejected, event_index,
            t_event, ts[:n_kept].copy(), ys[:n_kept].copy())
'''


def _kernel_text(n_state):
    """The step and dense-output kernels for this state size, as generated/dop853_kernels.py
    has them: the step kernel unrolled where one is generated for ``n_state``, else its loop
    form (which a fixed-size core still checks the size for); ``step_stages`` names the one
    chosen."""
    from symtop_gen.propagators.specialise import generated_kernels
    kernels = generated_kernels()
    name = "step_stages" if n_state is None else "step_stages_%d" % n_state
    if name not in kernels:
        name = "step_stages"
    text = kernels[name] + "\n\n" + kernels["dense_stages"]
    if name != "step_stages":
        text += "\n\nstep_stages = %s\n" % name
    return text


def _build_core(rhs, events, n_events, n_state):
    """The DOP853 core for ``rhs``/``events`` (see ``core`` in ``_CORE_TEMPLATE`` for its
    signature), from symtop_gen.propagators.specialise: cached on disk when both functions can
    be imported by module and name, else compiled in memory."""
    from symtop_gen.propagators.specialise import specialise
    consts = {"has_events": n_events > 0, "n_events": n_events, "n_ev": max(n_events, 1),
              "n_fixed": -1 if n_state is None else n_state}
    ns = specialise("dop853", _CORE_PROLOGUE, {"rhs": rhs, "events": events}, consts,
                    _kernel_text(n_state) + "\n\n" + _CORE_TEMPLATE)
    if hasattr(ns, "__file__"):
        _load_kernels(ns)
    return ns.core


def _load_kernels(ns):
    """Load (or compile) the two step kernels for the argument types the core passes them,
    before the core itself.  The core calls them by symbol; in the process that compiles the
    core those symbols resolve to these separately compiled kernels, and a core loaded from
    numba's cache into a fresh process would otherwise use its own copies of them, whose machine
    code can differ (fused multiply-adds formed differently: a last-bit difference in some
    dense-output points).  Loading them first makes a cached core compute exactly what a freshly
    compiled one does (~5 ms from the cache)."""
    from numba import float64
    a1, a2 = float64[::1], float64[:, ::1]
    stages = (a1,) * _N_STAGES_EXTENDED
    ns.step_stages.compile((float64, float64, a1, a1, float64, a1) + stages + (a1, a1))
    ns.dense_stages.compile((float64, float64, a1, a1, a1) + stages + (a1, a2))


def make_solver(rhs, events=None, n_events=0, n_state=None):
    """Return the compiled DOP853 core for ``rhs`` (and optional ``events``).

    ``rhs(t, y, p, out)`` and ``events(t, y, p, out)`` must be
    ``numba.njit`` functions; ``events`` writes ``n_events`` values.
    ``n_state``: the state size, if fixed (the step kernel is then the one
    generated unrolled over it, for the sizes in generated/dop853_kernels.py's
    ``UNROLLED_SIZES``, else the loop form; the core refuses any other size);
    ``None``: any size.  The result is cached per ``(rhs, events, n_events,
    n_state)`` in the process, and on disk (symtop_gen.propagators.specialise)
    when ``rhs`` and ``events`` can be imported by module and name, so neither
    repeated calls nor new processes recompile.  The returned function is itself
    ``njit``-compiled (lazily, on first call) and can be called from other
    compiled code, e.g. inside ``numba.prange``; see the ``core`` docstring
    (``_CORE_TEMPLATE``) for its signature.
    """
    _check_jitted("rhs", rhs)
    n_events = _check_n_events(events, n_events)
    if n_state is not None:
        if isinstance(n_state, bool) or not isinstance(n_state, (int, np.integer)) \
                or not 1 <= n_state <= 64:
            raise ValueError(f"n_state must be None or an integer in [1, 64]; got {n_state!r}")
        n_state = int(n_state)
    key = (rhs, events, n_events, n_state)
    solver = _SOLVER_CACHE.get(key)
    if solver is None:
        solver = _build_core(rhs, _no_events if events is None else events, n_events, n_state)
        _SOLVER_CACHE[key] = solver
    return solver


# ---------------------------------------------------------------------------
# Input validation (shared with ensemble.py).
# ---------------------------------------------------------------------------
def _check_jitted(name, fn):
    if not isinstance(fn, Dispatcher):
        raise TypeError(
            f"{name} must be a numba.njit-compiled function with signature "
            f"{name}(t, y, p, out); got {type(fn).__name__}")


def _check_n_events(events, n_events):
    if isinstance(n_events, bool) or not isinstance(n_events, (int, np.integer)):
        raise ValueError(f"n_events must be an integer >= 0; got {n_events!r}")
    n_events = int(n_events)
    if events is None:
        if n_events != 0:
            raise ValueError(
                f"n_events must be 0 when events is None; got n_events={n_events}")
    else:
        _check_jitted("events", events)
        if n_events < 1:
            raise ValueError(
                f"n_events must be >= 1 when an events function is given; "
                f"got n_events={n_events}")
    return n_events


def _event_names(event_names, n_events):
    if event_names is None:
        return tuple(f"event_{k}" for k in range(n_events))
    names = tuple(str(s) for s in event_names)
    if len(names) != n_events:
        raise ValueError(
            f"event_names must have n_events={n_events} entries; got {len(names)}")
    return names


def _float_array(name, value, ndim):
    try:
        arr = np.array(value, dtype=np.float64, order="C")
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a {ndim}-D array of real numbers") from None
    if arr.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-D array; got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must contain only finite values (no NaN/inf)")
    return arr


def _check_y0(y0):
    y0 = _float_array("y0", y0, 1)
    if y0.size == 0:
        raise ValueError("y0 must have at least one component")
    return y0


def _check_tolerances(rtol, atol, n):
    try:
        rtol_f = float(rtol)
    except (TypeError, ValueError):
        raise ValueError(f"rtol must be a real number in (0, 1); got {rtol!r}") from None
    if not (0.0 < rtol_f < 1.0):
        raise ValueError(f"rtol must be in the open interval (0, 1); got {rtol!r}")
    atol_a = np.array(atol, dtype=np.float64)
    if atol_a.ndim == 0:
        atol_a = np.full(n, float(atol_a))
    elif atol_a.shape != (n,):
        raise ValueError(
            f"atol must be a scalar or have shape ({n},) like y0; got shape {atol_a.shape}")
    if not np.all(np.isfinite(atol_a) & (atol_a > 0.0)):
        raise ValueError(f"atol must be finite and > 0 (every component); got {atol!r}")
    return rtol_f, np.ascontiguousarray(atol_a)


def _check_t_span(t_span):
    try:
        t0, t_end = (float(v) for v in t_span)
    except (TypeError, ValueError):
        raise ValueError(
            f"t_span must be a pair (t0, t_end) of finite reals; got {t_span!r}") from None
    if not (math.isfinite(t0) and math.isfinite(t_end)):
        raise ValueError(f"t_span must be finite; got {t_span!r}")
    if not t_end > t0:
        raise ValueError(
            f"t_span must be increasing (t_end > t0; backward integration is not "
            f"supported); got t0={t0!r}, t_end={t_end!r}")
    return t0, t_end


def _check_t_eval(t_eval, t0, t_end):
    if t_eval is None:
        return np.empty(0)
    t_eval = _float_array("t_eval", t_eval, 1)
    if t_eval.size and (t_eval[0] < t0 or t_eval[-1] > t_end
                        or np.any(t_eval < t0) or np.any(t_eval > t_end)):
        raise ValueError(
            f"t_eval values must lie within t_span [{t0!r}, {t_end!r}]; got range "
            f"[{t_eval.min()!r}, {t_eval.max()!r}]")
    if np.any(np.diff(t_eval) <= 0.0):
        raise ValueError("t_eval must be sorted in strictly increasing order")
    return t_eval


def _check_params(params, ndim=1):
    if params is None:
        return np.empty(0) if ndim == 1 else None
    return _float_array("params", params, ndim)


def _check_max_steps(max_steps):
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) \
            or max_steps < 1:
        raise ValueError(f"max_steps must be an integer >= 1; got {max_steps!r}")
    return int(max_steps)


def _check_first_step(first_step, t0, t_end):
    if first_step is None:
        return 0.0
    h = float(first_step)
    if not (math.isfinite(h) and 0.0 < h <= t_end - t0):
        raise ValueError(
            f"first_step must be in (0, t_end - t0] = (0, {t_end - t0!r}]; "
            f"got {first_step!r}")
    return h


def _status_message(status, t_final, event_name, max_steps, t_end):
    if status == SUCCESS:
        return f"reached t_end={t_final!r}"
    if status == EVENT:
        return f"terminated by event '{event_name}' at t={t_final!r}"
    if status == STEP_TOO_SMALL:
        return (f"step size fell below 10*ulp(t) at t={t_final!r} before t_end="
                f"{t_end!r} (singular or extremely stiff problem?)")
    if status == MAX_STEPS:
        return (f"max_steps={max_steps} accepted steps taken without reaching "
                f"t_end={t_end!r}; stopped at t={t_final!r}")
    if status == NON_FINITE:
        return (f"non-finite (NaN/inf) state or derivative near t={t_final!r}; "
                f"reducing the step did not avoid it")
    return f"unknown status {status}"


# ---------------------------------------------------------------------------
# Python wrapper.
# ---------------------------------------------------------------------------
@dataclass
class IntegrationResult:
    """Result of :func:`integrate`.

    ``t``/``y``: the ``t_eval`` points that were reached and the dense-output
    states there (``y`` has shape ``(n, len(t))`` like SciPy).  Without
    ``t_eval``: the accepted step points if ``keep_steps`` else just
    ``[t0, t_final]``.  ``t_steps``/``y_steps`` (``(s,)``/``(n, s)``) hold the
    step points (incl. ``t0`` and the final point) when ``keep_steps`` is set,
    else ``None``.  ``status``: 0 reached ``t_end``, 1 terminal event,
    -1 step too small, -2 ``max_steps`` exceeded, -3 non-finite state.
    ``n_rhs`` counts every ``rhs`` evaluation (as SciPy's ``nfev``).
    """

    t: np.ndarray
    y: np.ndarray
    t_final: float
    y_final: np.ndarray
    status: int
    message: str
    event_name: Optional[str]
    n_steps: int
    n_rhs: int
    n_rejected: int
    success: bool
    event_index: int = -1
    t_event: float = math.nan
    t_steps: Optional[np.ndarray] = None
    y_steps: Optional[np.ndarray] = None


def integrate(rhs, y0, t_span, params, rtol=1e-10, atol=1e-12, t_eval=None,
              events=None, n_events=0, event_names=None, max_steps=10**8,
              first_step=None, keep_steps=False) -> IntegrationResult:
    """Integrate ``dy/dt = rhs(t, y, params)`` over ``t_span`` with DOP853.

    Parameters
    ----------
    rhs : numba.njit function ``rhs(t, y, p, out)`` writing dy/dt into ``out``.
    y0 : array_like, shape (n,), finite.
    t_span : (t0, t_end) with ``t_end > t0`` (forward integration only).
    params : array_like, shape (m,), finite (``None`` -> empty), passed as ``p``.
    rtol : float in (0, 1).  atol : float or array (n,), > 0.
    t_eval : sorted (strictly increasing) times within ``t_span`` at which the
        7th-order dense output is stored; ``None`` for none.
    events : optional numba.njit ``events(t, y, p, out)`` writing ``n_events``
        values; event k fires (terminally) when value k goes from > 0 to <= 0.
    event_names : names used in ``message``/``event_name`` (default ``event_k``).
    max_steps : maximum number of accepted steps.
    first_step : initial step size (default: SciPy's ``select_initial_step``).
    keep_steps : also return every accepted step point (``t_steps``, ``y_steps``).

    See the module docstring for the method, error norm and step controller;
    on the same problem it takes the same steps as
    ``solve_ivp(method="DOP853")`` up to round-off.
    """
    _check_jitted("rhs", rhs)
    n_events = _check_n_events(events, n_events)
    names = _event_names(event_names, n_events)
    y0 = _check_y0(y0)
    t0, t_end = _check_t_span(t_span)
    rtol, atol = _check_tolerances(rtol, atol, y0.size)
    p = _check_params(params)
    t_eval_a = _check_t_eval(t_eval, t0, t_end)
    max_steps = _check_max_steps(max_steps)
    h0 = _check_first_step(first_step, t0, t_end)
    keep_steps = bool(keep_steps)

    core = make_solver(rhs, events, n_events, n_state=y0.size if y0.size <= 64 else None)
    n = y0.size
    y_eval = np.full((n, t_eval_a.size), np.nan)
    y_final = np.empty(n)
    (status, t_final, n_filled, n_steps, n_rhs, n_rejected, event_index,
     t_event, ts, ys) = core(y0, t0, t_end, p, t_eval_a, rtol, atol,
                             np.int64(max_steps), h0, keep_steps, y_eval, y_final)
    status = int(status)
    event_name = names[event_index] if status == EVENT else None

    t_steps = y_steps = None
    if keep_steps:
        t_steps = ts
        y_steps = np.ascontiguousarray(ys.T)
    if t_eval is not None:
        t_out = t_eval_a[:n_filled].copy()
        y_out = y_eval[:, :n_filled].copy()
    elif keep_steps:
        t_out, y_out = t_steps, y_steps
    else:
        t_out = np.array([t0, t_final])
        y_out = np.stack([y0, y_final], axis=1)

    return IntegrationResult(
        t=t_out, y=y_out, t_final=float(t_final), y_final=y_final,
        status=status,
        message=_status_message(status, float(t_final), event_name, max_steps, t_end),
        event_name=event_name, n_steps=int(n_steps), n_rhs=int(n_rhs),
        n_rejected=int(n_rejected), success=status >= 0,
        event_index=int(event_index), t_event=float(t_event),
        t_steps=t_steps, y_steps=y_steps)
