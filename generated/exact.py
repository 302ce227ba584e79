# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/exact.py, derive/kinematics.py, derive/rotations.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 145
# Derivation source hash: 9ef4c0928a80e9a4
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
