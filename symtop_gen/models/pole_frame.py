"""Continuous reference-frame Euler angles of a motion computed in the pole frame (beyond the memo).

With p_hat fixed, the exact solution (and any other pole-frame computation) works in the frame
whose Z axis is p_hat: R_ref = R_pole M with M p_hat = e_z (R = Rz(psi) Rx(theta) Rz(phi), memo
eq. 10, reference components to body components).  ``atan2`` gives the reference-frame phi and
psi only modulo 2 pi.  Their continuous values (the ones an integrator of the reference-frame
equations returns) are found here without following the motion sample by sample.

Write R_pole = Rz(psi_p) N(phi_p, theta_p) with N = Rx(theta_p) Rz(phi_p).  Then

* phi_ref = arg f_node, f_node = -a_Y + i a_X, a = M^T (sin th_p sin ph_p, -sin th_p cos ph_p,
  cos th_p) the symmetry axis in reference components;
* psi_ref = psi_p + arg f_spin, f_spin = v_y + i v_x, v = N m, m = M e_Z the reference Z axis in
  pole components.

Both f depend on the axis direction (phi_p, theta_p) only, and at fixed theta_p they are
trigonometric polynomials of degree one, f(E) = A E + B / E + C with E = exp(i phi_p).  Factor
E f = A (E - r1)(E - r2).  A root inside the unit circle contributes phi_p + Arg(1 - r e^(-i phi_p)),
a root outside contributes a constant + Arg(1 - e^(i phi_p) / r).  Each Arg is taken of a number
with positive real part, so the sum is the continuous arg of f along any unwrapped phi_p, up to
a constant.  This is done at one theta_c inside the nutation band.  The step from theta_c to the
sample's theta_p adds Arg(f(theta_p) / f(theta_c)), which is continuous: along a meridian arc
shorter than pi that does not pass through +-Z, the azimuth turns by less than pi.

Both f vanish on the unit circle only where the symmetry axis is along +-Z of the reference
frame, at theta_p = beta or pi - beta (beta the angle between p_hat and Z).  So the branch is
exact for a nutation band [theta_lo, theta_hi] that holds neither, and :func:`branch_table`
refuses a band that does (the exact solution then gives its figures but no state).  There the reference-frame angles depend on which side of the Z axis
each pass goes, which the pole-frame solution does not keep.

The table (N_BRANCH floats): cos theta_c, sin theta_c, then for (node, spin) two roots each as
(re, im, side) with |re + i im| < 1 (side +1: the root r itself, inside; -1: 1 / r, outside),
then the two offsets that make the branch reproduce the start state.
"""
import cmath
import math

import numba
import numpy as np

#: floats of a branch table
N_BRANCH = 16
_B_COS, _B_SIN, _B_NODE, _B_SPIN, _B_OFF = 0, 1, 2, 8, 14
#: the band must stay this far (rad) from the reference Z axis's pole-frame colatitude
BAND_MARGIN = 1e-6


@numba.njit(cache=True)
def _coefficients(Mf, which, ct, st):
    """(alpha, beta, gamma) with f = alpha cos(phi_p) + beta sin(phi_p) + gamma at theta_p
    (ct, st its cosine and sine); which 0: f_node, 1: f_spin; Mf = M row-major."""
    if which == 0:
        al = -st * complex(-Mf[4], Mf[3])
        be = st * complex(-Mf[1], Mf[0])
        ga = ct * complex(-Mf[7], Mf[6])
    else:
        m0, m1, m2 = Mf[2], Mf[5], Mf[8]
        al = complex(ct * m1, m0)
        be = complex(-ct * m0, m1)
        ga = complex(st * m2, 0.0)
    return al, be, ga


@numba.njit(cache=True)
def _value(Mf, which, ct, st, cf, sf):
    al, be, ga = _coefficients(Mf, which, ct, st)
    return al * cf + be * sf + ga


@numba.njit(cache=True)
def _arg(z):
    return math.atan2(z.imag, z.real)


@numba.njit(cache=True)
def _lift(Mf, br, which, ph, ct, st):
    """The continuous arg of f_which at the pole-frame (phi_p unwrapped, theta_p), up to the
    table's constant (see the module docstring)."""
    cf, sf = math.cos(ph), math.sin(ph)
    e = complex(cf, sf)
    k = _B_NODE if which == 0 else _B_SPIN
    g = -ph
    for j in range(2):
        z = complex(br[k + 3 * j], br[k + 3 * j + 1])
        if br[k + 3 * j + 2] > 0.0:
            g += ph + _arg(1.0 - z / e)
        else:
            g += _arg(1.0 - z * e)
    fc = _value(Mf, which, br[_B_COS], br[_B_SIN], cf, sf)
    f = _value(Mf, which, ct, st, cf, sf)
    return g + _arg(f * fc.conjugate())


