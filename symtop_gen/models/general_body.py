"""Any rigid body, and the quaternion formulation with no singularity at theta = 0, pi.
Thin runtime over generated/general_body.py and generated/quaternion.py.

No physics is written here: the right-hand sides (``rhs_general``: memo eq. 15 solved for the
Euler-angle accelerations; ``rhs_quat``: q' = 1/2 q (x) (0, Omega) and Euler's equations), the
conversions between Euler angles and quaternions and the invariants are generated from
derive/general_body.py and derive/quaternion.py.  This module validates, packs parameters,
watches validity (events) and strings integration segments together.

Formulations of :func:`simulate_general`:

* ``"euler"``      Euler angles throughout (memo eq. 15 / eq. 18); stops where sin(theta)
  reaches THETA_MIN, like :func:`symtop_gen.simulate`.
* ``"quaternion"`` (q, Omega_body) throughout; output also converted to Euler angles.
* ``"auto"``       Euler angles while |sin(theta)| >= sin(switch_angle); when theta comes
  within switch_angle of 0 or pi the run converts to (q, Omega) and goes on, and converts back
  once |sin(theta)| >= sin(2 switch_angle) (hysteresis, so it does not chatter).

Euler angles reported from quaternion segments: theta in [0, pi]; phi and psi from atan2, put
on the 2 pi branch followed continuously through every accepted integration step (so they
continue the Euler-angle values, as an Euler-angle run would, except across a pole, where they
are genuinely discontinuous); where |sin(theta)| < THETA_MIN phi, psi and the rates are undefined and
reported as NaN (the quaternion state ``y_quat`` is always defined).
"""
import math
from dataclasses import dataclass, fields

import numba
import numpy as np

from symtop_gen.generated import general_body as GG
from symtop_gen.generated import quaternion as GQ
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.result import SimulationResult
from symtop_gen.models.shield import check_lit, params_vector, validity_events
from symtop_gen.models.spacecraft import (THETA_MIN, Spacecraft, _finite, check_positive, check_pressure,
                                   check_state, check_t_end, check_t_eval, check_unit_vector)

FORMULATIONS = ("euler", "quaternion", "auto")
EVENT_NAMES = ("shield_partly_lit", "top_unlit", "theta_singular")
QUAT_EVENT_NAMES = ("shield_partly_lit", "top_unlit", "theta_safe")
N_TAIL = 14           # event tail appended to a RHS's parameters: p_hat(3), P, geom(8), s_lo, s_hi
QUAT_NORM_TOL = 1e-9


@dataclass(frozen=True)
class GeneralSpacecraft:
    """Any rigid body (principal moments I_x, I_y, I_z about body x, y, z) carrying the same
    cone-frustum shield and flat top as :class:`symtop_gen.Spacecraft` (same units and ranges).

    The moments must be > 0 and satisfy the triangle inequalities of a rigid body:
    I_x <= I_y + I_z, I_y <= I_x + I_z, I_z <= I_x + I_y.  The shield is axisymmetric about
    body z, so its torque does not depend on I_x, I_y.

    Raises ValueError naming the field and its valid range.
    """
    a: float
    b: float
    h: float
    alpha: float
    albedo_cone: float
    albedo_top: float
    I_x: float
    I_y: float
    I_z: float
    diffuse_cone: float = 0.0
    diffuse_top: float = 0.0

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        for k in ("I_x", "I_y", "I_z"):
            set_(k, check_positive(k, getattr(self, k)))
        I = {"I_x": self.I_x, "I_y": self.I_y, "I_z": self.I_z}
        for k, v in I.items():
            others = [o for o in I if o != k]
            s = I[others[0]] + I[others[1]]
            if v > s:
                raise ValueError(f"{k} must be <= {others[0]} + {others[1]} = {s} (triangle "
                                 f"inequality of a rigid body's principal moments), got {v}")
        # geometry and optics: the same validation as Spacecraft (its moments are placeholders)
        shield = Spacecraft(self.a, self.b, self.h, self.alpha, self.albedo_cone, self.albedo_top,
                            1.0, 1.0, self.diffuse_cone, self.diffuse_top)
        for k in ("a", "b", "h", "alpha", "albedo_cone", "albedo_top", "diffuse_cone",
                  "diffuse_top"):
            set_(k, getattr(shield, k))

    @classmethod
    def from_spacecraft(cls, sc, I_x=None, I_y=None, I_z=None):
        """The body of ``sc`` with the given principal moments (default: sc's I_xy, I_xy, I_z)."""
        if not isinstance(sc, Spacecraft):
            raise ValueError(f"sc must be a symtop_gen.Spacecraft, got {type(sc).__name__}")
        return cls(sc.a, sc.b, sc.h, sc.alpha, sc.albedo_cone, sc.albedo_top,
                   sc.I_xy if I_x is None else I_x, sc.I_xy if I_y is None else I_y,
                   sc.I_z if I_z is None else I_z, sc.diffuse_cone, sc.diffuse_top)

    @property
    def geom(self):
        """The generated code's GEOM layout (a, b, h, alpha, A_C, A_T, D_C, D_T)."""
        return np.array([self.a, self.b, self.h, self.alpha, self.albedo_cone, self.albedo_top,
                         self.diffuse_cone, self.diffuse_top], dtype=np.float64)

    @property
    def inertia3(self):
        return np.array([self.I_x, self.I_y, self.I_z], dtype=np.float64)

    def replace(self, **changes):
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d.update(changes)
        return GeneralSpacecraft(**d)


