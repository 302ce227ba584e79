"""Any rigid body, and the quaternion formulation with no singularity at theta = 0, pi.
Thin runtime over generated/general_body.py and generated/quaternion.py.

No physics is written here: the right-hand sides (``rhs_general``: memo eq. 15 solved for the
Euler-angle accelerations; ``rhs_quat``: q' = 1/2 q (x) (0, Omega) and Euler's equations), the
conversions between Euler angles and quaternions and the invariants are generated from
derive/general_body.py and derive/quaternion.py.  This module validates, packs parameters,
watches validity (events) and strings integration segments together.

Formulations of :func:`system` (and of :func:`attitude_system`, which the Sun-line frame and the
pressure fields reuse with their own forms):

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
from symtop_gen.models.system import (EULER, QUATERNION, SWITCH, Form, Segment, System,
                                      Transition)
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


@numba.njit(cache=True)
def quaternions_to_euler(qs, near, s_min, out):
    """quaternion_to_euler of each column of qs (7, n), compiled: out (6, n) the Euler states,
    phi and psi of column k on the 2 pi branch nearest near[:, k] (where finite); NaN but theta
    where |sin(theta)| < s_min (generated quat_to_euler, sin_theta_quat, omega_to_rates)."""
    q = np.empty(4)
    ang = np.empty(3)
    r = np.empty(3)
    two_pi = 2.0 * math.pi
    for k in range(qs.shape[1]):
        nq = math.sqrt(qs[0, k] ** 2 + qs[1, k] ** 2 + qs[2, k] ** 2 + qs[3, k] ** 2)
        for i in range(4):
            q[i] = qs[i, k] / nq
        GQ.quat_to_euler(q, ang)
        out[1, k] = ang[1]
        if GQ.sin_theta_quat(q) < s_min:
            out[0, k] = out[2, k] = out[3, k] = out[4, k] = out[5, k] = math.nan
            continue
        if math.isfinite(near[0, k]):
            ang[0] += two_pi * round((near[0, k] - ang[0]) / two_pi)
        if math.isfinite(near[1, k]):
            ang[2] += two_pi * round((near[1, k] - ang[2]) / two_pi)
        out[0, k], out[2, k] = ang[0], ang[2]
        GQ.omega_to_rates(ang, qs[4:, k].copy(), r)
        out[3, k], out[4, k], out[5, k] = r[0], r[1], r[2]


@numba.njit(cache=True)
def eulers_to_quaternion(es, out):
    """euler_to_quaternion of each column of es (6, n), compiled: out (7, n) (generated
    euler_to_quat, rates_to_omega)."""
    y = np.empty(6)
    q = np.empty(4)
    w = np.empty(3)
    for k in range(es.shape[1]):
        for i in range(6):
            y[i] = es[i, k]
        GQ.euler_to_quat(y[:3], q)
        GQ.rates_to_omega(y, w)
        for i in range(4):
            out[i, k] = q[i]
        out[4, k], out[5, k], out[6, k] = w[0], w[1], w[2]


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


# ---------------------------------------------------------------------------- the System
class FixedFrame:
    """Conversions between the Euler and the quaternion state when the reference frame is
    inertial (generated euler_to_quat, rates_to_omega, quat_to_euler, omega_to_rates; memo
    eqs. 10, 14).  A rotating reference frame (the Sun line) supplies its own."""

    @staticmethod
    def to_quaternion(t, y):
        return euler_to_quaternion(y)

    @staticmethod
    def to_euler(t, yq, near=None):
        return quaternion_to_euler(yq, near)

    @staticmethod
    def to_quaternion_many(t, es):
        """to_quaternion of each column of es (6, n) (finite Euler states)."""
        out = np.empty((7, es.shape[1]))
        eulers_to_quaternion(np.ascontiguousarray(es, dtype=np.float64), out)
        return out

    @staticmethod
    def to_euler_many(t, qs, near):
        """to_euler of each column of qs (7, n) with branch references near (2, n)."""
        out = np.empty((6, qs.shape[1]))
        quaternions_to_euler(np.ascontiguousarray(qs, dtype=np.float64),
                             np.ascontiguousarray(near, dtype=np.float64), THETA_MIN, out)
        return out


def _euler_report(frame):
    def report(t, y, y_final, steps, carry):
        """An Euler segment reported with its quaternion states."""
        es = np.asarray(y)
        qs = frame.to_quaternion_many(np.asarray(t, dtype=np.float64), es)
        ye_end = np.array(y_final, dtype=np.float64)
        carry = dict(carry, last=(ye_end[0], ye_end[2]))
        return Segment(np.asarray(t), es, qs, ye_end,
                       frame.to_quaternion(carry["t_final"], ye_end), carry)
    return report


def _quaternion_report(frame):
    def report(t, y, y_final, steps, carry):
        """A quaternion segment reported in Euler angles too: q normalised; phi, psi on the
        2 pi branch followed through every accepted step and output sample (module
        docstring)."""
        t_steps, y_steps = steps
        last = carry.get("last", (np.nan, np.nan))
        qs = np.array(y, dtype=np.float64)
        norm_dev = max(carry.get("norm_dev", 0.0),
                       float(np.max(np.abs(np.linalg.norm(qs[:4], axis=0) - 1.0), initial=0.0)),
                       float(np.max(np.abs(np.linalg.norm(y_steps[:4], axis=0) - 1.0))))
        qs[:4] /= np.linalg.norm(qs[:4], axis=0)
        t_all = np.concatenate([t_steps, t])
        order = np.argsort(t_all, kind="stable")
        q_all = np.concatenate([y_steps[:4], qs[:4]], axis=1)[:, order]
        q_all = q_all / np.linalg.norm(q_all, axis=0)
        br = _track_branches(np.ascontiguousarray(q_all), float(last[0]), float(last[1]),
                             THETA_MIN)
        pos = np.empty(order.size, dtype=np.int64)
        pos[order] = np.arange(order.size)
        out_pos = pos[t_steps.size:]
        es = frame.to_euler_many(np.asarray(t, dtype=np.float64), qs, br[:, out_pos])
        last = (br[0, -1], br[1, -1])
        yq_end = np.array(y_final, dtype=np.float64)
        yq_end[:4] /= np.linalg.norm(yq_end[:4])
        return Segment(np.asarray(t), es, qs, frame.to_euler(carry["t_final"], yq_end, last),
                       yq_end, dict(carry, last=last, norm_dev=norm_dev))
    return report


def _to_quaternion(t, y, segment):
    return segment.y_final_quat


def _to_euler(t, y, segment):
    return segment.y_final


def start_state(y0, formulation, frame=FixedFrame, t0=0.0):
    """(Euler y0 or None, quaternion y0) of a run's y0: the Euler state (6,), or for formulation
    "quaternion" / "auto" also (q0, q1, q2, q3, Omega_x, Omega_y, Omega_z) with |q| = 1."""
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {FORMULATIONS}, got {formulation!r}")
    y0 = np.asarray(y0, dtype=np.float64)
    if y0.shape == (7,) and formulation != "euler":
        return None, check_quat_state(y0)
    if y0.shape == (7,):
        raise ValueError("y0: a quaternion state (shape (7,)) needs formulation "
                         "'quaternion' or 'auto'")
    ye0 = check_state(y0, "y0")
    return ye0, frame.to_quaternion(t0, ye0)


def pole_limits(formulation, switch_angle):
    """(s_lo, s_hi): an Euler form stops where |sin theta| falls to s_lo, a quaternion form
    where it rises to s_hi (formulation "auto": the switch with its hysteresis)."""
    switch_angle = _finite("switch_angle", switch_angle)
    if not 1e-3 <= switch_angle <= math.pi / 4:
        raise ValueError(f"switch_angle must be in [1e-3, pi/4] rad, got {switch_angle}")
    s_lo = THETA_MIN if formulation == "euler" else math.sin(switch_angle)
    s_hi = 2.0 if formulation == "quaternion" else math.sin(2 * switch_angle)
    return s_lo, s_hi


def attitude_system(description, formulation, ye0, yq0, s_lo, euler, quaternion, drift,
                    frame=FixedFrame, event_names=(EVENT_NAMES, QUAT_EVENT_NAMES), **system_kw):
    """The System of a rigid body in any of the three formulations, from its forms:
    euler = (rhs, params, events) of the Euler-angle form (event names EVENT_NAMES, the third
    |sin theta| - s_lo), quaternion = (rhs, params, events) of the (q, Omega) form (names
    QUAT_EVENT_NAMES, the third s_hi - |sin theta|; other names for the first two with
    ``event_names``); ``frame`` converts between the two states.
    Formulation "euler": the Euler form alone; "quaternion": the quaternion form alone; "auto":
    both, switching at the pole events.  drift(yq0, end, stats): the drift report.  The other
    keywords go to System (time, label, t0, result_attrs, extras)."""
    forms = {}
    if formulation != "quaternion":
        rhs, p, ev = euler
        forms["euler"] = Form("euler", rhs, p, EULER, ev, event_names[0],
                              report=_euler_report(frame), kind="euler")
    if formulation != "euler":
        rhs, p, ev = quaternion
        forms["quaternion"] = Form("quaternion", rhs, p, QUATERNION, ev, event_names[1],
                                   report=_quaternion_report(frame), needs_steps=True,
                                   kind="quaternion")
    if formulation == "auto":
        forms["euler"].on_event["theta_singular"] = Transition(SWITCH, "quaternion",
                                                               _to_quaternion)
        forms["quaternion"].on_event["theta_safe"] = Transition(SWITCH, "euler", _to_euler)
    use_quat = formulation == "quaternion" or (
        formulation == "auto" and GQ.sin_theta_quat(yq0[:4]) < s_lo)
    norm_dev = abs(float(np.linalg.norm(yq0[:4])) - 1.0)
    last = (ye0[0], ye0[2]) if ye0 is not None else (np.nan, np.nan)
    return System(description, forms, "quaternion" if use_quat else "euler",
                  yq0 if use_quat else ye0,
                  drift=lambda start, end, stats: drift(
                      yq0, end, max(norm_dev, stats.get("norm_dev", 0.0))),
                  record_segments=True, initial_carry={"last": last, "norm_dev": norm_dev},
                  start_report=(ye0, yq0), **system_kw)


def system(sc, env, y0, formulation, options):
    """The System of any rigid body with the fully lit shield torque under ``env`` (a FixedSun)
    from y0 at t = 0.

    sc: GeneralSpacecraft (memo eq. 15, rhs_general) or Spacecraft (symmetric top: the Euler
    form uses rhs_symtop, memo eq. 18).  y0: see :func:`start_state` (with a quaternion state
    theta may be 0 or pi).  formulation "euler": one Euler form, stopping at theta = 0 or pi;
    "quaternion": one (q, Omega) form; "auto": both, switching to quaternions within
    options.switch_angle of a pole and back beyond twice that (module docstring).  Every form
    stops where the fully lit model stops being valid (shield partly lit, top unlit).

    Raises ValueError naming y0 / p_hat when y0 is invalid or outside the model."""
    body, sym = _body(sc)
    ye0, yq0 = start_state(y0, formulation)
    p_hat, P = env.p_hat, env.P
    s_lo, s_hi = pole_limits(formulation, options.switch_angle)
    if P > 0:
        check_lit(body, _pb_quat(yq0, p_hat), name="y0 / p_hat")
    if sym is not None:
        rhs_e, pe = GR.rhs_symtop, params_vector(sym, p_hat, P)
    else:
        rhs_e, pe = GG.rhs_general, params_general(body, p_hat, P)
    tail = _tail(body, p_hat, P, s_lo, s_hi)
    pe = np.concatenate([pe, tail])
    pq = np.concatenate([params_general(body, p_hat, P), tail])
    return attitude_system(
        f"{'symmetric top' if sym is not None else 'general body'} in {env!r}", formulation,
        ye0, yq0, s_lo, (rhs_e, pe, euler_events), (GQ.rhs_quat, pq, quat_events),
        lambda yq0_, end, norm_dev: _drift(body, sym, yq0_, end.y_quat, P, norm_dev))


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