@numba.njit(cache=True)
def reference_branch(Mf, br, ph, th, ps, f2, p2):
    """phi_ref, psi_ref: the atan2 values f2, p2 moved by multiples of 2 pi onto the continuous
    branch of the start state, for the pole-frame angles (ph, th, ps) (phi_p, psi_p unwrapped)."""
    ct, st = math.cos(th), math.sin(th)
    gf = _lift(Mf, br, 0, ph, ct, st) + br[_B_OFF]
    gp = ps + _lift(Mf, br, 1, ph, ct, st) + br[_B_OFF + 1]
    f2 += 2.0 * math.pi * round((gf - f2) / (2.0 * math.pi))
    p2 += 2.0 * math.pi * round((gp - p2) / (2.0 * math.pi))
    return f2, p2


def _roots(al, be, ga):
    """The two roots of E f(E) = A E^2 + C E + B as (re, im, side) triples of numbers inside
    the unit circle (see the module docstring)."""
    A, B, C = (al - 1j * be) / 2, (al + 1j * be) / 2, ga
    if A == 0 and B == 0 and C == 0:
        raise ValueError("f vanishes identically")
    D = cmath.sqrt(C * C - 4 * A * B)
    q = -(C + D) / 2 if abs(C + D) >= abs(C - D) else -(C - D) / 2
    if q == 0:                                      # C = 0 and A B = 0: f = A E or B / E
        return [(0.0, 0.0, 1.0)] * 2 if A != 0 else [(0.0, 0.0, -1.0)] * 2
    out = []
    # r1 = q / A (1 / r1 = A / q), r2 = B / q (1 / r2 = q / B)
    out.append((q / A, 1.0) if abs(q) < abs(A) else (A / q, -1.0))
    out.append((B / q, 1.0) if abs(B) < abs(q) else (q / B, -1.0))
    return [(z.real, z.imag, s) for z, s in out]


def branch_table(M, theta_band, start_pole, start_ref, name="y0 / p_hat"):
    """The branch table for the rotation M (R_ref = R_pole M) and a pole-frame nutation band
    theta_band = (theta_lo, theta_hi) (rad), with the start state's pole-frame angles
    start_pole = (phi_p, theta_p, psi_p) and its reference-frame (phi, psi) start_ref.

    Raises ValueError naming ``name`` where the band holds the reference Z axis's direction
    (within BAND_MARGIN), where the reference-frame angles have no branch to follow."""
    Mf = np.ascontiguousarray(M, dtype=np.float64).ravel()
    lo, hi = sorted(float(t) for t in theta_band)
    beta = math.acos(min(1.0, max(-1.0, Mf[8])))     # m_z = p_hat . Z
    for b, axis in ((beta, "+Z"), (math.pi - beta, "-Z")):
        if lo - BAND_MARGIN <= b <= hi + BAND_MARGIN:
            raise ValueError(
                f"{name}: the symmetry axis's nutation band ({math.degrees(lo):.6f} to "
                f"{math.degrees(hi):.6f} deg from p_hat) reaches the reference frame's {axis} "
                f"axis ({math.degrees(b):.6f} deg from p_hat): the reference-frame phi and psi "
                "then depend on which side of that axis each pass goes, which the solution in "
                "the pole frame does not hold; give y0 and p_hat in a reference frame whose Z "
                "axis is away from the band (or p_hat along Z), or use st.simulate")
    th_c = 0.5 * (lo + hi)
    br = np.zeros(N_BRANCH)
    br[_B_COS], br[_B_SIN] = math.cos(th_c), math.sin(th_c)
    for which, k in ((0, _B_NODE), (1, _B_SPIN)):
        al, be, ga = _coefficients(Mf, which, math.cos(th_c), math.sin(th_c))
        for j, tri in enumerate(_roots(al, be, ga)):
            br[k + 3 * j:k + 3 * j + 3] = tri
    ph, th, ps = (float(v) for v in start_pole)
    ct, st = math.cos(th), math.sin(th)
    br[_B_OFF] = float(start_ref[0]) - _lift(Mf, br, 0, ph, ct, st)
    br[_B_OFF + 1] = float(start_ref[1]) - ps - _lift(Mf, br, 1, ph, ct, st)
    return br


