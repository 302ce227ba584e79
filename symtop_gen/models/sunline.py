"""Runtime for the Sun-line frame: Euler angles measured from the frame that
turns with the Sun direction about the ecliptic normal, Earth on a circular or Keplerian orbit.

Thin layer over generated/sunline.py (derive/sunline_frame.py, derive/earth_orbit.py): input
validation, parameter packing, validity events, the compiled integrator.  No physics here.

Frame: +Z toward the Sun, +Y ecliptic north, X = Y x Z; it turns at lambda'(t) about +Y.
p_hat is fixed in this frame (radiation: (0, 0, -1)); P is the pressure at 1 AU, scaled by
(1 AU / r(t))^2 along the orbit (r = 1 AU on the circular orbit).
"""
import math

import numba
import numpy as np

from symtop_gen.generated import constants as C
from symtop_gen.generated import quaternion as GQ
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import sunline as GL
from symtop_gen.generated import sunline_bodies as GSB
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.generated import taylor_sunline as GTS
from symtop_gen.models.system import Form, System, TaylorForm, TimeDependence
from symtop_gen.propagators.taylor import USE_UNROLLED
from symtop_gen.models.shield import (EVENT_REACH_Z, N_P, _check_sc, body_direction, check_lit,
                                      validity_events)
from symtop_gen.models.spacecraft import (THETA_MIN, _finite, check_pressure, check_state,
                                          check_t_end, check_t_eval, check_unit_vector)

ORBITS = ("circular", "kepler")
N_SP = len(GL.SUNLINE_PARAMS)
N_TP = len(GTS.TAYLOR_SUNLINE_PARAMS)      # the Taylor kernels' own parameters; events' follow
EVENT_NAMES = ("shield_partly_lit", "top_unlit", "theta_singular")


def orbit_vector(orbit="circular", eccentricity=None, mean_anomaly0=0.0, year=None):
    """(n_orb, e_orb, M_0) of generated/sunline.py, validated.

    orbit         "circular" (e = 0, lambda' = 2 pi / year constant) or "kepler"
    eccentricity  kepler only: in [0, ECCENTRICITY_MAX]; default the Earth's 0.0167
    mean_anomaly0 kepler only: mean anomaly at t = 0, rad (0 = perihelion at t = 0)
    year          orbital period, s, > 0; default the sidereal year"""
    if not isinstance(orbit, str) or orbit not in ORBITS:
        raise ValueError(f"orbit must be one of {ORBITS}, got {orbit!r}")
    year = C.SIDEREAL_YEAR if year is None else _finite("year", year)
    if not year > 0:
        raise ValueError(f"year must be > 0 s, got {year}")
    M0 = _finite("mean_anomaly0", mean_anomaly0)
    if orbit == "circular":
        if eccentricity not in (None, 0, 0.0):
            raise ValueError("eccentricity must be None or 0 for orbit='circular' "
                             f"(use orbit='kepler'), got {eccentricity!r}")
        e = 0.0
    else:
        e = GL.EARTH_ECCENTRICITY if eccentricity is None else _finite("eccentricity", eccentricity)
        if not 0.0 <= e <= GL.ECCENTRICITY_MAX:
            raise ValueError(f"eccentricity must be in [0, {GL.ECCENTRICITY_MAX}] (the unrolled "
                             f"Newton solution of Kepler's equation converges there), got {e}")
    return np.array([2 * math.pi / year, e, M0], dtype=np.float64)


def orbit_state(t, orbit="circular", eccentricity=None, mean_anomaly0=0.0, year=None):
    """(E, lambda(t) - lambda(0), lambda', lambda'', (1 AU/r)^2) at time t (s).

    E, the eccentric anomaly, and lambda(t) - lambda(0), the Sun line's turn since t = 0, in
    rad; lambda' in rad/s, lambda'' in rad/s^2; (1 AU/r)^2 the pressure scale (1 on the circular
    orbit).  orbit "circular" or "kepler"; eccentricity (kepler only) in [0, 0.2], default the
    Earth's 0.0167; mean_anomaly0 in rad; year in s (default the sidereal year).  Raises
    ValueError naming the parameter for any invalid value."""
    t = _finite("t", t)
    out = np.empty(5)
    GL.orbit_state(t, orbit_vector(orbit, eccentricity, mean_anomaly0, year), out)
    return out


