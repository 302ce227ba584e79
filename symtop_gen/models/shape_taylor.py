"""The Taylor method for an axisymmetric shape on a piece of u_range where its k(u) is linear.

No physics here.  Between two breakpoints where every exposed face is fully lit or dark and
none is a cylinder, the shape's k(u) is a0 + a1 u (the sum of the faces' generated fully lit
polynomials, derive/band_torque.py; ``AxisymmetricSpacecraft.piece_blocks`` marks such a piece
``polynomial``).  That is the memo's fully lit torque form K = P (k1 u + k0) (z_hat x p_hat_body)
with k1 = a1, k0 = a0 (memo eqs. 47 + 49 written in u = z_hat . p_hat_body), whose Taylor
recurrences are generated already: generated/taylor_scaled.py under a fixed Sun and
generated/taylor_sunline.py in the Sun-line frame (derive/taylor.py, derive/taylor_sunline.py),
on the detrended state.  So a shape's run on such a piece is that kernel with the piece's
(k1, k0), and its events stop the run where u leaves the piece (``breakpoint_below`` /
``breakpoint_above``, or the ends of the shape's range) or |sin theta| falls to THETA_MIN.

Parameters: the kernel's own (p[:n]), then (u_lo, u_hi) of the piece (an end at -1 or 1 is
never an event).
"""
import math

import numba
import numpy as np

from symtop_gen.generated import band_torque as GBT
from symtop_gen.generated import scaled_state as GX
from symtop_gen.generated import taylor_scaled as GT
from symtop_gen.models.shield import EVENT_REACH_Z
from symtop_gen.models.spacecraft import THETA_MIN
from symtop_gen.models.system import TaylorForm

N_FIXED = 10        # taylor_scaled's parameters: I_xy, I_z, p_X, p_Y, p_Z, P, k1, k0, W_phi, W_psi


@numba.njit(cache=True)
def _piece_margins(u, lo, hi, out):
    out[0] = u - lo if lo > -1.0 else 1.0
    out[1] = hi - u if hi < 1.0 else 1.0


@numba.njit(cache=True)
def piece_events(t, y, p, out):
    """Events on the detrended state (v, theta, ...) with phi = v + W_phi t: u = z_hat .
    p_hat_body (generated axis_cosine, memo eq. 37) against the piece's ends p[-2:], and
    |sin theta| - THETA_MIN.  p[8] is W_phi, p[2:5] p_hat."""
    a = np.empty(2)
    a[0] = y[0] + p[8] * t
    a[1] = y[1]
    n = p.size
    _piece_margins(GBT.axis_cosine(a, p[2:5]), p[n - 2], p[n - 1], out)
    out[2] = abs(math.sin(y[1])) - THETA_MIN


@numba.njit(cache=True)
def piece_events_z(t, y, p, out):
    """piece_events for p_hat along Z (generated axis_cosine_z: u = p_Z cos theta)."""
    n = p.size
    _piece_margins(GBT.axis_cosine_z(y, p[2:5]), p[n - 2], p[n - 1], out)
    out[2] = abs(math.sin(y[1])) - THETA_MIN


def event_names(blocks, j):
    last = len(blocks) - 1
    return ("sun_angle_below_range" if j == 0 else "breakpoint_below",
            "sun_angle_above_range" if j == last else "breakpoint_above", "theta_singular")


def no_kernel_reason(blocks, j, u0):
    """Why the shape has no Taylor form from u0 on piece j of ``blocks`` (piece_blocks): in
    words, for the propagator's refusal."""
    lo, hi, _, block = blocks[j]
    what = ("k(u) there is the shadow table (part of the shape shades another)"
            if block[5] < 0.0 else "a face is partly lit there" if block[5] > 0.0
            else "a lit cylinder adds a sqrt(1 - u^2) term to k")
    return (f"u = z_hat . p_hat_body = {u0:.6g} at y0 is on the piece [{lo:.6g}, {hi:.6g}] of "
            f"the shape's k(u), where {what}; the Taylor kernels run only the pieces where k is "
            "linear in u (every exposed face fully lit or dark)")


