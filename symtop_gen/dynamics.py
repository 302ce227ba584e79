"""Thin runtime over generated/: torques, right-hand sides, simulation.

No physics is written here: every formula is a generated function (generated/*.py, produced by
``make derive`` from derive/).  This module validates inputs, packs parameter vectors, detects
states outside the formulas' validity, and drives the integrators.

Frames: ``p_hat`` is the unit direction of momentum flow (away from the Sun) in reference-frame
components; torques are in body components; y = (phi, theta, psi, phi', theta', psi').
"""
import math
from dataclasses import dataclass, field
from typing import Optional

import numba
import numpy as np

from generated import constants as C
from generated import invariants as GI
from generated import precession as GP
from generated import shield_torque as GS
from generated import symtop_rhs as GR
from generated import partly_lit as GPL   # issue 4.2: partly lit shield
from symtop_gen.spacecraft import (THETA_MIN, Spacecraft, check_pressure, check_state,
                                   check_t_end, check_t_eval, check_theta, check_unit_vector,
                                   _finite)

PARTS = ("cone", "top", "total")
N_P = len(C.PARAMS)          # the fused RHS's own parameters; geom follows them
EVENT_NAMES = ("shield_partly_lit", "top_unlit", "theta_singular")


def _check_sc(sc):
    if not isinstance(sc, Spacecraft):
        raise ValueError(f"sc must be a symtop_gen.Spacecraft, got {type(sc).__name__}")
    return sc


def body_direction(phi, theta, psi, p_hat):
    """memo eq. (37): p_hat in body components."""
    out = np.empty(3)
    GS.body_direction(np.array([phi, theta, psi], dtype=np.float64), p_hat, out)
    return out


def lit_margins(sc, pb):
    """(min cos chi over the cone, cos chi of the top), memo eq. (33)."""
    out = np.empty(2)
    GS.lit_margins(pb, sc.geom, out)
    return out


def sun_angle(pb):
    """Angle between the body z axis and the Sun (-p_hat), rad."""
    return math.acos(max(-1.0, min(1.0, -float(pb[2]))))


def check_lit(sc, pb, part="total"):
    """Raise ValueError if the closed forms of memo eqs. (47), (49) do not hold at this state."""
    m = lit_margins(sc, pb)
    xi = sun_angle(pb)
    if m[1] <= 0.0:
        raise ValueError(
            f"p_hat: the flat top is unlit (Sun angle {math.degrees(xi):.3f} deg >= 90 deg); the "
            "model assumes the body is shielded, valid range: Sun angle in [0, 90) deg")
    if part != "top" and m[0] <= 0.0:
        raise ValueError(
            f"p_hat: the shield is not fully lit (Sun angle {math.degrees(xi):.4f} deg >= cone "
            f"angle alpha = {math.degrees(sc.alpha):.4f} deg); the fully lit closed form (memo "
            "eqs. 33, 47) is valid for Sun angle < alpha")


def torque(sc, phi, theta, psi, p_hat, P, part="total"):
    """Body-frame torque (N m, shape (3,)) of pressure P (N/m^2) flowing along p_hat (ref frame).

    part: "cone" (memo eq. 47), "top" (eq. 49) or "total".  A partly lit shield (Sun angle >
    alpha) uses the lit-arc closed form (issue 4.2, generated/partly_lit.py).  Raises ValueError
    where the model is invalid: the flat top unlit (the body is no longer shielded)."""
    _check_sc(sc)
    if part not in PARTS:
        raise ValueError(f"part must be one of {PARTS}, got {part!r}")
    phi, theta, psi = (_finite(n, v) for n, v in (("phi", phi), ("theta", theta), ("psi", psi)))
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    pb = body_direction(phi, theta, psi, p_hat)
    check_lit(sc, pb, "top")
    out = np.empty(3)
    fn = {"cone": GS.torque_cone, "top": GS.torque_top, "total": GS.torque_total}[part]
    if part != "top" and lit_margins(sc, pb)[0] <= 0.0:        # partly lit (issue 4.2)
        fn = {"cone": GPL.torque_cone_partial, "total": GPL.torque_total_any}[part]
    fn(pb, sc.geom, P, out)
    return out


