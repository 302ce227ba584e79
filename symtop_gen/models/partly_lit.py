"""Runtime for the partly lit shield: which torque form holds at a state, and
simulation across the lit / partly-lit boundary.

No physics here: the torques and right-hand sides are generated (generated/partly_lit.py from
derive/partly_lit.py).  This module picks the form and drives the integrator.

Simulation across the boundary (the choice made, documented in the README): the run is split
into segments at every crossing of the boundary Sun angle = alpha.  A fully lit segment is
integrated with the memo's fused right-hand side ``rhs_symtop`` and its validity events (so a
run that stays fully lit is, bit for bit, what it was before this module existed); a partly lit
segment with ``rhs_symtop_any`` (the lit-arc closed form) and the event "fully lit again".  At
a crossing the terminal event locates the boundary on the dense output (to 1e-12 max(1, |t|) s)
and the integrator restarts there, so no step straddles the kink (the torque is C^1 but not C^2
across the boundary: derive/partly_lit.py).  Each crossing is reported in
``SimulationResult.crossings`` as (t, "partly_lit" | "fully_lit"), the state entered.  The top
going dark (Sun angle >= 90 deg) still stops the run (``top_unlit``): the model assumes the body
is shielded, which is false there.
"""
from types import SimpleNamespace

import numba
import numpy as np

from symtop_gen.generated import partly_lit as GPL
from symtop_gen.generated import shield_torque as GS
from symtop_gen.models.shield import N_P, validity_events

PARTLY_LIT_EVENT_NAMES = ("shield_fully_lit", "top_unlit", "theta_singular")
MAX_STALLED_RESTARTS = 100  # consecutive boundary events without progress in t: grazing


def shadow_arc(sc, pb):
    """(gamma0, gamma_d, lit fraction): the cone's dark arc is gamma0 -+ gamma_d (rad)."""
    out = np.empty(3)
    GPL.shadow_arc(np.asarray(pb, dtype=np.float64), sc.geom, out)
    return out


def lit_state(sc, pb):
    """"fully_lit", "partly_lit" or "top_unlit" (the flat top dark: outside the model)."""
    m = np.empty(2)
    GS.lit_margins(np.asarray(pb, dtype=np.float64), sc.geom, m)
    if m[1] <= 0.0:
        return "top_unlit"
    return "fully_lit" if m[0] > 0.0 else "partly_lit"


@numba.njit(cache=True)
def partly_lit_events(t, y, p, out):
    """Events of a partly lit segment (> 0 while it goes on): out[0] = -(min cos chi over the
    cone) (<= 0: fully lit again), out[1] = cos chi of the top, out[2] = |sin theta| - THETA_MIN."""
    validity_events(y, p[2:5], p[5], p[N_P:], out)
    out[0] = -out[0]


def _segment(integrate, rhs, events, names, y0, t0, t_end, p, rtol, atol, t_eval, max_steps):
    r = integrate(rhs, y0, (t0, t_end), p, rtol=rtol, atol=atol, t_eval=t_eval, events=events,
                  n_events=3, event_names=names, max_steps=max_steps)
    return SimpleNamespace(t=r.t, y=r.y, t_final=r.t_final, y_final=r.y_final, status=r.status,
                           message=r.message, event_index=r.event_index if r.status == 1 else -1,
                           n_steps=r.n_steps, n_rhs=r.n_rhs)


def simulate_segments(sc, y0, t_end, p, rtol, atol, t_eval, integrate, max_steps):
    """Integrate from t = 0 to t_end, switching the torque form at each lit / partly-lit
    crossing (see the module docstring).  Returns a SimpleNamespace with the fields of
    SimulationResult (t, y, t_final, y_final, status, message, stop_reason, n_steps, n_rhs)
    and crossings [(t, state entered)].  ``integrate``: the integrator of each segment (the
    compiled DOP853's or SciPy's :func:`integrate`)."""
    from symtop_gen.models.shield import EVENT_NAMES, body_direction, fully_lit_functions
    P, p_hat = float(p[5]), np.asarray(p[2:5])
    lit = P == 0.0 or lit_state(sc, body_direction(y0[0], y0[1], y0[2], p_hat)) == "fully_lit"
    t0, y = 0.0, np.asarray(y0, dtype=np.float64)
    ts, ys, crossings = [], [], []
    n_steps = n_rhs = 0
    stalled = 0
    first = True
    while True:
        rhs, ev, names = (fully_lit_functions(p_hat) + (EVENT_NAMES,) if lit else
                          (GPL.rhs_symtop_any, partly_lit_events, PARTLY_LIT_EVENT_NAMES))
        te = None
        if t_eval is not None:
            te = t_eval[t_eval >= t0] if first else t_eval[t_eval > t0]
        s = _segment(integrate, rhs, ev, names, y, t0, t_end, p, rtol, atol, te, max(max_steps - n_steps, 1))
        n_steps += s.n_steps
        n_rhs += s.n_rhs
        k0 = 0 if (first or t_eval is not None) else 1     # drop the repeated restart point
        ts.append(np.asarray(s.t)[k0:])
        ys.append(np.asarray(s.y)[:, k0:])
        first = False
        if s.status == 1 and s.event_index == 0 and s.t_final < t_end:
            stalled = stalled + 1 if s.t_final <= t0 else 0
            crossings.append((float(s.t_final), "partly_lit" if lit else "fully_lit"))
            t0, y, lit = float(s.t_final), np.array(s.y_final, dtype=np.float64), not lit
            if stalled < MAX_STALLED_RESTARTS:
                continue
            msg = (f"stopped at t={t0}: {stalled} boundary crossings without progress in t "
                   "(the Sun angle grazes the cone angle)")
            return SimpleNamespace(t=np.concatenate(ts), y=np.concatenate(ys, axis=1),
                                   t_final=t0, y_final=y, status=1, message=msg,
                                   stop_reason="shield_boundary_grazing", n_steps=n_steps,
                                   n_rhs=n_rhs, crossings=crossings)
        reason = names[s.event_index] if s.status == 1 and s.event_index >= 0 else None
        msg = s.message
        if crossings:
            msg += f"; crossed the lit / partly-lit boundary {len(crossings)} times"
        return SimpleNamespace(t=np.concatenate(ts), y=np.concatenate(ys, axis=1),
                               t_final=float(s.t_final), y_final=np.array(s.y_final),
                               status=int(s.status), message=msg, stop_reason=reason,
                               n_steps=n_steps, n_rhs=n_rhs, crossings=crossings)