# ---------------------------------------------------------------------------------------------
# the pole frame and the map back
# ---------------------------------------------------------------------------------------------
def rotation_to_pole(p_hat):
    """M (3x3) with M p_hat = e_z, and (linear?, s_phi, s_theta, o_phi, o_theta, o_psi): for
    p_hat = +-Z the pole-frame angles are a linear map of the reference ones."""
    p = np.asarray(p_hat, dtype=np.float64)
    if p[0] == 0.0 and p[1] == 0.0:
        if p[2] > 0:
            return np.eye(3), (True, 1.0, 1.0, 0.0, 0.0, 0.0)
        # Rz(psi) Rx(theta) Rz(phi) Rx(pi) = Rz(psi + pi) Rx(pi - theta) Rz(pi - phi)
        return np.diag([1.0, -1.0, -1.0]), (True, -1.0, -1.0, math.pi, math.pi, math.pi)
    ez = p / np.linalg.norm(p)
    a = np.array([0.0, 0.0, 1.0]) if abs(ez[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    ex = np.cross(a, ez)
    ex /= np.linalg.norm(ex)
    ey = np.cross(ez, ex)
    return np.array([ex, ey, ez]), (False, 1.0, 1.0, 0.0, 0.0, 0.0)


def euler_from_matrix(R):
    """(phi, theta, psi) of R = Rz(psi) Rx(theta) Rz(phi) (memo eq. 10), theta in [0, pi]."""
    th = math.atan2(math.hypot(R[2, 0], R[2, 1]), R[2, 2])
    return math.atan2(R[2, 0], -R[2, 1]), th, math.atan2(R[0, 2], R[1, 2])


def state_to_pole(y0, M):
    """The Euler state y0 (reference frame) in the frame R_pole = R_ref M^T: the angles from the
    rotation, the rates through the body angular velocity, which both frames share (generated
    rates_to_omega, omega_to_rates: memo eq. 14)."""
    from symtop_gen.generated import quaternion as GQ
    y0 = np.asarray(y0, dtype=np.float64)
    R = np.asarray(euler_matrix(y0[0], y0[1], y0[2])) @ np.asarray(M).T
    ang = np.array(euler_from_matrix(R))
    w = np.empty(3)
    GQ.rates_to_omega(y0, w)
    r = np.empty(3)
    GQ.omega_to_rates(ang, w, r)
    return np.concatenate([ang, r])


@numba.njit(cache=True)
def euler_matrix(ph, th, ps):
    """R = Rz(psi) Rx(theta) Rz(phi) (memo eq. 10)."""
    cf, sf = math.cos(ph), math.sin(ph)
    ct, st = math.cos(th), math.sin(th)
    cp, sp_ = math.cos(ps), math.sin(ps)
    R = np.empty((3, 3))
    R[0, 0] = cp * cf - sp_ * ct * sf
    R[0, 1] = cp * sf + sp_ * ct * cf
    R[0, 2] = sp_ * st
    R[1, 0] = -sp_ * cf - cp * ct * sf
    R[1, 1] = -sp_ * sf + cp * ct * cf
    R[1, 2] = cp * st
    R[2, 0] = st * sf
    R[2, 1] = -st * cf
    R[2, 2] = ct
    return R


@numba.njit(cache=True)
def to_reference(ph, th, ps, dph, dth, dps, Mflat, branch, out, j):
    """Pole-frame Euler angles and rates -> reference frame into out[:, j]: R_ref = R_pole M,
    the rates through the body angular velocity (memo eq. 14), phi and psi on the branch of
    the table ``branch`` (reference_branch)."""
    Rp = euler_matrix(ph, th, ps)
    M = np.ascontiguousarray(Mflat).reshape((3, 3))
    R = Rp @ M
    st_ = math.sqrt(R[2, 0] ** 2 + R[2, 1] ** 2)
    t2 = math.atan2(st_, R[2, 2])
    f2 = math.atan2(R[2, 0], -R[2, 1])
    p2 = math.atan2(R[0, 2], R[1, 2])
    f2, p2 = reference_branch(Mflat, branch, ph, th, ps, f2, p2)
    sps, cps, sth = math.sin(ps), math.cos(ps), math.sin(th)
    wx = dph * sps * sth + dth * cps
    wy = dph * cps * sth - dth * sps
    wz = dph * math.cos(th) + dps
    s2, c2 = math.sin(p2), math.cos(p2)
    d_ph = (wx * s2 + wy * c2) / st_
    out[0, j] = f2
    out[1, j] = t2
    out[2, j] = p2
    out[3, j] = d_ph
    out[4, j] = wx * c2 - wy * s2
    out[5, j] = wz - d_ph * R[2, 2]


@numba.njit(cache=True)
def to_reference_columns(ys, Mflat, branch):
    """to_reference of every column of the pole-frame Euler states ys (6, k)."""
    out = np.empty((6, ys.shape[1]))
    for j in range(ys.shape[1]):
        to_reference(ys[0, j], ys[1, j], ys[2, j], ys[3, j], ys[4, j], ys[5, j], Mflat, branch,
                     out, j)
    return out


def to_plain_in_reference(to_plain, M, branch):
    """A form's to_plain(t, ys) (pole-frame Euler states: one (6,) or columns (6, k)) made to
    return reference-frame ones (to_reference_columns with the rotation M and the branch
    table)."""
    Mf = np.ascontiguousarray(np.asarray(M, dtype=np.float64).ravel())

    def convert(t, ys):
        yp = np.asarray(to_plain(t, ys), dtype=np.float64)
        if yp.ndim == 1:
            return to_reference_columns(np.ascontiguousarray(yp.reshape(6, 1)), Mf, branch)[:, 0]
        return to_reference_columns(np.ascontiguousarray(yp), Mf, branch)
    return convert


__all__ = ["N_BRANCH", "BAND_MARGIN", "branch_table", "reference_branch", "rotation_to_pole",
           "euler_from_matrix", "state_to_pole", "euler_matrix", "to_reference",
           "to_reference_columns", "to_plain_in_reference"]
