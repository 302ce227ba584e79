"""Time-dependent multi-field dynamics: several seeded pressure series acting at once.

Composition only -- no formulas here.  ``rhs_fields`` evaluates every field's series at ``t``
(:func:`symtop_gen.fields.pressure_at`), turns each field's direction into body components
(generated ``body_direction``, memo eq. 37), adds the fields' generated shield torques
(``torque_total``, memo eqs. 47 + 49), each with its own direction and its own optics, and calls
the generated Euler-angle accelerations (``accel_symtop``, memo eq. 18).

Per-field optics: a field with ``albedo_override`` (the solar wind: absorbed protons, 0) uses
the spacecraft's geometry with A_C = A_T = D_C = D_T = that value's absorbed model (0); a field
without it (sunlight) uses the spacecraft's optical albedos.

Flat parameter vector ``p`` (one per ensemble member, so that
:func:`symtop_gen.ensemble.integrate_many` can take it):

    p = [I_xy, I_z, m, cubic,  (geom_f[8], t0_f, dt_f, n_f) for f in 0..m-1,
         (P_f[n_f], p_hat_f[n_f, 3] row-major) for f in 0..m-1,  tail-padding]

Stops: where the shield stops being fully lit for any field or the top is unlit
(events ``shield_partly_lit``, ``top_unlit``, as in :mod:`symtop_gen.models.fixed_sun`), where theta
reaches 0 or pi, and -- since series are never extrapolated -- the right-hand side is NaN
outside a series' grid (the run then stops with a non-finite status, reported as
``left_series_grid``); a run whose ``t_end`` lies beyond any grid is refused up front.
"""
import math
from typing import Sequence

import numba
import numpy as np

from symtop_gen.generated import general_body as GG
from symtop_gen.generated import quaternion as GQ
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.environment.pressure import PressureSeries, pressure_at
from symtop_gen.models.spacecraft import THETA_MIN, Spacecraft, check_state
from symtop_gen.models.system import Form, System, TimeDependence

HEADER = 4          # I_xy, I_z, m, cubic
PER_FIELD = 11      # geom (8), t0, dt, n
EVENT_NAMES = ("shield_partly_lit", "top_unlit", "theta_singular")


@numba.njit(cache=True, nogil=True)
def _data_offset(p, f):
    m = int(p[2])
    off = HEADER + PER_FIELD * m
    for g in range(f):
        off += 4 * int(p[HEADER + PER_FIELD * g + 10])
    return off


@numba.njit(cache=True, nogil=True)
def field_at(t, p, f, out_phat):
    """Pressure of field f at t (NaN outside its grid), its direction into out_phat (ref frame)."""
    base = HEADER + PER_FIELD * f
    t0 = p[base + 8]
    dt = p[base + 9]
    n = int(p[base + 10])
    off = _data_offset(p, f)
    P = p[off:off + n]
    ph = p[off + n:off + 4 * n].reshape((n, 3))
    return pressure_at(t, t0, dt, P, ph, out_phat, p[3] != 0.0)


@numba.njit(cache=True, nogil=True)
def _sum_field_torques(t, y, p, quat, K):
    """Sum over the fields of the generated shield torque (body frame, N m) into K, the
    attitude Euler angles (generated body_direction) or a quaternion (body_direction_quat)."""
    m = int(p[2])
    K[0] = 0.0
    K[1] = 0.0
    K[2] = 0.0
    ph = np.empty(3)
    pb = np.empty(3)
    Kf = np.empty(3)
    for f in range(m):
        P = field_at(t, p, f, ph)
        if P != P:
            K[0] = np.nan
            K[1] = np.nan
            K[2] = np.nan
            return
        if quat:
            GQ.body_direction_quat(y[:4], ph, pb)
        else:
            GS.body_direction(y[:3], ph, pb)
        base = HEADER + PER_FIELD * f
        GS.torque_total(pb, p[base:base + 8], P, Kf)
        K[0] += Kf[0]
        K[1] += Kf[1]
        K[2] += Kf[2]


@numba.njit(cache=True, nogil=True)
def torque_fields(t, y, p, K):
    """Sum over the fields of the generated shield torque (body frame, N m) into K."""
    _sum_field_torques(t, y, p, False, K)


@numba.njit(cache=True, nogil=True)
def rhs_fields(t, y, p, out):
    """dy/dt with the summed torques of every field (memo eq. 18 for K = sum_f K_f)."""
    K = np.empty(3)
    torque_fields(t, y, p, K)
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    acc = np.empty(3)
    GR.accel_symtop(y, K, p[0:2], acc)
    out[3] = acc[0]
    out[4] = acc[1]
    out[5] = acc[2]


