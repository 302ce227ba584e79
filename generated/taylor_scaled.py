# GENERATED FILE -- DO NOT EDIT.
# Produced by `make derive` (python -m symtop_gen.derive) from: derive/codegen.py, derive/cone_geometry.py, derive/cone_torque.py, derive/emit_scaled_state.py, derive/flattop_torque.py, derive/kinematics.py, derive/rigid_body.py, derive/rotations.py, derive/scaled_state.py, derive/surface_force.py, derive/taylor.py, derive/verify.py, symtop_gen/codegen/emitter.py
# SymPy 1.14.0; total operation count after CSE: 78
# Derivation source hash: 2bb2d8e8609df68c
"""Taylor-method recurrences of the scaled right-hand side: memo eqs. (18), (51)-(54) (beyond the memo); see derive/taylor.py.  N_ROWS rows of work space serve every kernel."""
import math

import numba

SCALED_STATE = ('v', 'theta', 'u', 'dv', 'dtheta', 'du')
SCALED_PARAMS = ('I_xy', 'I_z', 'p_X', 'p_Y', 'p_Z', 'P', 'k1', 'k0', 'W_phi', 'W_psi')
N_ROWS = 40
OPERATIONS = {'taylor_scaled': (('div', 1), ('lin', 16), ('mul', 12), ('sincos', 2), ('time', 1)), 'taylor_scaled_z': (('div', 1), ('lin', 10), ('mul', 7), ('sincos', 1))}