def params_vector_sunline(sc, p_hat, P, orb):
    """generated SUNLINE_PARAMS followed by geom (for the events)."""
    k = np.empty(2)
    GS.torque_coefficients(sc.geom, k)
    head = np.array([sc.I_xy, sc.I_z, p_hat[0], p_hat[1], p_hat[2], P, k[0], k[1]])
    return np.concatenate([head, orb, sc.geom])


def _common(sc, y, p_hat, P):
    _check_sc(sc)
    y = check_state(y)
    p_hat = check_unit_vector("p_hat", p_hat)
    P = check_pressure(P)
    if P > 0:
        check_lit(sc, body_direction(y[0], y[1], y[2], p_hat), name="y0 / p_hat")
    return y, p_hat, P


def rhs_sunline(t, y, sc, p_hat, P, orbit="circular", eccentricity=None, mean_anomaly0=0.0,
                year=None):
    """dy/dt, shape (6,), Euler angles from the Sun-line frame (generated rhs_symtop_sunline)."""
    t = _finite("t", t)
    y, p_hat, P = _common(sc, y, p_hat, P)
    orb = orbit_vector(orbit, eccentricity, mean_anomaly0, year)
    out = np.empty(6)
    GL.rhs_symtop_sunline(t, y, params_vector_sunline(sc, p_hat, P, orb), out)
    return out


def invariants_sunline(sc, y, dlam):
    """(Omega_z, kinetic energy, |L|, L in Sun-line components) with the full body rate."""
    _check_sc(sc)
    out = np.empty(6)
    GL.invariants_sunline(check_state(y), sc.inertia, _finite("dlam", dlam), out)
    return out


def precession_rate_sunline(sc, theta, spin_rate, p_hat, P, phi=0.0, orbit="circular",
                            eccentricity=None, mean_anomaly0=0.0, year=None):
    """Expected mean precession rate 2 pi / period (rad/s) about the Sun line in the Sun-line
    frame for an axis starting at Sun angle theta, node phi: (eq. 57 rate, first-order,
    second-order in lamb').  lambda' is taken at t = 0 (constant on the circular orbit; on the
    Keplerian orbit the expectation is for the instantaneous lambda' and pressure)."""
    from symtop_gen.design import precession_rate
    precession_rate(sc, theta, spin_rate, p_hat, P, phi)      # validates everything
    st0 = orbit_state(0.0, orbit, eccentricity, mean_anomaly0, year)
    out = np.empty(5)
    GL.precession_rate_sunline(float(theta), float(phi), float(spin_rate), st0[2], sc.geom,
                               sc.inertia, np.asarray(p_hat, float), float(P) * st0[4], out)
    return float(out[0]), float(out[3]), float(out[4])


@numba.njit(cache=True)
def sunline_events(t, y, p, out):
    """Validity events of the fully lit Euler-angle model (> 0 while valid)."""
    validity_events(y, p[2:5], p[5], p[N_SP:], out)


def axial_rate_drift(orb, inertia):
    """The drift report of a symmetric top in the Sun-line frame: axial_rate, the relative
    change of Omega_z with the full body rate (generated invariants_sunline at lambda' of the
    orbit; conserved: K_z = 0)."""
    def drift(start, end, stats):
        s0, s1, inv = np.empty(5), np.empty(5), np.empty(6)
        GL.orbit_state(float(start.t), orb, s0)
        GL.orbit_state(float(end.t), orb, s1)
        GL.invariants_sunline(np.asarray(start.y, dtype=np.float64), inertia, s0[2], inv)
        w0 = inv[0]
        GL.invariants_sunline(np.asarray(end.y, dtype=np.float64), inertia, s1[2], inv)
        return {"axial_rate": abs(inv[0] - w0) / max(abs(w0), 1e-300)}
    return drift


