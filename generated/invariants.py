# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/kinematics.py, derive/rotations.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 69
# Derivation source hash: 4c9a4444d2fe1fbe
"""Conserved and monitored quantities, memo eqs. (14) and (19)-(22)."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def invariants(y, inertia, out):
    """memo eqs. (14), (20): out = (Omega_z = psi' + phi' cos(theta), kinetic energy (J), |L| (kg m^2/s), L_ref x, y, z).

    Operation count after CSE: 69.
    """
    _x0 = math.cos(y[1])
    _x1 = y[3]*_x0 + y[5]
    _x2 = _x1*_x1
    _x3 = math.cos(y[2])
    _x4 = math.sin(y[2])
    _x5 = math.sin(y[1])
    _x6 = y[3]*_x5
    _x7 = y[4]*_x3 + _x4*_x6
    _x8 = _x7*_x7
    _x9 = ((1.0/2.0))*inertia[0]
    _x10 = -y[4]*_x4 + _x3*_x6
    _x11 = _x10*_x10
    _x12 = inertia[0]*inertia[0]
    _x13 = math.sin(y[0])
    _x14 = inertia[1]*_x1
    _x15 = _x14*_x5
    _x16 = math.cos(y[0])
    _x17 = _x13*_x4
    _x18 = inertia[0]*_x7
    _x19 = _x16*_x4
    _x20 = _x13*_x3
    _x21 = inertia[0]*_x10
    out[0] = _x1
    out[1] = ((1.0/2.0))*inertia[1]*_x2 + _x11*_x9 + _x8*_x9
    out[2] = math.sqrt(inertia[1]*inertia[1]*_x2 + _x11*_x12 + _x12*_x8)
    out[3] = _x13*_x15 + _x18*(-_x0*_x17 + _x16*_x3) + _x21*(-_x0*_x20 - _x19)
    out[4] = -_x15*_x16 + _x18*(_x0*_x19 + _x20) + _x21*(_x0*_x16*_x3 - _x17)
    out[5] = _x0*_x14 + _x18*_x4*_x5 + _x21*_x3*_x5