def start_piece(blocks, u0):
    j = 0
    while j < len(blocks) - 1 and u0 > blocks[j][1]:
        j += 1
    return j


def fixed_sun_mean_rates(sc, y0, p_hat, P):
    """(W_phi, W_psi), rad/s: memo eq. (57) for the shape (design.shape_precession_rate) at y0
    when P > 0 and psi' != 0, else y0's phi'; W_psi from the axial integral (memo eq. 20,
    generated spin_mean_rate)."""
    from symtop_gen.design import shape_precession_rate
    from symtop_gen.generated import invariants as GI
    w_phi = float(y0[3])
    if P > 0.0 and y0[5] != 0.0:
        w_phi = shape_precession_rate(sc, y0[1], y0[5], p_hat, P, phi=y0[0])
    inv = np.empty(6)
    GI.invariants(np.asarray(y0, dtype=np.float64), sc.inertia, inv)
    return w_phi, float(GX.spin_mean_rate(float(y0[1]), float(inv[0]), w_phi))


def fixed_sun_taylor_form(sc, y0, p_hat, P, block, names, order, w):
    """The Taylor form of the shape's piece ``block`` (piece_blocks, polynomial) under a fixed
    Sun: generated taylor_scaled (taylor_scaled_z for p_hat along Z) with k1 = a1, k0 = a0."""
    from symtop_gen.generated import taylor_unrolled as GU
    from symtop_gen.models.scaled import _to_plain_columns
    w = np.asarray(w, dtype=np.float64)
    lo, hi, a0, a1 = (float(v) for v in block[:4])
    p = np.concatenate([sc.inertia, p_hat, [P, a1, a0], w, [lo, hi]])
    ys0 = np.empty(6)
    GX.from_plain(0.0, np.asarray(y0, dtype=np.float64), w, ys0)
    z = p_hat[0] == p_hat[1] == 0.0
    name = "taylor_scaled_z" if z else "taylor_scaled"
    kernel = (getattr(GU, f"{name}_{order}") if order in GU.UNROLLED.get(name, ())
              else getattr(GT, name))
    return TaylorForm(kernel, GT.N_ROWS, piece_events_z if z else piece_events, names, p, ys0,
                      w, _to_plain_columns(w), event_reach=EVENT_REACH_Z if z else ())


def sunline_taylor_form(sc, y0, p_hat, P, orb, block, names, w, order=None):
    """The Taylor form of the shape's piece ``block`` (piece_blocks, polynomial) in the
    Sun-line frame: generated taylor_sunline (circular or Kepler orbit, _z for p_hat along Z)
    with k1 = a1, k0 = a0, on the state of models.sunline.taylor_form (psi' from the constant
    axial body rate, the true anomaly a state on the Kepler orbit)."""
    from symtop_gen.generated import sunline as GL
    from symtop_gen.generated import taylor_sunline as GTS
    from symtop_gen.models.sunline import N_TP, _plain_columns, kernel_start, taylor_kernel
    w = np.asarray(w, dtype=np.float64)
    y0 = np.asarray(y0, dtype=np.float64)
    lo, hi, a0, a1 = (float(v) for v in block[:4])
    s0, inv = np.empty(5), np.empty(6)
    GL.orbit_state(0.0, orb, s0)
    GL.invariants_sunline(y0, sc.inertia, s0[2], inv)
    p = np.concatenate([sc.inertia, p_hat, [P, a1, a0], w, orb[:2], [inv[0]], [lo, hi]])
    kepler = orb[1] != 0.0
    ys0 = kernel_start(y0, w, p, orb)
    z = p_hat[0] == p_hat[1] == 0.0
    name = "taylor_sunline_" + ("kepler" if kepler else "circular") + ("_z" if z else "")
    to_plain = _plain_columns(GTS.to_plain_kepler if kepler else GTS.to_plain_circular, p[:N_TP])
    return TaylorForm(taylor_kernel(name, order), GTS.N_ROWS,
                      piece_events_z if z else piece_events,
                      names, p, ys0, w, to_plain, rate_rows=(3, 4),
                      event_reach=EVENT_REACH_Z if z else ())
