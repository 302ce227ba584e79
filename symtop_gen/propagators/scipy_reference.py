"""The reference integrator: ``scipy.integrate.solve_ivp(method="DOP853")`` on the same
compiled right-hand side and validity events, behind the same call as
:func:`symtop_gen.propagators.dop853.integrate` (physics-free, plain arrays).

It is slow (a Python call per stage) and exists to check the compiled DOP853 against: on the
same problem both take the same steps up to round-off.  Events are terminal and fire when a
value goes from > 0 to <= 0, as in the compiled core; ``max_steps`` is not available in SciPy
and is ignored.
"""
import math

import numpy as np

from symtop_gen.propagators.dop853 import (IntegrationResult, _check_jitted, _check_n_events,
                                           _check_params, _check_t_eval, _check_t_span,
                                           _check_tolerances, _check_y0, _event_names)


def integrate(rhs, y0, t_span, params, rtol=1e-10, atol=1e-12, t_eval=None, events=None,
              n_events=0, event_names=None, max_steps=10 ** 8, first_step=None,
              keep_steps=False) -> IntegrationResult:
    """Integrate ``dy/dt = rhs(t, y, params)`` over ``t_span`` with SciPy's DOP853.

    Arguments and result as :func:`symtop_gen.propagators.dop853.integrate`; without
    ``t_eval`` the result holds SciPy's step points."""
    from scipy.integrate import solve_ivp
    _check_jitted("rhs", rhs)
    n_events = _check_n_events(events, n_events)
    names = _event_names(event_names, n_events)
    y0 = _check_y0(y0)
    t0, t_end = _check_t_span(t_span)
    rtol, atol = _check_tolerances(rtol, atol, y0.size)
    p = _check_params(params)
    t_eval_a = None if t_eval is None else _check_t_eval(t_eval, t0, t_end)
    n = y0.size
    buf = np.empty(n)
    ev = np.empty(max(n_events, 1))

    def f(t, y):
        rhs(t, y, p, buf)
        return buf.copy()

    def make_event(k):
        def e(t, y):
            events(t, y, p, ev)
            return ev[k]
        e.terminal = True
        e.direction = -1
        return e

    sol = solve_ivp(f, (t0, t_end), y0, method="DOP853", rtol=rtol, atol=atol, t_eval=t_eval_a,
                    events=[make_event(k) for k in range(n_events)] or None, dense_output=True,
                    first_step=first_step)
    k, t_final = -1, float(t_end)
    if sol.status == 1:
        k = next(i for i, te in enumerate(sol.t_events) if len(te))
        t_final = float(sol.t_events[k][0])
    elif sol.status < 0:
        t_final = float(sol.t[-1]) if sol.t.size else t0
    y_final = np.asarray(sol.sol(t_final)) if sol.sol is not None else y0.copy()
    event_name = names[k] if k >= 0 else None
    msg = sol.message if k < 0 else f"terminated by event '{event_name}' at t={t_final}"
    status = {0: 0, 1: 1}.get(int(sol.status), -1)
    steps = sol.sol.ts if sol.sol is not None else np.array([t0])
    return IntegrationResult(
        t=np.asarray(sol.t), y=np.asarray(sol.y), t_final=t_final, y_final=y_final,
        status=status, message=msg, event_name=event_name, n_steps=int(max(steps.size - 1, 0)),
        n_rhs=int(sol.nfev), n_rejected=0, success=status >= 0, event_index=k,
        t_event=t_final if k >= 0 else math.nan,
        t_steps=np.asarray(steps) if keep_steps else None,
        y_steps=np.asarray(sol.sol(steps)) if keep_steps else None)