@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')
def taylor_scaled(t, y, p, order, C):
    """memo eqs. (18), (51)-(54) in the scaled state (beyond the memo): the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, v', theta', u') at y, time t, p = SCALED_PARAMS; any p_hat.

    C: float64[N_ROWS >= 40, >= order + 1], rows 0-5 the state, the rest the elementary operations' series (work space); order >= 1.  Nothing is allocated.
    Elementary operations per order: 1 div, 16 lin, 12 mul, 2 sincos; 8 operations on parameters once per call (op count 39).  The Cauchy-type sums of one level are fused into one loop.
    """
    R0 = C[0]
    R1 = C[1]
    R2 = C[2]
    R3 = C[3]
    R4 = C[4]
    R5 = C[5]
    R6 = C[6]
    R7 = C[7]
    R8 = C[8]
    R9 = C[9]
    R10 = C[10]
    R11 = C[11]
    R12 = C[12]
    R13 = C[13]
    R14 = C[14]
    R15 = C[15]
    R16 = C[16]
    R17 = C[17]
    R18 = C[18]
    R19 = C[19]
    R20 = C[20]
    R21 = C[21]
    R22 = C[22]
    R23 = C[23]
    R24 = C[24]
    R25 = C[25]
    R26 = C[26]
    R27 = C[27]
    R28 = C[28]
    R29 = C[29]
    R30 = C[30]
    R31 = C[31]
    R32 = C[32]
    R33 = C[33]
    R34 = C[34]
    R35 = C[35]
    R36 = C[36]
    R37 = C[37]
    R38 = C[38]
    R39 = C[39]
    _c0 = p[8]
    _c1 = 1.0
    _c2 = p[9]
    _c3 = p[1]
    _c4 = p[2]
    _c5 = -p[7]
    _c6 = -p[6]
    _c7 = -p[6]*p[4]
    _c8 = p[6]*p[3]
    _c9 = p[5]
    _c10 = p[3]
    _c11 = -1.0
    _c12 = 2.0*p[0]
    _c13 = 1.0/p[0]
    _c14 = p[0]
    _c15 = p[4]
    # order 0
    R0[0] = y[0]
    R1[0] = y[1]
    R2[0] = y[2]
    R3[0] = y[3]
    R4[0] = y[4]
    R5[0] = y[5]
    R12[0] = t
    for k in range(1, order + 1):
        R12[k] = 0.0
    R12[1] = 1.0
    R6[0] = math.sin(R1[0])
    R7[0] = math.cos(R1[0])
    R8[0] = R3[0] + _c0
    R9[0] = R5[0] + _c2
    R10[0] = R7[0]*R8[0]
    R11[0] = _c3*R10[0] + _c3*R9[0]
    R13[0] = _c0*R12[0] + R0[0]
    R14[0] = math.sin(R13[0])
    R15[0] = math.cos(R13[0])
    R16[0] = _c4*R14[0]
    R17[0] = R16[0]*R6[0]
    R18[0] = R15[0]*R6[0]
    R19[0] = _c6*R17[0] + _c7*R7[0] + _c8*R18[0] + _c5
    R20[0] = _c9*R19[0]
    R21[0] = R6[0]*R8[0]
    R22[0] = _c10*R14[0] + _c4*R15[0]
    R23[0] = R20[0]*R22[0]
    R24[0] = _c11*R11[0] + _c12*R10[0]
    R25[0] = R24[0]*R4[0]
    R26[0] = _c11*R23[0] + _c11*R25[0]
    _i27 = 1.0/R6[0]
    R27[0] = R26[0]*_i27
    R28[0] = _c13*R27[0]
    R29[0] = _c11*R11[0] + _c14*R10[0]
    R30[0] = R21[0]*R29[0]
    R31[0] = R16[0]*R7[0]
    R32[0] = R15[0]*R7[0]
    R33[0] = _c10*R32[0] + _c11*R31[0] + _c15*R6[0]
    R34[0] = R20[0]*R33[0]
    R35[0] = R30[0] + R34[0]
    R36[0] = _c13*R35[0]
    R37[0] = R21[0]*R4[0]
    R38[0] = R28[0]*R7[0]
    R39[0] = R37[0] + _c11*R38[0]
    R0[1] = R3[0]
    R1[1] = R4[0]
    R2[1] = R5[0]
    R3[1] = R28[0]
    R4[1] = R36[0]
    R5[1] = R39[0]
    for k in range(1, order):
        rk = 1.0/k
        rk1 = 1.0/(k + 1)
        R8[k] = R3[k]
        R9[k] = R5[k]
        a6 = 0.0
        a7 = 0.0
        for j in range(1, k + 1):
            ja6 = R4[j - 1]
            a6 += ja6*R7[k - j]
            a7 -= ja6*R6[k - j]
        R6[k] = a6*rk
        R7[k] = a7*rk
        R13[k] = _c0*R12[k] + R0[k]
        a10 = R7[0]*R8[k]
        a21 = R6[0]*R8[k]
        a14 = 0.0
        a15 = 0.0
        for j in range(1, k + 1):
            a10 += R7[j]*R8[k - j]
            a21 += R6[j]*R8[k - j]
            ja14 = j*R13[j]
            a14 += ja14*R15[k - j]
            a15 -= ja14*R14[k - j]
        R10[k] = a10
        R21[k] = a21
        R14[k] = a14*rk
        R15[k] = a15*rk
        R11[k] = _c3*R10[k] + _c3*R9[k]
        R16[k] = _c4*R14[k]
        R22[k] = _c10*R14[k] + _c4*R15[k]
        R24[k] = _c11*R11[k] + _c12*R10[k]
        R29[k] = _c11*R11[k] + _c14*R10[k]
        a17 = R16[0]*R6[k]
        a18 = R15[0]*R6[k]
        a25 = R24[0]*R4[k]
        a30 = R21[0]*R29[k]
        a31 = R16[0]*R7[k]
        a32 = R15[0]*R7[k]
        a37 = R21[0]*R4[k]
        for j in range(1, k + 1):
            a17 += R16[j]*R6[k - j]
            a18 += R15[j]*R6[k - j]
            a25 += R24[j]*R4[k - j]
            a30 += R21[j]*R29[k - j]
            a31 += R16[j]*R7[k - j]
            a32 += R15[j]*R7[k - j]
            a37 += R21[j]*R4[k - j]
        R17[k] = a17
        R18[k] = a18
        R25[k] = a25
        R30[k] = a30
        R31[k] = a31
        R32[k] = a32
        R37[k] = a37
        R19[k] = _c6*R17[k] + _c7*R7[k] + _c8*R18[k]
        R20[k] = _c9*R19[k]
        R33[k] = _c10*R32[k] + _c11*R31[k] + _c15*R6[k]
        a23 = R20[0]*R22[k]
        a34 = R20[0]*R33[k]
        for j in range(1, k + 1):
            a23 += R20[j]*R22[k - j]
            a34 += R20[j]*R33[k - j]
        R23[k] = a23
        R34[k] = a34
        R26[k] = _c11*R23[k] + _c11*R25[k]
        R35[k] = R30[k] + R34[k]
        R36[k] = _c13*R35[k]
        a27 = R26[k]
        for j in range(1, k + 1):
            a27 -= R6[j]*R27[k - j]
        R27[k] = a27*_i27
        R28[k] = _c13*R27[k]
        a38 = R28[0]*R7[k]
        for j in range(1, k + 1):
            a38 += R28[j]*R7[k - j]
        R38[k] = a38
        R39[k] = R37[k] + _c11*R38[k]
        R0[k + 1] = R3[k]*rk1
        R1[k + 1] = R4[k]*rk1
        R2[k + 1] = R5[k]*rk1
        R3[k + 1] = R28[k]*rk1
        R4[k + 1] = R36[k]*rk1
        R5[k + 1] = R39[k]*rk1


