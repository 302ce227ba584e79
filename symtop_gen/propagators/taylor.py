"""The compiled adaptive Taylor integrator (physics-free; the Taylor propagator of
symtop_gen.propagation runs it on any System that brings a Taylor form, e.g.
symtop_gen.models.scaled's ``taylor_form``).

The core (``make_taylor_solver``) is physics-free and compiled whole with numba (no Python per
step).  It integrates dx/dt = f(t, x; p) given a kernel ``coeffs(t, x, p, order, C)`` that fills
C[i, k] = x_i^(k)(t)/k! (k = 0..order) for the first n rows -- for this project the recurrences
generated from the derivation (generated/taylor_scaled.py, built by derive/taylor.py from
generated rhs_scaled's own expressions).

Method (Jorba & Zou 2005, as heyoka documents and uses it):

* order p = ceil(-ln(tol)/2 + 1) (20 at tol = machine eps);
* step h = min(rho_{p-1}, rho_p) exp(-0.7/(p-1)) / e^2 with
  rho_k = (m / ||x^[k]||_inf)^(1/k), m = 1 while ||x||_inf <= 1 (absolute error), else
  m = ||x||_inf (relative error);  no step is ever rejected; a kernel with square-root rows
  (``branch_rows``) also limits the step by each such row's own radius (``_branch_step``,
  relative to the row's value): their branch points, where the torque is not analytic, are
  then approached but never stepped over;
* the norms are taken with rate components weighted by ``time_unit`` T (s): the same choice as
  integrating with time measured in units of T (angle coefficients scale as T^k, rate
  coefficients as T^(k+1)); T = 1 is plain SI;
* x(t + tau) = sum_k C[:, k] tau^k by Horner; the state and time are carried as unevaluated
  sums hi + lo updated with error-free TwoSum (compensated summation: with t ~ 3e7 s and
  psi' ~ 5e-3 rad/s the round-off of plain t += h alone would cost ~1e-9 rad in psi per year);
* dense output for free: a t_eval point inside a step is the step polynomial at that time;
* events ``events(t, x, p, out)`` (``n_events`` values, > 0 while valid) are checked at each
  step end (and at ``event_samples`` - 1 interior points of the step polynomial) and a crossing is located on the step polynomial with Brent's method (as
  symtop_gen/integrator.py does on DOP853's interpolant) to |dt| <= 1e-12 max(1, |t|).

References: A. Jorba, M. Zou, "A software package for the numerical integration of ODEs by means
of high-order Taylor methods", Experimental Mathematics 14 (2005) 99-117; F. Biscani, D. Izzo,
"Revisiting high-order Taylor methods for astrodynamics and celestial mechanics", MNRAS 504
(2021) 2614 (heyoka).
"""
import math

import numba
import numpy as np
from numba import njit

__all__ = ["make_taylor_solver", "taylor_order", "TOL_RANGE", "status_message", "SUCCESS", "EVENT"]

SUCCESS, EVENT, STEP_TOO_SMALL, MAX_STEPS, NON_FINITE = 0, 1, -1, -2, -3
TOL_RANGE = (1e-25, 1e-2)
_EVENT_XTOL = 1e-12
_EVENT_MAXITER = 200
#: with event_reach, a piece of a step that the bound cannot certify is halved down to
#: step / REACH_SPLIT; an excursion across an event and back inside a piece that short is the
#: only kind that can go unseen (the plain sampling misses those shorter than step / n_sub)
REACH_SPLIT = 256
#: the value a pass-through event is given right after it fired (the smallest positive float)
_TINY = 5e-324
#: pass-through crossings in a row with no progress in t after which the run stops
_MAX_STALLED = 64


#: numba before 0.68 compiles the generated unrolled (straight-line) Taylor kernels about ten
#: times slower (the fields' order-15 kernel: 273 s with numba 0.60 against 25 s with 0.68.1 on
#: the same 2-core machine), so there the models run their looped kernels at every order
UNROLLED_FROM_NUMBA = (0, 68)
USE_UNROLLED = tuple(int(x) for x in numba.__version__.split(".")[:2]) >= UNROLLED_FROM_NUMBA


def taylor_order(tol):
    """Jorba & Zou's order for tolerance tol: ceil(-ln(tol)/2 + 1), at least 2."""
    return max(2, int(math.ceil(-math.log(tol) / 2.0 + 1.0)))


@njit(cache=True)
def _two_sum(a, b):
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


