# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/emit_scaled_state.py, derive/flattop_torque.py, derive/kinematics.py, derive/rigid_body.py, derive/rotations.py, derive/scaled_state.py, derive/surface_force.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 112
# Derivation source hash: 53b2e65579e95dd0
"""Better-scaled state for long runs: phi and psi with their mean rates taken out (beyond the memo)."""
import math

import numba

SCALED_STATE = ('v', 'theta', 'u', 'dv', 'dtheta', 'du')
SCALED_PARAMS = ('I_xy', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0', 'W_phi', 'W_psi')


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_scaled(t, y, p, out):
    """memo eqs. (18), (51)-(54) in the scaled state (beyond the memo): d/dt (v, theta, u, v', theta', u'), phi = v + W_phi t, psi = u + W_psi t; p = SCALED_PARAMS.

    Operation count after CSE: 63.
    """
    _x0 = 1.0/p[0]
    _x1 = math.sin(y[1])
    _x2 = p[9] + y[5]
    _x3 = math.cos(y[1])
    _x4 = p[8] + y[3]
    _x5 = y[4]*_x3*_x4
    _x6 = p[0] - p[1]
    _x7 = p[8]*t + y[0]
    _x8 = math.cos(_x7)
    _x9 = math.sin(_x7)
    _x10 = _x9*p[2]
    _x11 = _x8*p[3]
    _x12 = p[7] + p[6]*(_x1*_x10 - _x1*_x11 + _x3*p[4])
    _x13 = _x0*(p[0]*y[4]*_x2 - p[0]*_x5 - y[4]*_x2*_x6 + p[5]*_x12*(_x8*p[2] + _x9*p[3]) - _x5*_x6)/_x1
    _x14 = _x1*_x4
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = _x13
    out[4] = -p[5]*_x0*_x12*(_x1*p[4] - _x10*_x3 + _x11*_x3) + _x0*_x1*_x2*_x4*_x6 + _x0*_x1*_x3*_x4*_x4*_x6 - _x14*_x2
    out[5] = y[4]*_x14 - _x13*_x3


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def validity_margins_scaled(t, y, w, p_ref, geom, out):
    """memo eq. (33) at the scaled state: as generated/shield_torque.py's validity_margins (cone and top lit margins, |sin(theta)|) with phi = v + W_phi t.

    Operation count after CSE: 34.
    """
    _x0 = math.cos(y[1])
    _x1 = math.sin(y[1])
    _x2 = w[0]*t + y[0]
    _x3 = math.sin(_x2)
    _x4 = _x3*p_ref[0]
    _x5 = math.cos(_x2)
    _x6 = _x5*p_ref[1]
    _x7 = _x0*p_ref[2] + _x1*_x4 - _x1*_x6
    out[0] = -_x7*math.sin(geom[3]) - math.sqrt((_x3*p_ref[1] + _x5*p_ref[0])*(_x3*p_ref[1] + _x5*p_ref[0]) + (-_x0*_x4 + _x0*_x6 + _x1*p_ref[2])*(-_x0*_x4 + _x0*_x6 + _x1*p_ref[2]))*math.cos(geom[3])
    out[1] = -_x7
    out[2] = abs(_x1)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def to_plain(t, y, w, out):
    """the plain state (phi, theta, psi, phi', theta', psi') of the scaled state y at time t; w = (W_phi, W_psi).

    Operation count after CSE: 6.
    """
    out[0] = w[0]*t + y[0]
    out[1] = y[1]
    out[2] = w[1]*t + y[2]
    out[3] = w[0] + y[3]
    out[4] = y[4]
    out[5] = w[1] + y[5]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def from_plain(t, y, w, out):
    """the scaled state of the plain state y at time t; w = (W_phi, W_psi).

    Operation count after CSE: 6.
    """
    out[0] = -w[0]*t + y[0]
    out[1] = y[1]
    out[2] = -w[1]*t + y[2]
    out[3] = y[3] - w[0]
    out[4] = y[4]
    out[5] = y[5] - w[1]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def spin_mean_rate(theta, Omega_z, W_phi):
    """W_psi = Omega_z - W_phi cos(theta), the axial integral (memo eq. 20) with phi' = W_phi.

    Operation count after CSE: 3.
    """
    return Omega_z - W_phi*math.cos(theta)
