# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/earth_orbit.py, derive/emit_general_body.py, derive/emit_sunline.py, derive/emit_sunline_bodies.py, derive/flattop_torque.py, derive/general_body.py, derive/kinematics.py, derive/quaternion.py, derive/rigid_body.py, derive/rotations.py, derive/sunline_bodies.py, derive/sunline_frame.py, derive/surface_force.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 1336
# Derivation source hash: 2e9843f6fe1fde09
"""Any rigid body and the quaternion state in the Sun-line frame (beyond the memo)."""
import math

import numba

SUNLINE_GENERAL_PARAMS = ('I_x', 'I_y', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0', 'n_orb', 'e_orb', 'M_0')


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_general_sunline(t, y, p, out):
    """dy/dt of any rigid body (principal moments I_x, I_y, I_z), Euler angles from the Sun-line frame (memo eq. 4 with the Sun-line body rate, derive/sunline_bodies.py), the fully lit shield and top (eqs. 47, 49), p_hat fixed in that frame, pressure P (1 AU/r)^2; p = SUNLINE_GENERAL_PARAMS.

    Operation count after CSE: 1108.
    """
    _x0 = math.sin(y[1])
    _x1 = 1.0/_x0
    _x2 = y[4]*_x1
    _x3 = math.sin(y[2])
    _x4 = _x3*_x3
    _x5 = y[5]*_x4
    _x6 = _x2*_x5
    _x7 = math.cos(y[2])
    _x8 = _x7*_x7
    _x9 = y[5]*_x8
    _x10 = _x2*_x9
    _x11 = 1.0/p[0]
    _x12 = p[1]*_x11
    _x13 = _x3*_x7
    _x14 = y[5]*_x13
    _x15 = y[3]*_x14
    _x16 = _x12*_x15
    _x17 = 1.0/p[1]
    _x18 = p[2]*_x17
    _x19 = _x15*_x18
    _x20 = p[2]*_x11
    _x21 = p[0]*_x17
    _x22 = math.cos(y[1])
    _x23 = y[3]*_x2
    _x24 = _x23*_x4
    _x25 = _x22*_x24
    _x26 = _x22*_x8
    _x27 = _x23*_x26
    _x28 = y[3]*y[3]
    _x29 = _x22*_x28
    _x30 = _x12*_x13
    _x31 = _x13*_x29
    _x32 = 1.0 - p[10]*p[10]
    _x33 = math.sqrt(_x32)
    _x34 = p[9]*t
    _x35 = p[11] + _x34
    _x36 = p[10]*math.sin(_x35)
    _x37 = _x35 + _x36
    _x38 = (_x36 - p[10]*math.sin(_x37))/(-p[10]*math.cos(_x37) + 1.0)
    _x39 = _x37 - _x38
    _x40 = -_x36 + _x38
    _x41 = (-_x40 - p[10]*math.sin(_x39))/(-p[10]*math.cos(_x39) + 1.0)
    _x42 = _x39 - _x41
    _x43 = _x40 + _x41
    _x44 = (-_x43 - p[10]*math.sin(_x42))/(-p[10]*math.cos(_x42) + 1.0)
    _x45 = _x42 - _x44
    _x46 = _x43 + _x44
    _x47 = -p[11] - _x34 + _x46 + (-_x46 - p[10]*math.sin(_x45))/(-p[10]*math.cos(_x45) + 1.0)
    _x48 = p[10]*math.cos(_x47) - 1.0
    _x49 = 1.0/(_x48*_x48)
    _x50 = _x33*_x49*p[9]
    _x51 = y[4]*_x50
    _x52 = math.cos(y[0])
    _x53 = _x4*_x52
    _x54 = _x51*_x53
    _x55 = _x52*_x8
    _x56 = _x51*_x55
    _x57 = math.sin(y[0])
    _x58 = _x1*_x57
    _x59 = _x5*_x50
    _x60 = _x58*_x59
    _x61 = _x50*_x9
    _x62 = _x58*_x61
    _x63 = p[9]*p[9]
    _x64 = 1.0/(_x48*_x48*_x48*_x48)
    _x65 = _x63*_x64
    _x66 = _x57*_x65
    _x67 = _x32*_x66
    _x68 = _x53*_x67
    _x69 = _x12*_x68
    _x70 = _x55*_x67
    _x71 = y[3]*_x50
    _x72 = _x58*_x71
    _x73 = _x4*_x72
    _x74 = _x22*_x73
    _x75 = _x26*_x72
    _x76 = _x3*_x50
    _x77 = _x52*_x7
    _x78 = y[3]*_x0
    _x79 = _x77*_x78
    _x80 = _x76*_x79
    _x81 = _x21*_x76
    _x82 = _x13*_x22
    _x83 = _x52*_x52
    _x84 = _x32*_x65
    _x85 = _x83*_x84
    _x86 = _x82*_x85
    _x87 = _x22*_x30
    _x88 = y[5]*_x1
    _x89 = _x22*_x77
    _x90 = _x76*_x89
    _x91 = _x88*_x90
    _x92 = _x81*_x89
    _x93 = _x12*_x71
    _x94 = _x22*_x22
    _x95 = _x1*_x77
    _x96 = _x3*_x95
    _x97 = _x94*_x96
    _x98 = _x18*_x94
    _x99 = _x71*_x96
    _x100 = _x20*_x71
    _x101 = _x21*_x94
    _x102 = _x0*_x57
    _x103 = p[8] + p[7]*(-_x0*_x52*p[4] + _x102*p[3] + _x22*p[5])
    _x104 = p[6]*_x103*_x49
    _x105 = _x104*_x7
    _x106 = _x0*p[5]
    _x107 = _x57*_x7
    _x108 = _x3*_x52
    _x109 = _x3*_x57
    _x110 = _x17*(_x106*_x3 + p[3]*(-_x109*_x22 + _x52*_x7) + p[4]*(_x107 + _x108*_x22))
    _x111 = _x1*_x105*_x110
    _x112 = _x107*_x22
    _x113 = _x106*_x7 + p[3]*(-_x108 - _x112) + p[4]*(-_x109 + _x22*_x52*_x7)
    _x114 = _x11*_x113
    _x115 = _x104*_x3
    _x116 = math.sin(_x47)
    _x117 = 2.0*_x116*_x33*p[10]
    _x118 = _x1*_x117*_x65
    _x119 = _x26*_x52
    _x120 = _x5*_x78
    _x121 = _x78*_x9
    _x122 = y[4]*_x14
    _x123 = y[3]*y[4]
    _x124 = _x0*_x26
    _x125 = _x0*_x4
    _x126 = _x53*_x71
    _x127 = _x55*_x71
    _x128 = _x22*_x52
    _x129 = _x128*_x59
    _x130 = _x128*_x61
    _x131 = y[5]*_x107*_x76
    _x132 = _x112*_x3
    _x133 = _x0*_x77
    _x134 = _x3*_x51
    _x135 = _x133*_x134
    _x136 = _x109*_x133*_x84
    _x137 = _x0*_x0
    _x138 = _x8*_x94
    _x139 = _x117*_x66
    _x140 = y[4]*y[4]
    _x141 = 1.0/p[2]
    _x142 = p[0]*_x141
    _x143 = _x22*_x6
    _x144 = _x10*_x22
    _x145 = y[4]*_x78
    _x146 = p[1]*_x141
    _x147 = _x13*_x28
    _x148 = _x102*_x71
    _x149 = _x22*_x54
    _x150 = _x119*_x51
    _x151 = _x57*_x57
    _x152 = _x13*_x84
    _x153 = _x22*_x60
    _x154 = _x22*_x62
    _x155 = _x119*_x67
    _x156 = _x73*_x94
    _x157 = _x138*_x72
    _x158 = _x78*_x90
    _x159 = _x152*_x83
    _x160 = _x159*_x94
    _x161 = _x22*_x22*_x22
    _x162 = y[5]*_x76*_x95
    out[0] = y[3]
    out[1] = y[4]
    out[2] = y[5]
    out[3] = -_x1*_x114*_x115 + _x10*_x18 - _x10*_x21 + _x10 - _x100*_x97 - _x101*_x99 + _x111 - _x118*_x119 - _x118*_x22*_x53 - _x12*_x25 + _x12*_x54 - _x12*_x6 - _x12*_x60 - _x12*_x74 - _x12*_x80 + _x12*_x88*_x90 - _x15*_x20 - _x15*_x21 + _x16 + _x18*_x27 + _x18*_x31 - _x18*_x56 + _x18*_x62 - _x18*_x70 + _x18*_x75 - _x18*_x80 - _x18*_x86 + _x18*_x91 + _x19 + _x20*_x25 - _x20*_x31 - _x20*_x54 + _x20*_x6 + _x20*_x60 - _x20*_x68 + _x20*_x74 + _x20*_x80 + _x20*_x86 - _x20*_x91 - _x21*_x27 - _x21*_x31 + _x21*_x56 - _x21*_x62 + _x21*_x70 - _x21*_x75 + _x21*_x82*_x85 - _x25 - _x27 + _x29*_x30 + _x54 + _x56 + _x6 + _x60 + _x62 + _x69 + _x74 + _x75 + _x79*_x81 - _x85*_x87 - _x88*_x92 + _x93*_x97 + _x98*_x99
    out[4] = p[0]*y[3]*y[5]*_x0*_x17*_x4 + p[0]*y[3]*y[4]*_x17*_x22*_x3*_x7 + p[0]*y[3]*_x17*_x22*_x3*_x33*_x49*_x57*_x7*p[9] + p[0]*y[3]*_x17*_x33*_x4*_x49*_x52*_x94*p[9] + p[0]*y[5]*y[4]*_x17*_x3*_x7 + p[0]*y[5]*_x17*_x22*_x33*_x4*_x49*_x52*p[9] + p[0]*y[5]*_x17*_x3*_x33*_x49*_x57*_x7*p[9] + p[0]*_x0*_x17*_x22*_x28*_x4 + p[1]*y[3]*y[5]*_x0*_x11*_x8 + p[1]*y[3]*_x11*_x33*_x49*_x52*_x8*_x94*p[9] + p[1]*y[5]*_x11*_x22*_x33*_x49*_x52*_x8*p[9] + p[1]*y[4]*_x0*_x11*_x3*_x33*_x49*_x52*_x7*p[9] + p[1]*_x0*_x11*_x22*_x28*_x8 + p[1]*_x0*_x11*_x3*_x32*_x52*_x57*_x63*_x64*_x7 + p[2]*y[3]*y[4]*_x11*_x22*_x3*_x7 + p[2]*y[3]*_x11*_x137*_x33*_x49*_x52*_x8*p[9] + p[2]*y[3]*_x11*_x22*_x3*_x33*_x49*_x57*_x7*p[9] + p[2]*y[3]*_x137*_x17*_x33*_x4*_x49*_x52*p[9] + p[2]*y[5]*y[4]*_x11*_x3*_x7 + p[2]*y[5]*_x11*_x3*_x33*_x49*_x57*_x7*p[9] + p[2]*y[4]*_x0*_x17*_x3*_x33*_x49*_x52*_x7*p[9] + p[2]*_x0*_x11*_x22*_x32*_x63*_x64*_x8*_x83 + p[2]*_x0*_x17*_x22*_x32*_x4*_x63*_x64*_x83 + p[2]*_x0*_x17*_x3*_x32*_x52*_x57*_x63*_x64*_x7 - _x100*_x138*_x52 - _x105*_x114 - _x110*_x115 - _x12*_x122 - _x12*_x124*_x85 - _x12*_x127*_x137 - _x12*_x131 - _x120*_x18 - _x120 - _x121*_x20 - _x121 - _x122*_x18 - _x123*_x18*_x82 - _x123*_x87 - _x124*_x20*_x28 - _x125*_x18*_x29 - _x125*_x21*_x22*_x85 - _x126*_x137*_x21 - _x126*_x98 - _x126 - _x127 - _x129*_x18 - _x129 - _x130*_x20 - _x130 - _x131*_x18 - _x132*_x18*_x71 - _x132*_x93 - _x135*_x20 - _x135*_x21 - _x136*_x20 - _x136*_x21 - _x139*_x4 - _x139*_x8
    out[5] = p[0]*y[3]*y[5]*_x17*_x22*_x3*_x7 + p[0]*y[3]*y[4]*_x0*_x141*_x8 + p[0]*y[3]*y[4]*_x1*_x17*_x8*_x94 + 2.0*p[0]*y[3]*_x0*_x141*_x22*_x3*_x33*_x49*_x52*_x7*p[9] + p[0]*y[3]*_x0*_x141*_x33*_x49*_x57*_x8*p[9] + p[0]*y[3]*_x1*_x161*_x17*_x3*_x33*_x49*_x52*_x7*p[9] + p[0]*y[3]*_x1*_x17*_x33*_x49*_x57*_x8*_x94*p[9] + p[0]*y[5]*y[4]*_x1*_x17*_x22*_x8 + p[0]*y[5]*_x1*_x17*_x22*_x33*_x49*_x57*_x8*p[9] + p[0]*y[5]*_x1*_x17*_x3*_x33*_x49*_x52*_x7*_x94*p[9] + p[0]*y[4]*_x141*_x22*_x33*_x49*_x52*_x8*p[9] + p[0]*_x137*_x141*_x28*_x3*_x7 + p[0]*_x141*_x22*_x32*_x52*_x57*_x63*_x64*_x8 + p[0]*_x141*_x3*_x32*_x63*_x64*_x7*_x83*_x94 + p[0]*_x17*_x28*_x3*_x7*_x94 + p[1]*y[3]*y[4]*_x0*_x141*_x4 + p[1]*y[3]*y[4]*_x1*_x11*_x4*_x94 + p[1]*y[3]*_x0*_x11*_x22*_x3*_x33*_x49*_x52*_x7*p[9] + p[1]*y[3]*_x0*_x141*_x33*_x4*_x49*_x57*p[9] + p[1]*y[3]*_x1*_x11*_x33*_x4*_x49*_x57*_x94*p[9] + p[1]*y[5]*y[4]*_x1*_x11*_x22*_x4 + p[1]*y[5]*_x1*_x11*_x22*_x33*_x4*_x49*_x57*p[9] + p[1]*y[4]*_x141*_x22*_x33*_x4*_x49*_x52*p[9] + 2.0*p[1]*y[4]*_x141*_x3*_x33*_x49*_x57*_x7*p[9] + p[1]*_x11*_x3*_x32*_x63*_x64*_x7*_x83*_x94 + p[1]*_x140*_x141*_x3*_x7 + p[1]*_x141*_x151*_x3*_x32*_x63*_x64*_x7 + p[1]*_x141*_x22*_x32*_x4*_x52*_x57*_x63*_x64 + p[2]*y[3]*y[5]*_x11*_x22*_x3*_x7 + p[2]*y[3]*_x0*_x17*_x22*_x3*_x33*_x49*_x52*_x7*p[9] + p[2]*y[3]*_x1*_x11*_x161*_x3*_x33*_x49*_x52*_x7*p[9] + p[2]*y[5]*_x1*_x11*_x3*_x33*_x49*_x52*_x7*_x94*p[9] + p[2]*y[4]*_x11*_x22*_x33*_x4*_x49*_x52*p[9] + p[2]*y[4]*_x17*_x22*_x33*_x49*_x52*_x8*p[9] + p[2]*_x11*_x22*_x32*_x4*_x52*_x57*_x63*_x64 + p[2]*_x11*_x28*_x3*_x7*_x94 + p[2]*_x17*_x22*_x32*_x52*_x57*_x63*_x64*_x8 + p[2]*_x17*_x3*_x32*_x63*_x64*_x7*_x83*_x94 + y[3]*y[4]*_x0 + y[3]*y[4]*_x1*_x4*_x94 + y[3]*y[4]*_x1*_x8*_x94 + y[4]*_x22*_x33*_x49*_x52*p[9] + p[6]*_x1*_x103*_x11*_x113*_x22*_x3*_x49 + 2.0*_x0*_x116*_x33*_x52*_x63*_x64*p[10] + 2.0*_x1*_x116*_x33*_x4*_x52*_x63*_x64*_x94*p[10] + 2.0*_x1*_x116*_x33*_x52*_x63*_x64*_x8*_x94*p[10] - _x101*_x159 - 2.0*_x107*_x134*_x142 - _x111*_x22 - _x12*_x149 - _x12*_x162*_x94 - _x13*_x140*_x142 - _x137*_x146*_x147 - _x138*_x18*_x23 - _x142*_x145*_x4 - _x142*_x148*_x4 - _x142*_x149 - _x142*_x151*_x152 - _x142*_x22*_x68 - _x143*_x20 - _x143 - _x144*_x18 - _x144 - _x145*_x146*_x8 - _x146*_x148*_x8 - _x146*_x150 - _x146*_x155 - 2.0*_x146*_x158 - _x146*_x160 - _x147*_x18*_x94 - _x148 - _x149 - _x150*_x21 - _x150 - _x153*_x20 - _x153 - _x154*_x18 - _x154 - _x155*_x21 - _x156*_x20 - _x156 - _x157*_x18 - _x157 - _x158*_x20 - _x16*_x22 - _x160*_x20 - _x161*_x18*_x99 - _x161*_x93*_x96 - _x162*_x98 - _x19*_x22 - _x20*_x24*_x94 - _x22*_x69 - _x28*_x30*_x94 - _x78*_x92


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def rhs_quat_sunline(t, y, p, out):
    """d/dt (q, Omega): q the attitude relative to the Sun-line frame, q' = (1/2) q (x) (0, Omega - R(q) (0, lambda', 0)), Omega the inertial body rate by Euler's equations (memo eq. 4), the fully lit shield and top torque of p_body = R(q) p_ref (eqs. 37, 47, 49) scaled by (1 AU/r)^2; p = SUNLINE_GENERAL_PARAMS.

    Operation count after CSE: 175.
    """
    _x0 = 2.0*y[0]
    _x1 = _x0*y[3]
    _x2 = 2.0*y[2]
    _x3 = _x1 + _x2*y[1]
    _x4 = y[1]*y[1]
    _x5 = y[3]*y[3]
    _x6 = y[0]*y[0]
    _x7 = y[2]*y[2]
    _x8 = _x6 + _x7
    _x9 = 1.0/(_x4 + _x5 + _x8)
    _x10 = p[9]*t
    _x11 = p[11] + _x10
    _x12 = p[10]*math.sin(_x11)
    _x13 = _x11 + _x12
    _x14 = (_x12 - p[10]*math.sin(_x13))/(-p[10]*math.cos(_x13) + 1.0)
    _x15 = _x13 - _x14
    _x16 = -_x12 + _x14
    _x17 = (-_x16 - p[10]*math.sin(_x15))/(-p[10]*math.cos(_x15) + 1.0)
    _x18 = _x15 - _x17
    _x19 = _x16 + _x17
    _x20 = (-_x19 - p[10]*math.sin(_x18))/(-p[10]*math.cos(_x18) + 1.0)
    _x21 = _x18 - _x20
    _x22 = _x19 + _x20
    _x23 = 1.0/((p[10]*math.cos(p[11] + _x10 - _x22 - (-_x22 - p[10]*math.sin(_x21))/(-p[10]*math.cos(_x21) + 1.0)) - 1.0)*(p[10]*math.cos(p[11] + _x10 - _x22 - (-_x22 - p[10]*math.sin(_x21))/(-p[10]*math.cos(_x21) + 1.0)) - 1.0))
    _x24 = _x23*_x9*p[9]*math.sqrt(1.0 - p[10]*p[10])
    _x25 = ((1.0/2.0))*y[4] - (1.0/2.0)*_x24*_x3
    _x26 = _x0*y[1]
    _x27 = -_x26 + 2.0*y[2]*y[3]
    _x28 = y[6] - _x24*_x27
    _x29 = ((1.0/2.0))*y[3]
    _x30 = -_x4
    _x31 = -_x5
    _x32 = _x30 + _x31 + _x8
    _x33 = y[5] - _x24*_x32
    _x34 = ((1.0/2.0))*y[2]
    _x35 = ((1.0/2.0))*y[1]
    _x36 = ((1.0/2.0))*y[0]
    _x37 = p[1]*y[5]
    _x38 = 1.0/p[0]
    _x39 = y[6]*_x38
    _x40 = _x9*p[3]
    _x41 = _x9*p[5]
    _x42 = _x9*p[4]
    _x43 = _x0*y[2]
    _x44 = _x6 - _x7
    _x45 = p[6]*_x23*(p[8] + p[7]*(_x27*_x42 + _x40*(_x43 + 2.0*y[1]*y[3]) + _x41*(_x30 + _x44 + _x5)))
    _x46 = 1.0/p[1]
    _x47 = y[4]*y[6]*_x46
    _x48 = y[4]/p[2]
    out[0] = -_x25*y[1] - _x28*_x29 - _x33*_x34
    out[1] = _x25*y[0] + _x28*_x34 - _x29*_x33
    out[2] = _x25*y[3] - _x28*_x35 + _x33*_x36
    out[3] = -_x25*y[2] + _x28*_x36 + _x33*_x35
    out[4] = -p[2]*y[5]*_x39 + _x37*_x39 + _x38*_x45*(-_x32*_x42 - _x40*(-_x1 + 2.0*y[1]*y[2]) - _x41*(_x2*y[3] + _x26))
    out[5] = -p[0]*_x47 + p[2]*_x47 + _x45*_x46*(_x3*_x42 + _x40*(_x31 + _x4 + _x44) + _x41*(-_x43 + 2.0*y[1]*y[3]))
    out[6] = p[0]*y[5]*_x48 - _x37*_x48


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def relative_rate_sunline(y, dlam, out):
    """Omega - R(q) (0, lambda', 0): the body's angular velocity relative to the Sun-line frame (body components) at y = (q, Omega).

    Operation count after CSE: 25.
    """
    _x0 = 2.0*y[0]
    _x1 = y[1]*y[1]
    _x2 = y[3]*y[3]
    _x3 = y[0]*y[0] + y[2]*y[2]
    _x4 = dlam/(_x1 + _x2 + _x3)
    out[0] = y[4] - _x4*(_x0*y[3] + 2.0*y[1]*y[2])
    out[1] = y[5] - _x4*(-_x1 - _x2 + _x3)
    out[2] = y[6] - _x4*(-_x0*y[1] + 2.0*y[2]*y[3])


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def omega_sunline_body(y, dlam, out):
    """the inertial body rate Omega (body components) of the Euler state y measured from the Sun-line frame: memo eq. (14) + R (0, lambda', 0).

    Operation count after CSE: 28.
    """
    _x0 = math.cos(y[2])
    _x1 = math.sin(y[2])
    _x2 = math.sin(y[1])
    _x3 = y[3]*_x2
    _x4 = dlam*math.sin(y[0])
    _x5 = math.cos(y[1])
    _x6 = dlam*math.cos(y[0])
    _x7 = _x5*_x6
    out[0] = y[4]*_x0 + _x0*_x4 + _x1*_x3 + _x1*_x7
    out[1] = -y[4]*_x1 + _x0*_x3 + _x0*_x7 - _x1*_x4
    out[2] = y[3]*_x5 + y[5] - _x2*_x6