@njit(cache=True, fastmath={'contract'})
def _horner_delta(C, n, order, tau, out):
    """out[i] = sum_{k=1..order} C[i, k] tau^k (the change of x_i over tau); the components'
    Horner chains interleaved (k outer)."""
    for i in range(n):
        out[i] = C[i, order]
    for k in range(order - 1, 0, -1):
        for i in range(n):
            out[i] = out[i] * tau + C[i, k]
    for i in range(n):
        out[i] *= tau


@njit(cache=True, fastmath={'contract'})
def _state_at(C, n, order, tau, x_hi, x_lo, out):
    _horner_delta(C, n, order, tau, out)
    for i in range(n):
        out[i] = x_hi[i] + (out[i] + x_lo[i])


@njit(cache=True)
def _step_size(C, x, n, order, w, rhofac):
    """Jorba & Zou: min over k = p-1, p of (m/||x^[k]||)^(1/k) times the safety factor."""
    nx = 0.0
    n1 = 0.0
    n2 = 0.0
    for i in range(n):
        nx = max(nx, w[i] * abs(x[i]))
        n1 = max(n1, w[i] * abs(C[i, order - 1]))
        n2 = max(n2, w[i] * abs(C[i, order]))
    m = nx if nx > 1.0 else 1.0
    if n1 == 0.0 and n2 == 0.0:
        return math.inf
    # min of the two radii in log space: one exp instead of two pow
    l1 = math.inf if n1 == 0.0 else math.log(m / n1) / (order - 1)
    l2 = math.inf if n2 == 0.0 else math.log(m / n2) / order
    return math.exp(min(l1, l2)) * rhofac


@njit(cache=True)
def _branch_step(C, r, order, rhofac):
    """The step allowed by row r of C taken relative to its own size: min over k = p-2, p-1 of
    (|C[r, 0]| / |C[r, k]|)^(1/k) times the safety factor (about 0.17 times the distance to a
    square-root branch point where that row, a sqrt, vanishes).  A work-space row holds the
    coefficients 0..p-1 only (the state's p-th needs no more)."""
    a0 = abs(C[r, 0])
    if a0 == 0.0:
        return 0.0
    n1 = abs(C[r, order - 2])
    n2 = abs(C[r, order - 1])
    l1 = math.inf if n1 == 0.0 else math.log(a0 / n1) / (order - 2)
    l2 = math.inf if n2 == 0.0 else math.log(a0 / n2) / (order - 1)
    m = min(l1, l2)
    return math.inf if m == math.inf else math.exp(m) * rhofac


# The core is specialised per (coeffs, events, n_events, n_rows, branch rows) by
# symtop_gen.propagators.specialise into a module that numba caches on disk; it reads its
# configuration as module globals: coeffs, events, has_events (n_events > 0), n_events,
# n_ev = max(n_events, 1) (the size of the event buffers), n_rows (rows of C), n_sub (points of
# each step at which the events are evaluated, its end included), and n_branch,
# branch_rows: rows of C (series of sqrt) whose own radius of convergence also limits the step
# (``_branch_step``; branch_rows = (-1,) when n_branch = 0; with branch_near, only when the
# row's majorant over the step reaches half its value), and has_stops, stops: with
# has_stops, no step goes past stops(t_hi, t_lo, p), the first time after t_hi + t_lo where the
# kernel's series stop being valid (e.g. a tabulated field's next grid node), and n_reach,
# reach_rows, reach_lip: the events are functions of those rows with Lipschitz constant
# reach_lip (n_reach = 0: unknown), which lets a step far from every event skip its interior
# event samples (with reach_sample, a step the bound cannot certify is sampled at n_sub points
# instead of halved; with reach_chord, also by the chord bound between the step's two ends, for
# events monotone or concave along the reach rows); n_pass, cross: events 0 .. n_pass - 1 pass
# through (the run goes on from the
# crossing after cross(k, t, x, p) has moved the kernel's parameters on), the others stop it.
_CORE_PROLOGUE = """\
from symtop_gen.propagators.taylor import (
    EVENT, MAX_STEPS, NON_FINITE, REACH_SPLIT, STEP_TOO_SMALL, SUCCESS, _EVENT_MAXITER,
    _EVENT_XTOL, _MAX_STALLED, _TINY, _branch_step, _horner_delta, _state_at, _step_size,
    _two_sum)
"""