@numba.njit(cache=True, nogil=True)
def events_fields(t, y, p, out):
    """Validity events (> 0 while valid): min over fields with P > 0 of the lit margins (memo
    eq. 33), and |sin theta| - THETA_MIN."""
    m = int(p[2])
    out[0] = 1.0
    out[1] = 1.0
    ph = np.empty(3)
    pb = np.empty(3)
    mg = np.empty(2)
    for f in range(m):
        P = field_at(t, p, f, ph)
        if P > 0.0:
            GS.body_direction(y[:3], ph, pb)
            base = HEADER + PER_FIELD * f
            GS.lit_margins(pb, p[base:base + 8], mg)
            if mg[0] < out[0]:
                out[0] = mg[0]
            if mg[1] < out[1]:
                out[1] = mg[1]
    out[2] = abs(math.sin(y[1])) - THETA_MIN


# ------------------------------------------------ any rigid body, and the quaternion state
FIELD_TAIL = 5      # appended to the packed fields: I_x, I_y, I_z, s_lo, s_hi


@numba.njit(cache=True, nogil=True)
def rhs_fields_general(t, y, p, out):
    """dy/dt of any rigid body (Euler angles, memo eq. 15 solved: generated accel_general) with
    the summed torques of every field; inertia3 from the tail."""
    n = p.shape[0]
    K = np.empty(3)
    torque_fields(t, y, p, K)
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    acc = np.empty(3)
    GG.accel_general(y, K, p[n - FIELD_TAIL:n - 2], acc)
    out[3] = acc[0]
    out[4] = acc[1]
    out[5] = acc[2]


@numba.njit(cache=True, nogil=True)
def rhs_fields_quat(t, y, p, out):
    """d/dt (q, Omega) with the summed torques of every field (generated quat_accel)."""
    n = p.shape[0]
    K = np.empty(3)
    _sum_field_torques(t, y, p, True, K)
    GQ.quat_accel(y, K, p[n - FIELD_TAIL:n - 2], out)


@numba.njit(cache=True, nogil=True)
def _field_margins(t, y, p, quat, out):
    m = int(p[2])
    out[0] = 1.0
    out[1] = 1.0
    ph = np.empty(3)
    pb = np.empty(3)
    mg = np.empty(2)
    for f in range(m):
        P = field_at(t, p, f, ph)
        if P > 0.0:
            if quat:
                GQ.body_direction_quat(y[:4], ph, pb)
            else:
                GS.body_direction(y[:3], ph, pb)
            base = HEADER + PER_FIELD * f
            GS.lit_margins(pb, p[base:base + 8], mg)
            if mg[0] < out[0]:
                out[0] = mg[0]
            if mg[1] < out[1]:
                out[1] = mg[1]


@numba.njit(cache=True, nogil=True)
def events_fields_euler(t, y, p, out):
    """events_fields with the pole limit |sin theta| - s_lo from the tail."""
    n = p.shape[0]
    _field_margins(t, y, p, False, out)
    out[2] = abs(math.sin(y[1])) - p[n - 2]


@numba.njit(cache=True, nogil=True)
def events_fields_quat(t, y, p, out):
    """Lit margins of every field at the quaternion attitude, and s_hi - |sin theta|."""
    n = p.shape[0]
    _field_margins(t, y, p, True, out)
    out[2] = p[n - 1] - GQ.sin_theta_quat(y[:4])


def field_geom(sc, series):
    """The geom a field's torque is evaluated with: the spacecraft's optics, or an override."""
    g = sc.geom.copy()
    if series.albedo_override is not None:
        a = float(series.albedo_override)
        if a != 0.0:
            raise ValueError(f"series {series.name!r}: albedo_override must be None or 0 "
                             f"(absorbed flux), got {a}")
        g[4:8] = 0.0
    return g


def _check_series(fields):
    if isinstance(fields, PressureSeries):
        fields = [fields]
    fields = list(fields)
    if not fields:
        raise ValueError("fields must be a non-empty sequence of PressureSeries")
    for s in fields:
        if not isinstance(s, PressureSeries):
            raise ValueError(f"fields must contain PressureSeries, got {type(s).__name__}")
        if not (np.all(np.isfinite(s.P)) and np.all(s.P >= 0) and np.all(np.isfinite(s.p_hat))):
            raise ValueError(f"series {s.name!r}: P must be finite and >= 0, p_hat finite")
    return fields


def pack_params(sc, fields, cubic=True, length=None):
    """The flat parameter vector of :func:`rhs_fields` (module docstring); zero-padded to
    ``length`` when given (so that ensemble members of different sizes share one array).
    A GeneralSpacecraft packs I_x in the place of I_xy (its forms read the tail's moments)."""
    if not isinstance(sc, Spacecraft) and type(sc).__name__ != "GeneralSpacecraft":
        raise ValueError(f"sc must be a symtop_gen.Spacecraft, got {type(sc).__name__}")
    fields = _check_series(fields)
    I_xy = sc.I_xy if isinstance(sc, Spacecraft) else sc.I_x
    head = [I_xy, sc.I_z, float(len(fields)), 1.0 if cubic else 0.0]
    for s in fields:
        head += list(field_geom(sc, s)) + [float(s.t0), float(s.dt), float(s.n)]
    data = [np.concatenate([s.P, s.p_hat.ravel()]) for s in fields]
    p = np.concatenate([np.array(head)] + data)
    if length is not None:
        if length < p.size:
            raise ValueError(f"length must be >= {p.size} (the packed size), got {length}")
        p = np.concatenate([p, np.zeros(length - p.size)])
    return p