def _body(sc):
    """(GeneralSpacecraft, symmetric Spacecraft or None) for either kind of input."""
    if isinstance(sc, GeneralSpacecraft):
        return sc, None
    if isinstance(sc, Spacecraft):
        return GeneralSpacecraft.from_spacecraft(sc), sc
    raise ValueError("sc must be a symtop_gen.Spacecraft or symtop_gen.GeneralSpacecraft, got "
                     f"{type(sc).__name__}")


def params_general(body, p_hat, P):
    """Parameters of generated rhs_general / rhs_quat (PARAMS_GENERAL) followed by geom."""
    k = np.empty(2)
    GS.torque_coefficients(body.geom, k)
    head = np.array([body.I_x, body.I_y, body.I_z, p_hat[0], p_hat[1], p_hat[2], P, k[0], k[1]])
    return np.concatenate([head, body.geom])


def _tail(body, p_hat, P, s_lo, s_hi):
    return np.concatenate([np.asarray(p_hat, float), [P], body.geom, [s_lo, s_hi]])


@numba.njit(cache=True)
def euler_events(t, y, p, out):
    """Euler-angle segments: (cone lit margin, top lit margin, |sin theta| - s_lo); > 0 valid.
    Reads the tail p[-14:] = (p_hat, P, geom, s_lo, s_hi)."""
    n = p.shape[0]
    tail = p[n - N_TAIL:]
    validity_events(y, tail[0:3], tail[3], tail[4:12], out)
    out[2] = abs(math.sin(y[1])) - tail[12]


@numba.njit(cache=True)
def quat_events(t, y, p, out):
    """Quaternion segments: (cone lit margin, top lit margin, s_hi - |sin theta|); > 0 valid."""
    n = p.shape[0]
    tail = p[n - N_TAIL:]
    if tail[3] > 0.0:
        pb = np.empty(3)
        GQ.body_direction_quat(y[:4], tail[0:3], pb)
        m = np.empty(2)
        GS.lit_margins(pb, tail[4:12], m)
        out[0] = m[0]
        out[1] = m[1]
    else:
        out[0] = 1.0
        out[1] = 1.0
    out[2] = tail[13] - GQ.sin_theta_quat(y[:4])


# ---------------------------------------------------------------------------- conversions
@numba.njit(cache=True)
def _track_branches(qs, phi0, psi0, s_min):
    """(phi, psi) of each column of qs (unit quaternions, in time order), each put on the
    2 pi branch nearest the previous defined value (start: phi0, psi0; NaN = none yet).
    Columns with sin(theta) < s_min keep the previous branch reference."""
    n = qs.shape[1]
    out = np.empty((2, n))
    ang = np.empty(3)
    ref0, ref1 = phi0, psi0
    two_pi = 2.0 * math.pi
    for k in range(n):
        q = qs[:, k].copy()
        GQ.quat_to_euler(q, ang)
        if GQ.sin_theta_quat(q) >= s_min:
            a0, a2 = ang[0], ang[2]
            if not math.isnan(ref0):
                a0 += two_pi * math.floor((ref0 - a0) / two_pi + 0.5)
            if not math.isnan(ref1):
                a2 += two_pi * math.floor((ref1 - a2) / two_pi + 0.5)
            ref0, ref1 = a0, a2
        out[0, k] = ref0
        out[1, k] = ref1
    return out


