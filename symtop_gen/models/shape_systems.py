"""Any axisymmetric spacecraft (a Shape of bands, symtop_gen.models.shape) compiled to a System:
the fixed Sun and the Sun-line frame, each in every formulation.

No physics here: the torque is K = P k(u) (z_hat x p_hat_body) with k from the shape's kernel
``k_of_u`` (the generated band closed forms, derive/band_torque.py) and generated
``torque_from_k``; the directions are generated ``body_direction`` (memo eq. 37, Euler angles)
or ``body_direction_quat``; the accelerations generated ``accel_symtop`` (memo eq. 18),
``quat_accel`` (Euler's equations, q' = q (x) (0, Omega)/2) -- under a fixed Sun in Euler
angles the psi-free fused form ``accel_symtop_scalar_k`` with u from ``axis_cosine`` -- or, in
the Sun-line frame,
``accel_symtop_sunline`` with lambda', lambda'' and (1 AU/r)^2 from generated ``orbit_state``;
the quaternion state in the Sun-line frame (q relative to the frame, Omega the inertial body
rate) takes q' = q (x) (0, Omega - R(q) (0, lambda', 0))/2 with generated
``relative_rate_sunline`` (derive/sunline_bodies.py) and Euler's equations from ``quat_accel``.

Parameters: p = (I_xy, I_z, p_X, p_Y, p_Z, P, [n_orb, e_orb, M_0], s_lo, s_hi) + the shape's
packed k_params() (its first three entries: number of faces, u_lo, u_hi) -- or, for the Euler
form under a fixed Sun, one piece's block (piece_blocks): that form runs on one piece of
u_range between breakpoints and restarts on the next at each (``breakpoint_below`` /
``breakpoint_above``, crossings "breakpoint"), as the memo's model restarts at the lit /
partly-lit boundary, so no step straddles a kink of k and k is read without a search.

Validity.  The torque is exact where no part of the shape shades another, u in the shape's
u_range: the events ``sun_angle_below_range`` (u < u_lo) and ``sun_angle_above_range``
(u > u_hi) stop the run there, never extrapolating (see k_held_at_the_range); the Euler
forms stop at |sin theta| = s_lo
(``theta_singular``, or the switch to quaternions in "auto").
"""
import math

import numba
import numpy as np

from symtop_gen.generated import band_torque as GBT
from symtop_gen.generated import quaternion as GQ
from symtop_gen.generated import shield_torque as GS
from symtop_gen.generated import sunline as GL
from symtop_gen.generated import sunline_bodies as GSB
from symtop_gen.models.shadow_table import table_value
from symtop_gen.models.shape import PIECE_BLOCK_HEAD, k_of_u_at, k_piece, k_piece_polynomial
from symtop_gen.models.shield import along_z
from symtop_gen.models.system import (RESTART, Form, ReportedState, System, TimeDependence,
                                      Transition)

EVENT_NAMES = ("sun_angle_below_range", "sun_angle_above_range", "theta_singular")
QUAT_EVENT_NAMES = ("sun_angle_below_range", "sun_angle_above_range", "theta_safe")
HEAD = 8          # I_xy, I_z, p_X, p_Y, p_Z, P, s_lo, s_hi
HEAD_SUNLINE = 11  # ... and n_orb, e_orb, M_0


@numba.njit(cache=True)
def _range_events(u, q, out):
    out[0] = u - q[1] if q[1] > -1.0 else 1.0
    out[1] = q[2] - u if q[2] < 1.0 else 1.0


@numba.njit(cache=True)
def k_held_at_the_range(u, p, o):
    """k_of_u_at(u, p, o) with u held inside the shape's range [p[o + 1], p[o + 2]], for the
    right-hand sides that search the whole packed shape (the single forms).
    Only a step that crosses the range's end sees a held value: its stages may lie beyond it,
    the range event locates the crossing on that step and the run stops there, so no reported
    state lies beyond the range.  (k_of_u itself is NaN there, and a step with a NaN stage is
    only shrunk, forever: the run would never reach the event.)"""
    return k_of_u_at(min(max(u, p[o + 1]), p[o + 2]), p, o)


@numba.njit(cache=True)
def _torque(pb, P, q, K):
    GBT.torque_from_k(pb, k_held_at_the_range(pb[2], q, 0), P, K)