def grid_span(fields):
    """(latest t0, earliest grid end) over the series: where every series is defined."""
    fields = _check_series(fields)
    return max(s.t0 for s in fields), min(s.t_end for s in fields)


def system(sc, env, y0, formulation, options):
    """The System of the symmetric top ``sc`` under the summed torques of ``env``'s fields (a
    PressureFields) from y0 at env.t0 (memo eq. 18 with K = sum_f K_f).  One form, fully lit for
    every field (rhs_fields, events_fields); its time dependence is tabulated: the run may not
    leave any series' grid (the right-hand side is NaN outside it and the run stops with
    stop_reason ``left_series_grid``).  Drift: axial_rate (Omega_z, memo eq. 20: K_z = 0 for
    every field's shield torque).

    Raises ValueError naming y0 when it is invalid or the shield is not fully lit (or the top
    unlit) for some field at t0."""
    from symtop_gen.models.shield import _invariants
    fields = _check_series(env.series)
    if formulation != "euler" or not isinstance(sc, Spacecraft):
        return attitude_system(sc, env, y0, formulation, options)
    if not isinstance(sc, Spacecraft):
        raise ValueError(f"sc must be a symtop_gen.Spacecraft, got {type(sc).__name__}")
    y0 = check_state(y0, "y0")
    t0 = env.t0
    lo, hi = grid_span(fields)
    p = pack_params(sc, fields, env.cubic)
    ev = np.empty(3)
    events_fields(t0, y0, p, ev)
    if ev[0] <= 0 or ev[1] <= 0:
        raise ValueError("y0: the shield is not fully lit (or the top is unlit) for some field "
                         "at t0; the closed-form torques (memo eqs. 33, 47, 49) do not apply")
    nodes = np.unique(np.concatenate([s.t0 + s.dt * np.arange(s.n) for s in fields]))
    form = Form("fully_lit", rhs_fields, p, events=events_fields, event_names=EVENT_NAMES)

    def drift(start, end, stats):
        w0 = _invariants(sc, start.y)[0]
        w1 = _invariants(sc, end.y)[0]
        return {"axial_rate": abs(w1 - w0) / max(abs(w0), 1e-300)}

    return System(f"symmetric top in {env!r}", {"fully_lit": form}, "fully_lit", y0, t0=t0,
                  time=TimeDependence("tabulated", (lo, hi), nodes, "every series' grid"),
                  drift=drift, label="-fields", result_attrs={"fields": fields})


def attitude_system(sc, env, y0, formulation, options):
    """The System of any rigid body (Spacecraft or GeneralSpacecraft) under ``env``'s fields in
    any formulation: the Euler form (rhs_fields for the symmetric top, else rhs_fields_general),
    the quaternion form (rhs_fields_quat), switched as in
    symtop_gen.models.general_body.attitude_system; tabulated in time as :func:`system`.
    Drift: quaternion_norm, and axial_rate for the symmetric top."""
    from symtop_gen.models import general_body as GBM
    body, sym = GBM._body(sc)
    fields = _check_series(env.series)
    ye0, yq0 = GBM.start_state(y0, formulation)
    s_lo, s_hi = GBM.pole_limits(formulation, options.switch_angle)
    t0 = env.t0
    lo, hi = grid_span(fields)
    p = np.concatenate([pack_params(sym if sym is not None else body, fields, env.cubic),
                        body.inertia3, [s_lo, s_hi]])
    ev = np.empty(3)
    events_fields_quat(t0, yq0, p, ev)
    if ev[0] <= 0 or ev[1] <= 0:
        raise ValueError("y0: the shield is not fully lit (or the top is unlit) for some field "
                         "at t0; the closed-form torques (memo eqs. 33, 47, 49) do not apply")
    euler = (rhs_fields if sym is not None else rhs_fields_general, p, events_fields_euler)
    quat = (rhs_fields_quat, p, events_fields_quat)
    nodes = np.unique(np.concatenate([s.t0 + s.dt * np.arange(s.n) for s in fields]))

    def drift(yq0_, end, norm_dev):
        d = {"quaternion_norm": norm_dev}
        if sym is not None:
            d["axial_rate"] = abs(end.y_quat[6] - yq0_[6]) / max(abs(yq0_[6]), 1e-300)
        return d

    return GBM.attitude_system(
        f"{'symmetric top' if sym is not None else 'general body'} in {env!r}", formulation,
        ye0, yq0, s_lo, euler, quat, drift, t0=t0,
        time=TimeDependence("tabulated", (lo, hi), nodes, "every series' grid"),
        label="-fields", result_attrs={"fields": fields})
