# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/band_torque.py, derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/emit_band_torque.py, derive/equations_of_motion.py, derive/flattop_torque.py, derive/kinematics.py, derive/precession.py, derive/rigid_body.py, derive/rotations.py, derive/surface_force.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 1146
# Derivation source hash: 616bc53f6d8a585f
"""Torque of the pressure on one band of an axisymmetric shape (beyond the memo; the memo's cone and flat top are special bands)."""
import math

import numba

N_COEF = 18


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def band_face_k(u, band, face):
    """k(u) of one face of one band, m^3 per unit pressure, with the torque K = P k(u) (z_hat x p_hat_body), u = z_hat . p_hat_body in [-1, 1]: the fully lit polynomial, the lit-arc closed form (partly lit) or 0 (dark), the cylinder's form when r1 == r0 (derive/band_torque.py; the memo's cone, eqs. 40-48, and flat top, eqs. 49-50, are special bands).  No shadows: the caller decides which faces are lit and unshadowed.

    Operation count after CSE: 537.
    """
    _x0 = band[0]*band[0]
    _x1 = band[1] - band[3]
    _x2 = -_x1
    _x3 = _x2*face[0]
    _x4 = _x3*u
    _x5 = _x0*_x4
    _x6 = face[2] + face[3]
    _x7 = band[0]*(band[1] + band[3])*((1.0) if (_x1 <= 0.0) else (-1.0))
    _x8 = u*u
    _x9 = 1.0 - _x8
    _x10 = max(0.0, _x9)
    _x11 = math.sqrt(_x10)
    _x12 = _x11*_x2
    _x13 = band[0] - band[2]
    _x14 = -_x13
    _x15 = _x14*_x14
    _x16 = _x2*_x2
    _x17 = _x15 + _x16
    _x18 = math.sqrt(_x17)
    _x19 = 6.0*band[0]
    _x20 = _x2*band[1]
    _x21 = _x14*_x14*_x14
    _x22 = 2.0*_x21
    _x23 = _x15*_x19
    _x24 = 3.0*band[0]
    _x25 = 6.0*_x14
    _x26 = _x0*_x25
    _x27 = 3.0*_x14
    _x28 = 2.0*_x14
    _x29 = _x16*_x24 + _x16*_x28 + _x19*_x20 + _x20*_x27 + _x22 + _x23 + _x26
    _x30 = 1.0/_x17
    _x31 = 4.0*face[1]
    _x32 = _x14*_x14*_x14*_x14
    _x33 = _x2*_x32
    _x34 = _x14*_x19
    _x35 = _x2*_x2*_x2
    _x36 = face[1]*_x35
    _x37 = 12.0*band[0]
    _x38 = face[1]*_x21
    _x39 = _x2*_x38
    _x40 = _x15*_x35
    _x41 = face[1]*_x16
    _x42 = _x41*band[1]
    _x43 = _x14*_x37
    _x44 = 12.0*face[1]
    _x45 = _x0*_x2
    _x46 = _x15*band[1]
    _x47 = 6.0*_x46
    _x48 = _x17*_x34
    _x49 = _x48*band[1]
    _x50 = 3.0*_x17
    _x51 = _x2*_x50
    _x52 = _x0*_x51
    _x53 = _x46*_x50
    _x54 = _x2*_x48
    _x55 = _x15*_x51
    _x56 = face[0]*u
    _x57 = _x14*_x56
    _x58 = _x15*_x8
    _x59 = (-_x16*_x9 + _x58 >= 0.0)
    _x60 = face[0]*face[0]
    _x61 = _x58*_x60
    _x62 = max(0.0, _x10*_x16 - _x58)
    _x63 = _x61 + _x62
    _x64 = ((1.0) if (_x3 >= 0.0) else (-1.0))
    _x65 = _x64*face[0]
    _x66 = _x41*_x65
    _x67 = 18.0*band[0]
    _x68 = _x17*band[1]
    _x69 = face[2]*_x18
    _x70 = _x24*_x35
    _x71 = _x69*_x70
    _x72 = face[3]*_x18
    _x73 = _x70*_x72
    _x74 = 9.0*_x17
    _x75 = _x4*_x74
    _x76 = _x46*_x56
    _x77 = _x16*band[1]
    _x78 = _x19*_x69
    _x79 = _x77*_x78
    _x80 = _x72*_x77
    _x81 = _x19*_x80
    _x82 = _x28*_x35
    _x83 = _x2*_x22
    _x84 = _x2*_x69
    _x85 = _x2*_x72
    _x86 = math.sqrt(_x62)
    _x87 = 1.0/math.sqrt(_x63)
    _x88 = _x44*_x65
    _x89 = _x14**5.0*_x8
    _x90 = face[1]*_x65
    _x91 = 36.0*band[0]
    _x92 = _x8*_x91
    _x93 = _x38*_x8
    _x94 = 36.0*_x0
    _x95 = _x3*_x64
    _x96 = _x95*band[1]
    _x97 = _x10*_x2*_x2*_x2*_x2
    _x98 = _x21*_x8
    _x99 = 12.0*_x98
    _x100 = _x58*_x67
    _x101 = _x10*band[1]
    _x102 = _x101*_x36*_x65
    _x103 = 18.0*_x14
    _x104 = _x10*_x16
    _x105 = _x104*_x65
    _x106 = _x64*u
    _x107 = _x106*_x69
    _x108 = 4.0*_x32
    _x109 = _x106*_x72
    _x110 = _x17*_x65
    _x111 = 6.0*_x110
    _x112 = _x21*_x37
    _x113 = _x100*_x110
    _x114 = _x0*_x8
    _x115 = _x103*_x110*_x114
    _x116 = _x107*_x15
    _x117 = 12.0*_x0
    _x118 = _x109*_x15
    _x119 = _x20*_x43
    _x120 = _x16*_x34
    _x121 = _x106*_x47
    _x122 = _x10*_x67*_x68*_x95
    _x123 = 4.0*_x16
    _x124 = _x74*band[0]
    _x125 = _x105*_x124
    _x126 = _x14*_x74
    _x127 = _x101*_x126*_x95
    _x128 = _x104*_x110*_x25
    _x129 = _x60*_x87
    _x130 = _x11*_x129
    _x131 = face[1]*_x130
    _x132 = _x61*_x87
    _x133 = _x11*_x132
    _x134 = _x130*_x98
    _x135 = _x32*_x4
    _x136 = _x11*_x87
    _x137 = 2.0*_x136
    _x138 = _x137*_x69
    _x139 = _x137*_x72
    _x140 = _x136*_x57
    _x141 = _x21*_x4
    _x142 = _x136*_x72
    _x143 = _x40*_x56
    _x144 = _x12*_x124*_x132
    _x145 = _x126*_x45*_x8
    _x146 = _x136*_x69
    _x147 = 6.0*_x15*_x5
    _x148 = 3.0*_x16*_x76
    return ((((1.0/3.0))*_x12*_x7*(face[1] + 3.0) + ((1.0/6.0))*math.pi*_x2*_x6*_x7 + ((1.0/2.0))*math.pi*_x5*(face[1] - 1.0)) if (_x13 == 0.0) else (-(1.0/3.0)*math.pi*_x30*_x56*(-face[1]*_x49 - face[1]*_x52 - face[1]*_x53 - face[1]*_x54 - face[1]*_x55 + _x15*_x44*_x45 + _x31*_x33 + _x31*_x40 + _x34*_x36 + _x37*_x39 + _x41*_x47 + _x42*_x43 + _x49 + _x52 + _x53 + _x54 + _x55) + ((1.0/9.0))*math.pi*_x2*_x29*_x6/_x18) if _x59 and (_x57 < 0.0) else (0.0) if _x59 else (-(2.0/9.0)*_x11*_x29*_x30*_x62**((3.0/2.0))*_x66/_x63**((3.0/2.0)) - (1.0/9.0)*_x30*(36.0*face[1]*_x0*_x15*_x2*face[0]*u - face[1]*_x0*_x75 + 36.0*face[1]*_x14*_x16*band[0]*face[0]*u*band[1] - face[1]*_x14*_x17*_x4*_x67 + 18.0*face[1]*_x14*_x35*band[0]*face[0]*u + 18.0*face[1]*_x15*_x16*face[0]*u*band[1] + 12.0*face[1]*_x15*_x35*face[0]*u - face[1]*_x15*_x75 + 36.0*face[1]*_x2*_x21*band[0]*face[0]*u + 12.0*face[1]*_x2*_x32*face[0]*u - face[1]*_x57*_x67*_x68 - face[1]*_x74*_x76 + 9.0*_x0*_x17*_x2*face[0]*u + 18.0*_x14*_x17*_x2*band[0]*face[0]*u + 18.0*_x14*_x17*band[0]*face[0]*u*band[1] + 9.0*_x15*_x17*_x2*face[0]*u + 9.0*_x15*_x17*face[0]*u*band[1] - _x23*_x84 - _x23*_x85 - _x26*_x84 - _x26*_x85 - _x27*_x69*_x77 - _x27*_x80 - _x69*_x82 - _x69*_x83 - _x71 - _x72*_x82 - _x72*_x83 - _x73 - _x79 - _x81)*math.atan2(_x86, _x57) + ((1.0/9.0))*_x30*_x86*_x87*(face[1]*_x105*_x14*_x94 + face[1]*_x105*_x15*_x91 - face[1]*_x113 - face[1]*_x115 - face[1]*_x122 - face[1]*_x125 - face[1]*_x127 - face[1]*_x128 + face[1]*_x144 + face[1]*_x58*_x91*_x96 + _x100*_x66 + _x102*_x103 + _x102*_x91 + 12.0*_x105*_x38 - _x107*_x108 - _x107*_x112 - _x107*_x119 - _x107*_x120 - _x108*_x109 - _x109*_x112 - _x109*_x119 - _x109*_x120 - _x111*_x93 + _x111*_x98 + _x113 - 36.0*_x114*_x130*_x39 + _x115 - _x116*_x117 - _x116*_x123 - _x117*_x118 - _x118*_x123 - _x12*_x129*_x44*_x89 - _x121*_x84 - _x121*_x85 + _x122 + _x125 + _x127 + _x128 - _x130*_x145 - _x130*_x36*_x99 + _x130*_x51*_x93 + _x131*_x145 - _x131*_x33*_x92 - _x133*_x36*_x67 - _x133*_x42*_x91 - 18.0*_x134*_x42 - _x134*_x51 + _x135*_x138 + _x135*_x139 + _x136*_x141*_x78 + _x138*_x143 + _x139*_x143 + _x14*_x88*_x97 + _x140*_x71 + _x140*_x73 + _x140*_x79 + _x140*_x81 + _x141*_x142*_x19 + _x142*_x147 + _x142*_x148 - _x144 + _x146*_x147 + _x146*_x148 + _x32*_x90*_x92 + _x65*_x93*_x94 + _x66*_x99 + _x67*_x90*_x97 + _x88*_x89 + 18.0*_x93*_x96)/_x11))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def band_face_coefficients(band, face, out):
    """the coefficient vector c (derive/band_torque.py, N_COEF = 18) of one face: c[0] kind (1 cylinder), c[1] u_b, c[2] sigma dr, c[3] dz^2, c[4] L^2, c[5:7] fully lit, c[7:10] cylinder, c[10:18] lit-arc coefficients; everything of band_face_k that does not depend on u, computed once per shape.

    Operation count after CSE: 418.
    """
    _x0 = band[0] - band[2]
    _x1 = band[1] - band[3]
    _x2 = -_x0
    _x3 = _x2*_x2
    _x4 = -_x1
    _x5 = _x4*_x4
    _x6 = _x3 + _x5
    _x7 = 1.0/math.sqrt(_x6)
    _x8 = _x2*face[0]
    _x9 = 3.0*face[2]
    _x10 = _x4*_x4*_x4
    _x11 = _x10*band[0]
    _x12 = _x11*_x9
    _x13 = 3.0*face[3]
    _x14 = _x11*_x13
    _x15 = 6.0*face[2]
    _x16 = _x5*band[1]
    _x17 = _x16*band[0]
    _x18 = _x15*_x17
    _x19 = 6.0*face[3]
    _x20 = _x17*_x19
    _x21 = 2.0*face[2]
    _x22 = _x10*_x2
    _x23 = _x21*_x22
    _x24 = _x2*_x2*_x2
    _x25 = _x24*_x4
    _x26 = _x21*_x25
    _x27 = 2.0*face[3]
    _x28 = _x22*_x27
    _x29 = _x25*_x27
    _x30 = _x15*_x4
    _x31 = _x3*band[0]
    _x32 = _x30*_x31
    _x33 = band[0]*band[0]
    _x34 = _x2*_x33
    _x35 = _x30*_x34
    _x36 = _x16*_x2
    _x37 = _x36*_x9
    _x38 = _x19*_x4
    _x39 = _x31*_x38
    _x40 = _x34*_x38
    _x41 = _x13*_x36
    _x42 = ((1.0/9.0))*_x7
    _x43 = _x2*_x2*_x2*_x2
    _x44 = 4.0*_x43
    _x45 = _x4*face[0]
    _x46 = face[1]*_x45
    _x47 = _x44*_x46
    _x48 = 6.0*_x8
    _x49 = face[1]*_x48
    _x50 = _x11*_x49
    _x51 = _x24*band[0]
    _x52 = 12.0*_x46
    _x53 = _x51*_x52
    _x54 = 4.0*_x3
    _x55 = face[1]*face[0]
    _x56 = _x10*_x54*_x55
    _x57 = 12.0*face[1]
    _x58 = _x17*_x57*_x8
    _x59 = _x33*_x45
    _x60 = math.pi*_x59
    _x61 = _x3*_x57
    _x62 = 6.0*_x3
    _x63 = _x16*_x55*_x62
    _x64 = _x48*_x6
    _x65 = _x64*band[0]
    _x66 = _x65*band[1]
    _x67 = 3.0*_x6
    _x68 = _x3*_x6
    _x69 = _x68*face[0]
    _x70 = 3.0*_x69*band[1]
    _x71 = _x4*_x65
    _x72 = _x45*_x68
    _x73 = 3.0*_x72
    _x74 = 1.0/_x6
    _x75 = ((1.0/3.0))*_x74
    _x76 = math.pi*face[2]
    _x77 = band[0]*((1.0) if (_x1 <= 0.0) else (-1.0))
    _x78 = _x4*band[1]
    _x79 = _x77*_x78
    _x80 = ((1.0/3.0))*_x79
    _x81 = math.pi*face[3]
    _x82 = _x5*_x77
    _x83 = ((1.0/6.0))*_x82
    _x84 = ((1.0/2.0))*_x60
    _x85 = -3.0*face[1]*_x33*_x4*_x6*face[0] + _x47 + _x50 + _x53 + _x56 + _x58 + _x59*_x61 + _x59*_x67 + _x63
    _x86 = _x42*(_x12 + _x14 + _x18 + _x20 + _x23 + _x26 + _x28 + _x29 + _x32 + _x35 + _x37 + _x39 + _x40 + _x41)
    _x87 = _x4*_x4*_x4*_x4
    _x88 = ((1.0) if (_x45 >= 0.0) else (-1.0))
    _x89 = _x55*_x88
    _x90 = 6.0*band[0]
    _x91 = _x89*_x90
    _x92 = 12.0*_x89
    _x93 = _x8*_x88
    _x94 = face[1]*_x93
    _x95 = _x24*_x88
    _x96 = _x55*_x95
    _x97 = 4.0*_x5*_x96
    _x98 = _x31*_x5
    _x99 = _x5*_x93
    _x100 = _x10*_x49*_x88*band[1] + _x11*_x92*band[1] + _x33*_x57*_x99 + _x87*_x91 + 4.0*_x87*_x94 + _x92*_x98 + _x97
    _x101 = _x67*band[0]
    _x102 = _x46*band[1]
    _x103 = 2.0*_x6
    _x104 = _x103*_x95
    _x105 = _x88*_x90
    _x106 = _x33*_x88
    _x107 = face[2]*_x88
    _x108 = face[3]*_x88
    _x109 = 12.0*_x107
    _x110 = 12.0*_x108
    _x111 = _x3*_x33
    _x112 = _x2*_x78*band[0]
    _x113 = _x2*_x5*_x90
    _x114 = _x62*_x78
    _x115 = _x5*_x54
    _x116 = _x101*_x5
    _x117 = _x67*_x78
    _x118 = _x105*_x6
    out[0] = ((1.0) if (_x0 == 0.0) else (0.0))
    out[1] = _x7*abs(_x1)
    out[2] = _x8
    out[3] = _x5
    out[4] = _x6
    out[5] = _x42*(math.pi*_x12 + math.pi*_x14 + math.pi*_x18 + math.pi*_x20 + math.pi*_x23 + math.pi*_x26 + math.pi*_x28 + math.pi*_x29 + math.pi*_x32 + math.pi*_x35 + math.pi*_x37 + math.pi*_x39 + math.pi*_x40 + math.pi*_x41)
    out[6] = _x75*(6.0*math.pi*face[1]*_x2*_x4*_x6*band[0]*face[0] + 6.0*math.pi*face[1]*_x2*_x6*band[0]*face[0]*band[1] + 3.0*math.pi*face[1]*_x3*_x4*_x6*face[0] + 3.0*math.pi*face[1]*_x3*_x6*face[0]*band[1] + 3.0*math.pi*face[1]*_x33*_x4*_x6*face[0] - math.pi*_x47 - math.pi*_x50 - math.pi*_x53 - math.pi*_x56 - math.pi*_x58 - _x60*_x61 - _x60*_x67 - math.pi*_x63 - math.pi*_x66 - math.pi*_x70 - math.pi*_x71 - math.pi*_x73)
    out[7] = _x76*_x80 + _x76*_x83 + _x80*_x81 + _x81*_x83
    out[8] = face[1]*_x84 - _x84
    out[9] = ((2.0/3.0))*face[1]*_x79 + ((1.0/3.0))*face[1]*_x82 + 2.0*_x79 + _x82
    out[10] = _x75*(6.0*face[1]*_x2*_x4*_x6*band[0]*face[0] + 6.0*face[1]*_x2*_x6*band[0]*face[0]*band[1] + 3.0*face[1]*_x3*_x4*_x6*face[0] + 3.0*face[1]*_x3*_x6*face[0]*band[1] - _x66 - _x70 - _x71 - _x73 - _x85)
    out[11] = _x86
    out[12] = -(1.0/9.0)*_x100*_x74
    out[13] = _x75*(3.0*face[1]*_x2*_x4*_x6*band[0]*face[0] + face[1]*_x3*_x4*_x6*face[0] - _x101*_x4*_x8 - _x72 - _x85)
    out[14] = _x86
    out[15] = _x75*(6.0*_x102*_x95 - _x104*_x55 + _x104*face[0] + _x105*_x69 - _x106*_x49*_x6 + _x106*_x64 + 4.0*_x2**5.0*_x89 + _x31*_x52*_x88*band[1] + 12.0*_x33*_x96 + _x43*_x92*band[0] - _x68*_x91 + 6.0*_x89*_x98 + _x97)
    out[16] = _x42*(-_x107*_x113 - _x107*_x114 - _x107*_x115 - _x107*_x44 - _x108*_x113 - _x108*_x114 - _x108*_x115 - _x108*_x44 - _x109*_x111 - _x109*_x112 - _x109*_x51 - _x110*_x111 - _x110*_x112 - _x110*_x51)
    out[17] = _x75*(_x100 - _x102*_x118 - _x103*_x5*_x94 + _x103*_x99 + _x116*_x88*face[0] - _x116*_x89 + _x117*_x93 - _x117*_x94 + _x118*_x45*band[1])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def face_regime(u, c):
    """0 dark, 1 fully lit, 2 partly lit, 3 cylinder: which form of k holds at u for the face with coefficient vector c.

    Operation count after CSE: 8.
    """
    _x0 = (c[3] - c[4]*u*u <= 0.0)
    return ((3.0) if (c[0] > (1.0/2.0)) else (1.0) if _x0 and (c[2]*u < 0.0) else (0.0) if _x0 else (2.0))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def face_k_full(u, c):
    """k of a fully lit face from c, m^3 (k = c5 + c6 u; the memo's eqs. 47, 49 for the cone and the top).

    Operation count after CSE: 2.
    """
    return c[5] + c[6]*u


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def face_k_cylinder(u, c):
    """k of a cylinder's face from c, m^3 (lit on half its circumference at every u).

    Operation count after CSE: 9.
    """
    return c[7] + c[8]*u + c[9]*math.sqrt(max(0.0, 1.0 - u*u))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def face_k_partial(u, c):
    """k of a partly lit face from c, m^3: the lit-arc closed form (valid where face_regime is 2: there q > 0).

    Operation count after CSE: 39.
    """
    _x0 = u*u
    _x1 = max(0.0, -_x0*c[4] + c[3])
    _x2 = math.sqrt(_x1)
    _x3 = c[2]*u
    _x4 = _x0*c[2]*c[2] + _x1
    _x5 = 1.0/math.sqrt(_x4)
    _x6 = math.sqrt(max(0.0, 1.0 - _x0))
    return _x2*_x5*(_x1*_x6*c[12]/_x4 + _x3*_x5*(c[13]*u + c[14]) + _x6*c[17] + (_x0*c[15] + c[16]*u)/_x6) + (c[10]*u + c[11])*math.atan2(_x2, _x3)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def band_breakpoint(band):
    """u_b = |z1 - z0| / L: for |u| < u_b both faces of the band are partly lit, for |u| >= u_b one is fully lit and the other dark (derive/band_torque.py).

    Operation count after CSE: 9.
    """
    _x0 = band[1] - band[3]
    return abs(_x0)/math.sqrt(_x0*_x0 + (-band[0] + band[2])*(-band[0] + band[2]))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def thermal_coefficient(optics):
    """E = (1 - A - D)(eps_lit - eps_other)/(eps_lit + eps_other) of a lit face, 0 if both emissivities are 0: thermal re-emission of the absorbed part along the face's normal, in units of the Lambertian term (McInnes 1999, sec. 2.6.2, B_f = B_b = 2/3).  optics = (A, D, eps_lit, eps_other).

    Operation count after CSE: 7.
    """
    _x0 = optics[2] + optics[3]
    return ((0.0) if (_x0 <= 0.0) else ((optics[2] - optics[3])*(-optics[0] - optics[1] + 1.0)/_x0))


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def torque_from_k(pb, k, P, out):
    """K = P k (z_hat x p_hat_body), body frame, N m, for the scalar k (m^3) of an axisymmetric shape (derive/band_torque.py: the band torque is along z_hat x p_hat).

    Operation count after CSE: 4.
    """
    _x0 = P*k
    out[0] = -_x0*pb[1]
    out[1] = _x0*pb[0]
    out[2] = 0.0


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def accel_symtop_scalar_k(y, p_ref, inertia, Pk, out):
    """memo eqs. (18), (51)-(54) fused for a torque K = Pk (z_hat x p_hat_body) with the scalar Pk = P k(u) (N m) given: (phi'', theta'', psi'') of the symmetric top, psi-free (codegen.fused_accelerations with k1 = 0, P k0 = Pk); y the Euler state, p_ref the reference-frame p_hat, inertia = (I_xy, I_z).

    Operation count after CSE: 50.
    """
    _x0 = 1.0/inertia[0]
    _x1 = math.sin(y[1])
    _x2 = math.cos(y[1])
    _x3 = y[3]*y[4]*_x2
    _x4 = inertia[0] - inertia[1]
    _x5 = math.cos(y[0])
    _x6 = math.sin(y[0])
    _x7 = _x0*(inertia[0]*y[5]*y[4] - inertia[0]*_x3 - y[5]*y[4]*_x4 + Pk*(_x5*p_ref[0] + _x6*p_ref[1]) - _x3*_x4)/_x1
    _x8 = y[3]*_x1
    out[0] = _x7
    out[1] = y[3]*y[3]*_x0*_x1*_x2*_x4 + y[3]*y[5]*_x0*_x1*_x4 - y[5]*_x8 - Pk*_x0*(_x1*p_ref[2] + _x2*_x5*p_ref[1] - _x2*_x6*p_ref[0])
    out[2] = y[4]*_x8 - _x2*_x7


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def accel_symtop_scalar_k_z(y, p_ref, inertia, Pk, out):
    """accel_symtop_scalar_k for p_hat along the reference Z axis (p_X = p_Y = 0 substituted, so phi drops out; p_ref[0], p_ref[1] are not read): memo eqs. (18), (51)-(54) fused for K = Pk (z_hat x p_hat_body).

    Operation count after CSE: 37.
    """
    _x0 = 1.0/inertia[0]
    _x1 = math.sin(y[1])
    _x2 = math.cos(y[1])
    _x3 = y[3]*y[4]*_x2
    _x4 = inertia[0] - inertia[1]
    _x5 = _x0*(inertia[0]*y[5]*y[4] - inertia[0]*_x3 - y[5]*y[4]*_x4 - _x3*_x4)/_x1
    _x6 = y[3]*_x1
    out[0] = _x5
    out[1] = y[3]*y[3]*_x0*_x1*_x2*_x4 + y[3]*y[5]*_x0*_x1*_x4 - y[5]*_x6 - Pk*_x0*_x1*p_ref[2]
    out[2] = y[4]*_x6 - _x2*_x5


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def axis_cosine_z(y, p_ref):
    """axis_cosine for p_hat along the reference Z axis (memo eq. 37, p_X = p_Y = 0): u = cos theta p_Z.

    Operation count after CSE: 2.
    """
    return p_ref[2]*math.cos(y[1])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def precession_rate_scalar_k(theta, phi, spin_rate, Pk, inertia, p_ref):
    """memo eq. (57) for a torque K = Pk (z_hat x p_hat_body) with the scalar Pk = P k(u) (N m) given: the fast-top precession rate Omega_phi (rad/s) at inclination theta, node phi, spin rate Omega_psi = psi' (rad/s); K_2 = Pk c_2 (derive/equations_of_motion.py, memo eq. 52).

    Operation count after CSE: 13.
    """
    _x0 = 1.0/math.tan(theta)
    return Pk*(_x0*p_ref[0]*math.sin(phi) - _x0*p_ref[1]*math.cos(phi) - p_ref[2])/(inertia[1]*spin_rate)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def axis_cosine(y, p_ref):
    """u = z_hat . p_hat_body (memo eq. 37, its z component): cos theta p_Z + sin theta (sin phi p_X - cos phi p_Y), psi-free.

    Operation count after CSE: 11.
    """
    _x0 = math.sin(y[1])
    return _x0*p_ref[0]*math.sin(y[0]) - _x0*p_ref[1]*math.cos(y[0]) + p_ref[2]*math.cos(y[1])
