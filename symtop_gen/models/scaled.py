"""Long, accurate runs in the better-scaled state: ``simulate_scaled``.

The compiled DOP853 integrates generated/scaled_state.py's ``rhs_scaled``: the state
(v, theta, u, v', theta', u') with phi = v + W_phi t, psi = u + W_psi t (derive/scaled_state.py).
With the mean rates taken out the angles stay small, so the error norm is no longer swamped by
psi (~1.6e5 rad after a year for a 20-minute spinner) and the round-off no longer grows with it.
Results are returned in the plain state, with the same events, stop reasons and drift report as
:func:`symtop_gen.simulate` with ``partly_lit="stop"`` (the memo's fully lit model: the
run stops where the shield stops being fully lit).

Default mean rates: W_phi = memo eq. (57) (``precession_rate``) at the initial state for the
specular model with P > 0, else the initial phi'; W_psi from the axial integral (memo eq. 20).
Any constant rates are exact (the substitution is an identity); good ones keep v, u small.
"""

import numba
import numpy as np

from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.models.shield import EVENT_NAMES, N_P, _check_sc, _drift, body_direction, check_lit, invariants, params_vector
from symtop_gen.result import SimulationResult
from symtop_gen.design import precession_rate
from symtop_gen.models.spacecraft import THETA_MIN
from symtop_gen.propagators.taylor import (EVENT, _check_tol, make_taylor_solver, status_message,
                                           taylor_order)
from symtop_gen.models.spacecraft import (_finite, check_pressure, check_state, check_t_end, check_t_eval,
                                   check_unit_vector)

__all__ = ["simulate_scaled", "run_taylor", "default_mean_rates"]


