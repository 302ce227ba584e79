# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/emit_partly_lit.py, derive/flattop_torque.py, derive/kinematics.py, derive/partly_lit.py, derive/rigid_body.py, derive/rotations.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 1543
# Derivation source hash: 888fd8c2dbae8d2b
"""Partly lit shield (beyond the memo): cone torque for any lit fraction and the right-hand side using it."""
import math

import numba


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def shadow_arc(pb, geom, out):
    """the cone's dark arc is gamma0 - gamma_d < gamma < gamma0 + gamma_d; out = (gamma0, gamma_d, lit fraction of the azimuth 1 - gamma_d/pi), rad.  gamma_d = 0: fully lit; pi: top side dark.

    Operation count after CSE: 20.
    """
    _x0 = math.sin(geom[3])
    _x1 = math.atan2(math.sqrt(max(0.0, -_x0*_x0*pb[2]*pb[2] + (pb[0]*pb[0] + pb[1]*pb[1])*math.cos(geom[3])*math.cos(geom[3]))), -_x0*pb[2])
    out[0] = math.atan2(pb[1], pb[0])
    out[1] = _x1
    out[2] = -_x1/math.pi + 1.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_cone_partial(pb, geom, P, out):
    """torque on the cone frustum for any lit fraction, body frame, N m: memo eq. (47) where fully lit, the lit-arc closed form (derive/partly_lit.py) where partly lit, 0 where its top side is dark.  Specular A_C, Lambertian D_C.

    Operation count after CSE: 464.
    """
    _x0 = math.cos(geom[3])
    _x1 = _x0*_x0*_x0
    _x2 = geom[6]*_x1
    _x3 = geom[0]*geom[1]
    _x4 = geom[0]*geom[0]
    _x5 = math.sin(geom[3])
    _x6 = _x5*_x5
    _x7 = geom[1]*geom[1]
    _x8 = _x5*pb[2]
    _x9 = _x7*_x8
    _x10 = 9.0*_x0
    _x11 = geom[0]*geom[2]
    _x12 = _x6*pb[2]
    _x13 = 9.0*_x12
    _x14 = geom[1]*geom[2]
    _x15 = 3.0*_x5
    _x16 = _x0*_x0
    _x17 = geom[6]*_x16
    _x18 = _x14*_x15
    _x19 = _x5*_x5*_x5
    _x20 = _x19*pb[2]
    _x21 = 12.0*geom[4]
    _x22 = _x21*_x3
    _x23 = _x20*_x22
    _x24 = _x21*_x4
    _x25 = _x20*_x24
    _x26 = _x21*_x9
    _x27 = _x21*_x7
    _x28 = _x20*_x27
    _x29 = 1.0/_x6
    _x30 = geom[0] - geom[1]
    _x31 = ((1.0/9.0))*P*_x30
    _x32 = _x29*_x31
    _x33 = math.pi*_x32*(9.0*geom[4]*_x0*_x5*_x7*pb[2] + 6.0*geom[4]*_x1*_x4*_x5*pb[2] + 6.0*geom[4]*_x1*_x5*geom[0]*geom[1]*pb[2] - geom[4]*_x11*_x13 - geom[4]*_x13*_x14 + 18.0*geom[4]*_x16*_x6*geom[0]*geom[2]*pb[2] + 18.0*geom[4]*_x16*_x6*geom[1]*geom[2]*pb[2] + 2.0*geom[6]*_x0*_x4*_x6 + 2.0*geom[6]*_x0*_x6*_x7 + 2.0*geom[6]*_x0*_x6*geom[0]*geom[1] + 2.0*geom[6]*_x1*_x7 - _x0*_x23 - _x0*_x25 - _x0*_x28 - _x1*_x26 - _x10*_x9 - _x11*_x15*_x17 - _x17*_x18 - _x2*_x3 - _x2*_x4 + 9.0*_x6*geom[0]*geom[2]*pb[2] + 9.0*_x6*geom[1]*geom[2]*pb[2])
    _x34 = pb[0]*pb[0] + pb[1]*pb[1]
    _x35 = math.sqrt(_x34)
    _x36 = _x0*_x35
    _x37 = (_x36 + _x8 <= 0.0)
    _x38 = (-_x36 + _x8 >= 0.0)
    _x39 = pb[2]*pb[2]
    _x40 = _x39*_x6
    _x41 = max(0.0, _x16*_x34 - _x40)
    _x42 = math.sqrt(_x41)
    _x43 = _x40 + _x41
    _x44 = 1.0/math.sqrt(_x43)
    _x45 = 2.0*_x6
    _x46 = 3.0*_x3
    _x47 = 3.0*_x4
    _x48 = geom[6]*_x16*_x3
    _x49 = geom[6]*_x16*_x4
    _x50 = _x0*_x11
    _x51 = 6.0*_x40
    _x52 = _x39*_x5*_x5*_x5*_x5
    _x53 = 2.0*_x8
    _x54 = 6.0*geom[6]
    _x55 = _x16*_x34
    _x56 = _x55*_x7
    _x57 = _x0*_x0*_x0*_x0
    _x58 = _x10*_x34*_x5
    _x59 = _x55*_x6
    _x60 = _x33*(-math.atan2(_x42, -_x8)/math.pi + 1.0) + _x42*_x44*(((2.0/9.0))*geom[4]*P*_x16*_x29*_x30*_x35*_x41*(3.0*_x0*_x5*geom[0]*geom[2] + 3.0*_x0*_x5*geom[1]*geom[2] + _x16*_x4 - 2.0*_x16*_x7 + _x16*geom[0]*geom[1] - _x3*_x45 - _x4*_x45 - _x45*_x7)/_x43 + _x0*_x31*_x44*pb[2]*(18.0*geom[4]*_x0*_x6*geom[0]*geom[2]*pb[2] + 18.0*geom[4]*_x0*_x6*geom[1]*geom[2]*pb[2] + 6.0*geom[4]*_x16*_x4*_x5*pb[2] + 6.0*geom[4]*_x16*_x5*geom[0]*geom[1]*pb[2] + 3.0*geom[4]*_x4*_x5*pb[2] + 3.0*geom[4]*_x5*_x7*pb[2] + 3.0*geom[4]*_x5*geom[0]*geom[1]*pb[2] - geom[6]*_x0*_x18 - geom[6]*_x15*_x50 + 2.0*geom[6]*_x16*_x7 + 2.0*geom[6]*_x4*_x6 + 2.0*geom[6]*_x6*_x7 + 2.0*geom[6]*_x6*geom[0]*geom[1] - _x16*_x26 - _x23 - _x25 - _x28 - _x46*_x8 - _x47*_x8 - _x48 - _x49 - 3.0*_x9)/_x5 - _x32*(18.0*geom[4]*_x0*_x19*_x39*geom[0]*geom[2] + 18.0*geom[4]*_x0*_x19*_x39*geom[1]*geom[2] + 18.0*geom[4]*_x1*_x34*_x5*geom[0]*geom[2] + 18.0*geom[4]*_x1*_x34*_x5*geom[1]*geom[2] - geom[4]*_x11*_x58 - geom[4]*_x14*_x58 + 6.0*geom[4]*_x16*_x34*_x7 + 6.0*geom[4]*_x16*_x39*_x4*_x6 + 6.0*geom[4]*_x16*_x39*_x6*geom[0]*geom[1] + 6.0*geom[4]*_x34*_x4*_x57 + 6.0*geom[4]*_x34*_x57*geom[0]*geom[1] + 6.0*geom[4]*_x39*_x4*_x6 + 6.0*geom[4]*_x39*_x6*_x7 + 6.0*geom[4]*_x39*_x6*geom[0]*geom[1] - geom[4]*_x46*_x55 - geom[4]*_x47*_x55 + 4.0*geom[6]*_x16*_x5*_x7*pb[2] + 4.0*geom[6]*_x19*_x4*pb[2] + 4.0*geom[6]*_x19*_x7*pb[2] + 4.0*geom[6]*_x19*geom[0]*geom[1]*pb[2] - _x0*_x12*_x14*_x54 + 9.0*_x0*_x34*_x5*geom[0]*geom[2] + 9.0*_x0*_x34*_x5*geom[1]*geom[2] - _x12*_x50*_x54 - _x16*_x27*_x40 + 3.0*_x16*_x34*_x4 + 3.0*_x16*_x34*geom[0]*geom[1] - _x21*_x56*_x6 - _x22*_x52 - _x22*_x59 - _x24*_x52 - _x24*_x59 - _x27*_x34*_x57 - _x27*_x52 - _x3*_x51 - _x4*_x51 - _x48*_x53 - _x49*_x53 - _x51*_x7 - 6.0*_x56)/_x35)
    out[0] = ((-_x33*pb[1]) if _x37 else (0.0) if _x38 else (-_x60*pb[1]))
    out[1] = ((_x33*pb[0]) if _x37 else (0.0) if _x38 else (_x60*pb[0]))
    out[2] = 0.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_total_any(pb, geom, P, out):
    """torque_cone_partial + the flat top (memo eq. 49), body frame, N m.  The top term is valid only while p_z < 0 (top lit; the model assumes the body is shielded): the caller must check.

    Operation count after CSE: 475.
    """
    _x0 = math.pi*pb[1]
    _x1 = geom[0]*geom[0]
    _x2 = P*_x1*geom[2]*pb[2]*(geom[5] - 1.0)
    _x3 = math.cos(geom[3])
    _x4 = _x3*_x3*_x3
    _x5 = geom[6]*_x4
    _x6 = geom[0]*geom[1]
    _x7 = math.sin(geom[3])
    _x8 = _x7*_x7
    _x9 = geom[1]*geom[1]
    _x10 = _x7*pb[2]
    _x11 = _x10*_x9
    _x12 = 9.0*_x3
    _x13 = geom[0]*geom[2]
    _x14 = _x8*pb[2]
    _x15 = 9.0*_x14
    _x16 = geom[1]*geom[2]
    _x17 = 3.0*_x7
    _x18 = _x3*_x3
    _x19 = geom[6]*_x18
    _x20 = _x16*_x17
    _x21 = _x7*_x7*_x7
    _x22 = _x21*pb[2]
    _x23 = 12.0*geom[4]
    _x24 = _x23*_x6
    _x25 = _x22*_x24
    _x26 = _x1*_x23
    _x27 = _x22*_x26
    _x28 = _x11*_x23
    _x29 = _x23*_x9
    _x30 = _x22*_x29
    _x31 = 1.0/_x8
    _x32 = geom[0] - geom[1]
    _x33 = ((1.0/9.0))*P*_x32
    _x34 = _x31*_x33
    _x35 = _x34*(6.0*geom[4]*_x1*_x4*_x7*pb[2] - geom[4]*_x13*_x15 - geom[4]*_x15*_x16 + 18.0*geom[4]*_x18*_x8*geom[0]*geom[2]*pb[2] + 18.0*geom[4]*_x18*_x8*geom[1]*geom[2]*pb[2] + 9.0*geom[4]*_x3*_x7*_x9*pb[2] + 6.0*geom[4]*_x4*_x7*geom[0]*geom[1]*pb[2] + 2.0*geom[6]*_x1*_x3*_x8 + 2.0*geom[6]*_x3*_x8*_x9 + 2.0*geom[6]*_x3*_x8*geom[0]*geom[1] + 2.0*geom[6]*_x4*_x9 - _x1*_x5 - _x11*_x12 - _x13*_x17*_x19 - _x19*_x20 - _x25*_x3 - _x27*_x3 - _x28*_x4 - _x3*_x30 - _x5*_x6 + 9.0*_x8*geom[0]*geom[2]*pb[2] + 9.0*_x8*geom[1]*geom[2]*pb[2])
    _x36 = pb[0]*pb[0] + pb[1]*pb[1]
    _x37 = math.sqrt(_x36)
    _x38 = _x3*_x37
    _x39 = (_x10 + _x38 <= 0.0)
    _x40 = (_x10 - _x38 >= 0.0)
    _x41 = pb[2]*pb[2]
    _x42 = _x41*_x8
    _x43 = max(0.0, _x18*_x36 - _x42)
    _x44 = math.sqrt(_x43)
    _x45 = math.pi*_x35
    _x46 = _x42 + _x43
    _x47 = 1.0/math.sqrt(_x46)
    _x48 = 2.0*_x8
    _x49 = 3.0*_x6
    _x50 = 3.0*_x1
    _x51 = geom[6]*_x18*_x6
    _x52 = geom[6]*_x1*_x18
    _x53 = _x13*_x3
    _x54 = 6.0*_x42
    _x55 = _x41*_x7*_x7*_x7*_x7
    _x56 = 2.0*_x10
    _x57 = 6.0*geom[6]
    _x58 = _x18*_x36
    _x59 = _x58*_x9
    _x60 = _x3*_x3*_x3*_x3
    _x61 = _x12*_x36*_x7
    _x62 = _x58*_x8
    _x63 = _x44*_x47*(((2.0/9.0))*geom[4]*P*_x18*_x31*_x32*_x37*_x43*(_x1*_x18 - _x1*_x48 - 2.0*_x18*_x9 + _x18*geom[0]*geom[1] + 3.0*_x3*_x7*geom[0]*geom[2] + 3.0*_x3*_x7*geom[1]*geom[2] - _x48*_x6 - _x48*_x9)/_x46 + _x3*_x33*_x47*pb[2]*(6.0*geom[4]*_x1*_x18*_x7*pb[2] + 3.0*geom[4]*_x1*_x7*pb[2] + 6.0*geom[4]*_x18*_x7*geom[0]*geom[1]*pb[2] + 18.0*geom[4]*_x3*_x8*geom[0]*geom[2]*pb[2] + 18.0*geom[4]*_x3*_x8*geom[1]*geom[2]*pb[2] + 3.0*geom[4]*_x7*_x9*pb[2] + 3.0*geom[4]*_x7*geom[0]*geom[1]*pb[2] + 2.0*geom[6]*_x1*_x8 - geom[6]*_x17*_x53 + 2.0*geom[6]*_x18*_x9 - geom[6]*_x20*_x3 + 2.0*geom[6]*_x8*_x9 + 2.0*geom[6]*_x8*geom[0]*geom[1] - _x10*_x49 - _x10*_x50 - 3.0*_x11 - _x18*_x28 - _x25 - _x27 - _x30 - _x51 - _x52)/_x7 - _x34*(6.0*geom[4]*_x1*_x18*_x41*_x8 + 6.0*geom[4]*_x1*_x36*_x60 + 6.0*geom[4]*_x1*_x41*_x8 - geom[4]*_x13*_x61 - geom[4]*_x16*_x61 + 6.0*geom[4]*_x18*_x36*_x9 + 6.0*geom[4]*_x18*_x41*_x8*geom[0]*geom[1] + 18.0*geom[4]*_x21*_x3*_x41*geom[0]*geom[2] + 18.0*geom[4]*_x21*_x3*_x41*geom[1]*geom[2] + 18.0*geom[4]*_x36*_x4*_x7*geom[0]*geom[2] + 18.0*geom[4]*_x36*_x4*_x7*geom[1]*geom[2] + 6.0*geom[4]*_x36*_x60*geom[0]*geom[1] + 6.0*geom[4]*_x41*_x8*_x9 + 6.0*geom[4]*_x41*_x8*geom[0]*geom[1] - geom[4]*_x49*_x58 - geom[4]*_x50*_x58 + 4.0*geom[6]*_x1*_x21*pb[2] + 4.0*geom[6]*_x18*_x7*_x9*pb[2] + 4.0*geom[6]*_x21*_x9*pb[2] + 4.0*geom[6]*_x21*geom[0]*geom[1]*pb[2] + 3.0*_x1*_x18*_x36 - _x1*_x54 - _x14*_x16*_x3*_x57 - _x14*_x53*_x57 - _x18*_x29*_x42 + 3.0*_x18*_x36*geom[0]*geom[1] - _x23*_x59*_x8 - _x24*_x55 - _x24*_x62 - _x26*_x55 - _x26*_x62 - _x29*_x36*_x60 - _x29*_x55 + 9.0*_x3*_x36*_x7*geom[0]*geom[2] + 9.0*_x3*_x36*_x7*geom[1]*geom[2] - _x51*_x56 - _x52*_x56 - _x54*_x6 - _x54*_x9 - 6.0*_x59)/_x37) + _x45*(-math.atan2(_x44, -_x10)/math.pi + 1.0)
    out[0] = -_x0*_x2 + ((-_x0*_x35) if _x39 else (0.0) if _x40 else (-_x63*pb[1]))
    out[1] = math.pi*_x2*pb[0] + ((_x45*pb[0]) if _x39 else (0.0) if _x40 else (_x63*pb[0]))
    out[2] = 0.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_symtop_any(t, y, p, out):
    """dy/dt of the symmetric top (memo eq. 18) with the cone torque for any lit fraction plus the top; p = PARAMS followed by GEOM (params_vector).  Fully lit: identical in form to rhs_symtop.  Valid while the top is lit (p_z < 0).

    Operation count after CSE: 584.
    """
    _x0 = math.cos(y[1])
    _x1 = y[3]*y[4]
    _x2 = _x0*_x1
    _x3 = p[0] - p[1]
    _x4 = y[5]*y[4]
    _x5 = _x3*_x4
    _x6 = math.cos(y[2])
    _x7 = math.sin(y[2])
    _x8 = math.sin(y[1])
    _x9 = _x8*p[4]
    _x10 = math.sin(y[0])
    _x11 = _x10*_x6
    _x12 = math.cos(y[0])
    _x13 = _x12*_x7
    _x14 = _x10*_x7
    _x15 = _x7*_x9 + p[2]*(-_x0*_x14 + _x12*_x6) + p[3]*(_x0*_x13 + _x11)
    _x16 = _x0*p[4] + _x10*_x8*p[2] - _x12*_x8*p[3]
    _x17 = math.sin(p[11])
    _x18 = _x16*_x17
    _x19 = math.cos(p[11])
    _x20 = _x6*_x9 + p[2]*(-_x0*_x11 - _x13) + p[3]*(_x0*_x12*_x6 - _x14)
    _x21 = _x15*_x15 + _x20*_x20
    _x22 = math.sqrt(_x21)
    _x23 = _x19*_x22
    _x24 = p[8]*p[8]
    _x25 = math.pi*p[5]
    _x26 = _x16*_x24*_x25*p[10]*(p[13] - 1.0)
    _x27 = -_x18
    _x28 = _x17*_x17
    _x29 = _x16*_x16
    _x30 = _x28*_x29
    _x31 = _x19*_x19
    _x32 = _x21*_x31
    _x33 = max(0.0, -_x30 + _x32)
    _x34 = math.sqrt(_x33)
    _x35 = p[8]*p[9]
    _x36 = _x19*_x19*_x19
    _x37 = p[14]*_x36
    _x38 = p[9]*p[9]
    _x39 = p[8]*p[10]
    _x40 = p[14]*_x39
    _x41 = 3.0*_x17*_x31
    _x42 = p[9]*p[10]
    _x43 = p[14]*_x42
    _x44 = 9.0*_x39
    _x45 = _x16*_x28
    _x46 = 9.0*_x42
    _x47 = _x17*_x17*_x17
    _x48 = _x16*_x47
    _x49 = 12.0*p[12]
    _x50 = _x35*_x49
    _x51 = _x48*_x50
    _x52 = _x24*_x49
    _x53 = _x48*_x52
    _x54 = _x38*_x49
    _x55 = _x48*_x54
    _x56 = 1.0/_x28
    _x57 = p[8] - p[9]
    _x58 = ((1.0/9.0))*_x56*_x57
    _x59 = _x30 + _x33
    _x60 = 1.0/math.sqrt(_x59)
    _x61 = 2.0*_x28
    _x62 = p[5]*_x57
    _x63 = p[14]*_x31*_x35
    _x64 = p[14]*_x24*_x31
    _x65 = _x17*_x19
    _x66 = 3.0*_x65
    _x67 = 3.0*_x18
    _x68 = 3.0*_x24
    _x69 = _x31*_x54
    _x70 = 6.0*_x30
    _x71 = _x17*_x17*_x17*_x17*_x29
    _x72 = 2.0*_x18
    _x73 = 6.0*_x19*_x45
    _x74 = _x32*_x38
    _x75 = _x32*_x35
    _x76 = _x19*_x19*_x19*_x19
    _x77 = _x21*_x65
    _x78 = _x28*_x49
    _x79 = ((p[5]*(_x16*p[6] + p[7])) if (_x18 + _x23 <= 0.0) else (_x26) if (_x23 + _x27 <= 0.0) else (_x25*_x58*(-math.atan2(_x34, _x27)/math.pi + 1.0)*(9.0*p[12]*_x16*_x17*_x19*_x38 + 6.0*p[12]*_x16*_x17*_x24*_x36 + 6.0*p[12]*_x16*_x17*_x36*p[8]*p[9] + 18.0*p[12]*_x16*_x28*_x31*p[8]*p[10] + 18.0*p[12]*_x16*_x28*_x31*p[9]*p[10] - p[12]*_x44*_x45 - p[12]*_x45*_x46 + 2.0*p[14]*_x19*_x24*_x28 + 2.0*p[14]*_x19*_x28*_x38 + 2.0*p[14]*_x19*_x28*p[8]*p[9] + 2.0*p[14]*_x36*_x38 + 9.0*_x16*_x28*p[8]*p[10] + 9.0*_x16*_x28*p[9]*p[10] - 9.0*_x18*_x19*_x38 - _x18*_x36*_x54 - _x19*_x51 - _x19*_x53 - _x19*_x55 - _x24*_x37 - _x35*_x37 - _x40*_x41 - _x41*_x43) + _x26 + _x34*_x60*(((2.0/9.0))*p[12]*_x22*_x31*_x33*_x56*_x62*(3.0*_x17*_x19*p[8]*p[10] + 3.0*_x17*_x19*p[9]*p[10] + _x24*_x31 - _x24*_x61 - 2.0*_x31*_x38 + _x31*p[8]*p[9] - _x35*_x61 - _x38*_x61)/_x59 - p[5]*_x58*(18.0*p[12]*_x17*_x21*_x36*p[8]*p[10] + 18.0*p[12]*_x17*_x21*_x36*p[9]*p[10] + 18.0*p[12]*_x19*_x29*_x47*p[8]*p[10] + 18.0*p[12]*_x19*_x29*_x47*p[9]*p[10] + 6.0*p[12]*_x21*_x24*_x76 + 6.0*p[12]*_x21*_x31*_x38 + 6.0*p[12]*_x21*_x76*p[8]*p[9] + 6.0*p[12]*_x24*_x28*_x29*_x31 + 6.0*p[12]*_x24*_x28*_x29 + 6.0*p[12]*_x28*_x29*_x31*p[8]*p[9] + 6.0*p[12]*_x28*_x29*_x38 + 6.0*p[12]*_x28*_x29*p[8]*p[9] - p[12]*_x32*_x68 - p[12]*_x44*_x77 - p[12]*_x46*_x77 - 3.0*p[12]*_x75 + 4.0*p[14]*_x16*_x17*_x31*_x38 + 4.0*p[14]*_x16*_x24*_x47 + 4.0*p[14]*_x16*_x38*_x47 + 4.0*p[14]*_x16*_x47*p[8]*p[9] + 9.0*_x17*_x19*_x21*p[8]*p[10] + 9.0*_x17*_x19*_x21*p[9]*p[10] + 3.0*_x21*_x24*_x31 + 3.0*_x21*_x31*p[8]*p[9] - _x21*_x54*_x76 - _x24*_x70 - _x28*_x32*_x52 - _x30*_x69 - _x35*_x70 - _x38*_x70 - _x40*_x73 - _x43*_x73 - _x50*_x71 - _x52*_x71 - _x54*_x71 - _x63*_x72 - _x64*_x72 - _x74*_x78 - 6.0*_x74 - _x75*_x78)/_x22 + ((1.0/9.0))*_x16*_x19*_x60*_x62*(6.0*p[12]*_x16*_x17*_x24*_x31 + 3.0*p[12]*_x16*_x17*_x24 + 6.0*p[12]*_x16*_x17*_x31*p[8]*p[9] + 3.0*p[12]*_x16*_x17*_x38 + 3.0*p[12]*_x16*_x17*p[8]*p[9] + 18.0*p[12]*_x16*_x19*_x28*p[8]*p[10] + 18.0*p[12]*_x16*_x19*_x28*p[9]*p[10] + 2.0*p[14]*_x24*_x28 + 2.0*p[14]*_x28*_x38 + 2.0*p[14]*_x28*p[8]*p[9] + 2.0*p[14]*_x31*_x38 - p[14]*_x39*_x66 - p[14]*_x42*_x66 - _x18*_x68 - _x18*_x69 - _x35*_x67 - _x38*_x67 - _x51 - _x53 - _x55 - _x63 - _x64)/_x17)))
    _x80 = _x20*_x79
    _x81 = _x7*_x80
    _x82 = 1.0/p[0]
    _x83 = 1.0/_x8
    _x84 = _x82*_x83
    _x85 = y[3]*_x8
    _x86 = _x15*_x79
    _x87 = 1.0/math.tan(y[1])
    _x88 = y[4]*_x85
    _x89 = _x3*_x3
    _x90 = _x82*_x89
    _x91 = _x6*_x86*_x87
    _x92 = _x81*_x87
    _x93 = _x3*_x82
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = _x84*(p[0]*y[5]*y[4] - p[0]*_x2 + _x15*_x6*_x79 - _x2*_x3 - _x5 - _x81)
    out[4] = ((1.0/2.0))*y[3]*y[3]*_x3*_x82*math.sin(2.0*y[1]) + y[3]*y[5]*_x3*_x8*_x82 - y[5]*_x85 - _x6*_x80*_x82 - _x7*_x82*_x86
    out[5] = _x82*(-p[0]*_x1*_x83 + p[0]*_x4*_x87 + _x1*_x84*_x89 + _x3*_x88 + _x4*_x87*_x90 - 2.0*_x5*_x87 - _x88*_x90 - _x91*_x93 + _x91 + _x92*_x93 - _x92)/(_x3*_x82 - 1.0)
