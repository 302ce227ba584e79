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
refuses a band that does.  There the reference-frame angles depend on which side of the Z axis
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


__all__ = ["N_BRANCH", "BAND_MARGIN", "branch_table", "reference_branch"]