@numba.njit(cache=True)
def taylor_events(t, y, p, out):
    """The validity events of sunline_events on the scaled state (generated
    validity_margins_scaled reads v, theta, u only);
    p = TAYLOR_SUNLINE_PARAMS + geom."""
    GX.validity_margins_scaled(t, y, p[N_P:N_P + 2], p[2:5], p[N_TP:], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


@numba.njit(cache=True)
def taylor_events_z(t, y, p, out):
    """taylor_events for p_hat along the Sun-line Z axis (generated validity_margins_z, phi-free);
    p = TAYLOR_SUNLINE_PARAMS + (sin alpha, cos alpha)."""
    GT.validity_margins_z(y, p[2:5], p[N_TP:N_TP + 2], out)
    if not p[5] > 0.0:
        out[0] = 1.0
        out[1] = 1.0
    out[2] -= THETA_MIN


def _plain_columns(to_plain, p):
    """to_plain(t, ys) of the kernels' states: columns (n, k) at the times t (k,), or one
    state (n,) at a scalar t; generated to_plain_circular / to_plain_kepler."""
    def convert(t, ys):
        ys = np.asarray(ys, dtype=np.float64)
        if ys.ndim == 1:
            out = np.empty(6)
            to_plain(float(t), np.ascontiguousarray(ys), p, out)
            return out
        y = np.empty((6, ys.shape[1]))
        many(np.ascontiguousarray(t, dtype=np.float64), np.ascontiguousarray(ys), p, y)
        return y
    many = {GTS.to_plain_kepler: _plain_many_kepler,
            GTS.to_plain_circular: _plain_many_circular}[to_plain]
    return convert


# One loop per kernel, not one taking the kernel as an argument: numba does not find such a
# function in its disk cache again (a compile of ~0.75 s in every process, measured).
@numba.njit(cache=True)
def _plain_many_circular(t, ys, p, out):
    """generated to_plain_circular of each column of ys at t[j], compiled."""
    y = np.empty(ys.shape[0])
    col = np.empty(6)
    for j in range(ys.shape[1]):
        for i in range(ys.shape[0]):
            y[i] = ys[i, j]
        GTS.to_plain_circular(t[j], y, p, col)
        for i in range(6):
            out[i, j] = col[i]


@numba.njit(cache=True)
def _plain_many_kepler(t, ys, p, out):
    """generated to_plain_kepler of each column of ys at t[j], compiled."""
    y = np.empty(ys.shape[0])
    col = np.empty(6)
    for j in range(ys.shape[1]):
        for i in range(ys.shape[0]):
            y[i] = ys[i, j]
        GTS.to_plain_kepler(t[j], y, p, col)
        for i in range(6):
            out[i, j] = col[i]


def taylor_kernel(name, order=None):
    """Generated taylor_sunline's kernel ``name``, or its unrolled form at ``order`` where one
    is generated (UNROLLED) and numba compiles it in good time (propagators.taylor's
    USE_UNROLLED)."""
    if USE_UNROLLED and order in GTS.UNROLLED.get(name, ()):
        return getattr(GTS, f"{name}_{order}")
    return getattr(GTS, name)


def kernel_start(y0, w, p, orb):
    """The Sun-line kernels' state at t = 0 of the plain state y0 (p[:N_TP] =
    TAYLOR_SUNLINE_PARAMS): circular, the detrended Euler rates (generated from_plain); Kepler,
    the inertial body rate and the true anomaly (generated from_plain_kepler, nu(0) from the
    mean anomaly by true_anomaly_start)."""
    ys0 = np.empty(6)
    if orb[1] != 0.0:
        nu0 = GTS.true_anomaly_start(float(orb[2]), float(orb[1]))
        GTS.from_plain_kepler(0.0, y0, p[:N_TP], nu0, ys0)
        return ys0
    GX.from_plain(0.0, y0, w, ys0)
    return ys0[:5].copy()


def taylor_form(sc, y0, p_hat, P, orb, w, order=None):
    """The fully lit Sun-line form's Taylor recurrences (generated/taylor_sunline.py,
    derive/taylor_sunline.py) on the scaled state (v, theta, u, v', theta') with mean rates w:
    psi' is no state but follows from the axial body rate Omega_z, constant (K_z = 0) and taken
    from y0 (generated invariants_sunline).  Kepler orbit: the state (v, theta, u, Omega_x,
    Omega_y, nu), the inertial body rate instead of the Euler rates (derive/taylor_sunline.py
    says why), and the true anomaly nu (nu(0) from the mean anomaly at t = 0, generated
    true_anomaly_start) with its own equation nu' = lambda'(nu) in the kernel.  For p_hat along Z (or no pressure) the kernel with
    p_X = p_Y = 0 and its phi-free margins."""
    w = np.asarray(w, dtype=np.float64)
    y0 = np.asarray(y0, dtype=np.float64)
    head = params_vector_sunline(sc, p_hat, P, orb)[:N_P]
    s0, inv = np.empty(5), np.empty(6)
    GL.orbit_state(0.0, orb, s0)
    GL.invariants_sunline(y0, sc.inertia, s0[2], inv)
    p = np.concatenate([head, w, orb[:2], [inv[0]]])
    kepler = orb[1] != 0.0
    ys0 = kernel_start(y0, w, p, orb)
    z = P == 0.0 or p_hat[0] == p_hat[1] == 0.0
    name = "taylor_sunline_" + ("kepler" if kepler else "circular") + ("_z" if z else "")
    if z and p_hat[0] == p_hat[1] == 0.0:
        events = taylor_events_z
        g = np.empty(2)
        GT.alpha_trig(sc.geom, g)
        p = np.concatenate([p, g])
    else:
        events = taylor_events
        p = np.concatenate([p, sc.geom])
    to_plain = _plain_columns(GTS.to_plain_kepler if kepler else GTS.to_plain_circular,
                              p[:N_TP])
    return TaylorForm(taylor_kernel(name, order), GTS.N_ROWS, events, EVENT_NAMES, p, ys0, w,
                      to_plain, rate_rows=(3, 4),
                      event_reach=EVENT_REACH_Z if events is taylor_events_z else ())


def system(sc, env, y0, formulation, options):
    """The System of the symmetric top ``sc`` with Euler angles measured from the Sun-line frame
    of ``env`` (a SunLine), from y0 at t = 0 (the Sun-line frame coincides with the fixed frame
    there).  One form, fully lit (generated rhs_symtop_sunline): the run stops where the model is
    invalid (shield partly lit, top unlit, theta at 0 or pi).  Drift: axial_rate, the relative
    change of Omega_z with the full body rate (conserved: K_z = 0).  Extras: mean_rates, the
    detrended state's default rates (the second-order Sun-line precession rate, else phi'(0),
    and psi'(0)); taylor, the generated Taylor recurrences on the detrended state
    (:func:`taylor_form`).

    Other formulations and any rigid body (a GeneralSpacecraft): :func:`attitude_system`.

    Raises ValueError naming y0 / p_hat when y0 is invalid or outside the model."""
    from symtop_gen.models.spacecraft import Spacecraft
    if formulation != "euler" or not isinstance(sc, Spacecraft):
        return attitude_system(sc, env, y0, formulation, options)
    y0, p_hat, P = _common(sc, y0, env.p_hat, env.P)
    orb = orbit_vector(env.orbit, env.eccentricity, env.mean_anomaly0, env.year)
    p = params_vector_sunline(sc, p_hat, P, orb)
    form = Form("fully_lit", GL.rhs_symtop_sunline, p, events=sunline_events,
                event_names=EVENT_NAMES)

    drift = axial_rate_drift(orb, sc.inertia)

    def mean_rates():
        w_phi = float(y0[3])
        if P > 0 and not (sc.diffuse_cone or sc.diffuse_top) and y0[5] != 0.0:
            w_phi = precession_rate_sunline(sc, y0[1], y0[5], p_hat, P, y0[0], env.orbit,
                                            env.eccentricity, env.mean_anomaly0, env.year)[2]
        return w_phi, float(y0[5])

    return System(f"symmetric top in {env!r}", {"fully_lit": form}, "fully_lit", y0,
                  time=TimeDependence("analytic"), drift=drift,
                  extras={"mean_rates": mean_rates,
                          "taylor": lambda order, w: taylor_form(sc, y0, p_hat, P, orb, w, order)},
                  label=f"-sunline-{env.orbit}")


class SunLineFrame:
    """Conversions between the Euler state (angles and rates measured from the Sun-line frame)
    and the quaternion state (q relative to the Sun-line frame, Omega the inertial body rate)
    at time t: generated euler_to_quat, quat_to_euler, omega_to_rates and the Sun-line body
    rates of generated/sunline_bodies.py (derive/sunline_bodies.py) with lambda'(t) from the
    orbit."""

    def __init__(self, orb):
        from symtop_gen.generated import quaternion as GQ
        from symtop_gen.generated import sunline_bodies as GB
        self.orb = orb
        self.GQ, self.GB = GQ, GB

    def dlam(self, t):
        s = np.empty(5)
        GL.orbit_state(float(t), self.orb, s)
        return s[2]

    def to_quaternion(self, t, y):
        y = np.ascontiguousarray(y, dtype=np.float64)
        out = np.empty(7)
        self.GQ.euler_to_quat(y[:3], out[:4])
        w = np.empty(3)
        self.GB.omega_sunline_body(y, self.dlam(t), w)
        out[4:] = w
        return out

    def to_euler(self, t, yq, near=None):
        from symtop_gen.models.general_body import quaternion_to_euler
        e = quaternion_to_euler(yq, near)
        if np.isnan(e[0]):
            return e
        rel = np.empty(3)
        self.GB.relative_rate_sunline(np.ascontiguousarray(yq, dtype=np.float64), self.dlam(t),
                                      rel)
        r = np.empty(3)
        self.GQ.omega_to_rates(np.ascontiguousarray(e[:3]), rel, r)
        e[3:] = r
        return e

    def to_quaternion_many(self, t, es):
        """to_quaternion of each column of es (6, n) at the times t (n,): compiled
        (:func:`_sunline_quaternions`)."""
        out = np.empty((7, es.shape[1]))
        _sunline_quaternions(np.ascontiguousarray(t, dtype=np.float64),
                             np.ascontiguousarray(es, dtype=np.float64), self.orb, out)
        return out

    def to_euler_many(self, t, qs, near):
        """to_euler of each column of qs (7, n) at the times t (n,), branch references near
        (2, n): compiled (general_body.quaternions_to_euler, then the rates relative to the
        frame, :func:`_sunline_rates`)."""
        from symtop_gen.models.general_body import quaternions_to_euler
        qs = np.ascontiguousarray(qs, dtype=np.float64)
        out = np.empty((6, qs.shape[1]))
        quaternions_to_euler(qs, np.ascontiguousarray(near, dtype=np.float64), THETA_MIN, out)
        _sunline_rates(np.ascontiguousarray(t, dtype=np.float64), qs, self.orb, out)
        return out


@numba.njit(cache=True)
def _sunline_quaternions(t, es, orb, out):
    """SunLineFrame.to_quaternion of each column of es at t[k] (generated euler_to_quat,
    orbit_state, omega_sunline_body)."""
    s = np.empty(5)
    y = np.empty(6)
    q = np.empty(4)
    w = np.empty(3)
    for k in range(es.shape[1]):
        for i in range(6):
            y[i] = es[i, k]
        GQ.euler_to_quat(y[:3], q)
        GL.orbit_state(t[k], orb, s)
        GSB.omega_sunline_body(y, s[2], w)
        for i in range(4):
            out[i, k] = q[i]
        out[4, k], out[5, k], out[6, k] = w[0], w[1], w[2]


@numba.njit(cache=True)
def _sunline_rates(t, qs, orb, out):
    """The Euler rates out[3:, k] of SunLineFrame.to_euler, from Omega relative to the Sun-line
    frame at t[k] (generated orbit_state, relative_rate_sunline, omega_to_rates), where the
    angles out[:3, k] are defined."""
    s = np.empty(5)
    rel = np.empty(3)
    r = np.empty(3)
    ang = np.empty(3)
    y = np.empty(7)
    for k in range(qs.shape[1]):
        if math.isnan(out[0, k]):
            continue
        GL.orbit_state(t[k], orb, s)
        for i in range(7):
            y[i] = qs[i, k]
        GSB.relative_rate_sunline(y, s[2], rel)
        ang[0], ang[1], ang[2] = out[0, k], out[1, k], out[2, k]
        GQ.omega_to_rates(ang, rel, r)
        out[3, k], out[4, k], out[5, k] = r[0], r[1], r[2]


def attitude_system(sc, env, y0, formulation, options):
    """The System of any rigid body (Spacecraft or GeneralSpacecraft) in the Sun-line frame in
    any formulation: the Euler form (generated rhs_symtop_sunline for the symmetric top, else
    rhs_general_sunline), the quaternion form (rhs_quat_sunline: q relative to the Sun-line
    frame, Omega inertial), switched as in symtop_gen.models.general_body.attitude_system.
    Drift: quaternion_norm; axial_rate (Omega_z) for the symmetric top; without pressure the
    kinetic energy and |L| (frame-independent)."""
    from symtop_gen.generated import sunline_bodies as GB
    from symtop_gen.models import general_body as GBM
    body, sym = GBM._body(sc)
    orb = orbit_vector(env.orbit, env.eccentricity, env.mean_anomaly0, env.year)
    frame = SunLineFrame(orb)
    ye0, yq0 = GBM.start_state(y0, formulation, frame)
    p_hat, P = env.p_hat, env.P
    s_lo, s_hi = GBM.pole_limits(formulation, options.switch_angle)
    if P > 0:
        check_lit(body, GBM._pb_quat(yq0, p_hat), name="y0 / p_hat")
    tail = GBM._tail(body, p_hat, P, s_lo, s_hi)
    pg = np.concatenate([GBM.params_general(body, p_hat, P)[:len(GB.SUNLINE_GENERAL_PARAMS)
                                                             - len(orb)], orb])
    if sym is not None:
        euler = (GL.rhs_symtop_sunline,
                 np.concatenate([params_vector_sunline(sym, p_hat, P, orb), tail]),
                 GBM.euler_events)
    else:
        euler = (GB.rhs_general_sunline, np.concatenate([pg, tail]), GBM.euler_events)
    quat = (GB.rhs_quat_sunline, np.concatenate([pg, tail]), GBM.quat_events)

    def drift(yq0_, end, norm_dev):
        i0 = GBM.invariants_quaternion(body, yq0_)
        i1 = GBM.invariants_quaternion(body, end.y_quat)
        rel = lambda a, b: abs(b - a) / max(abs(a), 1e-300)  # noqa: E731
        d = {"quaternion_norm": norm_dev}
        if sym is not None:
            d["axial_rate"] = rel(yq0_[6], end.y_quat[6])
        if P == 0.0:
            d["energy"] = rel(i0[0], i1[0])
            d["angular_momentum"] = rel(i0[1], i1[1])
        return d

    return GBM.attitude_system(
        f"{'symmetric top' if sym is not None else 'general body'} in {env!r}", formulation,
        ye0, yq0, s_lo, euler, quat, drift, frame=frame, time=TimeDependence("analytic"),
        label=f"-sunline-{env.orbit}")


# ------------------------------------------------------------------ precession-period check
