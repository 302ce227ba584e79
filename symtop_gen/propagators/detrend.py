"""The detrended state of any right-hand side: secular angles with their mean rates taken out.

Physics-free.  For a state whose components ``a_i`` (angle) with rates ``a_j`` (rate) grow as
``w_k t`` (the spin phase psi grows to ~1.6e5 rad in a year), integrate instead

    v_i = a_i - w_k t,    v_j = a_j - w_k,

an identity for any constant w_k: dv_i/dt = a_j - w_k = v_j, dv_j/dt = da_j/dt.  The error norm
then weighs the small v_i, not the large a_i, so a year-long run keeps the phase to the
tolerance.  :func:`detrended` wraps a numba ``rhs(t, y, p, out)`` and its ``events`` into the
detrended ones, each compiled once per (rhs, events, angle indices) as a module through
symtop_gen.propagators.specialise (cached on disk like the integrator cores); the wrapped
functions take ``p = (w_0, ..., w_{m-1}) + p_inner``.
"""
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

_BODY = '''
@numba.njit(cache=True)
def _plain(t, v, p, y):
    for k in range(v.shape[0]):
        y[k] = v[k]
    for k in range(N_SEC):
        y[ANGLE[k]] = v[ANGLE[k]] + p[k] * t
        y[RATE[k]] = v[RATE[k]] + p[k]


@numba.njit(cache=True)
def rhs(t, v, p, out):
    y = np.empty(v.shape[0])
    _plain(t, v, p, y)
    inner_rhs(t, y, p[N_SEC:], out)
    for k in range(N_SEC):
        out[ANGLE[k]] -= p[k]


@numba.njit(cache=True)
def events(t, v, p, out):
    y = np.empty(v.shape[0])
    _plain(t, v, p, y)
    if HAS_EVENTS:
        inner_events(t, y, p[N_SEC:], out)
'''


@dataclass(frozen=True)
class DetrendedFunctions:
    """The detrended rhs and events, their parameters, and the conversions of columns."""
    rhs: Any
    events: Any
    params: np.ndarray
    w: np.ndarray
    to_plain: Callable
    from_plain: Callable


_CACHE: dict = {}


def _wrap(rhs, events, secular):
    from symtop_gen.propagators.dop853 import _no_events
    from symtop_gen.propagators.specialise import specialise
    key = (rhs, events, secular)
    ns = _CACHE.get(key)
    if ns is None:
        consts = {"N_SEC": len(secular), "ANGLE": tuple(int(a) for a, _ in secular),
                  "RATE": tuple(int(r) for _, r in secular), "HAS_EVENTS": events is not None}
        ns = _CACHE[key] = specialise("detrend", "", {"inner_rhs": rhs,
                                                      "inner_events": events or _no_events},
                                      consts, _BODY)
    return ns.rhs, ns.events


def detrended(rhs, events, params, secular, w):
    """The detrended form of ``rhs``/``events`` (numba functions of (t, y, p, out)) with the
    secular (angle index, rate index) pairs and their mean rates ``w`` (rad/s): a
    DetrendedFunctions whose to_plain(t, V) / from_plain(t, Y) convert a state (n,) at a scalar
    t or columns (n, k) at the times t (k,)."""
    secular = tuple((int(a), int(r)) for a, r in secular)
    w = np.asarray(w, dtype=np.float64)
    if w.shape != (len(secular),) or not np.all(np.isfinite(w)):
        raise ValueError(f"mean_rates must be {len(secular)} finite rates (rad/s), one per "
                         f"secular angle, got {w!r}")
    d_rhs, d_events = _wrap(rhs, events, secular)
    p = np.concatenate([w, np.asarray(params, dtype=np.float64)])

    def shift(t, Y, sign):
        Y = np.array(Y, dtype=np.float64)
        t = np.asarray(t, dtype=np.float64)
        for (a, r), wk in zip(secular, w):
            Y[a] = Y[a] + sign * wk * t
            Y[r] = Y[r] + sign * wk
        return Y

    return DetrendedFunctions(d_rhs, d_events if events is not None else None, p, w,
                              lambda t, V: shift(t, V, 1.0), lambda t, Y: shift(t, Y, -1.0))


__all__ = ["detrended", "DetrendedFunctions"]