@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')
def taylor_scaled_z(t, y, p, order, C):
    """memo eqs. (18), (51)-(54) in the scaled state (beyond the memo): the normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, of the state x = (v, theta, u, v', theta', u') at y, time t, p = SCALED_PARAMS; p_hat along the reference Z axis (p_X = p_Y = 0, e.g. the Sun-line frame's (0, 0, -1)); p[2], p[3] are not read.

    C: float64[N_ROWS >= 26, >= order + 1], rows 0-5 the state, the rest the elementary operations' series (work space); order >= 1.  Nothing is allocated.
    Elementary operations per order: 1 div, 10 lin, 7 mul, 1 sincos; 7 operations on parameters once per call (op count 26).  The Cauchy-type sums of one level are fused into one loop.
    """
    R0 = C[0]
    R1 = C[1]
    R2 = C[2]
    R3 = C[3]
    R4 = C[4]
    R5 = C[5]
    R6 = C[6]
    R7 = C[7]
    R8 = C[8]
    R9 = C[9]
    R10 = C[10]
    R11 = C[11]
    R12 = C[12]
    R13 = C[13]
    R14 = C[14]
    R15 = C[15]
    R16 = C[16]
    R17 = C[17]
    R18 = C[18]
    R19 = C[19]
    R20 = C[20]
    R21 = C[21]
    R22 = C[22]
    R23 = C[23]
    R24 = C[24]
    R25 = C[25]
    _k0 = 1.0/p[0]
    _c0 = p[8]
    _c1 = 1.0
    _c2 = p[9]
    _c3 = p[1]
    _c4 = -1.0
    _c5 = 2.0*p[0]
    _c6 = -_k0
    _c7 = p[0]
    _c8 = p[7]
    _c9 = p[6]*p[4]
    _c10 = -p[5]*p[4]
    _c11 = _k0
    # order 0
    R0[0] = y[0]
    R1[0] = y[1]
    R2[0] = y[2]
    R3[0] = y[3]
    R4[0] = y[4]
    R5[0] = y[5]
    R6[0] = math.sin(R1[0])
    R7[0] = math.cos(R1[0])
    R8[0] = R3[0] + _c0
    R9[0] = R5[0] + _c2
    R10[0] = R7[0]*R8[0]
    R11[0] = _c3*R10[0] + _c3*R9[0]
    R12[0] = _c4*R11[0] + _c5*R10[0]
    R13[0] = R12[0]*R4[0]
    _i14 = 1.0/R6[0]
    R14[0] = R13[0]*_i14
    R15[0] = _c6*R14[0]
    R16[0] = _c4*R11[0] + _c7*R10[0]
    R17[0] = R16[0]*R8[0]
    R18[0] = _c9*R7[0] + _c8
    R19[0] = R17[0] + _c10*R18[0]
    R20[0] = R19[0]*R6[0]
    R21[0] = _c11*R20[0]
    R22[0] = R15[0]*R7[0]
    R23[0] = R4[0]*R6[0]
    R24[0] = R23[0]*R8[0]
    R25[0] = R24[0] + _c4*R22[0]
    R0[1] = R3[0]
    R1[1] = R4[0]
    R2[1] = R5[0]
    R3[1] = R15[0]
    R4[1] = R21[0]
    R5[1] = R25[0]
    for k in range(1, order):
        rk = 1.0/k
        rk1 = 1.0/(k + 1)
        R8[k] = R3[k]
        R9[k] = R5[k]
        a6 = 0.0
        a7 = 0.0
        for j in range(1, k + 1):
            ja6 = R4[j - 1]
            a6 += ja6*R7[k - j]
            a7 -= ja6*R6[k - j]
        R6[k] = a6*rk
        R7[k] = a7*rk
        R18[k] = _c9*R7[k]
        a10 = R7[0]*R8[k]
        a23 = R4[0]*R6[k]
        for j in range(1, k + 1):
            a10 += R7[j]*R8[k - j]
            a23 += R4[j]*R6[k - j]
        R10[k] = a10
        R23[k] = a23
        R11[k] = _c3*R10[k] + _c3*R9[k]
        R12[k] = _c4*R11[k] + _c5*R10[k]
        R16[k] = _c4*R11[k] + _c7*R10[k]
        a13 = R12[0]*R4[k]
        a17 = R16[0]*R8[k]
        a24 = R23[0]*R8[k]
        for j in range(1, k + 1):
            a13 += R12[j]*R4[k - j]
            a17 += R16[j]*R8[k - j]
            a24 += R23[j]*R8[k - j]
        R13[k] = a13
        R17[k] = a17
        R24[k] = a24
        R19[k] = R17[k] + _c10*R18[k]
        a20 = R19[0]*R6[k]
        a14 = R13[k]
        for j in range(1, k + 1):
            a20 += R19[j]*R6[k - j]
            a14 -= R6[j]*R14[k - j]
        R20[k] = a20
        R14[k] = a14*_i14
        R15[k] = _c6*R14[k]
        R21[k] = _c11*R20[k]
        a22 = R15[0]*R7[k]
        for j in range(1, k + 1):
            a22 += R15[j]*R7[k - j]
        R22[k] = a22
        R25[k] = R24[k] + _c4*R22[k]
        R0[k + 1] = R3[k]*rk1
        R1[k + 1] = R4[k]*rk1
        R2[k + 1] = R5[k]*rk1
        R3[k + 1] = R15[k]*rk1
        R4[k + 1] = R21[k]*rk1
        R5[k + 1] = R25[k]*rk1


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def validity_margins_z(y, p_ref, g, out):
    """memo eq. (33) in the scaled state, p_hat along Z (p_X = p_Y = 0): out = (cone lit margin, top lit margin, |sin(theta)|) as generated/shield_torque.py's validity_margins; g = (sin(alpha), cos(alpha)) from alpha_trig.

    Operation count after CSE: 11.
    """
    _x0 = p_ref[2]*math.cos(y[1])
    _x1 = math.sin(y[1])
    out[0] = -_x0*g[0] - g[1]*abs(_x1*p_ref[2])
    out[1] = -_x0
    out[2] = abs(_x1)


@numba.njit(cache=True, fastmath=False, error_model='numpy')
def alpha_trig(geom, out):
    """out = (sin(alpha), cos(alpha)) of the cone angle.

    Operation count after CSE: 2.
    """
    out[0] = math.sin(geom[3])
    out[1] = math.cos(geom[3])