_CORE_TEMPLATE = '''\
@numba.njit(cache=True)
def locate(k, fa, fb, lo, hi, t_hi, t_lo, C, n, order, x_hi, x_lo, p, ybuf, gbuf):
    """Root in tau of event k on the step polynomial over [lo, hi] (Brent, as SciPy's
    brentq); requires fa > 0 >= fb."""
    if fb == 0.0:
        return hi
    xtol = _EVENT_XTOL * max(1.0, abs(t_hi)) / 2.0
    xpre, xcur = lo, hi
    fpre, fcur = fa, fb
    xblk = fblk = spre = scur = 0.0
    for _ in range(_EVENT_MAXITER):
        if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = xtol
        sbis = 0.5 * (xblk - xcur)
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre = scur = sbis
        else:
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        _state_at(C, n, order, xcur, x_hi, x_lo, ybuf)
        tt, _ = _two_sum(t_hi, xcur + t_lo)
        events(tt, ybuf, p, gbuf)
        fcur = gbuf[k]
    return xcur

@numba.njit(cache=True)
def first_crossing(g_lo, g_hi, lo, hi, t_hi, t_lo, C, n, order, x_hi, x_lo, p, ybuf, gbuf,
                   fired, tau_stop):
    """(event, tau) of the earliest crossing (> 0 at lo, <= 0 at hi) on [lo, hi], located on the
    step polynomial, if earlier than (fired, tau_stop)."""
    for k in range(n_events):
        if g_lo[k] > 0.0 and g_hi[k] <= 0.0:
            tr = locate(k, g_lo[k], g_hi[k], lo, hi, t_hi, t_lo, C, n, order, x_hi, x_lo, p,
                        ybuf, gbuf)
            if fired < 0 or tr < tau_stop:
                fired = k
                tau_stop = tr
    return fired, tau_stop


@numba.njit(cache=True, fastmath={'contract'})
def core(y0, t0, t_end, p, order, w, t_eval, max_steps, y_eval, y_final):
    """Integrate from t0 to t_end (> t0).  Returns (status, t_final, n_filled, n_steps,
    event_index, h_min, h_max)."""
    n = y0.shape[0]
    rhofac = math.exp(-0.7 / (order - 1)) / math.e ** 2
    C = np.empty((n_rows, order + 1))
    x_hi = y0.copy()
    x_lo = np.zeros(n)
    x_new = np.empty(n)
    d = np.empty(n)
    ybuf = np.empty(n)
    g_old = np.empty(n_ev)
    g_new = np.empty(n_ev)
    g_lo = np.empty(n_ev)
    g_hi = np.empty(n_ev)
    gbuf = np.empty(n_ev)
    s_lo = np.empty(max(n_reach, 1))
    s_b = np.empty(max(n_reach, 1))
    t_hi, t_lo = t0, 0.0
    n_eval = t_eval.shape[0]
    j_eval = 0
    while j_eval < n_eval and t_eval[j_eval] <= t0:
        for i in range(n):
            y_eval[i, j_eval] = y0[i]
        j_eval += 1
    status = SUCCESS
    event_index = -1
    n_steps = 0
    stalled = 0
    h_min, h_max = math.inf, 0.0
    if has_events:
        events(t0, x_hi, p, g_old)
    while True:
        rem = (t_end - t_hi) - t_lo
        if rem <= 0.0:
            break
        if n_steps >= max_steps:
            status = MAX_STEPS
            break
        coeffs(t_hi, x_hi, p, order, C)
        h = _step_size(C, x_hi, n, order, w, rhofac)
        if has_stops:
            hs = (stops(t_hi, t_lo, p) - t_hi) - t_lo
            if hs < h:
                h = hs
        if n_branch > 0:
            for r in branch_rows:
                if branch_near:
                    # only a step whose polynomial may bring the row near its zero: the row's
                    # majorant over [0, h] (coefficients 1 .. p - 1) reaching half its value
                    sb = abs(C[r, order - 1])
                    for k in range(order - 2, 0, -1):
                        sb = sb * h + abs(C[r, k])
                    if sb * h < 0.5 * abs(C[r, 0]):
                        continue
                hb = _branch_step(C, r, order, rhofac)
                if hb < h:
                    h = hb
        if math.isnan(h):
            status = NON_FINITE
            break
        if h >= rem:                    # also h = inf: all coefficients vanish
            h = rem
        if h <= 0.0 or t_hi + (h + t_lo) == t_hi and t_lo + h == t_lo:
            status = STEP_TOO_SMALL
            break
        n_steps += 1
        h_min = min(h_min, h)
        h_max = max(h_max, h)
        _horner_delta(C, n, order, h, d)
        finite = True
        for i in range(n):
            x_new[i] = x_hi[i] + (d[i] + x_lo[i])
            if not math.isfinite(x_new[i]):
                finite = False
        if not finite:
            status = NON_FINITE
            break
        tau_stop = h
        fired = -1
        if has_events:
            t_new, _ = _two_sum(t_hi, h + t_lo)
            events(t_new, x_new, p, g_new)
            lo = 0.0
            g_lo[:] = g_old
            m_sub = n_sub
            if n_reach > 0 and reach_sample:
                # one bound over the whole step (as below): a step it certifies is checked at
                # its end only, any other at n_sub points as without event_reach.  With
                # reach_chord also the chord bound: a row departs from its chord between the
                # step's ends by at most h^2/8 max|row''| <= sum_k k (k - 1) |C[r, k]| h^k / 8,
                # and an event that is monotone or concave along the rows is, on the chord,
                # no lower than at the nearer end: the smaller end value above 2 reach_lip
                # times that departure certifies the step too (the linear term, most of a
                # row's motion over a step, does not enter)
                bound = 0.0
                chord = 0.0
                for i in range(n_reach):
                    r = reach_rows[i]
                    sb = abs(C[r, order])
                    sc = (order * (order - 1)) * sb
                    for k in range(order - 1, 0, -1):
                        a = abs(C[r, k])
                        sb = sb * h + a
                        if reach_chord:
                            sc = sc * h + (k * (k - 1)) * a
                    if sb * h > bound:
                        bound = sb * h
                    if reach_chord and sc * h > chord:
                        chord = sc * h
                chord *= 0.125
                m_sub = 1
                for k in range(n_events):
                    if not (g_lo[k] > 2.0 * reach_lip * bound
                            or reach_chord and min(g_lo[k], g_new[k]) > 2.0 * reach_lip * chord):
                        m_sub = n_sub
            if n_reach > 0 and not reach_sample:
                # certified subdivision: over [lo, b] the rows the events depend on move by at
                # most S(b) - S(lo), S(x) = sum_k |C[r, k]| x^k (monotone), so an event that
                # is above 2 reach_lip (S(b) - S(lo)) at lo cannot reach zero there; a piece
                # that cannot be certified is halved down to h / REACH_SPLIT and then checked
                # at its ends, as the plain sampling does
                for i in range(n_reach):
                    s_lo[i] = 0.0
                b = h
                while True:
                    bound = 0.0
                    for i in range(n_reach):
                        r = reach_rows[i]
                        sb = abs(C[r, order])
                        for k in range(order - 1, 0, -1):
                            sb = sb * b + abs(C[r, k])
                        s_b[i] = sb * b
                        if s_b[i] - s_lo[i] > bound:
                            bound = s_b[i] - s_lo[i]
                    safe = True
                    for k in range(n_events):
                        if not g_lo[k] > 2.0 * reach_lip * bound:
                            safe = False
                    if not safe and b - lo > h / REACH_SPLIT:
                        b = lo + 0.5 * (b - lo)
                        continue
                    if b == h:
                        g_hi[:] = g_new
                    else:
                        _state_at(C, n, order, b, x_hi, x_lo, ybuf)
                        tt, _ = _two_sum(t_hi, b + t_lo)
                        events(tt, ybuf, p, g_hi)
                    fired, tau_stop = first_crossing(g_lo, g_hi, lo, b, t_hi, t_lo, C, n, order,
                                                     x_hi, x_lo, p, ybuf, gbuf, fired, tau_stop)
                    if fired >= 0 or b == h:
                        break
                    lo = b
                    g_lo[:] = g_hi
                    for i in range(n_reach):
                        s_lo[i] = s_b[i]
                    b = h
            else:
                # the step polynomial sampled at m_sub - 1 interior points too: the first
                # sub-interval where an event goes from > 0 to <= 0 holds the crossing
                for m in range(1, m_sub + 1):
                    if m < m_sub:
                        hi = h * m / m_sub
                        _state_at(C, n, order, hi, x_hi, x_lo, ybuf)
                        tt, _ = _two_sum(t_hi, hi + t_lo)
                        events(tt, ybuf, p, g_hi)
                    else:
                        hi = h
                        g_hi[:] = g_new
                    fired, tau_stop = first_crossing(g_lo, g_hi, lo, hi, t_hi, t_lo, C, n, order,
                                                     x_hi, x_lo, p, ybuf, gbuf, fired, tau_stop)
                    if fired >= 0:
                        break
                    lo = hi
                    g_lo[:] = g_hi
        while j_eval < n_eval:
            tau = (t_eval[j_eval] - t_hi) - t_lo
            if tau > tau_stop:
                break
            _state_at(C, n, order, tau, x_hi, x_lo, ybuf)
            for i in range(n):
                y_eval[i, j_eval] = ybuf[i]
            j_eval += 1
        if fired >= 0:
            _state_at(C, n, order, tau_stop, x_hi, x_lo, ybuf)
            x_hi[:] = ybuf
            x_lo[:] = 0.0
            t_hi, t_lo = _two_sum(t_hi, tau_stop + t_lo)
            if fired < n_pass:
                # a pass-through event: the kernel's parameters move on (cross), and the run
                # goes on from the crossing.  The state is on the boundary to round-off, so the
                # pass-through events are taken as just inside it (> 0): none fires again
                # until its value has come back above zero and falls through it anew.
                cross(fired, t_hi + t_lo, x_hi, p)
                events(t_hi + t_lo, x_hi, p, g_old)
                for k in range(n_pass):
                    if not g_old[k] > 0.0:
                        g_old[k] = _TINY
                stalled = stalled + 1 if tau_stop == 0.0 else 0
                if stalled > _MAX_STALLED:
                    status = STEP_TOO_SMALL
                    break
                continue
            event_index = fired
            status = EVENT
            break
        for i in range(n):
            x_hi[i], x_lo[i] = _two_sum(x_hi[i], d[i] + x_lo[i])
        if h == rem:
            t_hi, t_lo = t_end, 0.0
        else:
            t_hi, t_lo = _two_sum(t_hi, h + t_lo)
        if has_events:
            g_old[:] = g_new
    for i in range(n):
        y_final[i] = x_hi[i] + x_lo[i]
    return status, t_hi + t_lo, j_eval, n_steps, event_index, h_min, h_max
'''


