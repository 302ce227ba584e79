"""The memo's model: the symmetric top under a fixed pressure direction p_hat (memo eqs. 18,
51-54), on any integrator with the :func:`symtop_gen.propagators.dop853.integrate` call.

No physics here: the right-hand side and events are generated (``fully_lit_functions``); this
module validates the state against the model and picks the torque form.
"""
from symtop_gen.models.shield import (EVENT_NAMES, _drift, body_direction, check_lit,
                                      fully_lit_functions, params_vector)
from symtop_gen.models.spacecraft import check_state, check_t_end, check_t_eval
from symtop_gen.result import SimulationResult

PARTLY_LIT_MODES = ("continue", "stop")


def run(sc, y0, t_end, p_hat, P, integrate, rtol, atol, t_eval, max_steps, partly_lit,
        method):
    """Integrate memo eqs. (18), (51)-(54) from t = 0 to t_end (s) with ``integrate``.

    The run stops with a reason where the model stops being valid: the top unlit, theta at 0
    or pi.  partly_lit "continue": through the lit / partly-lit boundary (Sun angle = alpha)
    with the torque form that holds on each side (symtop_gen.models.partly_lit), restarting at
    each crossing; "stop": the memo's model only, stopping at the boundary
    (stop_reason "shield_partly_lit")."""
    y0 = check_state(y0)
    t_end = check_t_end(t_end)
    if partly_lit not in PARTLY_LIT_MODES:
        raise ValueError(f"partly_lit must be one of {PARTLY_LIT_MODES}, got {partly_lit!r}")
    if P > 0:
        check_lit(sc, body_direction(y0[0], y0[1], y0[2], p_hat),
                  "top" if partly_lit == "continue" else "total", "y0 / p_hat")
    p = params_vector(sc, p_hat, P)
    t_eval = check_t_eval(t_eval, t_end)
    if partly_lit == "continue":
        from symtop_gen.models.partly_lit import simulate_segments
        s = simulate_segments(sc, y0, t_end, p, rtol, atol, t_eval, integrate, max_steps)
        res = SimulationResult(s.t, s.y, s.t_final, s.y_final, s.status, s.message,
                               s.stop_reason, s.n_steps, s.n_rhs, method, crossings=s.crossings)
    else:
        rhs_fn, events_fn = fully_lit_functions(p_hat)
        r = integrate(rhs_fn, y0, (0.0, t_end), p, rtol=rtol, atol=atol, t_eval=t_eval,
                      events=events_fn, n_events=3, event_names=EVENT_NAMES,
                      max_steps=max_steps)
        res = SimulationResult(r.t, r.y, r.t_final, r.y_final, r.status, r.message,
                               r.event_name, r.n_steps, r.n_rhs, method)
    res.drift = _drift(sc, y0, res.y_final, P, p_hat)
    return res
