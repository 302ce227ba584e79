"""A shape of bands (symtop_gen.models.shape) under several pressure fields at once
(``PressureFields``: seeded series of sunlight and solar wind), in every formulation.

Composition only -- no formulas here.  Each field f has its pressure P_f(t) and direction
p_hat_f(t) from its series (:func:`symtop_gen.models.fields.field_at`: the same interpolation as
the cone-and-top shield's fields); its torque is K_f = P_f k_f(u_f) (z_hat x p_hat_f,body)
(generated ``torque_from_k``, the shape's kernel ``k_of_u``), u_f = z_hat . p_hat_f,body from
generated ``body_direction`` (memo eq. 37) or ``body_direction_quat``.  The summed torque drives
generated ``accel_symtop`` (memo eq. 18) or ``quat_accel`` (Euler's equations).

Per-field optics, as for the cone-and-top shield: a field with ``albedo_override`` (the solar
wind: absorbed protons, 0) sees the shape's bands with every face absorbing (no specular or
diffuse part, no thermal re-emission); a field without it (sunlight) sees the shape's own optics.

Flat parameter vector (the series part laid out as symtop_gen.models.fields.pack_params, so that
``field_at`` reads it unchanged; the 8 slots that hold a shield's geom there hold the offset and
length of the field's packed k parameters here):

    p = [I_xy, I_z, m, cubic,  (k_off, k_len, 0 x 6, t0_f, dt_f, n_f) for f in 0..m-1,
         (P_f[n_f], p_hat_f[n_f, 3]) for f in 0..m-1,  k_params_f for f in 0..m-1,  s_lo, s_hi]

Validity: the torque is exact where no part of the shape shades another (u in the shape's
u_range) for every field with P > 0; the events ``sun_angle_below_range`` /
``sun_angle_above_range`` stop the run there (never extrapolated: see
shape_systems.k_held_at_the_range), the Euler form stops at
|sin theta| = s_lo (``theta_singular``, or the switch to quaternions in "auto"), and the run
stops with ``left_series_grid`` outside a series' grid (the right-hand side is NaN there).
"""
import numba
import numpy as np

from symtop_gen.generated import band_torque as GBT
from symtop_gen.generated import quaternion as GQ
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import symtop_rhs as GR
from symtop_gen.models.fields import HEADER, PER_FIELD, _check_series, field_at, grid_span
from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Shape
from symtop_gen.models.shape_systems import EVENT_NAMES, QUAT_EVENT_NAMES, k_held_at_the_range
from symtop_gen.models.system import TimeDependence


@numba.njit(cache=True, nogil=True)
def _field_torques(t, y, p, quat, K):
    """Sum over the fields of P_f k_f(u_f) (z x p_f,body) into K (body frame, N m); NaN
    outside a series' grid."""
    m = int(p[2])
    K[0], K[1], K[2] = 0.0, 0.0, 0.0
    ph, pb, Kf = np.empty(3), np.empty(3), np.empty(3)
    for f in range(m):
        P = field_at(t, p, f, ph)
        if P != P:
            K[0], K[1], K[2] = np.nan, np.nan, np.nan
            return
        if quat:
            GQ.body_direction_quat(y[:4], ph, pb)
        else:
            GS.body_direction(y[:3], ph, pb)
        base = HEADER + PER_FIELD * f
        GBT.torque_from_k(pb, k_held_at_the_range(pb[2], p, int(p[base])), P, Kf)
        K[0] += Kf[0]
        K[1] += Kf[1]
        K[2] += Kf[2]


@numba.njit(cache=True, nogil=True)
def _range_margins(t, y, p, quat, out):
    """min over the fields with P > 0 of u_f - u_lo and u_hi - u_f (1 where a bound is the
    end of [-1, 1])."""
    m = int(p[2])
    out[0], out[1] = 1.0, 1.0
    ph, pb = np.empty(3), np.empty(3)
    for f in range(m):
        P = field_at(t, p, f, ph)
        if P > 0.0:
            if quat:
                GQ.body_direction_quat(y[:4], ph, pb)
            else:
                GS.body_direction(y[:3], ph, pb)
            base = HEADER + PER_FIELD * f
            off = int(p[base])
            lo, hi = p[off + 1], p[off + 2]
            if lo > -1.0 and pb[2] - lo < out[0]:
                out[0] = pb[2] - lo
            if hi < 1.0 and hi - pb[2] < out[1]:
                out[1] = hi - pb[2]


@numba.njit(cache=True, nogil=True)
def rhs_shape_fields(t, y, p, out):
    """dy/dt of the shape's symmetric top under every field (memo eq. 18, K = sum_f K_f)."""
    K, acc = np.empty(3), np.empty(3)
    _field_torques(t, y, p, False, K)
    GR.accel_symtop(y, K, p[0:2], acc)
    out[0], out[1], out[2] = y[3], y[4], y[5]
    out[3], out[4], out[5] = acc[0], acc[1], acc[2]