def euler_to_quaternion(y):
    """(q0, q1, q2, q3, Omega_x, Omega_y, Omega_z) of the Euler state y = (phi, theta, psi,
    phi', theta', psi') (generated euler_to_quat, rates_to_omega; memo eqs. 10, 14)."""
    y = np.asarray(y, dtype=np.float64)
    if y.shape != (6,) or not np.all(np.isfinite(y)):
        raise ValueError(f"y must be a finite 6-vector (phi, theta, psi, phi', theta', psi'), got {y}")
    out = np.empty(7)
    GQ.euler_to_quat(y[:3], out[:4])
    w = np.empty(3)
    GQ.rates_to_omega(y, w)
    out[4:] = w
    return out


def check_quat_state(yq, name="y0"):
    yq = np.asarray(yq, dtype=np.float64)
    if yq.shape != (7,):
        raise ValueError(f"{name} must have shape (7,) = (q0, q1, q2, q3, Omega_x, Omega_y, "
                         f"Omega_z), got {yq.shape}")
    if not np.all(np.isfinite(yq)):
        raise ValueError(f"{name} must be finite, got {yq}")
    n = float(np.linalg.norm(yq[:4]))
    if abs(n - 1.0) > QUAT_NORM_TOL:
        raise ValueError(f"{name}[:4] must be a unit quaternion (|q| = 1 within {QUAT_NORM_TOL}), "
                         f"got |q| = {n}")
    return yq


def quaternion_to_euler(yq, near=None):
    """Euler state (phi, theta, psi, phi', theta', psi') of yq = (q, Omega) (q projected onto
    |q| = 1).  phi, psi on the branch nearest ``near`` = (phi, psi) if given.  Where
    |sin(theta)| < THETA_MIN, phi, psi and the rates are undefined: NaN."""
    yq = np.asarray(yq, dtype=np.float64)
    if yq.shape != (7,) or not np.all(np.isfinite(yq)) or not np.linalg.norm(yq[:4]) > 0:
        raise ValueError(f"yq must be a finite 7-vector (q, Omega) with q != 0, got {yq}")
    q = yq[:4] / np.linalg.norm(yq[:4])
    ang = np.empty(3)
    GQ.quat_to_euler(q, ang)
    out = np.full(6, np.nan)
    out[1] = ang[1]
    if GQ.sin_theta_quat(q) < THETA_MIN:
        return out
    if near is not None:
        for i, ref in ((0, near[0]), (2, near[1])):
            if np.isfinite(ref):
                ang[i] += 2 * math.pi * round((ref - ang[i]) / (2 * math.pi))
    out[0], out[2] = ang[0], ang[2]
    r = np.empty(3)
    GQ.omega_to_rates(ang, yq[4:], r)
    out[3:] = r
    return out


def invariants_quaternion(sc, yq):
    """(kinetic energy, |L|, L_ref x, y, z, |q|) at (q, Omega) for principal moments of sc."""
    body, _ = _body(sc)
    out = np.empty(6)
    GQ.invariants_quat(np.asarray(yq, dtype=np.float64), body.inertia3, out)
    return out


def rhs_general(t, y, sc, p_hat, P):
    """dy/dt, shape (6,): memo eq. (15) with the fully lit shield and top, any rigid body."""
    body, _ = _body(sc)
    _finite("t", t)
    y = check_state(y)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if P > 0:
        check_lit(body, _pb_euler(y, p_hat), name="y / p_hat")
    out = np.empty(6)
    GG.rhs_general(float(t), y, params_general(body, p_hat, P), out)
    return out


def rhs_quaternion(t, yq, sc, p_hat, P):
    """dy/dt, shape (7,), for y = (q, Omega_body): any rigid body."""
    body, _ = _body(sc)
    _finite("t", t)
    yq = check_quat_state(yq, "y")
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if P > 0:
        check_lit(body, _pb_quat(yq, p_hat), name="y / p_hat")
    out = np.empty(7)
    GQ.rhs_quat(float(t), yq, params_general(body, p_hat, P), out)
    return out


