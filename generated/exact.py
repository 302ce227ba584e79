# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/exact.py, derive/flattop_torque.py, derive/kinematics.py, derive/rotations.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 475
# Derivation source hash: 250ad737eeaee446
"""Exact solution of the memo's model (beyond the memo): the quartic f(c) and the integrals E = T + V, L . p_hat."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def quartic_coefficients(st, inertia, k, out):
    """beyond the memo (exact solution): out = a_0..a_4 with (dc/dt)^2 = f(c0 + x) = sum a_i x^i, the fully lit shield (V(u) = -P(k1 u^2/2 + k0 u)), pole frame (Z along p_hat), from the initial theta0 (c0, s0 = cos, sin), theta0', phi0' and Omega_z.  derive/exact.py.

    Operation count after CSE: 53.
    """
    _x0 = st[2]*st[2]
    _x1 = st[1]*st[1]
    _x2 = k[0]*k[1]
    _x3 = inertia[0]*st[0]
    _x4 = k[0]*k[2]
    _x5 = _x1*st[3]*st[3]
    _x6 = 1.0/inertia[0]
    _x7 = 2.0*_x6
    _x8 = inertia[0]*inertia[0]
    _x9 = inertia[0]*_x2
    out[0] = _x0*_x1
    out[1] = -_x7*(-inertia[1]*_x1*st[3]*st[4] + _x0*_x3 - _x1*_x4 + _x2*st[0]*st[0]*st[0] - _x2*st[0] + _x3*_x5)
    out[2] = -(inertia[1]*inertia[1]*st[4]*st[4] + _x0*_x8 - 5.0*_x1*_x9 + 4.0*_x3*_x4 + _x5*_x8 + 4.0*_x9)/_x8
    out[3] = -k[0]*_x7*(2.0*st[0]*k[1] + k[2])
    out[4] = -_x2*_x6


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def energy_Lp(y, inertia, p_ref, k, out):
    """beyond the memo (exact solution): out = (E = T + V(u), L . p_hat) at state y for the fully lit shield, V(u) = -P (k1 u^2/2 + k0 u), u = p_body,z (memo eqs. 14, 37, 47, 49); J and kg m^2/s.

    Operation count after CSE: 92.
    """
    _x0 = ((1.0/2.0))*inertia[1]
    _x1 = math.cos(y[1])
    _x2 = inertia[1]*y[3]
    _x3 = _x1*_x2
    _x4 = math.sin(y[2])*math.sin(y[2])
    _x5 = ((1.0/2.0))*inertia[0]
    _x6 = y[4]*y[4]*_x5
    _x7 = math.cos(y[2])*math.cos(y[2])
    _x8 = y[3]*y[3]
    _x9 = _x1*_x1
    _x10 = _x5*_x8
    _x11 = math.sin(y[1])
    _x12 = _x11*_x11
    _x13 = _x12*_x4
    _x14 = _x12*_x7
    _x15 = _x1*p_ref[2]
    _x16 = math.sin(y[0])
    _x17 = _x11*_x16*p_ref[0]
    _x18 = math.cos(y[0])
    _x19 = _x11*_x18*p_ref[1]
    _x20 = _x15 + _x17 - _x19
    _x21 = inertia[1]*y[5]
    _x22 = _x18*p_ref[0]
    _x23 = inertia[0]*y[4]
    _x24 = _x23*_x4
    _x25 = _x23*_x7
    _x26 = _x16*p_ref[1]
    _x27 = inertia[0]*y[3]
    _x28 = _x27*p_ref[2]
    _x29 = _x1*_x27
    _x30 = _x19*_x29
    _x31 = _x17*_x29
    out[0] = y[5]*y[5]*_x0 + y[5]*_x3 - k[0]*(((1.0/2.0))*_x20*_x20*k[1] + _x20*k[2]) + _x0*_x8*_x9 + _x10*_x13 + _x10*_x14 + _x4*_x6 + _x6*_x7
    out[1] = _x13*_x28 + _x14*_x28 + _x15*_x21 + _x17*_x21 + _x17*_x3 - _x19*_x21 - _x19*_x3 + _x2*_x9*p_ref[2] + _x22*_x24 + _x22*_x25 + _x24*_x26 + _x25*_x26 + _x30*_x4 + _x30*_x7 - _x31*_x4 - _x31*_x7


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def potential_fully_lit(u, k):
    """beyond the memo (exact solution): V(u) = -int k du (J) of the fully lit shield + top, k = P (k1 u + k0), u = z_hat . p_hat (memo eqs. 47, 49): the torque is -V'(u) (z_hat x p_hat).

    Operation count after CSE: 7.
    """
    return -k[0]*(k[2]*u + ((1.0/2.0))*k[1]*u*u)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_coefficient_gradients(geom, out):
    """beyond the memo (exact solution, design sensitivities): out = (dk1/dg for g in a, b, h, alpha, A_C, A_T, then dk0/dg), the derivatives of torque_coefficients (memo eqs. 47-50) by SymPy.

    Operation count after CSE: 323.
    """
    _x0 = geom[1]*geom[1]
    _x1 = math.cos(geom[3])
    _x2 = _x0*_x1
    _x3 = 3.0*_x2
    _x4 = 6.0*geom[4]
    _x5 = math.sin(geom[3])
    _x6 = _x5*geom[2]
    _x7 = _x4*_x6
    _x8 = geom[0]*geom[0]
    _x9 = _x1*_x1*_x1
    _x10 = _x0*_x4*_x9
    _x11 = _x1*_x1
    _x12 = _x1*_x8
    _x13 = _x5*_x5
    _x14 = 12.0*geom[4]
    _x15 = _x13*_x14
    _x16 = 1.0/_x5
    _x17 = ((1.0/3.0))*math.pi
    _x18 = _x16*_x17
    _x19 = 6.0*geom[1]
    _x20 = _x1*geom[0]
    _x21 = _x19*_x20
    _x22 = _x11*geom[1]
    _x23 = 3.0*_x5
    _x24 = _x0*_x23
    _x25 = _x23*_x8
    _x26 = geom[4]*_x24
    _x27 = _x11*_x8
    _x28 = _x4*_x5
    _x29 = _x0*_x11
    _x30 = geom[1]*geom[1]*geom[1]
    _x31 = _x1*_x30
    _x32 = 3.0*_x31
    _x33 = _x3*geom[0]
    _x34 = _x24*geom[2]
    _x35 = _x8*geom[2]
    _x36 = _x23*_x35
    _x37 = geom[0]*geom[0]*geom[0]
    _x38 = 2.0*_x37*_x9
    _x39 = 4.0*_x30
    _x40 = _x39*_x9
    _x41 = 4.0*_x13
    _x42 = _x1*_x37*_x41
    _x43 = _x31*_x41
    _x44 = _x1/_x13
    _x45 = _x1*_x35
    _x46 = _x5*_x5*_x5
    _x47 = geom[4]*_x11*_x5
    _x48 = 6.0*_x6
    _x49 = 2.0*_x13
    _x50 = _x49*geom[1]
    _x51 = _x1*_x23
    _x52 = geom[0] - geom[1]
    _x53 = ((1.0/9.0))*math.pi*geom[6]*_x44*_x52
    _x54 = math.pi*geom[6]*(-_x0*_x49 + 3.0*_x1*_x5*geom[0]*geom[2] + 3.0*_x1*_x5*geom[1]*geom[2] + _x11*_x8 + _x11*geom[0]*geom[1] - 2.0*_x29 - _x49*_x8 - _x50*geom[0])
    _x55 = ((1.0/9.0))*_x54
    _x56 = _x44*_x55
    _x57 = 3.0*_x13*geom[2]
    out[0] = _x18*(3.0*geom[4]*_x0*_x1 + 12.0*geom[4]*_x11*_x5*geom[0]*geom[2] + 6.0*geom[4]*_x8*_x9 + 6.0*geom[5]*_x5*geom[0]*geom[2] - _x10 - _x12*_x15 - _x3 - _x7*geom[0])
    out[1] = _x18*(12.0*geom[4]*_x0*_x1*_x13 + 12.0*geom[4]*_x0*_x9 + 6.0*geom[4]*_x1*geom[0]*geom[1] - 9.0*geom[4]*_x2 + 6.0*geom[4]*_x5*geom[1]*geom[2] + 9.0*_x0*_x1 - _x14*_x22*_x6 - _x14*_x9*geom[0]*geom[1] - _x19*_x6 - _x21)
    out[2] = _x18*(-geom[4]*_x25 + geom[5]*_x25 - _x24 + _x26 + _x27*_x28 - _x28*_x29)
    out[3] = ((1.0/3.0))*math.pi*_x16*(12.0*geom[4]*_x0*_x1*_x13*geom[2] + 3.0*geom[4]*_x0*_x1*geom[2] + 18.0*geom[4]*_x0*_x11*_x5*geom[0] + 3.0*geom[4]*_x30*_x5 + 4.0*geom[4]*_x37*_x46 - geom[4]*_x39*_x46 - 3.0*geom[4]*_x45 + 6.0*geom[4]*_x8*_x9*geom[2] + 3.0*geom[5]*_x1*_x8*geom[2] + 3.0*_x0*_x5*geom[0] - _x10*geom[2] - _x15*_x45 - _x23*_x30 - _x26*geom[0] - _x3*geom[2] - 14.0*_x37*_x47 - _x39*_x47) - _x17*_x44*(geom[4]*_x3*geom[0] - geom[4]*_x32 - geom[4]*_x36 + geom[4]*_x38 + geom[4]*_x40 - geom[4]*_x42 + geom[4]*_x43 + geom[5]*_x36 - _x10*geom[0] + _x26*geom[2] + _x27*_x7 - _x29*_x7 + _x32 - _x33 - _x34)
    out[4] = _x18*(-6.0*_x0*_x9*geom[0] + _x27*_x48 - _x29*_x48 - _x32 + _x33 + _x34 - _x36 + _x38 + _x40 - _x42 + _x43)
    out[5] = math.pi*_x35
    out[6] = -_x53*(2.0*_x11*geom[0] + _x22 - _x41*geom[0] - _x50 + _x51*geom[2]) - _x56
    out[7] = -_x53*(3.0*_x1*_x5*geom[2] + _x11*geom[0] - 4.0*_x22 - _x41*geom[1] - _x49*geom[0]) + _x56
    out[8] = -_x53*(_x20*_x23 + _x51*geom[1])
    out[9] = ((2.0/9.0))*_x11*_x52*_x54/_x46 + _x16*_x52*_x55 - _x53*(3.0*_x11*geom[0]*geom[2] + 3.0*_x11*geom[1]*geom[2] - 6.0*_x12*_x5 - _x21*_x5 - _x57*geom[0] - _x57*geom[1])
    out[10] = 0.0
    out[11] = 0.0
