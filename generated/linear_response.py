# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/flattop_torque.py, derive/kinematics.py, derive/linear_response.py, derive/rigid_body.py, derive/rotations.py, derive/surface_force.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 490
# Derivation source hash: 783e7279659148f2
"""Variational equations of the fused right-hand side and the attitude error (beyond the memo: section 6, linear response)."""
import math

import numba

SENSITIVITY_PARAMS = ('P', 'p_X', 'p_Y', 'p_Z', 'k1', 'k0')


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def jacobian_symtop(y, p, out):
    """memo eqs. (18), (51)-(54), linearised: out = df/dy (6 x 6, row-major) of rhs_symtop's f(y; p), y = STATE, p = PARAMS (sect. 6).

    Operation count after CSE: 137.
    """
    _x0 = math.sin(y[1])
    _x1 = math.cos(y[0])
    _x2 = _x1*p[2]
    _x3 = math.sin(y[0])
    _x4 = _x3*p[3]
    _x5 = _x0*_x2 + _x0*_x4
    _x6 = _x2 + _x4
    _x7 = p[5]*p[6]
    _x8 = _x6*_x7
    _x9 = _x3*p[2]
    _x10 = math.cos(y[1])
    _x11 = _x1*p[3]
    _x12 = -_x0*_x11 + _x0*_x9 + _x10*p[4]
    _x13 = _x12*p[6] + p[7]
    _x14 = p[5]*_x13
    _x15 = 1.0/p[0]
    _x16 = _x15/_x0
    _x17 = _x16*(_x14*(_x1*p[3] - _x9) + _x5*_x8)
    _x18 = p[0]*y[4]
    _x19 = y[3]*_x0
    _x20 = p[0] - p[1]
    _x21 = y[4]*_x20
    _x22 = _x0*p[4] + _x10*_x11 - _x10*_x3*p[2]
    _x23 = -_x22
    _x24 = _x16*(_x18*_x19 + _x19*_x21 + _x23*_x8)
    _x25 = _x0*_x0
    _x26 = _x10*_x18
    _x27 = y[5]*_x20
    _x28 = _x10*_x21
    _x29 = _x15*(p[0]*y[5]*y[4] - y[3]*_x26 - y[3]*_x28 - y[4]*_x27 + p[5]*_x13*_x6)
    _x30 = _x29/_x25
    _x31 = _x16*(-_x26 - _x28)
    _x32 = y[3]*_x10
    _x33 = _x16*(p[0]*y[5] - p[0]*_x32 - _x20*_x32 - _x27)
    _x34 = _x16*(_x18 - _x21)
    _x35 = _x15*_x22*_x7
    _x36 = _x14*_x15
    _x37 = y[3]*y[3]
    _x38 = _x15*_x20
    _x39 = _x10*_x10
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 1.0
    out[4] = 0.0
    out[5] = 0.0
    out[6] = 0.0
    out[7] = 0.0
    out[8] = 0.0
    out[9] = 0.0
    out[10] = 1.0
    out[11] = 0.0
    out[12] = 0.0
    out[13] = 0.0
    out[14] = 0.0
    out[15] = 0.0
    out[16] = 0.0
    out[17] = 1.0
    out[18] = _x17
    out[19] = -_x10*_x30 + _x24
    out[20] = 0.0
    out[21] = _x31
    out[22] = _x33
    out[23] = _x34
    out[24] = -_x35*_x5 - _x36*(-_x10*_x2 - _x10*_x4)
    out[25] = y[3]*y[5]*_x10*_x15*_x20 - y[5]*_x32 - _x12*_x36 + _x15*_x20*_x37*_x39 - _x23*_x35 - _x25*_x37*_x38
    out[26] = 0.0
    out[27] = -y[5]*_x0 + _x0*_x15*_x27 + 2.0*_x10*_x19*_x38
    out[28] = 0.0
    out[29] = y[3]*_x0*_x15*_x20 - _x19
    out[30] = -_x10*_x17
    out[31] = y[4]*_x32 - _x10*_x24 + _x29 + _x30*_x39
    out[32] = 0.0
    out[33] = y[4]*_x0 - _x10*_x31
    out[34] = -_x10*_x33 + _x19
    out[35] = -_x10*_x34


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def jacobian_symtop_z(y, p, out):
    """jacobian_symtop for p_hat along the reference Z axis (p_X = p_Y = 0 substituted): independent of phi and psi (sect. 6).

    Operation count after CSE: 95.
    """
    _x0 = p[0]*y[4]
    _x1 = math.sin(y[1])
    _x2 = y[3]*_x1
    _x3 = p[0] - p[1]
    _x4 = y[4]*_x3
    _x5 = 1.0/p[0]
    _x6 = _x5/_x1
    _x7 = _x6*(_x0*_x2 + _x2*_x4)
    _x8 = math.cos(y[1])
    _x9 = _x1*_x1
    _x10 = _x0*_x8
    _x11 = y[5]*_x3
    _x12 = _x4*_x8
    _x13 = _x5*(p[0]*y[5]*y[4] - y[3]*_x10 - y[3]*_x12 - y[4]*_x11)
    _x14 = _x13/_x9
    _x15 = _x6*(-_x10 - _x12)
    _x16 = y[3]*_x8
    _x17 = _x6*(p[0]*y[5] - p[0]*_x16 - _x11 - _x16*_x3)
    _x18 = _x6*(_x0 - _x4)
    _x19 = _x8*p[4]
    _x20 = y[3]*y[3]
    _x21 = _x3*_x5
    _x22 = _x8*_x8
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 1.0
    out[4] = 0.0
    out[5] = 0.0
    out[6] = 0.0
    out[7] = 0.0
    out[8] = 0.0
    out[9] = 0.0
    out[10] = 1.0
    out[11] = 0.0
    out[12] = 0.0
    out[13] = 0.0
    out[14] = 0.0
    out[15] = 0.0
    out[16] = 0.0
    out[17] = 1.0
    out[18] = 0.0
    out[19] = -_x14*_x8 + _x7
    out[20] = 0.0
    out[21] = _x15
    out[22] = _x17
    out[23] = _x18
    out[24] = 0.0
    out[25] = y[3]*y[5]*_x3*_x5*_x8 - y[5]*_x16 - p[5]*_x19*_x5*(_x19*p[6] + p[7]) + p[5]*_x5*_x9*p[6]*p[4]*p[4] - _x20*_x21*_x9 + _x20*_x22*_x3*_x5
    out[26] = 0.0
    out[27] = -y[5]*_x1 + _x1*_x11*_x5 + 2.0*_x2*_x21*_x8
    out[28] = 0.0
    out[29] = y[3]*_x1*_x3*_x5 - _x2
    out[30] = 0.0
    out[31] = y[4]*_x16 + _x13 + _x14*_x22 - _x7*_x8
    out[32] = 0.0
    out[33] = y[4]*_x1 - _x15*_x8
    out[34] = -_x17*_x8 + _x2
    out[35] = -_x18*_x8


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def sensitivity_symtop(y, p, out):
    """memo eqs. (18), (51)-(54), linearised: out = df/d(P, p_X, p_Y, p_Z, k1, k0) (6 x 6, row-major; column j = parameter j) of rhs_symtop's f(y; p) (sect. 6).

    Operation count after CSE: 79.
    """
    _x0 = math.cos(y[1])
    _x1 = math.sin(y[1])
    _x2 = math.sin(y[0])
    _x3 = _x2*p[2]
    _x4 = math.cos(y[0])
    _x5 = _x4*p[3]
    _x6 = _x0*p[4] + _x1*_x3 - _x1*_x5
    _x7 = _x6*p[6] + p[7]
    _x8 = _x2*p[3] + _x4*p[2]
    _x9 = 1.0/p[0]
    _x10 = _x9/_x1
    _x11 = _x10*_x8
    _x12 = _x11*_x7
    _x13 = _x1*p[6]
    _x14 = _x13*_x2
    _x15 = p[5]*_x8
    _x16 = p[5]*_x7
    _x17 = _x16*_x4
    _x18 = _x10*(_x14*_x15 + _x17)
    _x19 = _x13*_x4
    _x20 = _x10*(p[5]*_x2*_x7 - _x15*_x19)
    _x21 = p[5]*_x11
    _x22 = _x0*p[6]
    _x23 = _x21*_x6
    _x24 = _x9*(-_x0*_x3 + _x0*_x5 + _x1*p[4])
    _x25 = p[5]*_x24
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 0.0
    out[4] = 0.0
    out[5] = 0.0
    out[6] = 0.0
    out[7] = 0.0
    out[8] = 0.0
    out[9] = 0.0
    out[10] = 0.0
    out[11] = 0.0
    out[12] = 0.0
    out[13] = 0.0
    out[14] = 0.0
    out[15] = 0.0
    out[16] = 0.0
    out[17] = 0.0
    out[18] = _x12
    out[19] = _x18
    out[20] = _x20
    out[21] = _x21*_x22
    out[22] = _x23
    out[23] = _x21
    out[24] = -_x24*_x7
    out[25] = p[5]*_x0*_x2*_x7*_x9 - _x14*_x25
    out[26] = -_x0*_x17*_x9 + _x19*_x25
    out[27] = -_x1*_x16*_x9 - _x22*_x25
    out[28] = -_x25*_x6
    out[29] = -_x25
    out[30] = -_x0*_x12
    out[31] = -_x0*_x18
    out[32] = -_x0*_x20
    out[33] = -_x0*_x0*_x21*p[6]
    out[34] = -_x0*_x23
    out[35] = -_x0*_x21


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def attitude_error(angles, angles_p, out):
    """Small rotation (rad) from the reference attitude `angles` to the perturbed `angles_p` (memo eq. 10), in the reference node frame: out = (about the line of nodes, about node y, about the spin axis = along-scan); sin-exact vee of the skew part (sect. 6).

    Operation count after CSE: 177.
    """
    _x0 = math.cos(angles[1])
    _x1 = math.cos(angles_p[1])
    _x2 = math.sin(angles[1])
    _x3 = math.sin(angles[0])
    _x4 = _x2*_x3
    _x5 = math.sin(angles_p[0])
    _x6 = math.sin(angles_p[1])
    _x7 = math.cos(angles[0])
    _x8 = _x2*_x7
    _x9 = math.cos(angles_p[0])
    _x10 = _x6*_x9
    _x11 = _x0*_x1 + _x10*_x8 + _x4*_x5*_x6
    _x12 = math.sin(angles_p[2])
    _x13 = _x0*_x6
    _x14 = math.cos(angles_p[2])
    _x15 = _x14*_x5
    _x16 = _x12*_x9
    _x17 = _x1*_x16 + _x15
    _x18 = _x12*_x5
    _x19 = -_x1*_x18 + _x14*_x9
    _x20 = _x12*_x13 - _x17*_x8 + _x19*_x4
    _x21 = math.sin(angles[2])
    _x22 = _x2*_x21
    _x23 = _x1*_x14*_x9 - _x18
    _x24 = -_x1*_x15 - _x16
    _x25 = _x13*_x14 - _x23*_x8 + _x24*_x4
    _x26 = math.cos(angles[2])
    _x27 = _x2*_x26
    _x28 = ((1.0/2.0))*_x2
    _x29 = _x1*_x2 - _x13*_x3*_x5 - _x13*_x7*_x9
    _x30 = _x2*_x6
    _x31 = _x0*_x7
    _x32 = _x0*_x3
    _x33 = _x12*_x30 + _x17*_x31 - _x19*_x32
    _x34 = _x14*_x30 + _x23*_x31 - _x24*_x32
    _x35 = _x26*_x3
    _x36 = _x21*_x7
    _x37 = _x0*_x36 + _x35
    _x38 = _x21*_x3
    _x39 = _x0*_x26*_x7 - _x38
    _x40 = -_x11*_x8 + _x20*_x37 + _x25*_x39
    _x41 = ((1.0/2.0))*_x31
    _x42 = -_x0*_x38 + _x26*_x7
    _x43 = -_x0*_x35 - _x36
    _x44 = _x11*_x4 + _x20*_x42 + _x25*_x43
    _x45 = ((1.0/2.0))*_x32
    _x46 = -_x29*_x8 + _x33*_x37 + _x34*_x39
    _x47 = ((1.0/2.0))*_x8
    _x48 = _x29*_x4 + _x33*_x42 + _x34*_x43
    _x49 = -_x10*_x3 + _x5*_x6*_x7
    _x50 = _x17*_x3 + _x19*_x7
    _x51 = _x23*_x3 + _x24*_x7
    _x52 = _x0*_x49 + _x22*_x50 + _x27*_x51
    _x53 = _x37*_x50 + _x39*_x51 - _x49*_x8
    _x54 = _x4*_x49 + _x42*_x50 + _x43*_x51
    _x55 = ((1.0/2.0))*_x3
    _x56 = ((1.0/2.0))*_x7
    out[0] = -(1.0/2.0)*_x0*(_x0*_x29 + _x22*_x33 + _x27*_x34) + _x28*(_x0*_x11 + _x20*_x22 + _x25*_x27) - (1.0/2.0)*_x4*_x48 + _x40*_x41 - _x44*_x45 + _x46*_x47
    out[1] = ((1.0/2.0))*_x0*_x52 + ((1.0/2.0))*_x2*_x3*_x54 - _x40*_x55 - _x44*_x56 - _x47*_x53
    out[2] = -_x28*_x52 - _x41*_x53 + _x45*_x54 + _x46*_x55 + _x48*_x56


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def attitude_error_jacobian(angles, out):
    """d attitude_error / d angles_p at angles_p = angles (3 x 3, row-major): the output matrix of the linear response (sect. 6).

    Operation count after CSE: 2.
    """
    out[0] = 0.0
    out[1] = 1.0
    out[2] = 0.0
    out[3] = math.sin(angles[1])
    out[4] = 0.0
    out[5] = 0.0
    out[6] = math.cos(angles[1])
    out[7] = 0.0
    out[8] = 1.0