def _pb_euler(y, p_hat):
    pb = np.empty(3)
    GS.body_direction(np.asarray(y[:3], float), p_hat, pb)
    return pb


def _pb_quat(yq, p_hat):
    pb = np.empty(3)
    GQ.body_direction_quat(np.asarray(yq[:4], float), p_hat, pb)
    return pb


# ---------------------------------------------------------------------------- simulation
def simulate_general(sc, y0, t_end, p_hat, P, rtol=1e-10, atol=1e-12, t_eval=None,
                     formulation="euler", switch_angle=0.1, max_steps=10 ** 8, integrate=None,
                     method="compiled"):
    """Integrate any rigid body with the fully lit shield torque from t = 0 to t_end (s).

    sc: GeneralSpacecraft (memo eq. 15, rhs_general) or Spacecraft (symmetric top: the Euler
    segments use rhs_symtop, memo eq. 18).  y0: the Euler state (phi, theta, psi, phi', theta',
    psi'), or for formulation "quaternion" / "auto" also (q0, q1, q2, q3, Omega_x, Omega_y,
    Omega_z) with |q| = 1 (then theta may be 0 or pi).  formulation: "euler", "quaternion" or
    "auto" (see the module docstring); switch_angle (rad, in [1e-3, pi/4]) is the distance from
    the poles at which "auto" changes to quaternions.  Stops with a reason where the fully lit
    model stops being valid (shield partly lit, top unlit) and, for "euler", at theta = 0 or pi.
    """
    body, sym = _body(sc)
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
    y0 = np.asarray(y0, dtype=np.float64)
    if y0.shape == (7,) and formulation != "euler":
        yq0 = check_quat_state(y0)
        ye0 = None
    else:
        if y0.shape == (7,):
            raise ValueError("y0: a quaternion state (shape (7,)) needs formulation "
                             "'quaternion' or 'auto'")
        ye0 = check_state(y0)
        yq0 = euler_to_quaternion(ye0)
    t_end = check_t_end(t_end)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    switch_angle = _finite("switch_angle", switch_angle)
    if not 1e-3 <= switch_angle <= math.pi / 4:
        raise ValueError(f"switch_angle must be in [1e-3, pi/4] rad, got {switch_angle}")
    t_eval = check_t_eval(t_eval, t_end)
    if P > 0:
        check_lit(body, _pb_quat(yq0, p_hat), name="y0 / p_hat")
    if integrate is None:
        from symtop_gen.propagators.dop853 import integrate

    if sym is not None:
        rhs_e, pe = GR.rhs_symtop, params_vector(sym, p_hat, P)
    else:
        rhs_e, pe = GG.rhs_general, params_general(body, p_hat, P)
    pq = params_general(body, p_hat, P)
    s_lo = THETA_MIN if formulation == "euler" else math.sin(switch_angle)
    s_hi = 2.0 if formulation == "quaternion" else math.sin(2 * switch_angle)
    pe = np.concatenate([pe, _tail(body, p_hat, P, s_lo, s_hi)])
    pq = np.concatenate([pq, _tail(body, p_hat, P, s_lo, s_hi)])

    use_quat = formulation == "quaternion" or (
        formulation == "auto" and GQ.sin_theta_quat(yq0[:4]) < s_lo)
    t0, ye, yq = 0.0, ye0, yq0
    ts, yqs, yes, segs = [], [], [], []
    n_steps = n_rhs = 0
    norm_dev = abs(float(np.linalg.norm(yq0[:4])) - 1.0)
    last = (ye0[0], ye0[2]) if ye0 is not None else (np.nan, np.nan)
    while True:
        te = None if t_eval is None else t_eval[t_eval >= t0] if t0 == 0.0 else t_eval[t_eval > t0]
        if te is not None and te.size == 0:
            te = None
        if use_quat:
            r = integrate(GQ.rhs_quat, yq, (t0, t_end), pq, rtol=rtol, atol=atol, t_eval=te,
                          events=quat_events, n_events=3, event_names=QUAT_EVENT_NAMES,
                          max_steps=max_steps, keep_steps=True)
            qs = r.y
            norm_dev = max(norm_dev, float(np.max(np.abs(np.linalg.norm(qs[:4], axis=0) - 1.0))),
                           float(np.max(np.abs(np.linalg.norm(r.y_steps[:4], axis=0) - 1.0))))
            qs = qs.copy()
            qs[:4] /= np.linalg.norm(qs[:4], axis=0)
            # branches of phi, psi tracked through every accepted step and output sample
            t_all = np.concatenate([r.t_steps, r.t])
            order = np.argsort(t_all, kind="stable")
            q_all = np.concatenate([r.y_steps[:4], qs[:4]], axis=1)[:, order]
            q_all = q_all / np.linalg.norm(q_all, axis=0)
            br = _track_branches(np.ascontiguousarray(q_all), float(last[0]), float(last[1]),
                                 THETA_MIN)
            pos = np.empty(order.size, dtype=np.int64)
            pos[order] = np.arange(order.size)
            out_pos = pos[r.t_steps.size:]
            es = np.empty((6, qs.shape[1]))
            for k in range(qs.shape[1]):
                es[:, k] = quaternion_to_euler(qs[:, k], br[:, out_pos[k]])
            last = (br[0, -1], br[1, -1])
            yq_end = r.y_final.copy()
            yq_end[:4] /= np.linalg.norm(yq_end[:4])
            ye_end = quaternion_to_euler(yq_end, last)
            kind = "quaternion"
        else:
            r = integrate(rhs_e, ye, (t0, t_end), pe, rtol=rtol, atol=atol, t_eval=te,
                          events=euler_events, n_events=3, event_names=EVENT_NAMES,
                          max_steps=max_steps)
            es = r.y
            qs = np.empty((7, es.shape[1]))
            for k in range(es.shape[1]):
                qs[:, k] = euler_to_quaternion(es[:, k])
            ye_end = r.y_final.copy()
            yq_end = euler_to_quaternion(ye_end)
            last = (ye_end[0], ye_end[2])
            kind = "euler"
        if ts and t_eval is None:         # drop the repeated segment start
            es, qs, rt = es[:, 1:], qs[:, 1:], r.t[1:]
        else:
            rt = r.t
        ts.append(rt)
        yes.append(es)
        yqs.append(qs)
        segs.append((t0, r.t_final, kind))
        n_steps += r.n_steps
        n_rhs += r.n_rhs
        switching = formulation == "auto" and r.status == 1 and r.event_index == 2
        if not switching:
            break
        t0 = r.t_final
        use_quat = not use_quat
        if use_quat:
            yq = yq_end
        else:
            ye = ye_end
    t_out = np.concatenate(ts) if ts else np.empty(0)
    res = SimulationResult(
        t_out, np.concatenate(yes, axis=1), r.t_final, ye_end, r.status,
        r.message, r.event_name, n_steps, n_rhs, method,
        y_quat=np.concatenate(yqs, axis=1), y_final_quat=yq_end, formulation=formulation,
        segments=segs)
    res.drift = _drift(body, sym, yq0, yq_end, P, norm_dev)
    return res