@numba.njit(cache=True, nogil=True)
def events_shape_fields(t, y, p, out):
    _range_margins(t, y, p, False, out)
    out[2] = abs(np.sin(y[1])) - p[p.shape[0] - 2]


@numba.njit(cache=True, nogil=True)
def rhs_shape_fields_quat(t, y, p, out):
    """d/dt (q, Omega) of the shape's symmetric top under every field (quat_accel)."""
    K, I3 = np.empty(3), np.empty(3)
    _field_torques(t, y, p, True, K)
    I3[0], I3[1], I3[2] = p[0], p[0], p[1]
    GQ.quat_accel(y, K, I3, out)


@numba.njit(cache=True, nogil=True)
def events_shape_fields_quat(t, y, p, out):
    _range_margins(t, y, p, True, out)
    out[2] = p[p.shape[0] - 1] - GQ.sin_theta_quat(y[:4])


def absorbing(sc):
    """The spacecraft ``sc`` with every face of its shape absorbing (no specular or diffuse
    part, no thermal re-emission): what an absorbed field (albedo_override = 0) sees."""
    shape = Shape([Band(b.p0, b.p1) for b in sc.shape.bands])
    return AxisymmetricSpacecraft(shape, I_xy=sc.I_xy, I_z=sc.I_z, shadows=sc.shadows)


def pack_params(sc, fields, cubic, s_lo, s_hi):
    """The flat parameter vector of the module docstring."""
    fields = _check_series(fields)
    blocks = []
    for s in fields:
        if s.albedo_override is None:
            blocks.append(sc.k_params())
        elif float(s.albedo_override) == 0.0:
            blocks.append(absorbing(sc).k_params())
        else:
            raise ValueError(f"series {s.name!r}: albedo_override must be None or 0 (absorbed "
                             f"flux), got {s.albedo_override}")
    head = [sc.I_xy, sc.I_z, float(len(fields)), 1.0 if cubic else 0.0]
    data = [np.concatenate([s.P, s.p_hat.ravel()]) for s in fields]
    off = len(head) + PER_FIELD * len(fields) + sum(d.size for d in data)
    for s, b in zip(fields, blocks):
        head += [float(off), float(b.size)] + [0.0] * 6 + [float(s.t0), float(s.dt), float(s.n)]
        off += b.size
    return np.concatenate([np.array(head)] + data + blocks + [np.array([s_lo, s_hi])])


def system(sc, env, y0, formulation, options):
    """The System of the shape ``sc`` under ``env``'s fields (a PressureFields) from y0 at
    env.t0, in any formulation (the Euler and quaternion forms switched as
    general_body.attitude_system does); tabulated in time as the shield's fields are.
    Drift: axial_rate (Omega_z: K_z = 0 for every field) and, with a quaternion state,
    quaternion_norm.

    Raises ValueError naming y0 when some field's Sun angle at t0 is outside the shape's
    range."""
    from symtop_gen.models import general_body as GBM
    fields = _check_series(env.series)
    ye0, yq0 = GBM.start_state(y0, formulation)
    s_lo, s_hi = GBM.pole_limits(formulation, options.switch_angle)
    p = pack_params(sc, fields, env.cubic, s_lo, s_hi)
    ev = np.empty(3)
    events_shape_fields_quat(env.t0, yq0, p, ev)
    if ev[0] < 0 or ev[1] < 0:
        lo, hi = np.degrees(sc.sun_angle_range)
        raise ValueError(f"y0: some field's Sun angle at t0 is outside the shape's range "
                         f"[{lo:.6g}, {hi:.6g}] deg, where part of it would shade another "
                         "(the spacecraft was made with shadows=False)")
    lo_t, hi_t = grid_span(fields)
    nodes = np.unique(np.concatenate([s.t0 + s.dt * np.arange(s.n) for s in fields]))

    def drift(yq0_, end, norm_dev):
        w0, w1 = float(yq0_[6]), float(end.y_quat[6])
        return {"quaternion_norm": norm_dev, "axial_rate": abs(w1 - w0) / max(abs(w0), 1e-300)}

    return GBM.attitude_system(
        f"{sc!r} in {env!r}", formulation, ye0, yq0, s_lo,
        (rhs_shape_fields, p, events_shape_fields),
        (rhs_shape_fields_quat, p, events_shape_fields_quat), drift, t0=env.t0,
        event_names=(EVENT_NAMES, QUAT_EVENT_NAMES),
        time=TimeDependence("tabulated", (lo_t, hi_t), nodes, "every series' grid"),
        label="-fields", result_attrs={"fields": fields})
