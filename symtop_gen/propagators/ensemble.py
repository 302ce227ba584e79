"""Parallel ensembles of independent DOP853 integrations.

``integrate_many`` runs N independent initial-value problems (one initial
state and one parameter vector per member) with the compiled DOP853 core of
:mod:`symtop_gen.propagators.dop853`, in parallel over the machine's cores with
``numba.prange`` inside a single compiled function.  Each member is exactly the
computation :func:`symtop_gen.integrator.integrate` performs (the same
compiled core with the same inputs), so the results are bit-identical to a
member-by-member loop; only the scheduling differs.

Members are processed in chunks (one compiled parallel call per chunk) so that
a ``tqdm`` progress bar can be updated between chunks.  Within a chunk the
members are handed out to threads one at a time (``parallel_chunksize(1)``),
which balances members of very different cost.

Method, error norm, step-size controller and references: see
:mod:`symtop_gen.propagators.dop853` (Hairer, Nørsett & Wanner 1993, Sec. II.4-II.6;
SciPy's ``scipy.integrate._ivp.rk.DOP853``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Tuple

import numba
import numpy as np

from symtop_gen.propagators.dop853 import (
    EVENT,
    IntegrationResult,
    _check_first_step,
    _check_jitted,
    _check_max_steps,
    _check_n_events,
    _check_t_eval,
    _check_t_span,
    _check_tolerances,
    _event_names,
    _float_array,
    _status_message,
    make_solver,
)

__all__ = ["EnsembleResult", "make_ensemble_solver", "integrate_many"]

_ENSEMBLE_CACHE: dict = {}


def make_ensemble_solver(rhs, events=None, n_events=0, n_state=None):
    """Return the compiled parallel ensemble kernel for ``rhs``/``events``.

    Cached per ``(rhs, events, n_events, n_state)`` in the process, and on disk
    when the DOP853 core is (symtop_gen.propagators.specialise); ``n_state`` as for
    :func:`~symtop_gen.integrator.make_solver`.  The kernel signature is
    ``run(y0s, params, start, stop, t0, t_end, t_eval, rtol, atol, max_steps,
    first_step, keep_steps, Y, YF, status, t_final, n_filled, n_steps, n_rhs,
    n_rejected, event_index, t_event)`` and fills rows ``start:stop`` of the
    output arrays.
    ``keep_steps`` must be passed as the (non-literal) Python value ``False``:
    the kernel then calls exactly the core specialisation that
    :func:`~symtop_gen.integrator.integrate` uses (steps are never kept here).
    """
    core = make_solver(rhs, events, n_events, n_state)
    key = (rhs, events, n_events, n_state)
    run = _ENSEMBLE_CACHE.get(key)
    if run is None:
        from symtop_gen.propagators.specialise import specialise
        ns = specialise("ensemble", "from numba import prange\n", {"core": core}, {},
                        _RUN_TEMPLATE)
        if hasattr(ns, "__file__"):
            _load_core(core)
        run = _ENSEMBLE_CACHE[key] = ns.run
    return run


def _load_core(core):
    """Load (or compile) the DOP853 core for the argument types the parallel kernel passes it
    (those integrate() passes), before the kernel: as for the step kernels in
    dop853._load_kernels, a kernel loaded from numba's cache then calls the same machine code
    as integrate() instead of its own copy of the core, so members stay bit-identical."""
    from numba import boolean, float64, int64
    a1, a2 = float64[::1], float64[:, ::1]
    core.compile((a1, float64, float64, a1, a1, float64, a1, int64, float64, boolean, a2, a1))


# The parallel kernel, specialised per DOP853 core by symtop_gen.propagators.specialise into a
# module that numba caches on disk (it calls ``core`` as a module global).
_RUN_TEMPLATE = """\
@numba.njit(parallel=True, cache=True)
def run(y0s, params, start, stop, t0, t_end, t_eval, rtol, atol, max_steps,
        first_step, keep_steps, Y, YF, status, t_final, n_filled, n_steps, n_rhs,
        n_rejected, event_index, t_event):
    for k in prange(stop - start):
        i = start + k
        r = core(y0s[i], t0, t_end, params[i], t_eval, rtol, atol,
                 max_steps, first_step, keep_steps, Y[i], YF[i])
        status[i] = r[0]
        t_final[i] = r[1]
        n_filled[i] = r[2]
        n_steps[i] = r[3]
        n_rhs[i] = r[4]
        n_rejected[i] = r[5]
        event_index[i] = r[6]
        t_event[i] = r[7]