@numba.njit(cache=True)
def rhs_shape(t, y, p, out):
    """dy/dt of the shape's symmetric top under a fixed Sun: memo eqs. (18), (51)-(54) fused
    for K = P k(u) (z x p_body) (generated accel_symtop_scalar_k, psi-free), u from generated
    axis_cosine (memo eq. 37)."""
    u = GBT.axis_cosine(y, p[2:5])
    GBT.accel_symtop_scalar_k(y, p[2:5], p[0:2], p[5] * k_held_at_the_range(u, p, HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def rhs_shape_z(t, y, p, out):
    """rhs_shape for p_hat along the reference Z axis (generated accel_symtop_scalar_k_z and
    axis_cosine_z: p_X = p_Y = 0 substituted, phi drops out)."""
    u = GBT.axis_cosine_z(y, p[2:5])
    GBT.accel_symtop_scalar_k_z(y, p[2:5], p[0:2], p[5] * k_held_at_the_range(u, p, HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def events_shape(t, y, p, out):
    _range_events(GBT.axis_cosine(y, p[2:5]), p[HEAD:], out)
    out[2] = abs(math.sin(y[1])) - p[6]


@numba.njit(cache=True)
def events_shape_z(t, y, p, out):
    _range_events(GBT.axis_cosine_z(y, p[2:5]), p[HEAD:], out)
    out[2] = abs(math.sin(y[1])) - p[6]


# ---------------------------------------------------------------- one form per piece (Euler)
# The Euler form under a fixed Sun runs on one piece of u_range between breakpoints at a time
# and restarts on the next at each breakpoint (as the memo's model restarts at the lit /
# partly-lit boundary): no step straddles a kink of k, and k is read without a search or a
# branch.  Parameters: HEAD floats, then the piece's block (AxisymmetricSpacecraft.piece_blocks).
PIECE_EVENT_NAMES = ("breakpoint_below", "breakpoint_above", "theta_singular")


@numba.njit(cache=True)
def rhs_piece(t, y, p, out):
    """rhs_shape on one piece (generated axis_cosine, accel_symtop_scalar_k; k_piece)."""
    u = GBT.axis_cosine(y, p[2:5])
    GBT.accel_symtop_scalar_k(y, p[2:5], p[0:2], p[5] * k_piece(u, p, HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def rhs_piece_z(t, y, p, out):
    """rhs_piece for p_hat along Z (generated axis_cosine_z, accel_symtop_scalar_k_z)."""
    u = GBT.axis_cosine_z(y, p[2:5])
    GBT.accel_symtop_scalar_k_z(y, p[2:5], p[0:2], p[5] * k_piece(u, p, HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def rhs_piece_polynomial(t, y, p, out):
    """rhs_piece on a piece with fully lit and dark faces only (k_piece_polynomial)."""
    u = GBT.axis_cosine(y, p[2:5])
    GBT.accel_symtop_scalar_k(y, p[2:5], p[0:2], p[5] * k_piece_polynomial(u, p, HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def rhs_piece_polynomial_z(t, y, p, out):
    """rhs_piece_polynomial for p_hat along Z."""
    u = GBT.axis_cosine_z(y, p[2:5])
    GBT.accel_symtop_scalar_k_z(y, p[2:5], p[0:2], p[5] * k_piece_polynomial(u, p, HEAD),
                                out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def rhs_piece_table(t, y, p, out):
    """rhs_piece on a piece of the shadow table: its runtime form read by
    models.shadow_table.table_value directly.  Not through k_piece: its call (k_piece holds a
    loop and is not inlined) measured ~50 ns more per stage in a serial chain of right-hand
    sides, as a DOP853 step is."""
    u = GBT.axis_cosine(y, p[2:5])
    GBT.accel_symtop_scalar_k(y, p[2:5], p[0:2],
                              p[5] * table_value(u, p, HEAD + PIECE_BLOCK_HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def rhs_piece_table_z(t, y, p, out):
    """rhs_piece_table for p_hat along Z."""
    u = GBT.axis_cosine_z(y, p[2:5])
    GBT.accel_symtop_scalar_k_z(y, p[2:5], p[0:2],
                                p[5] * table_value(u, p, HEAD + PIECE_BLOCK_HEAD), out[3:])
    out[0], out[1], out[2] = y[3], y[4], y[5]


@numba.njit(cache=True)
def _piece_events(u, p, out):
    out[0] = u - p[HEAD] if p[HEAD] > -1.0 else 1.0
    out[1] = p[HEAD + 1] - u if p[HEAD + 1] < 1.0 else 1.0


@numba.njit(cache=True)
def events_piece(t, y, p, out):
    _piece_events(GBT.axis_cosine(y, p[2:5]), p, out)
    out[2] = abs(math.sin(y[1])) - p[6]


@numba.njit(cache=True)
def events_piece_z(t, y, p, out):
    _piece_events(GBT.axis_cosine_z(y, p[2:5]), p, out)
    out[2] = abs(math.sin(y[1])) - p[6]


def _piecewise_euler_system(sc, env, ye0, yq0, head, drift):
    """The Euler-angle System of the shape under a fixed Sun, one form per piece of u_range
    (``piece_blocks``), RESTART at each breakpoint (crossing "breakpoint"); the ends of
    u_range stop the run (``sun_angle_below_range`` / ``sun_angle_above_range``)."""
    from symtop_gen.models import general_body as GBM
    z = along_z(env.p_hat)
    blocks = sc.piece_blocks()
    u0 = float(GBT.axis_cosine(ye0, env.p_hat))
    start = 0
    while start < len(blocks) - 1 and u0 > blocks[start][1]:
        start += 1
    forms = {}
    last = len(blocks) - 1
    for j, (lo, hi, poly, block) in enumerate(blocks):
        if poly:
            rhs = rhs_piece_polynomial_z if z else rhs_piece_polynomial
        elif block[5] < 0.0:             # a piece of the shadow table
            rhs = rhs_piece_table_z if z else rhs_piece_table
        else:
            rhs = rhs_piece_z if z else rhs_piece
        names = ("sun_angle_below_range" if j == 0 else "breakpoint_below",
                 "sun_angle_above_range" if j == last else "breakpoint_above", "theta_singular")
        on = {}
        if j > 0:
            on["breakpoint_below"] = Transition(RESTART, f"piece_{j - 1}", crossing="breakpoint")
        if j < last:
            on["breakpoint_above"] = Transition(RESTART, f"piece_{j + 1}", crossing="breakpoint")
        forms[f"piece_{j}"] = Form(f"piece_{j}", rhs, np.concatenate([head, block]),
                                   events=events_piece_z if z else events_piece,
                                   event_names=names, on_event=on,
                                   report=GBM._euler_report(GBM.FixedFrame), kind="euler")
    norm_dev = abs(float(np.linalg.norm(yq0[:4])) - 1.0)

    def system_drift(s0, end, stats):
        if end.y_quat is None:               # the exact motion reports Euler states only
            end = ReportedState(end.t, end.y, GBM.FixedFrame.to_quaternion(end.t, end.y))
        return drift(yq0, end, max(norm_dev, stats.get("norm_dev", 0.0)))

    def exact():
        from symtop_gen.models.exact import exact_motion
        return exact_motion(sc, ye0, env.p_hat, env.P)
    from symtop_gen.models import shape_taylor as ST
    extras = {"exact": exact,
              "mean_rates": lambda: ST.fixed_sun_mean_rates(sc, ye0, env.p_hat, env.P)}
    unavailable = {}
    # the Taylor forms run from the reference frame's (ye0, p_hat), or from p_hat's pole
    # frame's (p_hat = +Z) where a piece they need has kernels for p_hat along Z only
    # (ST.PoleFrame; its wrap maps a form's to_plain back): the single form when its piece is
    # not linear in u, the forms through the breakpoints when any piece is not
    pole = ST.PoleFrame(sc, ye0, env.p_hat, env.P) \
        if ST.needs_pole_frame(blocks, env.p_hat) else None
    ref = (ye0, env.p_hat, lambda f: f)
    kind, tb = ST.taylor_piece(sc, blocks, start, env.p_hat, u0)
    y1, p1, wrap1 = ref
    if kind != "linear" and pole is not None:
        kind, tb = ST.taylor_piece(sc, blocks, start, pole.P_HAT, u0)
        y1, p1, wrap1 = pole.y0, pole.P_HAT, pole.wrap
        extras["taylor_mean_rates"] = pole.mean_rates
    if kind == "linear":              # k linear in u on the start piece: the memo's Taylor kernel
        extras["taylor"] = lambda order, w: wrap1(ST.fixed_sun_taylor_form(
            sc, y1, p1, env.P, blocks[start][3], ST.event_names(blocks, start), order, w))
    elif kind == "table":             # the table-cell kernels, cell to cell
        extras["taylor"] = lambda order, w: wrap1(ST.fixed_sun_table_form(
            sc, y1, p1, env.P, tb, start, order, w))
    else:
        unavailable["taylor"] = tb
    if kind is not None:              # through the breakpoints (partly_lit "continue")
        yt, pt, wrapt = ref if pole is None else (pole.y0, pole.P_HAT, pole.wrap)
        through = ST.through_forms(
            sc, blocks, pt, u0,
            lambda order, w: lambda block, names: wrapt(ST.fixed_sun_taylor_form(
                sc, yt, pt, env.P, block, names, order, w)),
            lambda order, w: lambda tb_, j, u, stops: wrapt(ST.fixed_sun_table_form(
                sc, yt, pt, env.P, tb_, j, order, w, u_start=u, stops=stops)))
        if through is not None:
            extras["taylor_forms"] = through
            if pole is not None:
                extras["taylor_forms_mean_rates"] = pole.mean_rates
    return System(f"{sc!r} in {env!r}", forms, f"piece_{start}", ye0,
                  drift=system_drift, extras=extras,
                  record_segments=True, initial_carry={"last": (ye0[0], ye0[2]),
                                                       "norm_dev": norm_dev},
                  start_report=(ye0, yq0),
                  crossing_message="crossed a breakpoint of k(u) {n} times",
                  unavailable=unavailable)


@numba.njit(cache=True)
def rhs_shape_quat(t, y, p, out):
    """d/dt (q, Omega) of the shape's symmetric top under a fixed Sun."""
    pb, K, I3 = np.empty(3), np.empty(3), np.empty(3)
    GQ.body_direction_quat(y[:4], p[2:5], pb)
    _torque(pb, p[5], p[HEAD:], K)
    I3[0], I3[1], I3[2] = p[0], p[0], p[1]
    GQ.quat_accel(y, K, I3, out)


@numba.njit(cache=True)
def events_shape_quat(t, y, p, out):
    pb = np.empty(3)
    GQ.body_direction_quat(y[:4], p[2:5], pb)
    _range_events(pb[2], p[HEAD:], out)
    out[2] = p[7] - GQ.sin_theta_quat(y[:4])


@numba.njit(cache=True)
def rhs_shape_sunline(t, y, p, out):
    """dy/dt of the shape's symmetric top, Euler angles from the Sun-line frame, p_hat fixed in
    that frame, pressure P (1 AU/r)^2 (generated accel_symtop_sunline, orbit_state)."""
    orb, pb, K, acc, lam = np.empty(5), np.empty(3), np.empty(3), np.empty(3), np.empty(2)
    GL.orbit_state(t, p[8:11], orb)
    GS.body_direction(y[:3], p[2:5], pb)
    _torque(pb, p[5] * orb[4], p[HEAD_SUNLINE:], K)
    lam[0], lam[1] = orb[2], orb[3]
    GL.accel_symtop_sunline(y, K, p[0:2], lam, acc)
    out[0], out[1], out[2] = y[3], y[4], y[5]
    out[3], out[4], out[5] = acc[0], acc[1], acc[2]


@numba.njit(cache=True)
def events_shape_sunline(t, y, p, out):
    pb = np.empty(3)
    GS.body_direction(y[:3], p[2:5], pb)
    _range_events(pb[2], p[HEAD_SUNLINE:], out)
    out[2] = abs(math.sin(y[1])) - p[6]


@numba.njit(cache=True)
def rhs_shape_quat_sunline(t, y, p, out):
    """d/dt (q, Omega) of the shape's symmetric top, q relative to the Sun-line frame, Omega the
    inertial body rate, p_hat fixed in the frame, pressure P (1 AU/r)^2: Euler's equations of
    generated quat_accel for K = P k(u) (z x p_body); q' the same function's
    q (x) (0, w)/2 evaluated at w = Omega - R(q) (0, lambda', 0) (generated
    relative_rate_sunline)."""
    orb, pb, K, I3 = np.empty(5), np.empty(3), np.empty(3), np.empty(3)
    GL.orbit_state(t, p[8:11], orb)
    GQ.body_direction_quat(y[:4], p[2:5], pb)
    _torque(pb, p[5] * orb[4], p[HEAD_SUNLINE:], K)
    I3[0], I3[1], I3[2] = p[0], p[0], p[1]
    GQ.quat_accel(y, K, I3, out)
    yr, dq = y.copy(), np.empty(7)
    GSB.relative_rate_sunline(y, orb[2], yr[4:7])
    GQ.quat_accel(yr, K, I3, dq)
    out[0], out[1], out[2], out[3] = dq[0], dq[1], dq[2], dq[3]


@numba.njit(cache=True)
def events_shape_quat_sunline(t, y, p, out):
    pb = np.empty(3)
    GQ.body_direction_quat(y[:4], p[2:5], pb)
    _range_events(pb[2], p[HEAD_SUNLINE:], out)
    out[2] = p[7] - GQ.sin_theta_quat(y[:4])


def _check_start(sc, u, name="y0 / p_hat"):
    lo, hi = sc.u_range
    if not lo <= u <= hi:
        xi = np.degrees(sc.sun_angle_range)
        raise ValueError(f"{name}: the Sun angle {math.degrees(math.acos(-u)):.6g} deg is "
                         f"outside the shape's range [{xi[0]:.6g}, {xi[1]:.6g}] deg, where part "
                         "of it would shade another (the spacecraft was made with shadows=False)")


def _drift(sc, p_hat, P):
    """Drift report from the quaternion states: axial_rate (Omega_z: K_z = 0), energy
    T + V(u) and L . p_hat (relative to |L|), exact integrals with p_hat fixed."""
    I3 = np.array([sc.I_xy, sc.I_xy, sc.I_z])

    def integrals(yq):
        inv = np.empty(6)
        GQ.invariants_quat(np.asarray(yq, dtype=np.float64), I3, inv)
        pb = np.empty(3)
        GQ.body_direction_quat(np.asarray(yq[:4], dtype=np.float64), p_hat, pb)
        V = sc.potential(min(max(pb[2], sc.u_range[0]), sc.u_range[1]), P) if P > 0 else 0.0
        return inv[0] + V, float(np.dot(inv[2:5], p_hat)), inv[1], float(yq[6])

    def drift(yq0, end, norm_dev):
        E0, L0, n0, w0 = integrals(yq0)
        E1, L1, _, w1 = integrals(end.y_quat)
        return {"quaternion_norm": norm_dev,
                "axial_rate": abs(w1 - w0) / max(abs(w0), 1e-300),
                "energy": abs(E1 - E0) / max(abs(E0), 1e-300),
                "L_p": abs(L1 - L0) / max(n0, 1e-300)}
    return drift


def fixed_sun_system(sc, env, y0, formulation, options):
    """The System of the shape ``sc`` under ``env`` (a FixedSun) in any formulation (the Euler
    and quaternion forms, switched as general_body.attitude_system does)."""
    from symtop_gen.models import general_body as GBM
    ye0, yq0 = GBM.start_state(y0, formulation)
    s_lo, s_hi = GBM.pole_limits(formulation, options.switch_angle)
    pb = np.empty(3)
    GQ.body_direction_quat(yq0[:4], env.p_hat, pb)
    _check_start(sc, pb[2])
    head = np.concatenate([sc.inertia, env.p_hat, [env.P, s_lo, s_hi]])
    if formulation == "euler":
        return _piecewise_euler_system(sc, env, ye0, yq0, head, _drift(sc, env.p_hat, env.P))
    p = np.concatenate([head, sc.k_params()])
    # chosen per run, not by a branch inside compiled code (as shield.fully_lit_functions)
    euler = (rhs_shape_z, p, events_shape_z) if along_z(env.p_hat) else (rhs_shape, p, events_shape)
    return GBM.attitude_system(
        f"{sc!r} in {env!r}", formulation, ye0, yq0, s_lo,
        euler, (rhs_shape_quat, p, events_shape_quat),
        _drift(sc, env.p_hat, env.P), event_names=(EVENT_NAMES, QUAT_EVENT_NAMES))


def sunline_system(sc, env, y0, formulation, options):
    """The System of the shape ``sc`` in the Sun-line frame of ``env`` (a SunLine): Euler angles
    measured from the frame (formulation "euler", one form), the quaternion state relative to
    the frame ("quaternion"), or both switched near the poles ("auto"), as
    general_body.attitude_system does.  Drift: axial_rate (Omega_z, conserved: K_z = 0) and, with
    a quaternion state, quaternion_norm."""
    from symtop_gen.models import general_body as GBM
    from symtop_gen.models.spacecraft import THETA_MIN, check_state
    from symtop_gen.models.sunline import SunLineFrame, axial_rate_drift, orbit_vector
    orb = orbit_vector(env.orbit, env.eccentricity, env.mean_anomaly0, env.year)
    if formulation == "euler":
        y0 = check_state(y0, "y0")
        pb = np.empty(3)
        GS.body_direction(y0[:3], env.p_hat, pb)
        _check_start(sc, pb[2])
        p = np.concatenate([sc.inertia, env.p_hat, [env.P, THETA_MIN, 2.0], orb, sc.k_params()])
        form = Form("shape", rhs_shape_sunline, p, events=events_shape_sunline,
                    event_names=EVENT_NAMES)
        from symtop_gen.models import shape_taylor as ST
        blocks = sc.piece_blocks()
        j = ST.start_piece(blocks, float(pb[2]))
        extras, unavailable = {}, {}
        kind, tb = ST.taylor_piece(sc, blocks, j, env.p_hat, float(pb[2]))
        if kind == "linear":      # k linear in u on the start piece: the memo's Taylor kernel
            extras["taylor"] = lambda order, w: ST.sunline_taylor_form(
                sc, y0, env.p_hat, env.P, orb, blocks[j][3], ST.event_names(blocks, j), w,
                order)
        elif kind == "table":     # the table-cell kernels, cell to cell
            extras["taylor"] = lambda order, w: ST.sunline_table_form(
                sc, y0, env.p_hat, env.P, orb, tb, j, w, order)
        else:
            unavailable["taylor"] = tb
        if kind is not None:      # through the breakpoints (partly_lit "continue")
            through = ST.through_forms(
                sc, blocks, env.p_hat, float(pb[2]),
                lambda order, w: lambda block, names: ST.sunline_taylor_form(
                    sc, y0, env.p_hat, env.P, orb, block, names, w, order, body=True),
                lambda order, w: lambda tb_, jj, u, stops: ST.sunline_table_form(
                    sc, y0, env.p_hat, env.P, orb, tb_, jj, w, order, u_start=u, stops=stops))
            if through is not None:
                extras["taylor_forms"] = through
        return System(f"{sc!r} in {env!r}", {"shape": form}, "shape", y0,
                      time=TimeDependence("analytic"), drift=axial_rate_drift(orb, sc.inertia),
                      extras=extras, label=f"-sunline-{env.orbit}", unavailable=unavailable,
                      crossing_message="crossed a breakpoint of k(u) {n} times")
    frame = SunLineFrame(orb)
    ye0, yq0 = GBM.start_state(y0, formulation, frame)
    s_lo, s_hi = GBM.pole_limits(formulation, options.switch_angle)
    pb = np.empty(3)
    GQ.body_direction_quat(yq0[:4], env.p_hat, pb)
    _check_start(sc, pb[2])
    p = np.concatenate([sc.inertia, env.p_hat, [env.P, s_lo, s_hi], orb, sc.k_params()])

    def drift(yq0_, end, norm_dev):
        w0, w1 = float(yq0_[6]), float(end.y_quat[6])
        return {"quaternion_norm": norm_dev, "axial_rate": abs(w1 - w0) / max(abs(w0), 1e-300)}

    return GBM.attitude_system(
        f"{sc!r} in {env!r}", formulation, ye0, yq0, s_lo,
        (rhs_shape_sunline, p, events_shape_sunline),
        (rhs_shape_quat_sunline, p, events_shape_quat_sunline), drift, frame=frame,
        event_names=(EVENT_NAMES, QUAT_EVENT_NAMES), time=TimeDependence("analytic"),
        label=f"-sunline-{env.orbit}")
