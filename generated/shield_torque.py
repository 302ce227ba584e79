# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/equations_of_motion.py, derive/flattop_torque.py, derive/rotations.py, derive/surface_force.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 522
# Derivation source hash: bb855bdec78a1505
"""Shield torques, memo eqs. (37)-(54), body frame."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def body_direction(angles, p_ref, out):
    """memo eq. (37): p_body = R(phi, theta, psi) p_ref.

    Operation count after CSE: 38.
    """
    _x0 = math.sin(angles[2])
    _x1 = math.sin(angles[1])
    _x2 = _x1*p_ref[2]
    _x3 = math.sin(angles[0])
    _x4 = math.cos(angles[2])
    _x5 = _x3*_x4
    _x6 = math.cos(angles[1])
    _x7 = math.cos(angles[0])
    _x8 = _x0*_x7
    _x9 = _x0*_x3
    out[0] = _x0*_x2 + p_ref[0]*(_x4*_x7 - _x6*_x9) + p_ref[1]*(_x5 + _x6*_x8)
    out[1] = _x2*_x4 + p_ref[0]*(-_x5*_x6 - _x8) + p_ref[1]*(_x4*_x6*_x7 - _x9)
    out[2] = _x1*_x3*p_ref[0] - _x1*_x7*p_ref[1] + _x6*p_ref[2]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_cone(pb, geom, P, out):
    """memo eq. (47): torque on the fully lit cone frustum, body frame, N m (specular A_C and Lambertian D_C; memo: D_C = 0).

    Operation count after CSE: 121.
    """
    _x0 = math.sin(geom[3])
    _x1 = _x0*_x0
    _x2 = math.cos(geom[3])
    _x3 = _x2*_x2*_x2
    _x4 = geom[6]*_x3
    _x5 = geom[0]*geom[1]
    _x6 = geom[0]*geom[0]
    _x7 = geom[1]*geom[1]
    _x8 = 9.0*pb[2]
    _x9 = _x0*_x7
    _x10 = geom[0]*geom[2]
    _x11 = _x1*_x8
    _x12 = geom[1]*geom[2]
    _x13 = _x2*_x2
    _x14 = 3.0*geom[6]*_x0
    _x15 = 12.0*geom[4]*pb[2]
    _x16 = _x0*_x0*_x0*_x15
    _x17 = _x16*_x2
    _x18 = ((1.0/9.0))*math.pi*P*(geom[0] - geom[1])*(9.0*geom[4]*_x0*_x2*_x7*pb[2] + 6.0*geom[4]*_x0*_x3*_x6*pb[2] + 6.0*geom[4]*_x0*_x3*geom[0]*geom[1]*pb[2] + 18.0*geom[4]*_x1*_x13*geom[0]*geom[2]*pb[2] + 18.0*geom[4]*_x1*_x13*geom[1]*geom[2]*pb[2] - geom[4]*_x10*_x11 - geom[4]*_x11*_x12 + 2.0*geom[6]*_x1*_x2*_x6 + 2.0*geom[6]*_x1*_x2*_x7 + 2.0*geom[6]*_x1*_x2*geom[0]*geom[1] + 2.0*geom[6]*_x3*_x7 + 9.0*_x1*geom[0]*geom[2]*pb[2] + 9.0*_x1*geom[1]*geom[2]*pb[2] - _x10*_x13*_x14 - _x12*_x13*_x14 - _x15*_x3*_x9 - _x16*_x2*_x6 - _x17*_x5 - _x17*_x7 - _x2*_x8*_x9 - _x4*_x5 - _x4*_x6)/_x1
    out[0] = -_x18*pb[1]
    out[1] = _x18*pb[0]
    out[2] = 0.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_top(pb, geom, P, out):
    """memo eq. (49): torque on the lit flat top, body frame, N m.

    Operation count after CSE: 10.
    """
    _x0 = math.pi*P*geom[0]*geom[0]*geom[2]*pb[2]*(geom[5] - 1.0)
    out[0] = -_x0*pb[1]
    out[1] = _x0*pb[0]
    out[2] = 0.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_total(pb, geom, P, out):
    """memo eqs. (47) + (49): cone + flat top, body frame, N m.

    Operation count after CSE: 130.
    """
    _x0 = math.pi*P
    _x1 = _x0*pb[1]
    _x2 = geom[0]*geom[0]
    _x3 = _x2*geom[2]*pb[2]*(geom[5] - 1.0)
    _x4 = math.sin(geom[3])
    _x5 = _x4*_x4
    _x6 = math.cos(geom[3])
    _x7 = _x6*_x6*_x6
    _x8 = geom[6]*_x7
    _x9 = geom[0]*geom[1]
    _x10 = geom[1]*geom[1]
    _x11 = 9.0*pb[2]
    _x12 = _x10*_x4
    _x13 = geom[0]*geom[2]
    _x14 = _x11*_x5
    _x15 = geom[1]*geom[2]
    _x16 = _x6*_x6
    _x17 = 3.0*geom[6]*_x4
    _x18 = 12.0*geom[4]*pb[2]
    _x19 = _x18*_x4*_x4*_x4
    _x20 = _x19*_x6
    _x21 = ((1.0/9.0))*(geom[0] - geom[1])*(9.0*geom[4]*_x10*_x4*_x6*pb[2] - geom[4]*_x13*_x14 - geom[4]*_x14*_x15 + 18.0*geom[4]*_x16*_x5*geom[0]*geom[2]*pb[2] + 18.0*geom[4]*_x16*_x5*geom[1]*geom[2]*pb[2] + 6.0*geom[4]*_x2*_x4*_x7*pb[2] + 6.0*geom[4]*_x4*_x7*geom[0]*geom[1]*pb[2] + 2.0*geom[6]*_x10*_x5*_x6 + 2.0*geom[6]*_x10*_x7 + 2.0*geom[6]*_x2*_x5*_x6 + 2.0*geom[6]*_x5*_x6*geom[0]*geom[1] - _x10*_x20 - _x11*_x12*_x6 - _x12*_x18*_x7 - _x13*_x16*_x17 - _x15*_x16*_x17 - _x19*_x2*_x6 - _x2*_x8 - _x20*_x9 + 9.0*_x5*geom[0]*geom[2]*pb[2] + 9.0*_x5*geom[1]*geom[2]*pb[2] - _x8*_x9)/_x5
    _x22 = _x0*pb[0]
    out[0] = -_x1*_x21 - _x1*_x3
    out[1] = _x21*_x22 + _x22*_x3
    out[2] = 0.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def lit_margins(pb, geom, out):
    """memo eq. (33): out[0] = min over the cone of cos(chi) (> 0 iff fully lit), out[1] = cos(chi) of the flat top (> 0 iff lit).

    Operation count after CSE: 12.
    """
    out[0] = -pb[2]*math.sin(geom[3]) - math.sqrt(pb[0]*pb[0] + pb[1]*pb[1])*math.cos(geom[3])
    out[1] = -pb[2]


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def validity_margins(y, p_ref, geom, out):
    """memo eq. (33) at the state: out = (min over the cone of cos(chi), cos(chi) of the flat top, |sin(theta)|); the shield is fully lit iff out[0] > 0 and out[1] > 0, and Euler angles are singular where out[2] -> 0.  Exactly independent of psi (proved in derive.codegen.validity_margins), emitted at psi = 0.

    Operation count after CSE: 32.
    """
    _x0 = math.cos(y[1])
    _x1 = math.sin(y[1])
    _x2 = math.sin(y[0])
    _x3 = _x2*p_ref[0]
    _x4 = math.cos(y[0])
    _x5 = _x4*p_ref[1]
    _x6 = _x0*p_ref[2] + _x1*_x3 - _x1*_x5
    out[0] = -_x6*math.sin(geom[3]) - math.sqrt((_x2*p_ref[1] + _x4*p_ref[0])*(_x2*p_ref[1] + _x4*p_ref[0]) + (-_x0*_x3 + _x0*_x5 + _x1*p_ref[2])*(-_x0*_x3 + _x0*_x5 + _x1*p_ref[2]))*math.cos(geom[3])
    out[1] = -_x6
    out[2] = abs(_x1)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def validity_margins_z(y, p_ref, geom, out):
    """memo eq. (33): validity_margins for p_hat along the reference Z axis (p_X = p_Y = 0 substituted; p_ref[0], p_ref[1] are not read).

    Operation count after CSE: 13.
    """
    _x0 = p_ref[2]*math.cos(y[1])
    _x1 = abs(math.sin(y[1]))
    out[0] = -_x0*math.sin(geom[3]) - _x1*math.cos(geom[3])*abs(p_ref[2])
    out[1] = -_x0
    out[2] = _x1


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_coefficients(geom, out):
    """out = (k1, k0) with the fully lit torque K = P (k1 p_z + k0) (z_hat x p_body), m^3 (memo eqs. 47-50; k0 = 0 if D = 0).

    Operation count after CSE: 89.
    """
    _x0 = math.sin(geom[3])
    _x1 = geom[1]*geom[1]*geom[1]
    _x2 = math.cos(geom[3])
    _x3 = 3.0*_x2
    _x4 = _x1*_x3
    _x5 = geom[1]*geom[1]
    _x6 = _x5*geom[0]
    _x7 = _x3*_x6
    _x8 = _x0*geom[2]
    _x9 = 3.0*_x8
    _x10 = _x5*_x9
    _x11 = geom[0]*geom[0]
    _x12 = _x11*_x9
    _x13 = geom[0]*geom[0]*geom[0]
    _x14 = geom[4]*_x2*_x2*_x2
    _x15 = 4.0*_x1
    _x16 = _x0*_x0
    _x17 = geom[4]*_x16*_x2
    _x18 = _x2*_x2
    _x19 = 6.0*geom[4]*_x8
    _x20 = _x18*_x5
    _x21 = 2.0*_x16
    out[0] = ((1.0/3.0))*math.pi*(geom[4]*_x10 - geom[4]*_x12 - geom[4]*_x4 + geom[4]*_x7 + geom[5]*_x12 - _x10 + _x11*_x18*_x19 + 2.0*_x13*_x14 - 4.0*_x13*_x17 + _x14*_x15 - 6.0*_x14*_x6 + _x15*_x17 - _x19*_x20 + _x4 - _x7)/_x0
    out[1] = -(1.0/9.0)*math.pi*geom[6]*_x2*(geom[0] - geom[1])*(3.0*_x0*_x2*geom[0]*geom[2] + 3.0*_x0*_x2*geom[1]*geom[2] + _x11*_x18 - _x11*_x21 + _x18*geom[0]*geom[1] - 2.0*_x20 - _x21*_x5 - _x21*geom[0]*geom[1])/_x16


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def G_parts(geom, inertia, P, out):
    """memo eq. (54): out = (G_C, G_T), 1/s^2 (specular model, D = 0).

    Operation count after CSE: 77.
    """
    _x0 = math.sin(geom[3])
    _x1 = geom[1]*geom[1]
    _x2 = math.cos(geom[3])
    _x3 = _x1*_x2
    _x4 = 3.0*_x0*geom[2]
    _x5 = _x2*_x2*_x2
    _x6 = geom[0]*geom[0]
    _x7 = 4.0*geom[4]*_x0*_x0
    _x8 = _x2*_x7
    _x9 = _x2*_x2
    _x10 = math.pi*P/inertia[0]
    out[0] = -(1.0/3.0)*_x10*(geom[0] - geom[1])*(6.0*geom[4]*_x0*_x9*geom[0]*geom[2] + 6.0*geom[4]*_x0*_x9*geom[1]*geom[2] + 3.0*geom[4]*_x1*_x2 - 4.0*geom[4]*_x1*_x5 - geom[4]*_x4*geom[0] - geom[4]*_x4*geom[1] + 2.0*geom[4]*_x5*_x6 + 2.0*geom[4]*_x5*geom[0]*geom[1] + 3.0*_x0*geom[0]*geom[2] + 3.0*_x0*geom[1]*geom[2] - _x3*_x7 - 3.0*_x3 - _x6*_x8 - _x8*geom[0]*geom[1])/_x0
    out[1] = -_x10*_x6*geom[2]*(geom[5] - 1.0)
