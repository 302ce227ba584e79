# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/flattop_torque.py, derive/kinematics.py, derive/rigid_body.py, derive/rotations.py, derive/surface_force.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 191
# Derivation source hash: 2f27e1201247ec00
"""Symmetric-top right-hand sides, memo eqs. (18) and (51)-(54)."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_symtop(t, y, p, out):
    """memo eqs. (18), (51)-(54): dy/dt of the symmetric top with the fully lit shield and top, y = (phi, theta, psi, phi', theta', psi'), p = PARAMS.

    Operation count after CSE: 59.
    """
    _x0 = 1.0/p[0]
    _x1 = math.sin(y[1])
    _x2 = math.cos(y[1])
    _x3 = y[3]*y[4]*_x2
    _x4 = p[0] - p[1]
    _x5 = math.cos(y[0])
    _x6 = math.sin(y[0])
    _x7 = _x6*p[2]
    _x8 = _x5*p[3]
    _x9 = p[7] + p[6]*(_x1*_x7 - _x1*_x8 + _x2*p[4])
    _x10 = _x0*(p[0]*y[5]*y[4] - p[0]*_x3 - y[5]*y[4]*_x4 + p[5]*_x9*(_x5*p[2] + _x6*p[3]) - _x3*_x4)/_x1
    _x11 = y[3]*_x1
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = _x10
    out[4] = y[3]*y[3]*_x0*_x1*_x2*_x4 + y[3]*y[5]*_x0*_x1*_x4 - y[5]*_x11 - p[5]*_x0*_x9*(_x1*p[4] - _x2*_x7 + _x2*_x8)
    out[5] = y[4]*_x11 - _x10*_x2


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def accel_symtop(y, K, inertia, out):
    """memo eq. (18): (phi'', theta'', psi'') of the symmetric top for a given body-frame torque K (N m).

    Operation count after CSE: 91.
    """
    _x0 = math.sin(y[2])
    _x1 = math.cos(y[2])
    _x2 = y[3]*y[4]
    _x3 = _x2*math.cos(y[1])
    _x4 = inertia[0] - inertia[1]
    _x5 = y[5]*y[4]*_x4
    _x6 = 1.0/inertia[0]
    _x7 = math.sin(y[1])
    _x8 = 1.0/_x7
    _x9 = y[3]*_x7
    _x10 = y[5]*_x9
    _x11 = _x4*_x6
    _x12 = 1.0/math.tan(y[1])
    _x13 = _x4*_x4
    out[0] = _x6*_x8*(inertia[0]*y[5]*y[4] - inertia[0]*_x3 + K[0]*_x0 + K[1]*_x1 - _x3*_x4 - _x5)
    out[1] = K[0]*_x1*_x6 - K[1]*_x0*_x6 + ((1.0/2.0))*y[3]*y[3]*_x11*math.sin(2.0*y[1]) + _x10*_x11 - _x10
    out[2] = _x6*(inertia[0]*y[5]*y[4]*_x12 - inertia[0]*_x2*_x8 - K[0]*_x0*_x11*_x12 + K[0]*_x0*_x12 - K[1]*_x1*_x11*_x12 + K[1]*_x1*_x12 - K[2] + y[3]*y[4]*_x13*_x6*_x8 + y[3]*y[4]*_x4*_x7 + y[5]*y[4]*_x12*_x13*_x6 - y[4]*_x13*_x6*_x9 - 2.0*_x12*_x5)/(_x4*_x6 - 1.0)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_symtop_z(t, y, p, out):
    """memo eqs. (18), (51)-(54): rhs_symtop for p_hat along the reference Z axis (the Sun-line frame's default): p_X = p_Y = 0 substituted, so phi drops out (p = PARAMS; p[2], p[3] are not read).

    Operation count after CSE: 41.
    """
    _x0 = 1.0/p[0]
    _x1 = math.sin(y[1])
    _x2 = math.cos(y[1])
    _x3 = y[3]*y[4]*_x2
    _x4 = p[0] - p[1]
    _x5 = _x0*(p[0]*y[5]*y[4] - p[0]*_x3 - y[5]*y[4]*_x4 - _x3*_x4)/_x1
    _x6 = y[3]*_x1
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = _x5
    out[4] = y[3]*y[3]*_x0*_x1*_x2*_x4 + y[3]*y[5]*_x0*_x1*_x4 - y[5]*_x6 - p[5]*_x0*_x1*p[4]*(_x2*p[6]*p[4] + p[7])
    out[5] = y[4]*_x6 - _x2*_x5