@numba.njit(cache=True)
def scaled_events(t, y, p, out):
    """symtop_events at the plain state; p = PARAMS + (W_phi, W_psi) + geom."""
    GX.validity_margins_scaled(t, y, p[N_P:N_P + 2], p[2:5], p[N_P + 2:], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def default_mean_rates(sc, y0, p_hat, P):
    """(W_phi, W_psi), rad/s: eq. (57) at y0 (specular, P > 0, else y0's phi') and the axial
    integral's spin rate."""
    w_phi = float(y0[3])
    if P > 0 and not (sc.diffuse_cone or sc.diffuse_top) and y0[5] != 0.0:
        w_phi = precession_rate(sc, y0[1], y0[5], p_hat, P, phi=y0[0])
    w_psi = float(GX.spin_mean_rate(float(y0[1]), float(invariants(sc, y0)[0]), w_phi))
    return w_phi, w_psi


def scaled_problem(sc, y0, t_end, p_hat, P, t_eval, mean_rates):
    """The validated inputs of a scaled-state run and its set-up, shared by simulate_scaled and
    simulate_taylor: (y0, t_end, p_hat, P, t_eval, w, p, ys0) with w = (W_phi, W_psi) (given or
    default_mean_rates), p = PARAMS + w + geom and ys0 the scaled initial state."""
    _check_sc(sc)
    y0 = check_state(y0)
    t_end = check_t_end(t_end)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if P > 0:
        check_lit(sc, body_direction(y0[0], y0[1], y0[2], p_hat), name="y0 / p_hat")
    t_eval = check_t_eval(t_eval, t_end)
    if mean_rates is None:
        w = default_mean_rates(sc, y0, p_hat, P)
    else:
        w = tuple(np.asarray(mean_rates, dtype=np.float64).ravel())
        if len(w) != 2:
            raise ValueError(f"mean_rates must be (W_phi, W_psi) in rad/s, got {mean_rates!r}")
        w = (_finite("mean_rates[0] (W_phi)", w[0]), _finite("mean_rates[1] (W_psi)", w[1]))
    w = np.array(w, dtype=np.float64)
    pv = params_vector(sc, p_hat, P)
    p = np.concatenate([pv[:N_P], w, pv[N_P:]])
    ys0 = np.empty(6)
    GX.from_plain(0.0, y0, w, ys0)
    return y0, t_end, p_hat, P, t_eval, w, p, ys0


def plain_columns(t, ys, w):
    """The plain states (6, k) of the scaled states ys (6, k) at the times t (k,)."""
    y = np.empty_like(ys)
    col = np.empty(6)
    for j in range(ys.shape[1]):
        GX.to_plain(float(t[j]), np.ascontiguousarray(ys[:, j]), w, col)
        y[:, j] = col
    return y


def simulate_scaled(sc, y0, t_end, p_hat, P, rtol=1e-13, atol=1e-15, t_eval=None,
                    mean_rates=None, max_steps=10 ** 8, integrate=None, method="compiled"):
    """Integrate memo eqs. (18), (51)-(54) from t = 0 to t_end (s) in the scaled state.

    Arguments as :func:`symtop_gen.simulate` (defaults tighter: rtol 1e-13, atol 1e-15, which
    this state can use); mean_rates = (W_phi, W_psi) in rad/s, default
    :func:`default_mean_rates`.  Returns a SimulationResult in the plain state, method
    "compiled-scaled"."""
    if integrate is None:
        from symtop_gen.propagators.dop853 import integrate
    y0, t_end, p_hat, P, t_eval, w, p, ys0 = scaled_problem(sc, y0, t_end, p_hat, P, t_eval,
                                                            mean_rates)
    r = integrate(GX.rhs_scaled, ys0, (0.0, t_end), p, rtol=rtol, atol=atol, t_eval=t_eval,
                  events=scaled_events, n_events=3, event_names=EVENT_NAMES, max_steps=max_steps)
    y_final = np.empty(6)
    GX.to_plain(r.t_final, r.y_final, w, y_final)
    y = plain_columns(r.t, r.y, w)
    if t_eval is None:
        y[:, 0] = y0
    res = SimulationResult(r.t, y, r.t_final, y_final, r.status, r.message, r.event_name,
                           r.n_steps, r.n_rhs, f"{method}-scaled")
    res.drift = _drift(sc, y0, y_final, P, p_hat)
    res.mean_rates = (float(w[0]), float(w[1]))
    return res


@numba.njit(cache=True)
def events_z(t, y, p, out):
    """The validity events of scaled_events for p_hat along Z, from generated
    validity_margins_z; p = PARAMS + (W_phi, W_psi) + (sin alpha, cos alpha)."""
    GT.validity_margins_z(y, p[2:5], p[N_P + 2:N_P + 4], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def run_taylor(sc, y0, t_end, p_hat, P, tol=2.0 ** -52, t_eval=None, mean_rates=None,
                    max_steps=10 ** 8, time_unit=1.0):
    """Integrate memo eqs. (18), (51)-(54) from t = 0 to t_end (s) with an adaptive Taylor
    method on the scaled state (phi = v + W_phi t, psi = u + W_psi t; beyond the memo).

    The recurrences are generated from the derivation (generated/taylor_scaled.py).  Arguments
    as :func:`simulate_scaled`; tol in TOL_RANGE sets the order
    (``taylor_order``), time_unit (s, > 0) the time unit of the step-size norm (rates weighted
    by it).  Stops where the fully lit model stops holding (stop_reason as simulate_scaled).
    Returns a SimulationResult in the plain state, method "taylor-scaled"; n_rhs counts
    coefficient-kernel calls; extra attributes mean_rates, order, h_range (s)."""
    y0, t_end, p_hat, P, t_eval, w, p, ys0 = scaled_problem(sc, y0, t_end, p_hat, P, t_eval,
                                                            mean_rates)
    tol = _check_tol(tol)
    T = _finite("time_unit", time_unit)
    if not T > 0:
        raise ValueError(f"time_unit must be > 0 s (valid range (0, inf)), got {time_unit!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise ValueError(f"max_steps must be an integer >= 1, got {max_steps!r}")
    order = taylor_order(tol)
    weights = np.array([1.0, 1.0, 1.0, T, T, T])
    te = np.empty(0) if t_eval is None else np.ascontiguousarray(t_eval, dtype=np.float64)
    # p_hat along Z (or no pressure): the kernel with p_X = p_Y = 0 substituted (fewer
    # operations), unrolled when generated for this order
    name = "taylor_scaled_z" if (P == 0.0 or p_hat[0] == p_hat[1] == 0.0) else "taylor_scaled"
    from symtop_gen.generated import taylor_unrolled as GU   # ~200 kB: only when used
    kernel = (getattr(GU, f"{name}_{order}") if order in GU.UNROLLED.get(name, ())
              else getattr(GT, name))
    if name == "taylor_scaled_z" and p_hat[0] == p_hat[1] == 0.0:
        events = events_z                 # the margins with p_X = p_Y = 0 (psi- and phi-free)
        g = np.empty(2)
        GT.alpha_trig(sc.geom, g)
        p = np.concatenate([p[:N_P + 2], g])
    else:
        events = scaled_events
    core = make_taylor_solver(kernel, GT.N_ROWS, events, 3)
    y_eval = np.full((6, te.size), np.nan)
    y_fin = np.empty(6)
    status, t_final, n_filled, n_steps, ev, h_min, h_max = core(
        ys0, 0.0, t_end, p, np.int64(order), weights, te, np.int64(max_steps), y_eval, y_fin)
    status, t_final = int(status), float(t_final)
    reason = EVENT_NAMES[ev] if status == EVENT else None
    msg = status_message(status, t_final, reason, max_steps, t_end)
    y_final = np.empty(6)
    GX.to_plain(t_final, y_fin, w, y_final)
    if t_eval is None:
        t_out = np.array([0.0, t_final])
        ys = np.stack([ys0, y_fin], axis=1)
    else:
        t_out = te[:n_filled].copy()
        ys = y_eval[:, :n_filled]
    y = plain_columns(t_out, ys, w)
    if t_eval is None:
        y[:, 0] = y0
        y[:, 1] = y_final
    res = SimulationResult(t_out, y, t_final, y_final, status, msg, reason, int(n_steps),
                           int(n_steps), "taylor-scaled")
    res.drift = _drift(sc, y0, y_final, P, p_hat)
    res.mean_rates = (float(w[0]), float(w[1]))
    res.order = order
    res.h_range = (float(h_min), float(h_max))
    return res