def params_vector(sc, p_hat, P):
    """Parameters of generated rhs_symtop (constants.PARAMS) followed by geom (for events)."""
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    head = np.array([sc.I_xy, sc.I_z, p_hat[0], p_hat[1], p_hat[2], P, k[0], k[1]])
    return np.concatenate([head, sc.geom])


def rhs(t, y, sc, p_hat, P):
    """dy/dt, shape (6,): memo eqs. (18), (51)-(54) with the shield and top (partly lit shield:
    generated rhs_symtop_any, issue 4.2; the top must be lit)."""
    _check_sc(sc)
    _finite("t", t)
    y = check_state(y)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    fn = fully_lit_functions(p_hat)[0]
    if P > 0:
        pb = body_direction(y[0], y[1], y[2], p_hat)
        check_lit(sc, pb, "top")
        if lit_margins(sc, pb)[0] <= 0.0:                      # partly lit (issue 4.2)
            fn = GPL.rhs_symtop_any
    out = np.empty(6)
    fn(float(t), y, params_vector(sc, p_hat, P), out)
    return out


@numba.njit(cache=True)
def validity_events(y, p_ref, P, geom, out):
    """out = (min cos chi on the cone, cos chi of the top, |sin theta| - THETA_MIN): the fully
    lit Euler-angle model holds while all three are > 0 (the lit ones only matter if P > 0)."""
    GS.validity_margins(y, p_ref, geom, out)        # generated: memo eq. (33), |sin theta|
    if not P > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


@numba.njit(cache=True)
def symtop_events(t, y, p, out):
    """Validity events of the fully lit Euler-angle model (> 0 while valid), p as rhs_symtop's."""
    validity_events(y, p[2:5], p[5], p[N_P:], out)


