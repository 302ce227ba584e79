# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/emit_instrument.py, derive/instrument.py, derive/kinematics.py, derive/rigid_body.py, derive/rotations.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 149
# Derivation source hash: c00e8920900f09f7
"""Scan geometry of a two-viewport spinning instrument (beyond the memo)."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def spin_axis(angles, out):
    """Spin (body z) axis in reference-frame components, R^T e_z (memo eq. 10).

    Operation count after CSE: 7.
    """
    _x0 = math.sin(angles[1])
    out[0] = _x0*math.sin(angles[0])
    out[1] = -_x0*math.cos(angles[0])
    out[2] = math.cos(angles[1])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def viewports(angles, basic, out):
    """out = (v_1, v_2): the viewports at body azimuths +Gamma/2 (preceding) and -Gamma/2 (following), reference frame.

    Operation count after CSE: 40.
    """
    _x0 = ((1.0/2.0))*basic
    _x1 = math.cos(_x0)
    _x2 = math.cos(angles[0])
    _x3 = math.cos(angles[2])
    _x4 = math.cos(angles[1])
    _x5 = math.sin(angles[0])
    _x6 = math.sin(angles[2])
    _x7 = _x5*_x6
    _x8 = _x1*(_x2*_x3 - _x4*_x7)
    _x9 = math.sin(_x0)
    _x10 = _x2*_x6
    _x11 = _x3*_x5
    _x12 = _x9*(-_x10 - _x11*_x4)
    _x13 = _x10*_x4 + _x11
    _x14 = _x9*(_x2*_x3*_x4 - _x7)
    _x15 = math.sin(angles[1])
    _x16 = _x15*_x3*_x9
    out[0] = _x12 + _x8
    out[1] = _x1*_x13 + _x14
    out[2] = _x1*_x15*_x6 + _x16
    out[3] = -_x12 + _x8
    out[4] = _x1*_x13 - _x14
    out[5] = _x1*_x15*_x6 - _x16


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def scan_phase(angles, basic, out):
    """out = (psi + Gamma/2, psi - Gamma/2): viewport scan phases from the ascending node of the scan plane on the ref XY-plane, rad.

    Operation count after CSE: 3.
    """
    _x0 = ((1.0/2.0))*basic
    out[0] = _x0 + angles[2]
    out[1] = -_x0 + angles[2]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def transit_functions(angles, star, basic, out):
    """out = (g_1, g_2, s.v_1, s.v_2, s.z) with g_k = s.(z x v_k): a star s transits viewport k where g_k falls through 0 with s.v_k > 0; asin(s.z) is its across-scan angle.

    Operation count after CSE: 65.
    """
    _x0 = math.sin(angles[1])
    _x1 = ((1.0/2.0))*basic
    _x2 = _x1 + angles[2]
    _x3 = math.cos(_x2)
    _x4 = math.cos(angles[0])
    _x5 = math.sin(_x2)
    _x6 = _x4*_x5
    _x7 = math.cos(angles[1])
    _x8 = math.sin(angles[0])
    _x9 = _x3*_x8
    _x10 = _x5*_x8
    _x11 = _x3*_x4
    _x12 = _x1 - angles[2]
    _x13 = math.cos(_x12)
    _x14 = _x0*star[2]
    _x15 = math.sin(_x12)
    _x16 = _x15*_x8
    _x17 = _x13*_x4
    _x18 = _x13*_x8
    out[0] = _x0*_x3*star[2] - star[0]*(_x6 + _x7*_x9) - star[1]*(_x10 - _x11*_x7)
    out[1] = _x13*_x14 + star[0]*(_x15*_x4 - _x18*_x7) + star[1]*(_x16 + _x17*_x7)
    out[2] = _x14*_x5 - star[0]*(_x10*_x7 - _x11) + star[1]*(_x6*_x7 + _x9)
    out[3] = -_x14*_x15 + star[0]*(_x16*_x7 + _x17) + star[1]*(-_x15*_x4*_x7 + _x18)
    out[4] = -_x0*_x4*star[1] + _x0*_x8*star[0] + _x7*star[2]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def ecliptic_lonlat(u, out):
    """out = (lambda - lambda_sun, beta) of a unit vector u in Sun-line-frame components, rad.

    Operation count after CSE: 2.
    """
    out[0] = math.atan2(u[0], u[2])
    out[1] = math.asin(u[1])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def star_direction(lonlat, out):
    """Unit vector (Sun-line frame) at ecliptic longitude lambda_sun + lonlat[0], latitude lonlat[1].

    Operation count after CSE: 6.
    """
    _x0 = math.cos(lonlat[1])
    out[0] = _x0*math.sin(lonlat[0])
    out[1] = math.sin(lonlat[1])
    out[2] = _x0*math.cos(lonlat[0])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def angle_between(u, v):
    """atan2(|u x v|, u.v), rad: e.g. the attitude perturbation between two spin axes.

    Operation count after CSE: 22.
    """
    return math.atan2(math.sqrt((u[0]*v[1] - u[1]*v[0])*(u[0]*v[1] - u[1]*v[0]) + (-u[0]*v[2] + u[2]*v[0])*(-u[0]*v[2] + u[2]*v[0]) + (u[1]*v[2] - u[2]*v[1])*(u[1]*v[2] - u[2]*v[1])), u[0]*v[0] + u[1]*v[1] + u[2]*v[2])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def nutation_rate(theta_L, Omega_z, inertia):
    """Torque-free coning rate of the symmetry axis about L, I_z Omega_z / (I_xy cos theta_L), rad/s (memo eq. 18 with K = 0).

    Operation count after CSE: 4.
    """
    return inertia[1]*Omega_z/(inertia[0]*math.cos(theta_L))
