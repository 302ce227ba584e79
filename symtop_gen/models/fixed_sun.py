"""The memo's model: the symmetric top under a fixed pressure direction p_hat (memo eqs. 18,
51-54), integrated by the compiled DOP853 or SciPy's."""
import numpy as np

from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models.shield import (EVENT_NAMES, _check_sc, _drift, body_direction, check_lit,
                                      fully_lit_functions, params_vector, symtop_events)
from symtop_gen.models.spacecraft import check_pressure, check_state, check_t_end, check_t_eval, check_unit_vector
from symtop_gen.result import SimulationResult


def simulate(sc, y0, t_end, p_hat, P, rtol=1e-10, atol=1e-12, t_eval=None, method="compiled",
             max_steps=10 ** 8, partly_lit="continue", formulation="euler"):
    """Integrate memo eqs. (18), (51)-(54) from t = 0 to t_end (s).

    method "compiled" (default) is symtop_gen.propagators.dop853's numba DOP853; "scipy" is
    scipy.integrate.solve_ivp(method="DOP853") on the same generated RHS.  The run stops with
    a clear reason (result.stop_reason, result.message) where the model stops being valid:
    the top unlit, theta reaching 0 or pi.

    partly_lit "continue" (default, issue 4.2): the run goes on through the lit / partly-lit
    boundary (Sun angle = alpha) with the torque form that holds on each side, restarting the
    integrator at each crossing (symtop_gen.models.partly_lit); result.crossings lists them.  "stop": the
    memo's model only -- the run stops at the boundary (stop_reason "shield_partly_lit"), as
    simulate_many does.

    formulation "euler" (default): Euler angles as above.  "quaternion" or "auto" (issue 4.5):
    symtop_gen.general.simulate_general -- quaternion + body rates throughout, or Euler angles
    switching to quaternions near theta = 0, pi; fully lit model (those stop at
    "shield_partly_lit"), method "compiled" only."""
    if formulation != "euler":  # issue 4.5
        from symtop_gen.models.general_body import FORMULATIONS, simulate_general
        if formulation not in FORMULATIONS:
            raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
        if method != "compiled":
            raise ValueError(f"method must be 'compiled' with formulation={formulation!r}, got {method!r}")
        _check_sc(sc)
        return simulate_general(sc, y0, t_end, p_hat, P, rtol=rtol, atol=atol, t_eval=t_eval,
                                formulation=formulation, max_steps=max_steps)
    _check_sc(sc)
    y0 = check_state(y0)
    t_end = check_t_end(t_end)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if method not in ("compiled", "scipy"):
        raise ValueError(f"method must be 'compiled' or 'scipy', got {method!r}")
    if partly_lit not in ("continue", "stop"):
        raise ValueError(f"partly_lit must be 'continue' or 'stop', got {partly_lit!r}")
    if P > 0:
        check_lit(sc, body_direction(y0[0], y0[1], y0[2], p_hat),
                  "top" if partly_lit == "continue" else "total")
    p = params_vector(sc, p_hat, P)
    t_eval = check_t_eval(t_eval, t_end)
    if partly_lit == "continue":
        from symtop_gen.models.partly_lit import simulate_segments
        s = simulate_segments(sc, y0, t_end, p, rtol, atol, t_eval, method, max_steps)
        res = SimulationResult(s.t, s.y, s.t_final, s.y_final, s.status, s.message,
                               s.stop_reason, s.n_steps, s.n_rhs, method, crossings=s.crossings)
    elif method == "compiled":
        from symtop_gen.propagators.dop853 import integrate
        rhs_fn, events_fn = fully_lit_functions(p_hat)
        r = integrate(rhs_fn, y0, (0.0, t_end), p, rtol=rtol, atol=atol, t_eval=t_eval,
                      events=events_fn, n_events=3, event_names=EVENT_NAMES,
                      max_steps=max_steps)
        res = SimulationResult(r.t, r.y, r.t_final, r.y_final, r.status, r.message,
                               r.event_name, r.n_steps, r.n_rhs, method)
    else:
        res = _simulate_scipy(y0, t_end, p, rtol, atol, t_eval)
    res.drift = _drift(sc, y0, res.y_final, P, p_hat)
    return res


def _simulate_scipy(y0, t_end, p, rtol, atol, t_eval):
    from scipy.integrate import solve_ivp
    buf = np.empty(6)
    ev = np.empty(3)

    def f(t, y):
        GR.rhs_symtop(t, y, p, buf)
        return buf.copy()

    def make_event(k):
        def e(t, y):
            symtop_events(t, y, p, ev)
            return ev[k]
        e.terminal = True
        e.direction = -1
        return e

    sol = solve_ivp(f, (0.0, t_end), y0, method="DOP853", rtol=rtol, atol=atol, t_eval=t_eval,
                    events=[make_event(k) for k in range(3)], dense_output=True)
    reason, t_final = None, float(t_end)
    if sol.status == 1:
        k = next(i for i, te in enumerate(sol.t_events) if len(te))
        reason, t_final = EVENT_NAMES[k], float(sol.t_events[k][0])
    y_final = np.asarray(sol.sol(t_final))
    msg = sol.message if reason is None else f"terminated by event '{reason}' at t={t_final}"
    return SimulationResult(sol.t, sol.y, t_final, y_final, int(sol.status), msg, reason,
                            int(len(sol.t)), int(sol.nfev), "scipy")