@numba.njit(cache=True)
def symtop_events_z(t, y, p, out):
    """symtop_events for p_hat along Z (p[2] = p[3] = 0): the generated margins with
    p_X = p_Y = 0 substituted (no phi, two libm calls fewer)."""
    GS.validity_margins_z(y, p[2:5], p[N_P:], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def along_z(p_hat):
    """True when p_hat is exactly along the reference Z axis (p_X = p_Y = 0)."""
    return float(p_hat[0]) == 0.0 and float(p_hat[1]) == 0.0


def fully_lit_functions(p_hat):
    """(rhs, events) of the fully lit model (memo eqs. 18, 51-54) for this p_hat: generated
    rhs_symtop_z / validity_margins_z (p_X = p_Y = 0 substituted: phi drops out, 41 operations
    and two libm calls instead of 59 and four) when p_hat is along Z, else rhs_symtop.  Chosen
    here, per run, not by a branch inside compiled code (which would keep the compiler from
    inlining either)."""
    return fully_lit_pair(along_z(p_hat))


def fully_lit_pair(p_along_z):
    """(rhs, events): the p_hat-along-Z pair if p_along_z, else the general one."""
    return (GR.rhs_symtop_z, symtop_events_z) if p_along_z else (GR.rhs_symtop, symtop_events)


def nulling_angle(sc, tol=1e-13):
    """memo eqs. (60)-(61): the cone angle alpha (rad) nulling the precession, the root of
    G(alpha) = 0 nearest below pi/2.  Raises ValueError when there is none in (0, pi/2]."""
    _check_sc(sc)
    if sc.diffuse_cone or sc.diffuse_top:
        raise ValueError("sc: nulling_angle (memo eq. 61) is derived for the specular model; "
                         "diffuse_cone and diffuse_top must be 0")
    g = sc.geom[[0, 1, 2, 3, 4, 5]]
    out = np.empty(2)

    def f(al):
        GP.nulling_residual(al, g, out)
        return out[0], out[1]

    grid = np.linspace(math.pi / 2, 1e-6, 4001)
    prev = f(grid[0])[0]
    if prev == 0.0:
        return math.pi / 2
    for lo, hi in zip(grid[1:], grid[:-1]):
        cur = f(lo)[0]
        if cur == 0.0 or (cur > 0) != (prev > 0):
            from scipy.optimize import brentq
            root = brentq(lambda al: f(al)[0], lo, hi, xtol=tol, rtol=4 * np.finfo(float).eps)
            return float(root)
        prev = cur
    raise ValueError("sc: no cone angle alpha in (0, pi/2] nulls the precession for this "
                     "geometry (G(alpha) of memo eq. 61 has no root there)")


def precession_rate(sc, theta, spin_rate, p_hat, P, phi=0.0):
    """memo eq. (57): the fast-top precession rate Omega_phi (rad/s) at inclination theta,
    node phi, spin rate Omega_psi = psi' (rad/s), for the fully lit shield (specular model)."""
    _check_sc(sc)
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero (the fast-top result, memo eq. 57, divides by it)")
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    phi = _finite("phi", phi)
    pb = body_direction(phi, theta, 0.0, p_hat)
    check_lit(sc, pb)
    if sc.diffuse_cone or sc.diffuse_top:
        raise ValueError("sc: precession_rate (memo eq. 57) is derived for the specular model; "
                         "diffuse_cone and diffuse_top must be 0")
    return float(GP.precession_rate(theta, phi, spin_rate, sc.geom, sc.inertia, p_hat, P))


def invariants(sc, y):
    """(Omega_z, kinetic energy, |L|, L_ref x, y, z) at state y (memo eqs. 14, 20)."""
    out = np.empty(6)
    GI.invariants(np.asarray(y, dtype=np.float64), sc.inertia, out)
    return out


@dataclass
class SimulationResult:
    """t (s), y (6, len(t)), final state, status and reason, counters, conserved-quantity drift."""
    t: np.ndarray
    y: np.ndarray
    t_final: float
    y_final: np.ndarray
    status: int
    message: str
    stop_reason: Optional[str]
    n_steps: int
    n_rhs: int
    method: str
    drift: dict = field(default_factory=dict)
    crossings: list = field(default_factory=list)   # [(t, "partly_lit"|"fully_lit")], issue 4.2

    @property
    def success(self):
        return self.status >= 0


def _drift(sc, y0, y1, P):
    i0, i1 = invariants(sc, y0), invariants(sc, y1)
    rel = lambda a, b: abs(b - a) / max(abs(a), 1e-300)  # noqa: E731
    d = {"axial_rate": rel(i0[0], i1[0])}          # K_z = 0 for the shield torques (eq. 20)
    if P == 0.0:
        d["energy"] = rel(i0[1], i1[1])
        d["angular_momentum"] = rel(i0[2], i1[2])
    return d


def simulate(sc, y0, t_end, p_hat, P, rtol=1e-10, atol=1e-12, t_eval=None, method="compiled",
             max_steps=10 ** 8, partly_lit="continue", formulation="euler"):
    """Integrate memo eqs. (18), (51)-(54) from t = 0 to t_end (s).

    method "compiled" (default) is symtop_gen.integrator's numba DOP853; "scipy" is
    scipy.integrate.solve_ivp(method="DOP853") on the same generated RHS.  The run stops with
    a clear reason (result.stop_reason, result.message) where the model stops being valid:
    the top unlit, theta reaching 0 or pi.

    partly_lit "continue" (default, issue 4.2): the run goes on through the lit / partly-lit
    boundary (Sun angle = alpha) with the torque form that holds on each side, restarting the
    integrator at each crossing (symtop_gen.shadow); result.crossings lists them.  "stop": the
    memo's model only -- the run stops at the boundary (stop_reason "shield_partly_lit"), as
    simulate_many does.

    formulation "euler" (default): Euler angles as above.  "quaternion" or "auto" (issue 4.5):
    symtop_gen.general.simulate_general -- quaternion + body rates throughout, or Euler angles
    switching to quaternions near theta = 0, pi; fully lit model (those stop at
    "shield_partly_lit"), method "compiled" only."""
    if formulation != "euler":  # issue 4.5
        from symtop_gen.general import FORMULATIONS, simulate_general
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
        from symtop_gen.shadow import simulate_segments
        s = simulate_segments(sc, y0, t_end, p, rtol, atol, t_eval, method, max_steps)
        res = SimulationResult(s.t, s.y, s.t_final, s.y_final, s.status, s.message,
                               s.stop_reason, s.n_steps, s.n_rhs, method, crossings=s.crossings)
    elif method == "compiled":
        from symtop_gen.integrator import integrate
        rhs_fn, events_fn = fully_lit_functions(p_hat)
        r = integrate(rhs_fn, y0, (0.0, t_end), p, rtol=rtol, atol=atol, t_eval=t_eval,
                      events=events_fn, n_events=3, event_names=EVENT_NAMES,
                      max_steps=max_steps)
        res = SimulationResult(r.t, r.y, r.t_final, r.y_final, r.status, r.message,
                               r.event_name, r.n_steps, r.n_rhs, method)
    else:
        res = _simulate_scipy(y0, t_end, p, rtol, atol, t_eval)
    res.drift = _drift(sc, y0, res.y_final, P)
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


def cone_angle_for(sc, precession_period, theta, spin_rate, p_hat, P, phi=0.0):
    """The cone angle alpha (rad) giving a wanted precession period (s) by memo eq. (57)
    (beyond the memo, issue 4): the inverse of precession_rate in alpha.

    precession_period is signed: > 0 for precession in the sense of the flat shield's
    (alpha = pi/2), < 0 for the opposite sense; the nulling angle is the infinite-period case.
    Only shields fully lit at this Sun angle are considered (alpha above the Sun angle); of
    several solutions the one nearest pi/2 is returned.  ValueError when none exists."""
    _check_sc(sc)
    T = _finite("precession_period", precession_period)
    if T == 0.0:
        raise ValueError("precession_period must be nonzero (s); use nulling_angle for an "
                         "infinite period")
    theta = check_theta(theta)
    spin_rate = _finite("spin_rate", spin_rate)
    if spin_rate == 0.0:
        raise ValueError("spin_rate must be nonzero")
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    pb = body_direction(phi, theta, 0.0, p_hat)
    xi = sun_angle(pb)
    if xi >= math.pi / 2:
        raise ValueError("theta/p_hat: the flat top is unlit at this Sun angle "
                         f"({math.degrees(xi):.3f} deg >= 90 deg)")
    flat_sense = math.copysign(1.0, precession_rate(sc.replace(alpha=math.pi / 2), theta,
                                                   spin_rate, p_hat, P, phi))
    want = flat_sense * 2 * math.pi / T
    g = sc.geom.copy()

    def f(al):
        g[3] = al
        return GP.precession_rate(theta, phi, spin_rate, g, sc.inertia, p_hat, P) - want

    lo_lim = xi + 1e-9
    grid = np.linspace(math.pi / 2, lo_lim, 2001)
    prev = f(grid[0])
    if prev == 0.0:
        return math.pi / 2
    from scipy.optimize import brentq
    for lo, hi in zip(grid[1:], grid[:-1]):
        cur = f(lo)
        if (cur > 0) != (prev > 0):
            return float(brentq(f, lo, hi, xtol=1e-14, rtol=4 * np.finfo(float).eps))
        prev = cur
    raise ValueError(
        f"precession_period: no cone angle alpha in ({math.degrees(xi):.3f}, 90] deg (fully lit at "
        f"this Sun angle) gives a precession period of {T:.6g} s; reachable rates span "
        f"[{min(f(a) + want for a in grid):.4g}, {max(f(a) + want for a in grid):.4g}] rad/s "
        "(signed, flat-shield sense positive)")