@njit(cache=True)
def _no_events(t, y, p, out):  # pragma: no cover - placeholder, never called without events
    pass


@njit(cache=True)
def _no_stops(t_hi, t_lo, p):  # pragma: no cover - placeholder, never called without stops
    return math.inf


@njit(cache=True)
def _no_cross(k, t, x, p):  # pragma: no cover - placeholder, never called without n_pass
    pass


def _build_core(coeffs, events, n_events, n_rows, branch_rows=(), event_samples=1, stops=None,
                event_reach=(), n_pass=0, cross=None, branch_near=False, reach_sample=False,
                reach_chord=False):
    from symtop_gen.propagators.specialise import specialise
    rows, lip = event_reach if event_reach else ((), 0.0)
    consts = {"has_events": n_events > 0, "n_events": n_events, "n_ev": max(n_events, 1),
              "n_pass": int(n_pass), "branch_near": bool(branch_near),
              "n_rows": n_rows, "n_sub": int(event_samples), "n_branch": len(branch_rows),
              "branch_rows": tuple(int(r) for r in branch_rows) or (-1,),
              "has_stops": stops is not None, "n_reach": len(rows),
              "reach_rows": tuple(int(r) for r in rows) or (-1,), "reach_lip": float(lip),
              "reach_sample": bool(reach_sample), "reach_chord": bool(reach_chord)}
    fns = {"coeffs": coeffs, "events": events, "stops": _no_stops if stops is None else stops,
           "cross": _no_cross if cross is None else cross}
    ns = specialise("taylor", _CORE_PROLOGUE, fns, consts, _CORE_TEMPLATE)
    if hasattr(ns, "__file__"):
        # as symtop_gen.propagators.dop853._load_kernels: a core loaded from numba's cache then
        # calls the separately compiled kernel and events, as a freshly compiled core does
        from numba import float64, int64
        a1, a2 = float64[::1], float64[:, ::1]
        coeffs.compile((float64, a1, a1, int64, a2))
        events.compile((float64, a1, a1, a1))
        if stops is not None:
            stops.compile((float64, float64, a1))
        if cross is not None:
            cross.compile((int64, float64, a1, a1))
    return ns.core