"""


@dataclass
class EnsembleResult:
    """Result of :func:`integrate_many` for N members.

    ``t``: the ``t_eval`` array (k,).  ``y``: (N, n, k) dense-output states;
    columns a member did not reach (it stopped early) are NaN, and
    ``n_filled[i]`` says how many leading columns member i filled.
    ``y_final`` (N, n) and ``t_final`` (N,): where each member stopped.
    ``status`` (N,): 0 reached t_end, 1 terminal event, -1 step too small,
    -2 max_steps exceeded, -3 non-finite state.  ``event_index``/``t_event``:
    -1/NaN unless the member stopped at an event.  ``n_steps``, ``n_rhs``,
    ``n_rejected``: per-member counters.
    """

    t: np.ndarray
    y: np.ndarray
    n_filled: np.ndarray
    t_final: np.ndarray
    y_final: np.ndarray
    status: np.ndarray
    event_index: np.ndarray
    t_event: np.ndarray
    n_steps: np.ndarray
    n_rhs: np.ndarray
    n_rejected: np.ndarray
    event_names: Tuple[str, ...] = ()
    t_span: Tuple[float, float] = (0.0, 0.0)
    max_steps: int = 10**8

    @property
    def success(self) -> np.ndarray:
        """Boolean (N,): member reached t_end or stopped at an event."""
        return self.status >= 0

    def __len__(self) -> int:
        return self.status.shape[0]

    def member(self, i: int) -> IntegrationResult:
        """Member ``i`` as an :class:`IntegrationResult` (``t``/``y`` = the
        filled ``t_eval`` points)."""
        st = int(self.status[i])
        k = int(self.n_filled[i])
        name = self.event_names[int(self.event_index[i])] if st == EVENT else None
        tf = float(self.t_final[i])
        return IntegrationResult(
            t=self.t[:k].copy(), y=self.y[i, :, :k].copy(), t_final=tf,
            y_final=self.y_final[i].copy(), status=st,
            message=_status_message(st, tf, name, self.max_steps, self.t_span[1]),
            event_name=name, n_steps=int(self.n_steps[i]), n_rhs=int(self.n_rhs[i]),
            n_rejected=int(self.n_rejected[i]), success=st >= 0,
            event_index=int(self.event_index[i]), t_event=float(self.t_event[i]))


def integrate_many(rhs, y0s, params, t_end, t_eval, rtol, atol, events=None,
                   n_events=0, progress=False, chunk=None, *, t0=0.0,
                   max_steps=10**8, first_step=None,
                   event_names=None) -> EnsembleResult:
    """Integrate N independent members from ``t0`` (default 0) to ``t_end``.

    Parameters
    ----------
    rhs : numba.njit ``rhs(t, y, p, out)``.
    y0s : (N, n) finite initial states.
    params : (N, m) finite parameters, or a single (m,) vector for all members.
    t_end : end time (> t0).  t_eval : sorted times in [t0, t_end] (or None).
    rtol, atol : as for :func:`symtop_gen.integrator.integrate`.
    events, n_events : optional terminal events, as for ``integrate``.
    progress : show a tqdm progress bar, updated after each chunk.
    chunk : members per compiled parallel call (default: all of them, or about
        1/50 of them, at least 4 per thread, when ``progress`` is set).
    t0, max_steps, first_step, event_names : as for ``integrate``.

    Member ``i`` gives bit-for-bit what ``integrate(rhs, y0s[i], (t0, t_end),
    params[i], rtol, atol, t_eval, events, n_events, max_steps=max_steps,
    first_step=first_step)`` gives.
    """
    _check_jitted("rhs", rhs)
    n_events = _check_n_events(events, n_events)
    names = _event_names(event_names, n_events)
    y0s = _float_array("y0s", y0s, 2)
    N, n = y0s.shape
    if n == 0:
        raise ValueError("y0s must have shape (N, n) with n >= 1")
    try:
        t0, t_end = _check_t_span((t0, t_end))
    except ValueError:
        raise ValueError(
            f"t0 and t_end must be finite with t_end > t0 (backward integration is "
            f"not supported); got t0={t0!r}, t_end={t_end!r}") from None
    rtol, atol = _check_tolerances(rtol, atol, n)
    t_eval_a = _check_t_eval(t_eval, t0, t_end)
    max_steps = _check_max_steps(max_steps)
    h0 = _check_first_step(first_step, t0, t_end)

    if params is None:
        params = np.empty((N, 0))
    p = np.array(params, dtype=np.float64)
    if p.ndim == 1:
        p = np.broadcast_to(p, (N, p.shape[0]))
    if p.ndim != 2 or p.shape[0] != N:
        raise ValueError(
            f"params must have shape (N, m) with N={N} (as y0s) or be a single 1-D "
            f"vector; got shape {np.shape(params)}")
    if not np.all(np.isfinite(p)):
        raise ValueError("params must contain only finite values (no NaN/inf)")
    p = np.ascontiguousarray(p)

    if chunk is None:
        if progress:
            chunk = max(4 * numba.get_num_threads(), math.ceil(N / 50))
        else:
            chunk = max(N, 1)
    if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
        raise ValueError(f"chunk must be an integer >= 1 or None; got {chunk!r}")
    chunk = int(chunk)

    k = t_eval_a.shape[0]
    Y = np.full((N, n, k), np.nan)
    YF = np.empty((N, n))
    status = np.zeros(N, dtype=np.int64)
    t_final = np.empty(N)
    n_filled = np.zeros(N, dtype=np.int64)
    n_steps = np.zeros(N, dtype=np.int64)
    n_rhs = np.zeros(N, dtype=np.int64)
    n_rejected = np.zeros(N, dtype=np.int64)
    event_index = np.full(N, -1, dtype=np.int64)
    t_event = np.full(N, np.nan)

    run = make_ensemble_solver(rhs, events, n_events, n_state=n if n <= 64 else None)
    bar = None
    if progress:
        from tqdm.auto import tqdm
        bar = tqdm(total=N, unit="member", desc="integrate_many")
    try:
        with numba.parallel_chunksize(1):
            for start in range(0, N, chunk):
                stop = min(N, start + chunk)
                run(y0s, p, np.int64(start), np.int64(stop), t0, t_end, t_eval_a,
                    rtol, atol, np.int64(max_steps), h0, False, Y, YF, status, t_final,
                    n_filled, n_steps, n_rhs, n_rejected, event_index, t_event)
                if bar is not None:
                    bar.update(stop - start)
    finally:
        if bar is not None:
            bar.close()

    return EnsembleResult(
        t=t_eval_a, y=Y, n_filled=n_filled, t_final=t_final, y_final=YF,
        status=status, event_index=event_index, t_event=t_event, n_steps=n_steps,
        n_rhs=n_rhs, n_rejected=n_rejected, event_names=names,
        t_span=(t0, t_end), max_steps=max_steps)
