# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_torque.py, derive/equations_of_motion.py, derive/flattop_torque.py, derive/precession.py, derive/rigid_body.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 197
# Derivation source hash: 84a76d9c6528fc10
"""Fast-top precession and its nulling, memo eqs. (55)-(61)."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def precession_rate(theta, phi, spin_rate, geom, inertia, p_ref, P):
    """memo eq. (57): fast-top precession rate Omega_phi (rad/s) for spin rate Omega_psi = psi' (rad/s); specular model.

    Operation count after CSE: 105.
    """
    _x0 = math.sin(theta)
    _x1 = 1.0/inertia[0]
    _x2 = math.cos(theta)
    _x3 = math.sin(phi)
    _x4 = math.cos(phi)
    _x5 = geom[0]*geom[0]
    _x6 = math.pi*P*_x1
    _x7 = math.sin(geom[3])
    _x8 = geom[1]*geom[1]
    _x9 = math.cos(geom[3])
    _x10 = _x8*_x9
    _x11 = 3.0*_x7*geom[2]
    _x12 = _x9*_x9*_x9
    _x13 = 4.0*geom[4]*_x7*_x7
    _x14 = _x13*_x9
    _x15 = _x9*_x9
    return -(-_x5*_x6*geom[2]*(geom[5] - 1.0) - (1.0/3.0)*_x6*(geom[0] - geom[1])*(-geom[4]*_x11*geom[0] - geom[4]*_x11*geom[1] + 2.0*geom[4]*_x12*_x5 - 4.0*geom[4]*_x12*_x8 + 2.0*geom[4]*_x12*geom[0]*geom[1] + 6.0*geom[4]*_x15*_x7*geom[0]*geom[2] + 6.0*geom[4]*_x15*_x7*geom[1]*geom[2] + 3.0*geom[4]*_x8*_x9 - _x10*_x13 - 3.0*_x10 - _x14*_x5 - _x14*geom[0]*geom[1] + 3.0*_x7*geom[0]*geom[2] + 3.0*_x7*geom[1]*geom[2])/_x7)*(-_x0*p_ref[2] + _x2*_x3*p_ref[0] - _x2*_x4*p_ref[1])*(-_x0*_x3*p_ref[0] + _x0*_x4*p_ref[1] - _x2*p_ref[2])/(spin_rate*_x0*(_x1*(inertia[0] - inertia[1]) - 1.0))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def nulling_residual(alpha, geom, out):
    """memo eq. (61): out = (G I_xy sin(alpha)/(pi P), its derivative in alpha); geom[3] (alpha) is ignored in favour of the argument.

    Operation count after CSE: 92.
    """
    _x0 = math.cos(alpha)
    _x1 = geom[1]*geom[1]*geom[1]
    _x2 = _x0*_x1
    _x3 = geom[0]*geom[0]*geom[0]
    _x4 = geom[4]*_x3
    _x5 = ((2.0/3.0))*_x4
    _x6 = ((1.0/3.0))*geom[4]
    _x7 = geom[1]*geom[1]
    _x8 = math.sin(alpha)
    _x9 = geom[0]*geom[0]
    _x10 = _x9*geom[2]
    _x11 = _x10*_x8
    _x12 = _x8*_x8*_x8
    _x13 = _x7*geom[2]
    _x14 = 2.0*_x12
    _x15 = geom[4]*_x14
    _x16 = _x8*_x8
    _x17 = _x7*geom[0]
    _x18 = _x1*_x8
    _x19 = _x0*_x13
    _x20 = _x17*_x8
    _x21 = geom[4]*_x19
    _x22 = geom[4]*_x20
    _x23 = _x0*_x10
    _x24 = geom[4]*_x23
    _x25 = 4.0*_x0*_x0
    _x26 = 6.0*_x16
    out[0] = -2.0*geom[4]*_x0*_x16*_x17 + 2.0*geom[4]*_x0*_x16*_x3 + geom[4]*_x0*_x7*geom[0] - geom[4]*_x11 + 2.0*geom[4]*_x12*_x9*geom[2] + geom[4]*_x7*_x8*geom[2] - geom[5]*_x11 - _x0*_x5 + _x0*_x7*geom[0] - _x13*_x15 - _x2*_x6 - _x2 + _x7*_x8*geom[2]
    out[1] = -geom[5]*_x23 - _x14*_x4 + _x15*_x17 + _x18*_x6 + _x18 + _x19 - _x20 - _x21*_x26 + _x21 - _x22*_x25 - _x22 + _x24*_x26 - _x24 + _x25*_x4*_x8 + _x5*_x8