def _drift(body, sym, yq0, yq1, P, norm_dev):
    i0, i1 = invariants_quaternion(body, yq0), invariants_quaternion(body, yq1)
    rel = lambda a, b: abs(b - a) / max(abs(a), 1e-300)  # noqa: E731
    d = {"quaternion_norm": norm_dev}
    if sym is not None:
        d["axial_rate"] = rel(yq0[6], yq1[6])       # K_z = 0 and I_x = I_y: Omega_z conserved
    if P == 0.0:
        d["energy"] = rel(i0[0], i1[0])
        d["angular_momentum"] = rel(i0[1], i1[1])
        d["L_direction"] = float(np.linalg.norm(i1[2:5] / i1[1] - i0[2:5] / i0[1]))
    return d


def attitude_difference(yq_a, yq_b):
    """Rotation angle (rad) between the attitudes of two (q, ...) states or arrays (7, n) of them:
    2 acos |q_a . q_b| (q normalized); a runtime measure, no physics."""
    a = np.asarray(yq_a, float)[:4]
    b = np.asarray(yq_b, float)[:4]
    a = a / np.linalg.norm(a, axis=0)
    b = b / np.linalg.norm(b, axis=0)
    s = np.where(np.sum(a * b, axis=0) < 0, -1.0, 1.0)
    # |a - s b| = 2 sin(angle / 4) for unit quaternions: no cancellation near angle = 0
    return 4.0 * np.arcsin(np.clip(np.linalg.norm(a - s * b, axis=0) / 2.0, 0.0, 1.0))