_CACHE = {}


def make_taylor_solver(coeffs, n_rows, events=None, n_events=0, branch_rows=(),
                       event_samples=1, stops=None, event_reach=(), n_pass=0, cross=None,
                       branch_near=False, reach_sample=False, reach_chord=False):
    """The compiled core for a coefficient kernel (cached per (kernel, events, n_events,
    n_rows, branch_rows) in the process, and on disk when the kernel and events can be imported
    by module and name: symtop_gen.propagators.specialise).  branch_rows: rows of C whose own
    radius of convergence also limits the step (``_branch_step``); event_samples: the events
    are evaluated at that many equally spaced points of each step (its end included), so that
    an excursion across a boundary and back shorter than a step is still seen if it lasts
    longer than step / event_samples; stops: ``stops(t_hi, t_lo, p)``, the first time after
    t_hi + t_lo that no step may pass (where the kernel's series stop being valid), or None;
    event_reach: () or (rows, lipschitz), where every event is a function of those state rows
    with |d event| <= lipschitz max |d row|: a step whose polynomial moves those rows by at most
    reach = max_r sum_k |C[r, k]| h^k, with every event at the step's start above
    2 lipschitz reach, cannot cross zero inside it, and is checked at its end only; n_pass,
    cross: the first n_pass events pass through: at such a crossing (located as any other)
    ``cross(k, t, x, p)`` updates the parameters in place (e.g. the cell of a table the kernel
    reads) and the run goes on from there; the other events stop it; branch_near: a branch
    row limits a step only when the row's majorant over the step, sum_k>=1 |C[r, k]| h^k,
    reaches half its value |C[r, 0]| (its zero within reach), instead of always: far from its
    branch point the state's own coefficients carry the row's complex singularities, as they
    do for any other singularity of the solution; reach_sample: with event_reach, a step the
    bound does not certify is checked at its event_samples points, as without event_reach,
    instead of being halved down to step / REACH_SPLIT (cheaper where the events' crossings
    are frequent: each halving costs a bound, and each certified piece an event evaluation);
    reach_chord: with reach_sample, a step is also certified when every event at both its ends
    is above 2 lipschitz chord, chord = max_r sum_k k (k - 1) |C[r, k]| h^k / 8 (how far the
    rows' polynomial can depart from its chord between the ends); that needs events monotone
    or concave along the reach rows (on the chord no lower than the smaller end value), as
    margins in u = p_z cos(theta) and |sin theta| are in theta on (0, pi)."""
    event_reach = (tuple(int(r) for r in event_reach[0]), float(event_reach[1])) \
        if event_reach else ()
    if n_pass and cross is None or not 0 <= n_pass <= n_events:
        raise ValueError(f"n_pass must be in [0, n_events = {n_events}] with a cross function "
                         f"when > 0, got {n_pass!r} (cross {cross!r})")
    if reach_sample and not event_reach:
        raise ValueError("reach_sample needs event_reach (the rows and Lipschitz constant of "
                         "the events), got event_reach = ()")
    if reach_chord and not reach_sample:
        raise ValueError("reach_chord needs reach_sample (the end values it compares are "
                         "those of a step checked at its end only), got reach_sample = False")
    key = (coeffs, events, n_events, n_rows, tuple(branch_rows), int(event_samples), stops,
           event_reach, int(n_pass), cross, bool(branch_near), bool(reach_sample),
           bool(reach_chord))
    if key not in _CACHE:
        _CACHE[key] = _build_core(coeffs, _no_events if events is None else events, n_events,
                                  n_rows, tuple(branch_rows), int(event_samples), stops,
                                  event_reach, int(n_pass), cross, bool(branch_near),
                                  bool(reach_sample), bool(reach_chord))
    return _CACHE[key]


def _check_tol(tol):
    if isinstance(tol, bool):
        raise ValueError(f"tol must be a real number, got {tol!r}")
    try:
        tol = float(tol)
    except (TypeError, ValueError):
        raise ValueError(f"tol must be a real number, got {tol!r}") from None
    if not math.isfinite(tol):
        raise ValueError(f"tol must be finite, got {tol}")
    lo, hi = TOL_RANGE
    if not lo <= tol <= hi:
        raise ValueError(f"tol must be in [{lo:g}, {hi:g}] (Taylor order ceil(-ln(tol)/2 + 1)), "
                         f"got {tol!r}")
    return tol


def status_message(status, t_final, event_name, max_steps, t_end):
    """A Taylor run's stop reason in words."""
    return {SUCCESS: f"reached t_end={t_final!r}",
            EVENT: f"terminated by event '{event_name}' at t={t_final!r}",
            STEP_TOO_SMALL: f"step size too small at t={t_final!r}",
            MAX_STEPS: f"max_steps={max_steps} steps taken without reaching t_end={t_end!r}; "
                       f"stopped at t={t_final!r}",
            NON_FINITE: f"non-finite Taylor coefficients or state near t={t_final!r}"}[status]
