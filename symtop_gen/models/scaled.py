"""Long, accurate runs in the better-scaled state (issue 3): ``simulate_scaled``.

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
from symtop_gen.models.shield import EVENT_NAMES, N_P, _check_sc, _drift, body_direction, check_lit, invariants, params_vector
from symtop_gen.result import SimulationResult
from symtop_gen.design import precession_rate
from symtop_gen.models.spacecraft import THETA_MIN
from symtop_gen.models.spacecraft import (_finite, check_pressure, check_state, check_t_end, check_t_eval,
                                   check_unit_vector)

__all__ = ["simulate_scaled", "default_mean_rates"]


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
        check_lit(sc, body_direction(y0[0], y0[1], y0[2], p_hat))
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
                    mean_rates=None, max_steps=10 ** 8):
    """Integrate memo eqs. (18), (51)-(54) from t = 0 to t_end (s) in the scaled state.

    Arguments as :func:`symtop_gen.simulate` (defaults tighter: rtol 1e-13, atol 1e-15, which
    this state can use); mean_rates = (W_phi, W_psi) in rad/s, default
    :func:`default_mean_rates`.  Returns a SimulationResult in the plain state, method
    "compiled-scaled"."""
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
                           r.n_steps, r.n_rhs, "compiled-scaled")
    res.drift = _drift(sc, y0, y_final, P, p_hat)
    res.mean_rates = (float(w[0]), float(w[1]))
    return res
